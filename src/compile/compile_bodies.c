/* Bodies: the rigid-attachment tree, generalised coordinates of root bodies,
 * body and CG maps, the generalised mass matrix M = sum G^T D G and the
 * Cholesky factors of its per-root blocks; and the size pass of mg_compile. */
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "compile/compile_internal.h"

/* parent of each body (-2 root, -1 fixed to the track, >= 0 body) and a
 * topological order; cycle and double-attachment checks */
static int build_tree(const mgSpec* s, int* parent, int* order, char* err, size_t errsz) {
  int nb = s->nbody;
  for (int b = 0; b < nb; b++) parent[b] = -2;
  for (int c = 0; c < s->nconn; c++) {
    const mgSpecConnection* cn = &s->conn[c];
    if (cn->type != MG_CONN_RIGID) continue;
    if (cn->body2 < 0 || cn->body2 >= nb)
      return mg_cerr(err, errsz, &cn->loc, "body2", "connection '%s': body2 must be a body",
                     cn->name);
    if (parent[cn->body2] != -2)
      return mg_cerr(err, errsz, &cn->loc, "body2", "body '%s' is rigidly attached twice",
                     s->body[cn->body2].name);
    parent[cn->body2] = cn->body1 >= 0 ? cn->body1 : -1;
  }
  /* order: repeatedly take bodies whose parent is placed */
  unsigned char* placed = calloc((size_t)nb + 1, 1);
  if (!placed) return mg_cerr(err, errsz, NULL, "bodies", "out of memory");
  int n = 0;
  for (int pass = 0; pass <= nb && n < nb; pass++)
    for (int b = 0; b < nb; b++) {
      if (placed[b]) continue;
      if (parent[b] < 0 || placed[parent[b]]) {
        placed[b] = 1;
        order[n++] = b;
      }
    }
  free(placed);
  if (n < nb)
    for (int b = 0; b < nb; b++)
      if (parent[b] >= 0) {
        const mgSpecBody* bd = &s->body[b];
        return mg_cerr(err, errsz, &bd->loc, "connections",
                       "rigid attachments of body '%s' form a cycle", bd->name);
      }
  return 0;
}

/* exact rotations (seed 001 eqs 2, 14-19): a free root body with roll,
 * pitch and yaw free, without rigid attachments, connections or contacts
 * (their point maps are linear) and not on a free-speed vehicle */
static int check_exact(const mgSpec* s, const int* parent, char* err, size_t errsz) {
  for (int b = 0; b < s->nbody; b++) {
    const mgSpecBody* bd = &s->body[b];
    if (bd->rotations != MG_ROT_EXACT) continue;
    const char* why = NULL;
    if (parent[b] != -2) why = "is rigidly attached";
    else if (!bd->free[3] || !bd->free[4] || !bd->free[5])
      why = "needs roll, pitch and yaw free";
    else if (bd->vehicle >= 0 && bd->vehicle < s->nvehicle &&
             s->vehicle[bd->vehicle].speed_mode == MG_SPEED_FREE)
      why = "is on a free-speed vehicle";
    for (int c = 0; c < s->nconn && !why; c++)
      if (s->conn[c].body1 == b || s->conn[c].body2 == b) why = "has a connection";
    for (int c = 0; c < s->ncontact && !why; c++)
      if (s->contact[c].body == b) why = "has a contact";
    if (why)
      return mg_cerr(err, errsz, &bd->loc, "rotations",
                     "body '%s' with exact rotations %s (supported: a free root body with "
                     "magnets only)",
                     bd->name, why);
  }
  return 0;
}

/* the tree into fresh arrays (caller frees) */
static int tree_alloc(const mgSpec* s, int** parent, int** order, char* err, size_t errsz) {
  *parent = malloc(((size_t)s->nbody + 1) * sizeof(int));
  *order = malloc(((size_t)s->nbody + 1) * sizeof(int));
  if (!*parent || !*order) return mg_cerr(err, errsz, NULL, "bodies", "out of memory");
  return build_tree(s, *parent, *order, err, errsz);
}

int mg_compile_sizes(const mgSpec* s, mgModelSizes* z, char* err, size_t errsz) {
  memset(z, 0, sizeof(*z));
  if (s->nbody == 0) {
    snprintf(err, errsz, "%s: model has no bodies", s->file ? s->file : "model");
    return -1;
  }
  z->nbody = s->nbody;
  int *parent = NULL, *order = NULL, rc = tree_alloc(s, &parent, &order, err, errsz);
  for (int b = 0; b < s->nbody && !rc; b++) {
    if (parent[b] != -2) continue;
    int nq = 0;
    for (int j = 0; j < 6; j++) nq += s->body[b].free[j] != 0;
    z->ndof += nq;
    z->nblock += nq > 0;
  }
  free(parent);
  free(order);
  if (rc) return -1;
  z->nconn = s->nconn;
  z->ncontact = s->ncontact;
  z->ndist = s->ndist;
  for (int k = 0; k < s->ndist; k++) z->ndtab += s->dist[k].ntab;
  for (int c = 0; c < s->ncontact; c++) z->ncpt += s->contact[c].npoint;
  z->ncomfort = s->ncomfort;
  z->nmag = s->nmag;
  for (int u = 0; u < s->nmag; u++) {
    z->nmagpt += s->mag[u].npoint;
    if (s->mag[u].accel == MG_ACCEL_SENSOR) z->nsensor += s->mag[u].npoint;
  }
  z->nvehicle = s->nvehicle;
  for (int v = 0; v < s->nvehicle; v++)
    if (s->vehicle[v].speed_mode == MG_SPEED_PROFILE) z->nprofile += s->vehicle[v].nprofile;
  z->nline = s->track.nline;
  z->ngroup = s->ngroup;
  z->nparam = s->nparam;
  z->npattern = s->scenario.nchannel;
  for (int q = 0; q < s->nmag; q++)
    if (s->mag[q].enabled) z->nroot += 2 * s->mag[q].npoint;
  return 0;
}

