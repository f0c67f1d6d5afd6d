/* The time driver: one loop for every stepper (solver_internal.h). Per step:
 * the stepper advances; the gap check (steppers without event functions);
 * the output samples inside the step; the gap events; the recycling of
 * infinite-guideway spans; the stop criteria. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/status.h"
#include "maglev/structure.h"
#include "solver/solver_internal.h"

int mg_sim_auto_method(const mgModel* m) {
  /* no coils, no controllers, no contacts and no sampled controllers: the
   * states are mechanical and structural (oscillators under moving loads),
   * where an explicit method takes far fewer steps than BDF; with a
   * monolithic diagonal structure system the exponential method, which
   * integrates the structure's modes exactly (its step does not depend on
   * the highest frequency); otherwise BDF (magnet coils, observers and
   * contacts are stiff) */
  if (m->sample_period > 0 || m->z.ncpt > 0) return MG_METHOD_BDF;
  for (int u = 0; u < m->z.nmag; u++)
    if (m->mag_nz[u] + m->mag_nzc[u] > 0) return MG_METHOD_BDF;
  for (int p = 0; p < m->z.nmagpt; p++)
    if (m->pt_sensor[p] >= 0) return MG_METHOD_BDF;
  if (m->st && m->st_x >= 0) {
    mgBandSystem sys;
    mg_struct_system(m->st, &sys);
    if (sys.kd == 0) return MG_METHOD_EXP;
  }
  return MG_METHOD_ERK;
}

void mg_sim_options_default(const mgModel* m, mgSimOptions* o) {
  memset(o, 0, sizeof(*o));
  o->t0 = 0;
  o->t1 = m->opt.duration;
  o->rate = m->opt.rate;
  o->stop_kinetic = m->opt.stop_kinetic;
  o->stop_min_time = m->opt.stop_min_time;
  o->stop_on_gap = 1;
  o->stop_on_touchdown = m->opt.stop_on_touchdown;
}

int mg_sim_options_check(const mgSimOptions* o, char* msg, size_t msgsz) {
  if (!o) {
    snprintf(msg, msgsz, "options: none given");
    return MG_ERR_INPUT;
  }
  if (!isfinite(o->t0) || !isfinite(o->t1) || !(o->t1 >= o->t0)) {
    snprintf(msg, msgsz, "t0, t1: simulation interval [%g, %g] s: need finite t0 <= t1", o->t0,
             o->t1);
    return MG_ERR_INPUT;
  }
  if (!(o->rate > 0) || !isfinite(o->rate)) {
    snprintf(msg, msgsz, "rate: output rate %g Hz: need a finite rate > 0", o->rate);
    return MG_ERR_INPUT;
  }
  double ns = (o->t1 - o->t0) * o->rate + 1;
  if (!(ns <= (double)MG_SIM_MAX_SAMPLES)) {
    snprintf(msg, msgsz,
             "rate: %.4g output rows ((t1 - t0) x rate + 1) exceed the limit of %ld "
             "(MG_LIMIT_ROWS)",
             ns, MG_SIM_MAX_SAMPLES);
    return MG_ERR_INPUT;
  }
  if (!(o->stop_kinetic >= 0) || !isfinite(o->stop_kinetic)) {
    snprintf(msg, msgsz, "stop_kinetic: %g J: need a finite value >= 0", o->stop_kinetic);
    return MG_ERR_INPUT;
  }
  if (!isfinite(o->stop_min_time)) {
    snprintf(msg, msgsz, "stop_min_time: %g s: need a finite time", o->stop_min_time);
    return MG_ERR_INPUT;
  }
  if (o->stop_on_gap != 0 && o->stop_on_gap != 1) {
    snprintf(msg, msgsz, "stop_on_gap: %d: need 0 or 1", o->stop_on_gap);
    return MG_ERR_INPUT;
  }
  if (o->stop_on_touchdown != 0 && o->stop_on_touchdown != 1) {
    snprintf(msg, msgsz, "stop_on_touchdown: %d: need 0 or 1", o->stop_on_touchdown);
    return MG_ERR_INPUT;
  }
  if (!(o->checkpoint_every >= 0) || !isfinite(o->checkpoint_every)) {
    snprintf(msg, msgsz, "checkpoint_every: %g s: need a finite value >= 0", o->checkpoint_every);
    return MG_ERR_INPUT;
  }
  if (o->checkpoint_every > 0 && !(o->checkpoint_every * o->rate >= 1 - 1e-9)) {
    snprintf(msg, msgsz, "checkpoint_every: %g s is shorter than the output interval %g s",
             o->checkpoint_every, 1.0 / o->rate);
    return MG_ERR_INPUT;
  }
  if (o->checkpoint_every > 0 && !o->checkpoint) {
    snprintf(msg, msgsz, "checkpoint_every: %g s without a checkpoint function",
             o->checkpoint_every);
    return MG_ERR_INPUT;
  }
  return MG_OK;
}

