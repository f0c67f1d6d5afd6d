/* How to add a magnet model, a controller and a structure type (docs/
 * architecture.md), each a small type object written here, put into a
 * parsed spec by code (no registry entry needed), compiled and checked
 * against a closed form:
 *  (a) magnet "hooke": F = F0 + k (S - S0), no coils, on the spring-mass
 *      model with F0 = 0: the static deflection of the mechanics is m g / k;
 *  (b) controller "pd_plain": U = U0 + Us dS + Uv dS', no states, on the
 *      single-pole 1-DOF model: the eigenvalues of the linearised model are
 *      the roots of the cubic of seed 004 §29.6.5 with Ua = 0
 *      (maglev/magnet_theory.h);
 *  (c) structure type "sprung_track": the whole guideway one rigid mass mg
 *      on a spring kg (one unknown), under the spring-mass vehicle: at rest
 *      the track sinks by the total weight / kg and the vehicle spring
 *      deflects by m g / kp (springs in series);
 *  (d) sampled controller "zoh_pd": a voltage fluctuation computed every
 *      T from the measured gap and gap rate and held in between, on the
 *      linear 1-DOF EMS model: the states at the sample times equal the
 *      exact zero-order-hold recursion x_k+1 = Phi x_k + Gamma u_k of the
 *      linearised plant (matrix exponential, maglev/pim.h). */
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "maglev/maglev.h"
#include "maglev/structure_type.h"

#define SPRING_MASS MG_SOURCE_DIR "/models/basic/spring_mass.yaml"
#define MAGNET_1DOF MG_SOURCE_DIR "/models/um/magnet_1dof.yaml"

/* ---- (a) a magnet model ------------------------------------------------- */
static const mgMagnetParam hooke_params[] = {
    {"k", "N/m", 0, MG_PARAM_REQUIRED | MG_PARAM_POSITIVE, "gap stiffness"}};

static int hooke_compile(mgMagnetUnit* u, int* bad, char* msg, size_t n) {
  (void)msg, (void)n;
  *bad = -1;
  u->ncoil = 0;
  return 0;
}

static int hooke_force(const mgMagnetUnit* u, double t, const mgMagnetKin* kin, const double* z,
                       double* fa, double* fl) {
  (void)t, (void)z;
  for (int i = 0; i < u->npoint; i++) {
    fa[i] = u->F0 + u->param[0] * (kin[i].gap - u->S0);
    fl[i] = 0;
  }
  return 0;
}

static const mgMagnetType hooke = {.name = "hooke",
                                   .doc = "F = F0 + k (S - S0)",
                                   .nparam = 1,
                                   .param = hooke_params,
                                   .min_points = 1,
                                   .max_points = 1,
                                   .is_lti = 1,
                                   .drive = MG_DRIVE_NONE,
                                   .compile = hooke_compile,
                                   .force = hooke_force};

static void test_magnet(void) {
  char err[1024], msg[512];
  const char* set[] = {"F0=0"};
  mgSpec* s = mg_spec_load(SPRING_MASS, 1, set, err, sizeof(err));
  if (!check_true("(a) spring_mass.yaml loads", s != NULL)) return;
  double k = 4.19e6, m = s->body[0].mass, g = s->scenario.gravity;
  s->mag[0].type = &hooke; /* the new model, its parameter in table order */
  s->mag[0].param[0] = k;
  mgModel* mo = mg_compile(s, err, sizeof(err));
  mg_spec_free(s);
  if (!check_true("(a) compiles with the new magnet model", mo != NULL)) {
    printf("  %s\n", err);
    return;
  }
  mgData* d = mg_data_create(mo);
  mgEquilibriumOptions eo;
  mg_equilibrium_options_default(&eo);
  eo.method = MG_EQ_NEWTON;
  eo.problem = MG_EQP_MECHANICS;
  eo.tol = 1e-13;
  mgEquilibriumInfo info;
  check_status("(a) static equilibrium", mg_equilibrium_solve(mo, d, &eo, &info, msg, sizeof msg),
               MG_OK);
  check_rel("(a) hooke: static deflection = m g / k", -d->x[0], m * g / k, 1e-9);
  mg_data_free(d);
  mg_model_free(mo);
}

