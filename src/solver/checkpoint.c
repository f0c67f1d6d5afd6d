/* Checkpoints of a simulation (sim.h, docs/reliability.md "Checkpoint and
 * restart").
 *
 * An integrator's internal history (CVODE's Nordsieck array and step-size
 * history, ARKODE's error-controller memory) cannot be saved, so a run with
 * checkpoints re-creates its stepper at every checkpoint time from the state
 * there, exactly as a run restarted from that checkpoint creates it at its
 * start: both continue with the same sequence of steps, and their rows are
 * the same bit for bit. (The re-creation restarts the multistep history, so
 * a run with checkpoints differs from one without them within the
 * integration tolerance.)
 *
 * The file is native binary (doubles and 64-bit integers of the machine
 * that wrote it): a header with the version, a fingerprint of the model
 * (sizes, solver options, parameter values), the time, the output and
 * controller sample indices, then the state vector, the sampled
 * controllers' memory, the ring of recycled spans, the stepper's own state,
 * and an FNV-1a checksum of everything before it. */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "maglev/status.h"
#include "solver/solver_internal.h"

#define MG_CKPT_MAGIC "MGCKPT1"
#define MG_CKPT_VERSION 1
#define MG_CKPT_MAX_BYTES (1L << 31) /* a checkpoint is read only up to this size */

typedef struct {
  char magic[8];
  int64_t version;
  uint64_t fingerprint;
  char stepper[16];
  double t, t0, rate;
  double every;       /* s, checkpoint_every of the writing run */
  int64_t k;          /* next output sample index */
  int64_t ksample;    /* next controller sample index */
  double next_sample; /* s */
  int64_t nx, ndisc, nring, nblob;
  int64_t ring_on, ring_nreset;
} Header;

/* FNV-1a over bytes */
static uint64_t fnv(uint64_t h, const void* p, size_t n) {
  const unsigned char* b = p;
  for (size_t i = 0; i < n; i++) h = (h ^ b[i]) * 1099511628211ull;
  return h;
}
#define FNV0 1469598103934665603ull

/* fingerprint of a model: sizes, solver options and parameter values (a
 * restart with another --set or another model is refused) */
static uint64_t fingerprint(const mgModel* m) {
  uint64_t h = FNV0;
  int64_t sz[] = {m->z.nx, m->z.ndisc, m->z.nmagpt, m->z.nsd, m->z.nbody, m->nchan, m->z.nparam};
  h = fnv(h, sz, sizeof(sz));
  const mgSpecSolver* so = &m->opt.solver;
  int64_t si[] = {so->method, so->erk_order, so->linsol, so->max_steps, so->coupling,
                  so->vehicle_integrator, so->coupling_maxit, so->relaxation, so->coupling_warn};
  double sd[] = {so->rtol, so->atol, so->max_step, so->init_step, so->dt, so->coupling_tol,
                 so->omega, m->sample_period};
  h = fnv(h, si, sizeof(si));
  h = fnv(h, sd, sizeof(sd));
  for (int p = 0; p < m->z.nparam; p++) {
    h = fnv(h, m->param_name[p], strlen(m->param_name[p]));
    h = fnv(h, &m->param_value[p], sizeof(double));
  }
  return h;
}

/* ---- writing */

typedef struct {
  FILE* f;
  uint64_t h;
  int bad;
} Out;

static void put(Out* o, const void* p, size_t n) {
  if (n == 0 || o->bad) return;
  if (fwrite(p, 1, n, o->f) != n) o->bad = 1;
  o->h = fnv(o->h, p, n);
}

