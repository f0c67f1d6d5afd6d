/* The C side of the Python module (maglev_py.h). */
#include "maglev_py.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "maglev/maglev.h"
#include "maglev/stats.h"

void mgpy_sizes(const mgModel* m, mgpySizes* z) {
  memset(z, 0, sizeof(*z));
  z->nbody = m->z.nbody;
  for (int b = 0; b < m->z.nbody; b++) z->nroot += m->body_root[b] == b;
  z->ndof = m->z.ndof;
  z->nx = m->z.nx;
  for (int u = 0; u < m->z.nmag; u++) z->nmag_states += m->mag_nz[u] + m->mag_nzc[u];
  z->nsensor = m->z.nsensor;
  z->nstructure_states = m->st_x >= 0 ? 2 * m->z.nsd : 0;
  z->nsd = m->z.nsd;
  z->partitioned = m->st && m->opt.solver.coupling == MG_COUPLING_PARTITIONED;
  z->nmag = m->z.nmag;
  z->nmagpt = m->z.nmagpt;
  z->ncontact = m->z.ncontact;
  z->ncpt = m->z.ncpt;
  z->nvehicle = m->z.nvehicle;
  z->nparam = m->z.nparam;
  z->npattern = m->z.npattern;
  z->nchan = m->nchan;
  z->duration = m->opt.duration;
  z->rate = m->opt.rate;
  z->gravity = m->opt.gravity;
}

const char* mgpy_file(const mgModel* m) { return m->file; }
const char* mgpy_chan_name(const mgModel* m, int k) { return m->chan[k].name; }
const char* mgpy_chan_unit(const mgModel* m, int k) { return m->chan[k].unit; }
const char* mgpy_param_name(const mgModel* m, int p) { return m->param_name[p]; }
double mgpy_param_value(const mgModel* m, int p) { return m->param_value[p]; }
const char* mgpy_pattern(const mgModel* m, int i) { return m->pattern[i]; }
const char* mgpy_state_name(const mgModel* m, int i) { return m->state_name[i]; }
const char* mgpy_body_name(const mgModel* m, int b) { return m->body_name[b]; }
double mgpy_body_mass(const mgModel* m, int b) { return m->body_mass[b]; }

int mgpy_static_loads(const mgModel* m, mgpyEq* eq, mgpyPoint* pts, mgpyContact* cts) {
  mgData* d = mg_data_create(m);
  if (!d) return -1;
  mgEquilibriumOptions eo;
  mg_equilibrium_options_default(&eo);
  eo.method = MG_EQ_NEWTON;
  eo.problem = MG_EQP_MECHANICS;
  eo.maxit = 200; /* as maglev check */
  mgEquilibriumInfo info;
  char msg[512];
  eq->status = mg_equilibrium_solve(m, d, &eo, &info, msg, sizeof(msg));
  eq->iterations = info.iterations;
  eq->residual = info.residual;
  eq->method = info.method;
  for (int p = 0; p < m->z.nmagpt; p++) {
    int u = m->pt_mag[p];
    pts[p].name = m->pt_name[p];
    pts[p].unit = m->mag_name[u];
    pts[p].model = m->mag_unit[u].type->name;
    pts[p].F0 = m->mag_unit[u].F0;
    pts[p].force = d->fa[p];
    pts[p].vertical = d->fa[p] * m->mag_axis[3 * u + 2];
    pts[p].gap = d->kin[p].gap;
    pts[p].enabled = m->mag_enabled[u];
  }
  for (int k = 0; k < m->z.ncpt; k++) {
    cts[k].name = "";
    for (int j = 0; j < m->nchan; j++)
      if (m->chan[j].kind == MG_CH_CONTACT_N && m->chan[j].index == k) cts[k].name = m->chan[j].name;
    cts[k].N = d->contact_N[k];
  }
  mg_data_free(d);
  return 0;
}

int mgpy_linearize(const mgModel* m, int method, double* A, double* x, mgpyEq* eq, char* msg,
                   size_t msgsz) {
  mgData* d = mg_data_create(m);
  if (!d) {
    snprintf(msg, msgsz, "out of memory");
    return MG_ERR_MEMORY;
  }
  mgEquilibriumInfo info;
  memset(&info, 0, sizeof(info));
  int st = mg_equilibrium(m, d, method, &info, msg, msgsz);
  eq->status = st;
  eq->iterations = info.iterations;
  eq->residual = info.residual;
  eq->method = info.method;
  if (st == MG_OK) {
    st = mg_linearize(m, d, A);
    if (st != MG_OK) snprintf(msg, msgsz, "linearisation: %s", mg_strerror(st));
  }
  memcpy(x, d->x, (size_t)m->z.nx * sizeof(double));
  mg_data_free(d);
  return st;
}