int mg_sim_check(const mgModel* m, const mgSimOptions* o, char* msg, size_t msgsz) {
  int st = mg_sim_options_check(o, msg, msgsz);
  if (st) return st;
  int partitioned = m->st && m->opt.solver.coupling == MG_COUPLING_PARTITIONED;
  double h = partitioned                          ? m->opt.solver.dt
             : m->opt.solver.method == MG_METHOD_RK4 ? mg_erk_step_size(m)
                                                     : 0;
  if (partitioned || m->opt.solver.method == MG_METHOD_RK4) {
    double steps = (o->t1 - o->t0) / h;
    if (!(h > 0) || !(steps <= (double)MG_LIMIT_FIXED_STEPS)) {
      snprintf(msg, msgsz,
               "dt: %g s at a fixed step of %g s gives %.4g steps, exceeding the limit of %ld "
               "(MG_LIMIT_FIXED_STEPS)",
               o->t1 - o->t0, h, steps, MG_LIMIT_FIXED_STEPS);
      return MG_ERR_INPUT;
    }
  }
  return MG_OK;
}

/* evaluate dynamics and outputs at (t, d->x) with the stepper's guideway */
int mg_sim_evaluate(mgSim* s, double t) {
  mgGuideway gw;
  s->type->guideway(s, &gw);
  const mgGuideway* g = gw.Y || gw.u ? &gw : NULL;
  int r = mg_forward(s->m, s->d, g, t, s->d->x, s->d->xdot);
  if (r == 0 || (r > 0 && s->d->bad_state >= 0)) mg_forward_outputs(s->m, s->d, g, t, s->d->x);
  return r;
}

/* sampled controllers: their sample step at the current time with the
 * measurements of an evaluation there, then the integrator's restart */
static int controller_sample(mgSim* s, char* msg, size_t msgsz) {
  double tu;
  s->type->state_at(s, s->t, s->d->x, &tu);
  mgGuideway gw;
  s->type->guideway(s, &gw);
  const mgGuideway* g = gw.Y || gw.u ? &gw : NULL;
  int r = mg_forward(s->m, s->d, g, tu, s->d->x, s->d->xdot);
  if (r == 0) r = mg_forward_sample(s->m, s->d, tu, s->d->x);
  /* the evaluation with the new drive: the next step's first stage */
  if (r == 0 && s->type->first_stage && tu == s->t) {
    r = mg_forward_rederive(s->m, s->d, tu, s->d->x, s->d->xdot);
    if (r == 0) s->type->first_stage(s, s->d->xdot);
  }
  if (r) {
    snprintf(msg, msgsz, "t = %.6g s: %s: sampled controller failed (%d)", tu,
             mg_sim_point_name(s->m, s->d->bad_point), r);
    return r < 0 ? MG_ERR_CALLBACK : MG_ERR_SOLVER;
  }
  s->ksample++;
  s->next_sample = s->opt.t0 + (double)s->ksample * s->m->sample_period;
  return s->type->restart ? s->type->restart(s, msg, msgsz) : MG_OK;
}

/* ---- checkpoints (checkpoint.c writes and reads them) */