int mg_sim_checkpoint_write(const mgSim* s, const char* path, char* msg, size_t msgsz) {
  const mgModel* m = s->m;
  const mgData* d = s->d;
  size_t nb = s->type->state_size ? s->type->state_size(s) : 0;
  double* blob = nb ? malloc(nb * sizeof(double)) : NULL;
  if (nb && !blob) {
    snprintf(msg, msgsz, "%s: out of memory", path);
    return MG_ERR_IO;
  }
  if (nb) s->type->state_save(s, blob);
  Header hd;
  memset(&hd, 0, sizeof(hd));
  memcpy(hd.magic, MG_CKPT_MAGIC, 8);
  hd.version = MG_CKPT_VERSION;
  hd.fingerprint = fingerprint(m);
  snprintf(hd.stepper, sizeof(hd.stepper), "%s", s->type->name);
  hd.t = s->t;
  hd.t0 = s->opt.t0;
  hd.rate = s->opt.rate;
  hd.every = s->opt.checkpoint_every;
  hd.k = s->k;
  hd.ksample = s->ksample;
  hd.next_sample = s->next_sample;
  hd.nx = m->z.nx;
  hd.ndisc = m->z.ndisc;
  hd.nring = s->ring.on ? s->ring.n : 0;
  hd.nblob = (int64_t)nb;
  hd.ring_on = s->ring.on;
  hd.ring_nreset = s->ring.nreset;
  /* a unique temporary name in the same directory, renamed when complete */
  char tmp[4200];
  const char* slash = strrchr(path, '/');
  if (slash)
    snprintf(tmp, sizeof(tmp), "%.*s/.maglev-%s.XXXXXX", (int)(slash - path), path, slash + 1);
  else
    snprintf(tmp, sizeof(tmp), ".maglev-%s.XXXXXX", path);
  int fd = mkstemp(tmp);
  Out o = {fd >= 0 ? fdopen(fd, "wb") : NULL, FNV0, 0};
  if (!o.f) {
    snprintf(msg, msgsz, "%s: cannot write: %s", path, strerror(errno));
    if (fd >= 0) close(fd), unlink(tmp);
    free(blob);
    return MG_ERR_IO;
  }
  put(&o, &hd, sizeof(hd));
  put(&o, d->x, (size_t)m->z.nx * sizeof(double));
  put(&o, d->disc, (size_t)m->z.ndisc * sizeof(double));
  for (int i = 0; i < hd.nring; i++) {
    int64_t v = s->ring.held[i];
    put(&o, &v, sizeof(v));
  }
  put(&o, blob, nb * sizeof(double));
  uint64_t h = o.h;
  if (!o.bad && fwrite(&h, sizeof(h), 1, o.f) != 1) o.bad = 1;
  int err = errno;
  if (fflush(o.f) || fsync(fileno(o.f))) o.bad = 1, err = errno;
  if (fclose(o.f)) o.bad = 1, err = errno;
  free(blob);
  if (o.bad || rename(tmp, path)) {
    if (!o.bad) err = errno;
    snprintf(msg, msgsz, "%s: cannot write the checkpoint: %s", path, strerror(err));
    unlink(tmp);
    return MG_ERR_IO;
  }
  return MG_OK;
}

/* ---- reading */

typedef struct {
  Header hd;
  double *x, *disc, *blob;
  int64_t* held;
} Ckpt;

static void ckpt_free(Ckpt* c) {
  free(c->x);
  free(c->disc);
  free(c->blob);
  free(c->held);
}

static int get(FILE* f, uint64_t* h, void* p, size_t n) {
  if (n == 0) return 0;
  if (fread(p, 1, n, f) != n) return -1;
  *h = fnv(*h, p, n);
  return 0;
}

/* read and verify a checkpoint file */
static int ckpt_read(const char* path, Ckpt* c, char* msg, size_t msgsz) {
  memset(c, 0, sizeof(*c));
  FILE* f = fopen(path, "rb");
  if (!f) {
    snprintf(msg, msgsz, "%s: cannot open the checkpoint: %s", path, strerror(errno));
    return MG_ERR_IO;
  }
  uint64_t h = FNV0, stored = 0;
  Header* hd = &c->hd;
  int rc = MG_ERR_IO;
  if (get(f, &h, hd, sizeof(*hd)) || memcmp(hd->magic, MG_CKPT_MAGIC, 8)) {
    snprintf(msg, msgsz, "%s: not a maglev checkpoint", path);
    goto done;
  }
  if (hd->version != MG_CKPT_VERSION) {
    snprintf(msg, msgsz, "%s: checkpoint version %lld, this maglev reads version %d", path,
             (long long)hd->version, MG_CKPT_VERSION);
    goto done;
  }
  /* sizes before any allocation (a damaged header is not a memory bomb) */
  int64_t lim = MG_CKPT_MAX_BYTES / (int64_t)sizeof(double);
  if (hd->nx < 0 || hd->nx > lim || hd->ndisc < 0 || hd->ndisc > lim || hd->nring < 0 ||
      hd->nring > lim || hd->nblob < 0 || hd->nblob > lim) {
    snprintf(msg, msgsz, "%s: damaged checkpoint (sizes)", path);
    goto done;
  }
  c->x = malloc(((size_t)hd->nx + 1) * sizeof(double));
  c->disc = malloc(((size_t)hd->ndisc + 1) * sizeof(double));
  c->held = malloc(((size_t)hd->nring + 1) * sizeof(int64_t));
  c->blob = malloc(((size_t)hd->nblob + 1) * sizeof(double));
  if (!c->x || !c->disc || !c->held || !c->blob) {
    snprintf(msg, msgsz, "%s: out of memory", path);
    goto done;
  }
  if (get(f, &h, c->x, (size_t)hd->nx * sizeof(double)) ||
      get(f, &h, c->disc, (size_t)hd->ndisc * sizeof(double)) ||
      get(f, &h, c->held, (size_t)hd->nring * sizeof(int64_t)) ||
      get(f, &h, c->blob, (size_t)hd->nblob * sizeof(double)) ||
      fread(&stored, sizeof(stored), 1, f) != 1) {
    snprintf(msg, msgsz, "%s: truncated checkpoint", path);
    goto done;
  }
  if (stored != h || fgetc(f) != EOF) {
    snprintf(msg, msgsz, "%s: damaged checkpoint (checksum)", path);
    goto done;
  }
  rc = MG_OK;
done:
  fclose(f);
  if (rc) ckpt_free(c);
  return rc;
}