/* ---- (b) a controller ---------------------------------------------------- */
static const mgMagnetParam pd_params[] = {
    {"U0", "V", NAN, 0, "stationary voltage (default: nominal)"},
    {"Us", "V/m", 0, 0, "gap factor"},
    {"Uv", "V s/m", 0, 0, "gap-rate factor"}};

static int pd_compile(mgControllerUnit* c, const mgMagnetUnit* mag, int* bad, char* msg,
                      size_t n) {
  (void)msg, (void)n;
  *bad = -1;
  c->cst[0] = isnan(c->param[0]) ? mag->u_nom : c->param[0];
  return 0;
}

static int pd_nstate(const mgControllerUnit* c, const mgMagnetUnit* mag) {
  (void)c, (void)mag;
  return 0;
}

static int pd_output(const mgControllerUnit* c, const mgMagnetUnit* mag, const mgControlInput* in,
                     const double* z, double* u, double* rate, double* comp) {
  (void)z, (void)rate, (void)comp;
  for (int k = 0; k < mag->ncoil; k++)
    u[k] = c->cst[0] + c->param[1] * (in->kin[k].gap - mag->S0) + c->param[2] * in->kin[k].gapdot;
  return 0;
}

static const mgControllerType pd_plain = {.name = "pd_plain",
                                          .doc = "U = U0 + Us dS + Uv dS'",
                                          .nparam = 3,
                                          .param = pd_params,
                                          .drives = MG_DRIVE_VOLTAGE,
                                          .compile = pd_compile,
                                          .nstate = pd_nstate,
                                          .output = pd_output};

static void test_controller(void) {
  char err[1024], msg[512];
  mgSpec* s = mg_spec_load(MAGNET_1DOF, 0, NULL, err, sizeof(err));
  if (!check_true("(b) magnet_1dof.yaml loads", s != NULL)) return;
  mgSpecMagnet* g = &s->mag[0];
  double Us = 2130.7, Uv = 283.9;
  g->ctrl = &pd_plain;
  g->ctrl_param[0] = NAN;
  g->ctrl_param[1] = Us;
  g->ctrl_param[2] = Uv;
  mgMagnetTheoryInput in = {g->S0, g->F0, s->body[0].mass, g->param[0], g->param[1], NAN, Us, Uv, 0};
  mgModel* m = mg_compile(s, err, sizeof(err));
  mg_spec_free(s);
  if (!check_true("(b) compiles with the new controller", m != NULL)) {
    printf("  %s\n", err);
    return;
  }
  check_int("(b) states: z, vz, current (no controller states)", m->z.nx, 3);
  mgData* d = mg_data_create(m);
  mgEquilibriumInfo info;
  check_status("(b) equilibrium", mg_equilibrium(m, d, MG_EQ_NEWTON, &info, msg, sizeof msg),
               MG_OK);
  double A[9], wr[3], wi[3], w[256];
  mg_linearize(m, d, A);
  mg_eig(3, A, wr, wi, NULL, w);
  mgMagnetTheory th;
  check_status("(b) closed-form cubic", mg_magnet_theory_compute(&in, &th), MG_OK);
  /* match every root of the cubic to an eigenvalue */
  double worst = 0, scale = 0;
  for (int r = 0; r < 3; r++) scale = fmax(scale, hypot(th.root_re[r], th.root_im[r]));
  for (int r = 0; r < 3; r++) {
    double best = INFINITY;
    for (int e = 0; e < 3; e++) best = fmin(best, hypot(wr[e] - th.root_re[r], wi[e] - th.root_im[r]));
    worst = fmax(worst, best);
  }
  check_abs("(b) pd_plain: eigenvalues vs the cubic's roots, max distance / |root|", worst / scale,
            0, 1e-6);
  mg_data_free(d);
  mg_model_free(m);
}

/* ---- (c) a structure type ------------------------------------------------ */
typedef struct {
  double mg, kg, cg;
} Sprung;

static int sprung_compile(const mgStructSpec* spec, mgStructure* st, char* err, size_t errsz) {
  (void)err, (void)errsz;
  Sprung* p = malloc(sizeof(*p));
  if (!p) return MG_ERR_MEMORY;
  /* the parameters ride on the first span's fields: mass per length, EI as kg, c as cg */
  p->mg = spec->span[0].mass * mg_struct_length(st);
  p->kg = spec->span[0].EI;
  p->cg = spec->span[0].c;
  mg_struct_set_impl(st, p);
  int r = mg_struct_set_system(st, 1, 0);
  if (r) return r;
  mg_struct_M(st)[0] = p->mg;
  mg_struct_C(st)[0] = p->cg;
  mg_struct_K(st)[0] = p->kg;
  mg_struct_set_dofname(st, 0, "w");
  r = mg_struct_set_nfreq(st, 1);
  if (r) return r;
  mg_struct_set_frequency(st, 0, sqrt(p->kg / p->mg), MG_MODE_VERTICAL);
  return MG_OK;
}

