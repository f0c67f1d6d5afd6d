/* The evaluator is thread-safe: two threads, each with its own evaluator
 * and parameter table, evaluate different expressions concurrently many
 * times, and every result equals the libm closed form exactly (and every
 * interleaved erroneous expression gets its own exact message); two threads
 * loading the UM bogie at the same time get the same bits as a load alone
 * (C11 threads). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <threads.h>

#include "check.h"
#include "maglev/spec.h"
#include "maglev/status.h"
#include "parse/expr.h"

#define NITER 20000

typedef struct {
  const char* text;   /* expression of x and y */
  double x, y;        /* base values; x grows by 1e-3 per iteration */
  double (*ref)(double x, double y);
  const char* bad;    /* an erroneous expression, every 10th iteration */
  const char* badmsg; /* its message */
  long nbad;          /* results that differ from the closed form */
  long nmsg;          /* messages that differ */
  long nerr;          /* evaluations that failed */
  char msg[256];
} Job;

static double ref_a(double x, double y) { return sqrt(x) * sin(y) + pow(x, 1.5) / log(y + 3); }
static double ref_b(double x, double y) { return floor(x / y) + atan2(y, x) * exp(-x / 7) - cosh(y); }

static int work(void* arg) {
  Job* j = arg;
  mgExpr* ex = NULL;
  if (mg_expr_create(&ex) != MG_OK) {
    j->nerr = NITER;
    return 0;
  }
  mgParamTable t = {0};
  mg_param_set(&t, "y", j->y);
  for (int i = 0; i < NITER; i++) {
    volatile double x = j->x + 1e-3 * i;
    mg_param_set(&t, "x", x);
    double v;
    char m[256] = "";
    if (i % 10 == 0 && (!mg_expr_eval(ex, j->bad, &t, &v, m, sizeof(m)) || strcmp(m, j->badmsg)))
      j->nmsg++;
    if (mg_expr_eval(ex, j->text, &t, &v, j->msg, sizeof(j->msg)))
      j->nerr++;
    else if (memcmp(&v, &(double){j->ref(x, j->y)}, sizeof(double)))
      j->nbad++;
  }
  mg_param_free(&t);
  mg_expr_free(ex);
  return 0;
}

typedef struct {
  const char* path;
  mgSpec* s;
} Load;

static int load(void* arg) {
  Load* l = arg;
  char err[1024];
  l->s = mg_spec_load(l->path, 0, NULL, err, sizeof(err));
  return 0;
}

/* same parameter, body, magnet values bit for bit */
static int same_spec(const mgSpec* a, const mgSpec* b) {
  if (!a || !b || a->nparam != b->nparam || a->nbody != b->nbody || a->nmag != b->nmag) return 0;
  if (memcmp(a->param_value, b->param_value, (size_t)a->nparam * sizeof(double))) return 0;
  for (int i = 0; i < a->nbody; i++)
    if (memcmp(a->body[i].pos, b->body[i].pos, sizeof(a->body[i].pos)) ||
        a->body[i].mass != b->body[i].mass)
      return 0;
  for (int i = 0; i < a->nmag; i++)
    if (memcmp(a->mag[i].param, b->mag[i].param, sizeof(a->mag[i].param)) ||
        memcmp(a->mag[i].point, b->mag[i].point, 3 * (size_t)a->mag[i].npoint * sizeof(double)))
      return 0;
  return 1;
}

int main(void) {
  Job jobs[2] = {
      {"sqrt(x)*sin(y) + x^1.5/log(y + 3)", 2.385, 0.731, ref_a, "x + zz1",
       "undefined parameter 'zz1' in 'x + zz1'", 0, 0, 0, ""},
      {"floor(x/y) + atan2(y, x)*exp(-x/7) - cosh(y)", 1.117, 0.4625, ref_b, "y*(x +* 2)",
       "cannot parse expression 'y*(x +* 2)': unexpected '*' at position 7", 0, 0, 0, ""},
  };
  thrd_t th[2];
  int ok = 1;
  for (int k = 0; k < 2; k++) ok &= thrd_create(&th[k], work, &jobs[k]) == thrd_success;
  for (int k = 0; k < 2 && ok; k++) thrd_join(th[k], NULL);
  check_true("two threads started", ok);
  for (int k = 0; k < 2; k++) {
    printf("thread %d: %s, %d evaluations\n", k + 1, jobs[k].text, NITER);
    if (jobs[k].nerr) printf("  %s\n", jobs[k].msg);
    check_abs("  failed evaluations", (double)jobs[k].nerr, 0, 0);
    check_abs("  results differing from the closed form in any bit", (double)jobs[k].nbad, 0, 0);
    check_abs("  wrong messages of the interleaved bad expression", (double)jobs[k].nmsg, 0, 0);
  }

  /* concurrent loads of a whole model */
  char path[1024], err[1024];
  snprintf(path, sizeof(path), "%s/models/um/bogie_6dof.yaml", MG_SOURCE_DIR);
  mgSpec* alone = mg_spec_load(path, 0, NULL, err, sizeof(err));
  Load l[2] = {{path, NULL}, {path, NULL}};
  ok = 1;
  for (int k = 0; k < 2; k++) ok &= thrd_create(&th[k], load, &l[k]) == thrd_success;
  for (int k = 0; k < 2 && ok; k++) thrd_join(th[k], NULL);
  check_true("bogie loads alone and in two threads", alone && l[0].s && l[1].s);
  check_true("concurrent loads equal the load alone (parameters, bodies, magnets)",
             same_spec(alone, l[0].s) && same_spec(alone, l[1].s));
  mg_spec_free(alone);
  mg_spec_free(l[0].s);
  mg_spec_free(l[1].s);
  return mg_check_done();
}