int mg_compile_bodies(const mgSpec* s, mgModel* m, char* err, size_t errsz) {
  int nb = s->nbody, ndof = 0;
  int *parent = NULL, *order = NULL;
  int rc = tree_alloc(s, &parent, &order, err, errsz);
  if (!rc) rc = check_exact(s, parent, err, errsz);
  if (rc) goto done;
  for (int b = 0; b < nb; b++) {
    const mgSpecBody* bd = &s->body[b];
    memcpy(m->body_name[b], bd->name, MG_NAME_MAX);
    m->body_exact[b] = bd->rotations == MG_ROT_EXACT;
    m->body_mass[b] = bd->mass;
    memcpy(&m->body_inertia[3 * b], bd->inertia, sizeof(bd->inertia));
    memcpy(&m->body_pos[3 * b], bd->pos, sizeof(bd->pos));
    m->body_vehicle[b] = bd->vehicle;
    m->body_group[b] = bd->group;
  }
  /* coordinates of root bodies, in body order */
  for (int b = 0; b < nb; b++)
    for (int j = 0; j < 6; j++) m->root_dof[6 * b + j] = -1;
  for (int b = 0; b < nb; b++) {
    if (parent[b] != -2) continue;
    for (int j = 0; j < 6; j++)
      if (s->body[b].free[j]) m->root_dof[6 * b + j] = ndof++;
  }
  /* body maps in topological order */
  for (int k = 0; k < nb; k++) {
    int b = order[k];
    double* T = &m->body_T[36 * b];
    if (parent[b] == -2) {
      m->body_root[b] = b;
      for (int i = 0; i < 6; i++) T[i * 6 + i] = 1;
    } else if (parent[b] == -1) {
      m->body_root[b] = -1;
    } else {
      int p = parent[b];
      double d[3], A[36];
      for (int i = 0; i < 3; i++) d[i] = s->body[b].pos[i] - s->body[p].pos[i];
      mg_offset_matrix(d, A);
      mg_matmul6(A, &m->body_T[36 * p], T);
      m->body_root[b] = m->body_root[p];
    }
  }
  for (int b = 0; b < nb; b++) {
    const double zero[3] = {0, 0, 0};
    mg_point_map_make(m, b, zero, &m->body_cg[b]);
  }
  for (int b = 0; b < nb; b++)
    for (int j = 0; j < 6; j++) {
      int q = m->root_dof[6 * b + j];
      if (q >= 0) {
        m->dof_body[q] = b;
        m->dof_axis[q] = j;
      }
    }
  /* generalised mass matrix M = sum G^T D G (column-major) */
  for (int b = 0; b < nb; b++) {
    const mgSpecBody* bd = &s->body[b];
    const mgPointMap* cg = &m->body_cg[b];
    double D[6] = {bd->mass, bd->mass, bd->mass, bd->inertia[0], bd->inertia[1], bd->inertia[2]};
    const double* T = &m->body_T[36 * b];
    for (int i = 0; i < 6; i++)
      for (int a = 0; a < 6; a++) {
        int qa = cg->dof[a];
        if (qa < 0 || T[i * 6 + a] == 0) continue;
        for (int c = 0; c < 6; c++) {
          int qc = cg->dof[c];
          if (qc < 0) continue;
          m->mass[(size_t)qc * ndof + qa] += T[i * 6 + a] * D[i] * T[i * 6 + c];
        }
      }
  }
  /* per-root blocks: coordinates of one root are numbered contiguously */
  int nblk = 0;
  for (int b = 0; b < nb; b++) {
    int q0 = -1, nq = 0;
    for (int j = 0; j < 6; j++)
      if (m->root_dof[6 * b + j] >= 0) {
        if (q0 < 0) q0 = m->root_dof[6 * b + j];
        nq++;
      }
    if (nq == 0) continue;
    int k = nblk++;
    m->block_n[k] = nq;
    m->block_q0[k] = q0;
    double* L = &m->block_chol[36 * k];
    for (int j = 0; j < nq; j++)
      for (int i = 0; i < nq; i++) L[j * nq + i] = m->mass[(size_t)(q0 + j) * ndof + q0 + i];
    int info = LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'L', nq, L, nq);
    if (info != 0) {
      int q = q0 + (info > 0 ? info - 1 : 0);
      const mgSpecBody* bd = &s->body[m->dof_body[q]];
      rc = mg_cerr(err, errsz, &bd->loc, "mass",
                   "mass matrix is singular at coordinate %s of body '%s'",
                   mg_dof_name(m->dof_axis[q]), bd->name);
      goto done;
    }
  }
done:
  free(parent);
  free(order);
  return rc;
}