static void sprung_point(const mgStructure* st, int line, double x, const double* Y, double z[3],
                         double y[3]) {
  (void)st, (void)line, (void)x;
  z[0] = Y[0], z[1] = z[2] = 0;
  y[0] = y[1] = y[2] = 0;
}

static void sprung_integral(const mgStructure* st, int line, double x1, double x2, const double* Y,
                            double* iz, double* iy) {
  (void)st, (void)line;
  *iz = Y[0] * (x2 - x1);
  *iy = 0;
}

static void sprung_load_point(const mgStructure* st, int line, double x, double Fz, double Fy,
                              double* f) {
  (void)st, (void)line, (void)x, (void)Fy;
  f[0] += Fz;
}

static void sprung_load_uniform(const mgStructure* st, int line, double x1, double x2, double qz,
                                double qy, double* f) {
  (void)st, (void)line, (void)qy;
  f[0] += qz * (x2 - x1);
}

static const mgStructType sprung = {.name = "sprung_track",
                                    .kind = -1,
                                    .compile = sprung_compile,
                                    .free = free,
                                    .point = sprung_point,
                                    .integral = sprung_integral,
                                    .load_point = sprung_load_point,
                                    .load_uniform = sprung_load_uniform};

static void test_structure(void) {
  char err[1024], msg[512];
  mgSpec* s = mg_spec_load(SPRING_MASS, 0, NULL, err, sizeof(err));
  if (!check_true("(c) spring_mass.yaml loads", s != NULL)) return;
  double m = s->body[0].mass, g = s->scenario.gravity, kp = s->mag[0].param[0];
  double mgu = 3712.0, kg = 2.96e7, len = 100;
  mgStructSpec* st = calloc(1, sizeof(*st));
  mg_struct_spec_default(st);
  st->type = &sprung; /* the new type; its parameters on the first span */
  st->nspan = 1;
  st->span[0].length = len;
  st->span[0].mass = mgu / len;
  st->span[0].EI = kg;
  st->span[0].c = 2 * 0.7 * sqrt(kg * mgu);
  st->span[0].nmodes = 1;
  s->track.structure = st; /* owned by the spec from here on */
  s->track.structure_origin = -0.5 * len;
  s->solver.coupling = MG_COUPLING_MONOLITHIC;
  s->mag[0].F0 = 0;     /* the spring carries the weight by deflecting */
  s->mag[0].param[1] = 2 * 0.7 * sqrt(kp * m);
  s->body[0].q0[2] = 0;
  s->scenario.duration = 8;
  mgModel* mo = mg_compile(s, err, sizeof(err));
  mg_spec_free(s);
  if (!check_true("(c) compiles with the new structure type", mo != NULL)) {
    printf("  %s\n", err);
    return;
  }
  check_int("(c) states: z, vz + structure w, vw", mo->z.nx, 4);
  mgData* d = mg_data_create(mo);
  mgSimOptions o;
  mg_sim_options_default(mo, &o);
  mgSimStats sst;
  check_status("(c) settles", mg_simulate(mo, d, &o, NULL, NULL, &sst, msg, sizeof msg), MG_OK);
  /* structure axes z down: the track sinks by (m g) / kg; the body by that plus m g / kp */
  double wt = m * g / kg, wv = m * g / kp;
  check_rel("(c) sprung_track: track sinks by m g / kg", d->x[mo->st_x], wt, 1e-6);
  check_rel("(c) vehicle body sinks by m g / kg + m g / kp", -d->x[0], wt + wv, 1e-6);
  mg_data_free(d);
  mg_model_free(mo);
}

/* ---- (d) a sampled controller ------------------------------------------- */
#define ZOH_T 2e-3
static const mgMagnetParam zoh_params[] = {{"kp", "V/m", 0, 0, "gap gain"},
                                           {"kd", "V s/m", 0, 0, "gap-rate gain"},
                                           {"ka", "V s^2/m", 0, 0, "acceleration gain"}};