double mg_sim_next_checkpoint(const mgSim* s, long k) {
  if (s->ckpt_every <= 0) return INFINITY;
  long kc = (k / s->ckpt_every + 1) * s->ckpt_every;
  double tc = s->opt.t0 + (double)kc * s->dt_out; /* as the sample times (driver.c) */
  if (tc >= s->opt.t1 * (1 - MG_TIME_EPS) - MG_TIME_EPS) return INFINITY;
  return tc;
}

int mg_sim_recreate(mgSim* s, char* msg, size_t msgsz) {
  size_t nb = s->type->state_size ? s->type->state_size(s) : 0;
  double* buf = nb ? malloc(nb * sizeof(double)) : NULL;
  if (nb && !buf) {
    snprintf(msg, msgsz, "t = %.6g s: checkpoint: out of memory", s->t);
    return MG_ERR_MEMORY;
  }
  if (nb) s->type->state_save(s, buf);
  s->type->stats(s, &s->st); /* the counters of the stepper that goes */
  s->type->free(s);
  int st = s->type->create(s, msg, msgsz);
  if (st == MG_OK && nb) st = s->type->state_load(s, buf, msg, msgsz);
  free(buf);
  return st;
}

/* report the current evaluation as an output sample */
static int emit(mgSim* s) {
  s->st.samples++;
  if (s->out && s->out(s->m, s->d, s->ctx)) return MG_ERR_INTERRUPT;
  return MG_OK;
}

int mg_sim_alloc(const mgModel* m, mgData* d, const mgSimOptions* opt, mgOutputFn out, void* ctx,
                 mgSim** sim, char* msg, size_t msgsz) {
  *sim = NULL;
  int st = mg_sim_check(m, opt, msg, msgsz);
  if (st) return st;
  mgSim* s = calloc(1, sizeof(*s));
  if (!s) {
    snprintf(msg, msgsz, "simulation: out of memory");
    return MG_ERR_MEMORY;
  }
  s->m = m;
  s->d = d;
  s->opt = *opt;
  s->out = out;
  s->ctx = ctx;
  s->t = s->t_prev = opt->t0;
  s->dt_out = 1.0 / opt->rate;
  s->ckpt_every = opt->checkpoint_every > 0 ? lround(opt->checkpoint_every * opt->rate) : 0;
  if (opt->checkpoint_every > 0 && s->ckpt_every < 1) s->ckpt_every = 1;
  s->next_ckpt = INFINITY;
  int partitioned = m->st && m->opt.solver.coupling == MG_COUPLING_PARTITIONED;
  int method = m->opt.solver.method == MG_METHOD_AUTO ? mg_sim_auto_method(m)
                                                       : m->opt.solver.method;
  s->type = partitioned ? &mg_stepper_coupled
            : method == MG_METHOD_RK4 || method == MG_METHOD_RK2 || method == MG_METHOD_RK3
                ? &mg_stepper_erk
            : method == MG_METHOD_ERK ? &mg_stepper_erk_adaptive
            : method == MG_METHOD_EXP ? &mg_stepper_exp
                                      : &mg_stepper_cvode;
  s->next_sample = INFINITY;
  *sim = s;
  return MG_OK;
}