struct mgpySS {
  mgStateSpace* ss;
  mgData* d;
};

void mgpy_ss_free(mgpySS* s) {
  if (!s) return;
  mg_ss_free(s->ss);
  mg_data_free(s->d);
  free(s);
}

mgpySS* mgpy_ss_create(const mgModel* m, const double* x, int nin, const char* const* in, int nout,
                       const char* const* out, char* msg, size_t msgsz) {
  mgpySS* s = calloc(1, sizeof(*s));
  if (s) s->d = mg_data_create(m);
  if (!s || !s->d) {
    snprintf(msg, msgsz, "out of memory");
    mgpy_ss_free(s);
    return NULL;
  }
  memcpy(s->d->x, x, (size_t)m->z.nx * sizeof(double));
  if (mg_ss_build(m, s->d, nin, in, nout, out, &s->ss, msg, msgsz) != MG_OK) {
    mgpy_ss_free(s);
    return NULL;
  }
  return s;
}

void mgpy_ss_sizes(const mgpySS* s, int* nu, int* ny) {
  *nu = s->ss->nu;
  *ny = s->ss->ny;
}

void mgpy_ss_copy(const mgpySS* s, double* B, double* C, double* D) {
  const mgStateSpace* ss = s->ss;
  memcpy(B, ss->B, (size_t)ss->nx * ss->nu * sizeof(double));
  memcpy(C, ss->C, (size_t)ss->ny * ss->nx * sizeof(double));
  memcpy(D, ss->D, (size_t)ss->ny * ss->nu * sizeof(double));
}

const char* mgpy_ss_input(const mgpySS* s, int j) { return s->ss->in[j].name; }
const char* mgpy_ss_input_unit(const mgpySS* s, int j) { return s->ss->in[j].unit; }
const char* mgpy_ss_output(const mgpySS* s, int i) { return s->ss->m->chan[s->ss->out[i]].name; }

int mgpy_modes(int n, const double* A, int sort, mgpyMode* modes, int* nmodes, double* wr,
               double* wi, double* vr) {
  size_t nw = mg_modes_work_size(n), ne = mg_eig_work_size(n);
  double* w = malloc((nw > ne ? nw : ne) * sizeof(double) + 1);
  mgMode* md = malloc((size_t)(n > 0 ? n : 1) * sizeof(mgMode));
  if (!w || !md) {
    free(w);
    free(md);
    return MG_ERR_MEMORY;
  }
  int st = mg_modes_compute(n, A, (mgtModeSort)sort, md, nmodes, wr, wi, w);
  for (int k = 0; st == MG_OK && k < *nmodes; k++) {
    mgpyMode* o = &modes[k];
    o->re = md[k].re;
    o->im = md[k].im;
    o->freq_hz = md[k].freq_hz;
    o->damping = md[k].damping;
    o->tau = md[k].tau;
    o->is_pair = md[k].is_pair;
    o->eig_index = md[k].eig_index;
    o->ndom = md[k].ndom < 4 ? md[k].ndom : 4;
    for (int j = 0; j < o->ndom; j++) {
      o->dom_state[j] = md[k].dom_state[j];
      o->dom_share[j] = md[k].dom_share[j];
    }
  }
  /* the eigenvectors (the same eigenvalues, LAPACK dgeev) */
  if (st == MG_OK && vr) {
    double* wr2 = malloc((size_t)(n > 0 ? n : 1) * 2 * sizeof(double));
    st = wr2 ? mg_eig(n, A, wr2, wr2 + n, vr, w) : MG_ERR_MEMORY;
    free(wr2);
  }
  free(w);
  free(md);
  return st;
}

/* ---- runs */

struct mgpyRun {
  const mgModel* m;
  mgData* d;
  int n;            /* channels recorded */
  int* sel;         /* (n) */
  long rows, cap;   /* rows recorded, capacity */
  double* buf;      /* (cap x (n + 1)) */
  int oom;
  char* outdir;
  unsigned formats;
  mgComfortRun* comfort; /* the comfort points' meters (NULL: none) */
  char* comfort_json;    /* `"comfort": {...}` of the last run, "" */
};

