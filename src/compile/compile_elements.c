/* Connections (spring-dampers, rigid attachments) and contacts: their
 * constants and the maps of their attachment and contact points. */
#include <string.h>

#include "compile/compile_internal.h"

int mg_compile_elements(const mgSpec* s, mgModel* m, char* err, size_t errsz) {
  for (int c = 0; c < s->nconn; c++) {
    const mgSpecConnection* cn = &s->conn[c];
    memcpy(m->conn_name[c], cn->name, MG_NAME_MAX);
    m->conn_type[c] = cn->type;
    m->conn_body[2 * c] = cn->body1;
    m->conn_body[2 * c + 1] = cn->body2;
    memcpy(&m->conn_k[3 * c], cn->k, sizeof(cn->k));
    memcpy(&m->conn_c[3 * c], cn->c, sizeof(cn->c));
    memcpy(&m->conn_kr[3 * c], cn->kr, sizeof(cn->kr));
    memcpy(&m->conn_cr[3 * c], cn->cr, sizeof(cn->cr));
    memcpy(&m->conn_f0[3 * c], cn->f0, sizeof(cn->f0));
    mg_point_map_make(m, cn->body1, cn->p1, &m->conn_map[2 * c]);
    mg_point_map_make(m, cn->body2, cn->p2, &m->conn_map[2 * c + 1]);
  }
  int k = 0;
  for (int c = 0; c < s->ncontact; c++) {
    const mgSpecContact* ct = &s->contact[c];
    memcpy(m->contact_name[c], ct->name, MG_NAME_MAX);
    m->contact_body[c] = ct->body;
    m->contact_enabled[c] = ct->enabled;
    memcpy(&m->contact_normal[3 * c], ct->normal, sizeof(ct->normal));
    m->contact_gap[c] = ct->gap;
    m->contact_k[c] = ct->k;
    m->contact_c[c] = ct->c;
    m->contact_mu[c] = ct->mu;
    m->contact_vslip[c] = ct->v_slip;
    for (int i = 0; i < ct->npoint; i++, k++) {
      m->cpt_contact[k] = c;
      mg_point_map_make(m, ct->body, &ct->point[3 * i], &m->cpt_map[k]);
    }
  }
  /* disturbance loads */
  int nt = 0;
  for (int c = 0; c < s->ndist; c++) {
    const mgSpecDisturbance* ds = &s->dist[c];
    memcpy(m->dist_name[c], ds->name, MG_NAME_MAX);
    m->dist_body[c] = ds->body;
    m->dist_shape[c] = ds->shape;
    m->dist_t0[c] = ds->t0;
    m->dist_T[c] = ds->T;
    memcpy(&m->dist_force[3 * c], ds->force, sizeof(ds->force));
    memcpy(&m->dist_moment[3 * c], ds->moment, sizeof(ds->moment));
    m->dist_tab0[c] = nt;
    m->dist_ntab[c] = ds->ntab;
    if (ds->ntab) {
      memcpy(&m->dtab_t[nt], ds->tab_t, (size_t)ds->ntab * sizeof(double));
      memcpy(&m->dtab_g[nt], ds->tab_g, (size_t)ds->ntab * sizeof(double));
    }
    nt += ds->ntab;
  }
  /* comfort points: channels NAME.ax, .ay, .az must not clash with a body's */
  for (int c = 0; c < s->ncomfort; c++) {
    const mgSpecComfort* cf = &s->comfort[c];
    for (int b = 0; b < s->nbody; b++)
      if (strcmp(s->body[b].name, cf->name) == 0)
        return mg_cerr(err, errsz, &cf->loc, "name",
                       "comfort point '%s' has the name of a body (their channels would clash)",
                       cf->name);
    memcpy(m->cft_name[c], cf->name, MG_NAME_MAX);
    m->cft_body[c] = cf->body;
    memcpy(&m->cft_point[3 * c], cf->point, sizeof(cf->point));
  }
  return 0;
}