int mg_sim_create(const mgModel* m, mgData* d, const mgSimOptions* opt, mgOutputFn out,
                  void* ctx, mgSim** sim, char* msg, size_t msgsz) {
  *sim = NULL;
  msg[0] = 0;
  mgSim* s = NULL;
  int st = mg_sim_alloc(m, d, opt, out, ctx, &s, msg, msgsz);
  if (st) return st;
  st = s->type->create(s, msg, msgsz);
  if (st == MG_OK) st = mg_ring_create(m, s->t, d->x, &s->ring);
  if (st == MG_OK && m->sample_period > 0) st = controller_sample(s, msg, msgsz);
  if (st != MG_OK) {
    if (!msg[0]) snprintf(msg, msgsz, "t = %.6g s: %s", s->t, mg_strerror(st));
    mg_sim_free(s);
    return st;
  }
  /* initial sample */
  double t = s->t;
  if (mg_sim_evaluate(s, t)) {
    snprintf(msg, msgsz, "t = %.6g s: %s: cannot evaluate the initial state (gap closed?)", t,
             d->bad_point >= 0 ? mg_sim_point_name(m, d->bad_point)
                               : d->bad_state >= 0 ? mg_sim_state_name(m, d->bad_state) : "model");
    mg_sim_free(s);
    return MG_ERR_INPUT;
  }
  int gp = opt->stop_on_gap ? mg_sim_gap_check(m, d) : -1;
  if (gp >= 0) {
    snprintf(msg, msgsz, "t = %.6g s: %s: initial gap %.6g m outside [0, %.6g] m", t,
             mg_sim_point_name(m, gp), d->kin[gp].gap, 2 * m->mag_unit[m->pt_mag[gp]].S0);
    s->done = 1;
    s->status = MG_ERR_LEVITATION;
    *sim = s;
    return MG_ERR_LEVITATION;
  }
  if (emit(s)) {
    snprintf(msg, msgsz, "t = %.6g s: stopped by the output function (interrupted)", t);
    s->done = 1;
    s->status = MG_ERR_INTERRUPT;
    *sim = s;
    return MG_ERR_INTERRUPT;
  }
  s->k = 1;
  s->next_ckpt = mg_sim_next_checkpoint(s, 0);
  *sim = s;
  return MG_OK;
}

/* the output samples inside the step (t_prev, t] */
static int samples(mgSim* s, char* msg, size_t msgsz) {
  const mgSimOptions* o = &s->opt;
  for (;;) {
    double ts = o->t0 + (double)s->k * s->dt_out;
    if (ts > s->t * (1 + MG_TIME_EPS) + MG_TIME_EPS) break;
    if (ts > o->t1 * (1 + MG_TIME_EPS)) break;
    double tu;
    if (s->type->state_at(s, ts, s->d->x, &tu)) break;
    int bad = mg_sim_nonfinite(s->m, s->d->x);
    if (bad >= 0) {
      snprintf(msg, msgsz, "t = %.6g s: %s: non-finite value in the state", tu,
               mg_sim_state_name(s->m, bad));
      return MG_ERR_NONFINITE;
    }
    mg_sim_evaluate(s, tu);
    if (emit(s)) {
      snprintf(msg, msgsz, "t = %.6g s: stopped by the output function (interrupted)", tu);
      return MG_ERR_INTERRUPT;
    }
    s->k++;
    if (o->stop_kinetic > 0 && tu >= o->stop_min_time && s->d->kinetic < o->stop_kinetic) {
      snprintf(msg, msgsz, "t = %.6g s: kinetic energy %.6g J below %.6g J", tu, s->d->kinetic,
               o->stop_kinetic);
      return MG_STOP_KINETIC;
    }
  }
  return MG_OK;
}

/* at a checkpoint time (the samples up to it reported): the stepper
 * re-created from the state there, exactly as a run restarted from the
 * checkpoint creates it, then the caller's checkpoint function */
static int checkpoint(mgSim* s, char* msg, size_t msgsz) {
  double tu;
  long kc = lround((s->next_ckpt - s->opt.t0) * s->opt.rate);
  s->next_ckpt = mg_sim_next_checkpoint(s, kc);
  int st = s->type->state_at(s, s->t, s->d->x, &tu);
  if (st == MG_OK) st = mg_sim_recreate(s, msg, msgsz);
  if (st) return st;
  if (s->opt.checkpoint(s, s->opt.checkpoint_ctx)) {
    snprintf(msg, msgsz, "t = %.6g s: checkpoint: the checkpoint function failed", s->t);
    return MG_ERR_IO;
  }
  return MG_OK;
}