void mgpy_run_free(mgpyRun* r) {
  if (!r) return;
  mg_data_free(r->d);
  free(r->sel);
  free(r->buf);
  free(r->outdir);
  mg_comfort_run_free(r->comfort);
  free(r->comfort_json);
  free(r);
}

mgpyRun* mgpy_run_create(const mgModel* m, int nsel, const int* sel, const char* outdir,
                         unsigned formats, char* err, size_t errsz) {
  mgpyRun* r = calloc(1, sizeof(*r));
  if (r) {
    r->m = m;
    r->n = nsel;
    r->d = mg_data_create(m);
    r->sel = malloc((size_t)(nsel > 0 ? nsel : 1) * sizeof(int));
    r->formats = formats;
    if (outdir) {
      r->outdir = malloc(strlen(outdir) + 1);
      if (r->outdir) strcpy(r->outdir, outdir);
    }
  }
  if (!r || !r->d || !r->sel || (outdir && !r->outdir)) {
    snprintf(err, errsz, "out of memory");
    mgpy_run_free(r);
    return NULL;
  }
  memcpy(r->sel, sel, (size_t)nsel * sizeof(int));
  return r;
}

typedef struct {
  mgpyRun* run;
  mgRecorder* rec;
  double t_rec; /* s, first recorded time (scenario settle_time) */
} SampleCtx;

/* one output sample: the selected channels into the buffer (grown rarely:
 * it is sized for the whole run up front), and to the recorder */