int mg_sim_checkpoint_info(const char* path, double* t, double* every, char* msg, size_t msgsz) {
  Ckpt c;
  int rc = ckpt_read(path, &c, msg, msgsz);
  if (rc) return rc;
  *t = c.hd.t;
  *every = c.hd.every;
  ckpt_free(&c);
  return MG_OK;
}

int mg_sim_restart(const mgModel* m, mgData* d, const mgSimOptions* opt, const char* path,
                   mgOutputFn out, void* ctx, mgSim** sim, char* msg, size_t msgsz) {
  *sim = NULL;
  msg[0] = 0;
  Ckpt c;
  int rc = ckpt_read(path, &c, msg, msgsz);
  if (rc) return rc;
  const Header* hd = &c.hd;
  mgSim* s = NULL;
  if (hd->fingerprint != fingerprint(m) || hd->nx != m->z.nx || hd->ndisc != m->z.ndisc) {
    snprintf(msg, msgsz,
             "%s: the checkpoint was written by another model (sizes, solver options or "
             "parameter values differ)",
             path);
    rc = MG_ERR_INPUT;
    goto done;
  }
  if (hd->t0 != opt->t0 || hd->rate != opt->rate) {
    snprintf(msg, msgsz,
             "%s: the checkpoint's run started at t0 = %.17g s with rate %.17g Hz; the restart "
             "needs the same (got %.17g s, %.17g Hz)",
             path, hd->t0, hd->rate, opt->t0, opt->rate);
    rc = MG_ERR_INPUT;
    goto done;
  }
  if (!(opt->t1 >= hd->t)) {
    snprintf(msg, msgsz, "%s: the checkpoint is at t = %.17g s, after the end %.17g s", path,
             hd->t, opt->t1);
    rc = MG_ERR_INPUT;
    goto done;
  }
  rc = mg_sim_alloc(m, d, opt, out, ctx, &s, msg, msgsz);
  if (rc) goto done;
  if (strcmp(hd->stepper, s->type->name) != 0) {
    snprintf(msg, msgsz, "%s: the checkpoint is of the %s stepper, this model runs %s", path,
             hd->stepper, s->type->name);
    rc = MG_ERR_INPUT;
    goto done;
  }
  size_t nb = s->type->state_size ? s->type->state_size(s) : 0;
  if ((int64_t)nb != hd->nblob) {
    snprintf(msg, msgsz, "%s: the checkpoint's stepper state has %lld values, expected %zu", path,
             (long long)hd->nblob, nb);
    rc = MG_ERR_INPUT;
    goto done;
  }
  memcpy(d->x, c.x, (size_t)m->z.nx * sizeof(double));
  memcpy(d->disc, c.disc, (size_t)m->z.ndisc * sizeof(double));
  s->t = s->t_prev = d->t = hd->t;
  s->k = hd->k;
  s->ksample = hd->ksample;
  s->next_sample = hd->next_sample;
  rc = s->type->create(s, msg, msgsz);
  if (rc == MG_OK && nb) rc = s->type->state_load(s, c.blob, msg, msgsz);
  if (rc == MG_OK) rc = mg_ring_create(m, s->t, d->x, &s->ring);
  if (rc == MG_OK && (s->ring.on != hd->ring_on || (s->ring.on && s->ring.n != hd->nring))) {
    snprintf(msg, msgsz, "%s: the checkpoint's ring of spans does not match the model", path);
    rc = MG_ERR_INPUT;
  }
  if (rc == MG_OK && s->ring.on) {
    for (int i = 0; i < s->ring.n; i++) s->ring.held[i] = (long)c.held[i];
    s->ring.nreset = (long)hd->ring_nreset;
  }
  /* the data at the checkpoint's state (no sample: the run that wrote it
   * reported the one at this time) */
  if (rc == MG_OK && mg_sim_evaluate(s, s->t)) {
    snprintf(msg, msgsz, "t = %.6g s: cannot evaluate the checkpoint's state", s->t);
    rc = MG_ERR_INPUT;
  }
  if (rc == MG_OK) {
    long kc = s->k - 1; /* the sample index of the checkpoint */
    s->next_ckpt = mg_sim_next_checkpoint(s, kc);
  }
done:
  ckpt_free(&c);
  if (rc) {
    if (!msg[0]) snprintf(msg, msgsz, "%s: %s", path, mg_strerror(rc));
    mg_sim_free(s);
    return rc;
  }
  *sim = s;
  return MG_OK;
}