/* a gap left its range at the step's end: the state there as a last sample */
static int gap_lost(mgSim* s, int p, int upper, int root, int sampled, char* msg, size_t msgsz) {
  double tu;
  if (!sampled) {
    s->type->state_at(s, s->t, s->d->x, &tu);
    mg_sim_evaluate(s, tu);
    if (s->out) s->out(s->m, s->d, s->ctx);
    s->st.samples++;
  }
  double S0 = s->m->mag_unit[s->m->pt_mag[p]].S0;
  if (root)
    snprintf(msg, msgsz, "t = %.6g s: %s: gap reached %s %.6g m (levitation lost)", s->t,
             mg_sim_point_name(s->m, p), upper ? "the upper limit 2*S0 =" : "zero,",
             upper ? 2 * S0 : 0.0);
  else
    snprintf(msg, msgsz, "t = %.6g s: %s: gap %.6g m left [0, %.6g] m (levitation lost)", s->t,
             mg_sim_point_name(s->m, p), s->d->kin[p].gap, 2 * S0);
  return MG_ERR_LEVITATION;
}

/* a contact point in contact at the step's end (stop_on_touchdown) */
static int touchdown(mgSim* s, char* msg, size_t msgsz) {
  const mgModel* m = s->m;
  mgData* d = s->d;
  double tu;
  if (s->type->state_at(s, s->t, d->x, &tu) != MG_OK) return MG_OK;
  mg_sim_evaluate(s, tu);
  for (int k = 0; k < m->z.ncpt; k++) {
    if (!(d->contact_N[k] > 0)) continue;
    int c = m->cpt_contact[k], j = 0;
    for (int q = 0; q < k; q++) j += m->cpt_contact[q] == c;
    snprintf(msg, msgsz, "t = %.6g s: %s point %d: touched down (normal force %.6g N)", tu,
             m->contact_name[c], j + 1, d->contact_N[k]);
    return MG_ERR_TOUCHDOWN;
  }
  return MG_OK;
}

/* a failed step near a gap bound: the gap closed (or opened) and the forces
 * there outran the integrator; the fault is the levitation's, named so
 * (docs/reliability.md, "Numerical faults") */
static int name_fault(mgSim* s, int status, char* msg, size_t msgsz) {
  const mgModel* m = s->m;
  mgData* d = s->d;
  if (!s->opt.stop_on_gap || m->z.nmagpt == 0) return status;
  double tu;
  if (s->type->state_at(s, s->t, d->x, &tu) != MG_OK || mg_sim_nonfinite(m, d->x) >= 0)
    return status;
  mg_sim_evaluate(s, tu);
  int p = -1;
  double worst = INFINITY;
  for (int q = 0; q < m->z.nmagpt; q++) {
    int u = m->pt_mag[q];
    if (!m->mag_enabled[u]) continue;
    double S0 = m->mag_unit[u].S0, g = d->kin[q].gap;
    double margin = fmin(g, 2 * S0 - g) / S0; /* distance to the nearer bound, in S0 */
    if (margin < worst) worst = margin, p = q;
  }
  if (p < 0 || !(worst < MG_GAP_LOST_FRAC)) return status;
  char cause[768];
  const char* c = strstr(msg, " s: ");
  snprintf(cause, sizeof(cause), "%s", c ? c + 4 : msg);
  double S0 = m->mag_unit[m->pt_mag[p]].S0, g = d->kin[p].gap;
  snprintf(msg, msgsz,
           "t = %.6g s: %s: gap %.6g m within %g %% of S0 of %s (levitation lost; then %s: %s)", tu,
           mg_sim_point_name(m, p), g, 100 * MG_GAP_LOST_FRAC,
           g < S0 ? "closing (0 m)" : "its upper limit 2*S0", mg_status_key(status), cause);
  return MG_ERR_LEVITATION;
}