static int zoh_compile(mgControllerUnit* c, const mgMagnetUnit* mag, int* bad, char* msg,
                       size_t n) {
  (void)c, (void)mag, (void)msg, (void)n;
  *bad = -1;
  return 0;
}

static int zoh_nstate(const mgControllerUnit* c, const mgMagnetUnit* mag) {
  (void)c, (void)mag;
  return 0;
}

static double zoh_period(const mgControllerUnit* c) {
  (void)c;
  return ZOH_T;
}

static int zoh_ndisc(const mgControllerUnit* c, const mgMagnetUnit* mag) {
  (void)c, (void)mag;
  return 1;
}

/* u_k = kp mean(S - S0) + kd mean(S') - ka mean(accel), held until the next
 * sample (the acceleration measured at t_k with the drive held before) */
static int zoh_sample(const mgControllerUnit* c, const mgMagnetUnit* mag, const mgControlInput* in,
                      const double* z, double* disc) {
  (void)z;
  double e = 0, ed = 0, a = 0;
  for (int i = 0; i < in->npoint; i++) {
    e += in->kin[i].gap - mag->S0;
    ed += in->kin[i].gapdot;
    a += in->kin[i].accel;
  }
  disc[0] = (c->param[0] * e + c->param[1] * ed - c->param[2] * a) / in->npoint;
  return 0;
}

static int zoh_output(const mgControllerUnit* c, const mgMagnetUnit* mag, const mgControlInput* in,
                      const double* z, double* u, double* rate, double* comp) {
  (void)c, (void)mag, (void)z, (void)rate, (void)comp;
  u[0] = in->disc[0];
  return 0;
}

static const mgControllerType zoh_pd = {.name = "zoh_pd",
                                        .doc = "sampled PD with zero-order hold",
                                        .nparam = 3,
                                        .param = zoh_params,
                                        .drives = MG_DRIVE_DVOLTAGE,
                                        .compile = zoh_compile,
                                        .nstate = zoh_nstate,
                                        .output = zoh_output,
                                        .period = zoh_period,
                                        .ndisc = zoh_ndisc,
                                        .sample = zoh_sample};

typedef struct {
  int n;
  double z[512];
} ZohRec;

static int zoh_record(const mgModel* m, const mgData* d, void* ctx) {
  (void)m;
  ZohRec* r = ctx;
  if (r->n < 512) r->z[r->n++] = d->x[0];
  return 0;
}

/* the plant at t = 0 with the held drive u: x' = f(x, u) */
typedef struct {
  const mgModel* m;
  mgData* d;
  const double* x;
} ZohCtx;

static int f_x(double t, const double* x, double* out, void* ctx) {
  ZohCtx* c = ctx;
  return mg_forward(c->m, c->d, NULL, t, x, out);
}

static int f_u(double t, const double* u, double* out, void* ctx) {
  ZohCtx* c = ctx;
  double keep = c->d->disc[0];
  c->d->disc[0] = u[0];
  int r = mg_forward(c->m, c->d, NULL, t, c->x, out);
  c->d->disc[0] = keep;
  return r;
}

/* run (d) with CVODE (rk4 = 0) or with rk4 at dt = ZOH_T/8: the steps
 * between the samples must end on the sample times */
