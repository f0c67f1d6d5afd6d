/* The CVODE stepper: the whole state (vehicles, magnets, controllers,
 * sensors and, monolithic, the structure) by one CVODE integrator, one
 * internal step at a time (CV_ONE_STEP), samples by CVodeGetDky, the gap
 * bounds as event functions, a restart of the multistep history where
 * recycled spans are zeroed. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/status.h"
#include "maglev/structure.h"
#include "solver/cvode_common.h"
#include "solver/solver_internal.h"

typedef struct {
  mgCvode* cv;
  mgSimStats acc; /* counters before the last CVodeReInit (ring, samples) */
  double tstop;   /* s, the stop time set */
} CvStep;

static int create(mgSim* s, char* msg, size_t msgsz) {
  CvStep* c = calloc(1, sizeof(*c));
  if (!c) return MG_ERR_MEMORY;
  s->impl = c;
  int st = mg_cvode_create(s->m, s->d, s->t, s->d->x, 0, 1, &c->cv, msg, msgsz);
  if (st) return st;
  c->tstop = s->opt.t1;
  CVodeSetStopTime(c->cv->mem, c->tstop);
  return MG_OK;
}

/* the state with the largest weighted local error estimate of the failed
 * step: the element the integrator could not resolve (a failure path:
 * cv->yout is free scratch; the weights need one more vector) */
static const char* worst_state(mgCvode* cv) {
  const mgModel* m = cv->m;
  N_Vector w = N_VClone(cv->yout);
  if (!w) return "model";
  const char* nm = "model";
  if (CVodeGetEstLocalErrors(cv->mem, cv->yout) == CV_SUCCESS &&
      CVodeGetErrWeights(cv->mem, w) == CV_SUCCESS) {
    const double* e = N_VGetArrayPointer(cv->yout);
    const double* wt = N_VGetArrayPointer(w);
    double best = -1;
    int ib = -1;
    for (int i = 0; i < m->z.nx; i++) {
      double v = fabs(e[i] * wt[i]);
      if (v > best) best = v, ib = i;
    }
    if (ib >= 0) nm = mg_sim_state_name(m, ib);
  }
  N_VDestroy(w);
  return nm;
}

static int step(mgSim* s, double tout, double* tnew, mgStepEvent* ev, char* msg, size_t msgsz) {
  CvStep* c = s->impl;
  mgCvode* cv = c->cv;
  const mgModel* m = s->m;
  double tret = s->t;
  if (tout != c->tstop) { /* a sample time before the end */
    c->tstop = tout;
    CVodeSetStopTime(cv->mem, tout);
  }
  int flag = CVode(cv->mem, tout, cv->y, &tret, CV_ONE_STEP);
  *tnew = tret;
  if (flag < 0) {
    int bad = mg_sim_nonfinite(m, N_VGetArrayPointer(cv->y));
    if (bad >= 0) {
      snprintf(msg, msgsz, "t = %.6g s: %s: non-finite value in the state", tret,
               mg_sim_state_name(m, bad));
      return MG_ERR_NONFINITE;
    }
    if (flag == CV_RHSFUNC_FAIL || flag == CV_REPTD_RHSFUNC_ERR || flag == CV_UNREC_RHSFUNC_ERR ||
        flag == CV_FIRST_RHSFUNC_ERR) {
      const mgData* d = s->d;
      const char* nm = d->bad_state >= 0   ? mg_sim_state_name(m, d->bad_state)
                       : d->bad_point >= 0 ? mg_sim_point_name(m, d->bad_point)
                                           : "model";
      snprintf(msg, msgsz, "t = %.6g s: %s: model evaluation failed repeatedly (%s)", tret, nm,
               cv->cvmsg);
      return MG_ERR_SOLVER;
    }
    snprintf(msg, msgsz, "t = %.6g s: %s: CVODE: %s", tret, worst_state(cv), cv->cvmsg);
    return MG_ERR_SOLVER;
  }
  if (flag == CV_ROOT_RETURN) {
    CVodeGetRootInfo(cv->mem, cv->rootsfound);
    for (int i = 0; i < m->z.nroot; i++)
      if (cv->rootsfound[i]) {
        ev->gap_point = cv->rootpt[i / 2];
        ev->gap_upper = i % 2;
        break;
      }
  }
  return MG_OK;
}

static int state_at(mgSim* s, double ts, double* x, double* tused) {
  CvStep* c = s->impl;
  mgCvode* cv = c->cv;
  int n = s->m->z.nx;
  if (ts == s->t) { /* the step's end: the integrator's state itself */
    memcpy(x, N_VGetArrayPointer(cv->y), (size_t)n * sizeof(double));
    *tused = s->t;
    return MG_OK;
  }
  if (CVodeGetDky(cv->mem, ts, 0, cv->yout) != CV_SUCCESS) return MG_ERR_SOLVER;
  memcpy(x, N_VGetArrayPointer(cv->yout), (size_t)n * sizeof(double));
  *tused = ts;
  return MG_OK;
}

static void guideway(mgSim* s, mgGuideway* gw) {
  (void)s;
  memset(gw, 0, sizeof(*gw)); /* the model's own (monolithic: from the state) */
}

/* restart the multistep history at s->t from the integrator's state */
static int restart(mgSim* s, char* msg, size_t msgsz) {
  CvStep* c = s->impl;
  mgSimStats one;
  memset(&one, 0, sizeof(one));
  mg_cvode_counters(c->cv, &one);
  mg_sim_stats_add(&c->acc, &one);
  if (CVodeReInit(c->cv->mem, s->t, c->cv->y) != CV_SUCCESS) {
    snprintf(msg, msgsz, "t = %.6g s: CVODE re-initialisation failed: %s", s->t, c->cv->cvmsg);
    return MG_ERR_SOLVER;
  }
  c->tstop = s->opt.t1;
  CVodeSetStopTime(c->cv->mem, c->tstop);
  return MG_OK;
}

/* infinite guideway: zero the recycled spans' modal states and restart the
 * multistep history there */
static int zero_spans(mgSim* s, const int* list, int n, char* msg, size_t msgsz) {
  CvStep* c = s->impl;
  const mgModel* m = s->m;
  if (m->st_x < 0) return MG_OK;
  double* y = N_VGetArrayPointer(c->cv->y);
  for (int i = 0; i < n; i++) {
    int d0, nd;
    mg_struct_span_info(m->st, list[i], &d0, &nd, NULL, NULL);
    for (int j = d0; j < d0 + nd; j++) y[m->st_x + j] = y[m->st_x + m->z.nsd + j] = 0.0;
  }
  return restart(s, msg, msgsz);
}

static void stats(const mgSim* s, mgSimStats* st) {
  const CvStep* c = s->impl;
  if (!c || !c->cv || !c->cv->mem) return;
  mgSimStats one;
  memset(&one, 0, sizeof(one));
  mg_cvode_counters(c->cv, &one);
  st->last_step = one.last_step;
  mg_sim_stats_add(&one, &c->acc);
  mg_sim_stats_add(st, &one);
}

static void release(mgSim* s) {
  CvStep* c = s->impl;
  mg_cvode_free(c->cv);
  free(c);
  s->impl = NULL;
}

const mgStepperType mg_stepper_cvode = {
    .name = "cvode",
    .create = create,
    .step = step,
    .state_at = state_at,
    .guideway = guideway,
    .zero_spans = zero_spans,
    .restart = restart,
    .stats = stats,
    .free = release,
    .has_roots = 1,
};