int mg_sim_advance(mgSim* s, double t_stop, char* msg, size_t msgsz) {
  msg[0] = 0;
  if (s->done) return s->status;
  const mgModel* m = s->m;
  if (t_stop > s->opt.t1) t_stop = s->opt.t1;
  int status = MG_OK;
  while (s->t < t_stop - 1e-12 * (1 + fabs(t_stop))) {
    if (s->opt.interrupt && *s->opt.interrupt) {
      snprintf(msg, msgsz, "t = %.6g s: interrupted by a signal", s->t);
      status = MG_ERR_INTERRUPT;
      break;
    }
    mgStepEvent ev = {-1, 0};
    double tnew = s->t;
    s->t_prev = s->t;
    double tout = s->next_sample < t_stop ? s->next_sample : t_stop;
    if (s->next_ckpt < tout) tout = s->next_ckpt;
    status = s->type->step(s, tout, &tnew, &ev, msg, msgsz);
    if (status < 0) {
      s->t = tnew;
      if (status == MG_ERR_SOLVER || status == MG_ERR_NONFINITE || status == MG_ERR_CALLBACK)
        status = name_fault(s, status, msg, msgsz);
      break;
    }
    if (status > 0) { /* the stepper's grid ends before t_stop */
      status = MG_OK;
      break;
    }
    s->t = tnew;
    /* steppers without event functions: the gap of the step's last evaluation */
    int gp = !s->type->has_roots && s->opt.stop_on_gap ? mg_sim_gap_check(m, s->d) : -1;
    long k0 = s->k;
    status = samples(s, msg, msgsz);
    if (status != MG_OK) break;
    if (ev.gap_point >= 0) s->st.roots++;
    if (gp >= 0 || (ev.gap_point >= 0 && s->opt.stop_on_gap)) {
      int p = gp >= 0 ? gp : ev.gap_point;
      status = gap_lost(s, p, ev.gap_upper, gp < 0, s->k > k0 && gp >= 0, msg, msgsz);
      break;
    }
    if (s->opt.stop_on_touchdown && m->z.ncpt > 0) {
      status = touchdown(s, msg, msgsz);
      if (status) break;
    }
    if (ev.gap_point >= 0) { /* not stopping: the state at the root for the record */
      double tu;
      s->type->state_at(s, s->t, s->d->x, &tu);
      mg_sim_evaluate(s, tu);
    }
    /* sampled controllers: the new drive from the measurements at t_k */
    if (s->t >= s->next_sample - MG_TIME_EPS * (1 + fabs(s->next_sample))) {
      status = controller_sample(s, msg, msgsz);
      if (status) break;
    }
    /* infinite guideway: recycle the spans the vehicles have left */
    if (s->ring.on) {
      if (m->lon_x >= 0) { /* free vehicles: their chainage at the step's end */
        double tu;
        s->type->state_at(s, s->t, s->d->x, &tu);
      }
      int nr = mg_ring_update(m, s->t, s->d->x, &s->ring, msg, msgsz);
      if (nr < 0) {
        status = nr;
        break;
      }
      if (nr > 0) {
        status = s->type->zero_spans(s, s->ring.list, nr, msg, msgsz);
        if (status) break;
        s->st.ring_resets += nr;
      }
    }
    /* a checkpoint: the integrator re-created from the state here, saved */
    if (s->t >= s->next_ckpt - MG_TIME_EPS * (1 + fabs(s->next_ckpt))) {
      status = checkpoint(s, msg, msgsz);
      if (status) break;
    }
  }
  if (status != MG_OK) {
    s->done = 1;
    s->status = status;
  }
  if (status != MG_STOP_KINETIC) {
    double tu;
    if (s->type->state_at(s, s->t, s->d->x, &tu) == MG_OK) s->d->t = tu;
  }
  return status;
}

void mg_sim_stats(const mgSim* s, mgSimStats* st) {
  *st = s->st;
  s->type->stats(s, st);
  st->t_end = s->t;
}

void mg_sim_free(mgSim* s) {
  if (!s) return;
  if (s->type && s->impl) s->type->free(s);
  mg_ring_free(&s->ring);
  free(s);
}

int mg_simulate(const mgModel* m, mgData* d, const mgSimOptions* opt, mgOutputFn out, void* ctx,
                mgSimStats* stats, char* msg, size_t msgsz) {
  memset(stats, 0, sizeof(*stats));
  mgSim* s = NULL;
  int st = mg_sim_create(m, d, opt, out, ctx, &s, msg, msgsz);
  if (st == MG_OK) st = mg_sim_advance(s, opt->t1, msg, msgsz);
  if (s) mg_sim_stats(s, stats);
  mg_sim_free(s);
  return st;
}