static int sample(const mgModel* m, const mgData* d, void* ctx) {
  SampleCtx* c = ctx;
  mgpyRun* r = c->run;
  if (d->t < c->t_rec - 1e-9) return 0; /* settle phase: not recorded */
  if (r->rows == r->cap) {
    long cap = r->cap ? 2 * r->cap : 1024;
    double* b = realloc(r->buf, (size_t)cap * (size_t)(r->n + 1) * sizeof(double));
    if (!b) {
      r->oom = 1;
      return 1; /* stops the run (MG_ERR_INTERRUPT) */
    }
    r->buf = b;
    r->cap = cap;
  }
  double* row = r->buf + (size_t)r->rows * (size_t)(r->n + 1);
  row[0] = d->t;
  for (int i = 0; i < r->n; i++) row[i + 1] = mg_channel_value(m, d, r->sel[i]);
  r->rows++;
  if (r->comfort) mg_comfort_run_sample(m, d, r->comfort);
  return c->rec ? mg_recorder_sample(m, d, c->rec) : 0;
}

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int mgpy_run(mgpyRun* r, double duration, double rate, mgpyStats* out, int* io_error, char* msg,
             size_t msgsz) {
  const mgModel* m = r->m;
  double w0 = now();
  *io_error = 0;
  msg[0] = 0;
  memset(out, 0, sizeof(*out));
  mgSimOptions opt;
  mg_sim_options_default(m, &opt);
  if (duration > 0) opt.t1 = duration;
  if (rate > 0) opt.rate = rate;
  if (mg_sim_options_check(&opt, msg, msgsz) != MG_OK) return MG_ERR_INPUT;
  mg_data_reset(m, r->d);
  r->rows = 0;
  long want = (long)((opt.t1 - opt.t0) * opt.rate) + 2;
  if (want > r->cap) {
    double* b = realloc(r->buf, (size_t)want * (size_t)(r->n + 1) * sizeof(double));
    if (!b) {
      snprintf(msg, msgsz, "out of memory for %ld samples", want);
      return MG_ERR_MEMORY;
    }
    r->buf = b;
    r->cap = want;
  }
  SampleCtx c = {r, NULL, opt.t0};
  opt.t0 -= mg_sim_settle_time(m, opt.rate);
  char err[1024];
  /* the comfort points' meters at this run's rate */
  mg_comfort_run_free(r->comfort);
  r->comfort = NULL;
  free(r->comfort_json);
  r->comfort_json = NULL;
  if (m->z.ncomfort > 0 &&
      mg_comfort_run_create(m, opt.rate, want, &r->comfort, msg, msgsz) != MG_OK)
    return MG_ERR_INPUT;
  if (r->outdir) {
    c.rec = mg_recorder_open_format(m, r->outdir, r->formats, err, sizeof(err));
    if (!c.rec) {
      snprintf(msg, msgsz, "%s", err);
      *io_error = 1;
      return MG_ERR_IO;
    }
  }
  mgSimStats st;
  memset(&st, 0, sizeof(st));
  /* scenario start: equilibrium (docs/model-format.md) */
  int status = m->opt.start_equilibrium ? mg_start_equilibrium(m, r->d, opt.t0, msg, msgsz) : MG_OK;
  if (status == MG_OK) status = mg_simulate(m, r->d, &opt, sample, &c, &st, msg, msgsz);
  if (r->oom) snprintf(msg, msgsz, "out of memory recording the samples");
  out->steps = st.steps;
  out->rhs_evals = st.rhs_evals;
  out->jac_evals = st.jac_evals;
  out->lin_setups = st.lin_setups;
  out->err_fails = st.err_fails;
  out->nonlin_iters = st.nonlin_iters;
  out->nonlin_fails = st.nonlin_fails;
  out->roots = st.roots;
  out->last_step = st.last_step;
  out->t_end = st.t_end;
  out->samples = st.samples;
  out->cpl_steps = st.cpl_steps;
  out->cpl_iters = st.cpl_iters;
  out->cpl_iters_max = st.cpl_iters_max;
  out->cpl_res_max = st.cpl_res_max;
  out->cpl_nonconv = st.cpl_nonconv;
  out->ring_resets = st.ring_resets;
  out->wall = now() - w0;
  if (r->comfort && mg_comfort_run_evaluate(r->comfort, err, sizeof(err)) == MG_OK) {
    size_t cap = 4096 + (size_t)m->z.ncomfort * 2048;
    r->comfort_json = malloc(cap);
    if (r->comfort_json && mg_comfort_run_json(r->comfort, r->comfort_json, cap) < 0)
      r->comfort_json[0] = 0;
  }
  if (c.rec) {
    char tim[8192];
    size_t lc = r->comfort_json ? strlen(r->comfort_json) : 0;
    char* extra = malloc(lc + sizeof(tim) + 8);
    int nt = mg_timings_json(m, opt.t1, tim, sizeof(tim));
    if (extra) {
      snprintf(extra, lc + sizeof(tim) + 8, "%s%s%s", lc ? r->comfort_json : "",
               lc && nt > 0 ? ",\n  " : "", nt > 0 ? tim : "");
      if (extra[0]) mg_recorder_set_extra(c.rec, extra);
      free(extra);
    }
    if (mg_recorder_close(c.rec, r->d, status, msg, &st, out->wall, err, sizeof(err))) {
      *io_error = 1;
      snprintf(msg, msgsz, "%s", err);
    }
  }
  return status;
}

long mgpy_run_rows(const mgpyRun* r) { return r->rows; }
const char* mgpy_run_comfort_json(const mgpyRun* r) { return r->comfort_json ? r->comfort_json : ""; }
const double* mgpy_run_data(const mgpyRun* r) { return r->buf; }

int mgpy_run_warnings(const mgpyRun* r, mgpyWarning* w, int maxw) {
  int n = 0;
  for (int k = 0; k < MG_NWARN; k++) {
    const mgWarningStat* ws = &r->d->warning[k];
    if (ws->number == 0) continue;
    if (n < maxw) {
      w[n].key = mg_warning_key(k);
      w[n].text = mg_warning_text(k);
      w[n].count = ws->number;
      w[n].t_first = ws->first_t;
      w[n].t_last = ws->last_t;
      w[n].element = mg_warning_element(r->m, k, ws->last_index);
      w[n].value = ws->last_value;
    }
    n++;
  }
  return n;
}

int mgpy_sample_stats(const double* x, int n, double confidence, int npct, const double* pct,
                      double* work, mgpySampleStats* s, double* q, char* err, size_t errsz) {
  mgSampleStats t;
  int rc = mgu_sample_stats(x, n, confidence, npct, pct, work, &t, q, err, errsz);
  s->n = t.n;
  s->mean = t.mean;
  s->std = t.std;
  s->mean_lo = t.mean_lo;
  s->mean_hi = t.mean_hi;
  s->min = t.min;
  s->max = t.max;
  return rc;
}