static void run_sampled(int rk4) {
  char err[1024], msg[512];
  mgSpec* s = mg_spec_load(MG_SOURCE_DIR "/tests/data/magnets/linear_ems_1dof.yaml", 0, NULL, err,
                           sizeof(err));
  if (!check_true("(d) linear_ems_1dof.yaml loads", s != NULL)) return;
  double kp = 1.98e5, kd = 1.02e4, ka = 240; /* the continuous observer_pd gains */
  s->mag[0].ctrl = &zoh_pd;
  s->mag[0].ctrl_param[0] = kp;
  s->mag[0].ctrl_param[1] = kd;
  s->mag[0].ctrl_param[2] = ka;
  s->scenario.duration = 0.4;
  s->scenario.rate = 1 / ZOH_T;
  s->solver.rtol = 1e-11;
  s->solver.atol = 1e-15;
  if (rk4) {
    s->solver.method = MG_METHOD_RK4;
    s->solver.dt = ZOH_T / 8;
  }
  mgModel* m = mg_compile(s, err, sizeof(err));
  mg_spec_free(s);
  if (!check_true("(d) compiles with the sampled controller", m != NULL)) {
    printf("  %s\n", err);
    return;
  }
  check_rel("(d) the model's sample period (s)", m->sample_period, ZOH_T, 0);
  check_int("(d) states: z, vz, dcurrent", m->z.nx, 3);
  int n = m->z.nx;
  mgData* d = mg_data_create(m);
  /* the exact ZOH recursion of the (linear) plant from the same start */
  double x0[3] = {0, 0, 0}, A[9], B[3], w[16];
  memcpy(x0, m->x0, sizeof(x0));
  double xe[3] = {0, 0, 0}, u0 = 0;
  ZohCtx zc = {m, d, xe};
  mgFdOptions fo = {1, 1e-6, 1.0, NULL, 0};
  for (int j = 0; j < n; j++) mg_jacobian_fd_column(f_x, &zc, 0, n, xe, n, NULL, j, &fo, &A[3 * j], w, NULL);
  mg_jacobian_fd_column(f_u, &zc, 0, 1, &u0, n, NULL, 0, &fo, B, w, NULL);
  mgPim* pim = NULL;
  mgPimOptions po;
  mg_pim_options_default(&po);
  check_status("(d) exponential of the plant", mg_pim_create(n, 1, &pim) || mg_pim_setup(pim, A, B, ZOH_T, &po), MG_OK);
  /* simulate */
  ZohRec rec = {0, {0}};
  mgSimOptions o;
  mg_sim_options_default(m, &o);
  mgSimStats st;
  check_status("(d) run", mg_simulate(m, d, &o, zoh_record, &rec, &st, msg, sizeof msg), MG_OK);
  double x[3], xn[3], pw[64], worst = 0, peak = 0, uprev = 0;
  memcpy(x, x0, sizeof(x));
  for (int k = 0; k < rec.n; k++) {
    worst = fmax(worst, fabs(rec.z[k] - x[0]));
    peak = fmax(peak, fabs(x[0]));
    /* u_k from the measurements at t_k: S - S0 = -z, S' = -vz (rigid track),
     * the acceleration z'' = (A x + B u_k-1) row 1 along the axis */
    double acc = A[1] * x[0] + A[4] * x[1] + A[7] * x[2] + B[1] * uprev;
    double u = kp * (-x[0]) + kd * (-x[1]) - ka * acc;
    uprev = u;
    mg_pim_step(pim, x, &u, &u, xn, pw);
    memcpy(x, xn, sizeof(x));
  }
  printf("(d) %d samples of %g s, peak |z| %.4g m, %ld %s steps\n", rec.n, ZOH_T, peak, st.steps,
         rk4 ? "rk4" : "CVODE");
  check_true(rk4 ? "(d) rk4: 201 samples recorded" : "(d) 201 samples recorded", rec.n == 201);
  if (!rk4) {
    check_abs("(d) zoh_pd: z at the sample times vs the exact ZOH recursion, max error / peak",
              worst / peak, 0, 1e-6);
  } else {
    /* the global error of RK4 with h = T/8: (r h)^5/120 per step over
     * 0.4 s / h steps, r the plant's spectral radius, plus the round-off
     * of the reference (1e-10); a step running past a sample time instead
     * errs by ~ r h (the defect this guards against) */
    double r = 0, h = ZOH_T / 8, Ac[9], wr[3], wi[3];
    memcpy(Ac, A, sizeof Ac);
    if (LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'N', 3, Ac, 3, wr, wi, NULL, 1, NULL, 1) == 0)
      for (int i = 0; i < 3; i++) r = fmax(r, hypot(wr[i], wi[i]));
    else
      r = INFINITY;
    printf("(d) plant spectral radius %.4g 1/s, r h = %.3g\n", r, r * h);
    double tol = 0.4 / h * pow(r * h, 5) / 120 + 1e-10;
    check_abs("(d) zoh_pd, rk4 at T/8: z at the sample times vs the exact ZOH recursion, max "
              "error / peak",
              worst / peak, 0, tol);
  }
  mg_pim_free(pim);
  mg_data_free(d);
  mg_model_free(m);
}

static void test_sampled(void) {
  run_sampled(0);
  run_sampled(1);
}

int main(void) {
  test_magnet();
  test_controller();
  test_structure();
  test_sampled();
  return mg_check_done();
}
