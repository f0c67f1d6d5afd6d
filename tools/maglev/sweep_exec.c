/* maglev sweep: where the runs run. Each rank (one without MPI) starts its
 * runs in worker processes (fork, at most `jobs` at a time): a crash or an
 * abort in one run cannot take the sweep down, and the parent records it.
 *
 * With MPI (built with it, started by mpirun) the runs are handed out
 * dynamically by rank 0 (a master/worker queue): a rank asks for the next
 * run whenever one of its worker processes is free and gets its index, or
 * -1 when none is left; rank 0 serves the queue between its own runs, so
 * it computes too. Runs differ in cost (car counts, speeds), which a queue
 * balances and a static split would not. Ranks wait with MPI_Test and
 * short sleeps instead of blocking calls, which spin in Open MPI and would
 * take the core from the run beside them. The child processes never call
 * MPI. */
#define _DEFAULT_SOURCE 1 /* wait4: the CPU time of each worker process */
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif
#ifdef MG_HAVE_MPI
#include <mpi.h>
#endif

#include "cli_common.h"
#include "commands.h"
#include "maglev/status.h"
#include "sweep.h"

#define TAG_REQ 1
#define TAG_WORK 2

int sw_exec_has_mpi(void) {
#ifdef MG_HAVE_MPI
  return 1;
#else
  return 0;
#endif
}

#ifdef MG_HAVE_MPI
static void nap(long usec) {
  struct timespec ts = {usec / 1000000, (usec % 1000000) * 1000};
  nanosleep(&ts, NULL);
}
#endif

/* the world size mpirun announces to its processes (Open MPI, MPICH/Hydra, PMIx), 0 if none */
static int launcher_size(void) {
  const char* v[] = {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", NULL};
  for (int i = 0; v[i]; i++) {
    const char* s = getenv(v[i]);
    if (s && atoi(s) > 0) return atoi(s);
  }
  return getenv("PMIX_RANK") ? 1 : 0;
}

int sw_exec_init(Sweep* S, int* argc, char*** argv) {
  S->rank = 0;
  S->nrank = 1;
  int n = launcher_size();
  if (n == 0) return 0;
#ifdef MG_HAVE_MPI
  if (MPI_Init(argc, argv) != MPI_SUCCESS) {
    fprintf(stderr, "maglev sweep: MPI_Init failed\n");
    return -1;
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &S->rank);
  MPI_Comm_size(MPI_COMM_WORLD, &S->nrank);
  return 0;
#else
  (void)argc;
  (void)argv;
  if (n > 1) {
    fprintf(stderr,
            "maglev sweep: started by mpirun with %d processes, but this maglev was built "
            "without MPI (install libopenmpi-dev and build again): every process would run "
            "the whole sweep\n",
            n);
    return -1;
  }
  return 0;
#endif
}

#ifdef MG_HAVE_MPI
static void wait_req(MPI_Request* rq, long usec) {
  int flag = 0;
  while (MPI_Test(rq, &flag, MPI_STATUS_IGNORE) == MPI_SUCCESS && !flag) nap(usec);
}
#endif

int sw_exec_share(const Sweep* S, int code) {
#ifdef MG_HAVE_MPI
  if (S->nrank > 1) {
    MPI_Request rq;
    MPI_Ibcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD, &rq);
    wait_req(&rq, 2000);
  }
#else
  (void)S;
#endif
  return code;
}

void sw_exec_barrier(const Sweep* S) {
#ifdef MG_HAVE_MPI
  if (S->nrank > 1) {
    MPI_Request rq;
    MPI_Ibarrier(MPI_COMM_WORLD, &rq);
    wait_req(&rq, 2000);
  }
#else
  (void)S;
#endif
}

void sw_exec_finalize(const Sweep* S) {
#ifdef MG_HAVE_MPI
  int init = 0, fin = 0;
  MPI_Initialized(&init);
  MPI_Finalized(&fin);
  if (init && !fin) MPI_Finalize();
#endif
  (void)S;
}

/* ------------------------------------------------------ worker processes */

typedef struct {
  pid_t pid;
  long k;
  double t0;
} Slot;

typedef struct {
  const Sweep* S;
  SwLedger* L;
  Slot* slot;
  long jobs, running, finished, total;
  int bad;
} Pool;

static void record(Pool* P, long k, SwResult* r, double wall, double cpu) {
  const Sweep* S = P->S;
  if (sw_ledger_append(P->L, S, k, r, wall, cpu)) {
    fprintf(stderr, "maglev sweep: run %ld: cannot append its row: %s\n", k, strerror(errno));
    P->bad = 1;
  }
  P->finished++;
  char who[32] = "";
  if (S->nrank > 1) snprintf(who, sizeof(who), " [rank %d]", S->rank);
  if (r->status == SW_CRASHED)
    fprintf(stderr, "maglev sweep: run %ld: %s%s\n", k, r->msg, who);
  else
    fprintf(stderr, "maglev sweep: run %ld/%ld: %s (%.3f s)%s\n", k, S->nrun,
            mg_status_key(r->status), wall, who);
}

/* start run k in a worker process; 0, or -1 (recorded as crashed) */
static int start(Pool* P, long k) {
  int s = 0;
  while (P->slot[s].pid) s++;
  fflush(stdout);
  fflush(stderr);
  double t0 = mg_cli_now();
  pid_t p = fork();
  if (p == 0) {
#ifdef __linux__
    prctl(PR_SET_PDEATHSIG, SIGKILL); /* a killed sweep leaves no orphan runs */
#endif
    _exit(sw_point_run(P->S, k));
  }
  if (p < 0) {
    SwResult r;
    memset(&r, 0, sizeof(r));
    r.status = SW_CRASHED;
    for (int j = 0; j < P->S->nm; j++) r.metric[j] = NAN;
    snprintf(r.msg, sizeof(r.msg), "fork failed: %s", strerror(errno));
    record(P, k, &r, 0, 0);
    return -1;
  }
  P->slot[s] = (Slot){p, k, t0};
  P->running++;
  return 0;
}

/* reap one finished worker (block: wait for it); 1 reaped, 0 none */
static int reap(Pool* P, int block) {
  int wst;
  struct rusage ru;
  pid_t p = wait4(-1, &wst, block ? 0 : WNOHANG, &ru);
  if (p <= 0) return 0;
  int s = 0;
  while (s < P->jobs && P->slot[s].pid != p) s++;
  if (s == P->jobs) return 1; /* not ours */
  long k = P->slot[s].k;
  double wall = mg_cli_now() - P->slot[s].t0;
  double cpu = ru.ru_utime.tv_sec + 1e-6 * ru.ru_utime.tv_usec + ru.ru_stime.tv_sec +
               1e-6 * ru.ru_stime.tv_usec;
  P->slot[s].pid = 0;
  P->running--;
  SwResult r;
  memset(&r, 0, sizeof(r));
  if (!WIFEXITED(wst) || sw_point_result(P->S, k, &r)) {
    r.status = SW_CRASHED;
    for (int j = 0; j < P->S->nm; j++) r.metric[j] = NAN;
    if (WIFSIGNALED(wst))
      snprintf(r.msg, sizeof(r.msg), "worker killed by signal %d (%s)", WTERMSIG(wst),
               strsignal(WTERMSIG(wst)));
    else
      snprintf(r.msg, sizeof(r.msg), "worker ended without a result (exit code %d)",
               WIFEXITED(wst) ? WEXITSTATUS(wst) : -1);
  }
  record(P, k, &r, wall, cpu);
  return 1;
}

#ifdef MG_HAVE_MPI
/* a worker rank: the next run from rank 0, -1 when none is left */
static long request(void) {
  int dummy = 0;
  long k = -1;
  MPI_Request rq[2];
  MPI_Irecv(&k, 1, MPI_LONG, 0, TAG_WORK, MPI_COMM_WORLD, &rq[1]);
  MPI_Isend(&dummy, 1, MPI_INT, 0, TAG_REQ, MPI_COMM_WORLD, &rq[0]);
  wait_req(&rq[0], 100);
  wait_req(&rq[1], 100);
  return k;
}

/* rank 0: answer the requests that are waiting; returns how many */
static int serve(const long* todo, long ntodo, long* next, int* stopped) {
  int n = 0;
  for (;;) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, TAG_REQ, MPI_COMM_WORLD, &flag, &st);
    if (!flag) return n;
    int dummy;
    MPI_Recv(&dummy, 1, MPI_INT, st.MPI_SOURCE, TAG_REQ, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    long k = *next < ntodo ? todo[(*next)++] : -1;
    if (k < 0) (*stopped)++;
    MPI_Request rq;
    MPI_Isend(&k, 1, MPI_LONG, st.MPI_SOURCE, TAG_WORK, MPI_COMM_WORLD, &rq);
    wait_req(&rq, 100);
    n++;
  }
}
#endif

int sw_exec_run(const Sweep* S, const unsigned char* done, long jobs) {
  Pool P = {S, NULL, calloc((size_t)jobs, sizeof(Slot)), jobs, 0, 0, 0, 0};
  long* todo = S->rank == 0 ? malloc((size_t)S->nrun * sizeof(long)) : NULL;
  long ntodo = 0, next = 0;
  if (!P.slot || (S->rank == 0 && !todo)) {
    fprintf(stderr, "maglev sweep: out of memory\n");
    free(P.slot);
    free(todo);
    return -1;
  }
  for (long k = 0; S->rank == 0 && k < S->nrun; k++)
    if (!done[k]) todo[ntodo++] = k;
  P.L = sw_ledger_open(S);
  if (!P.L) {
    free(P.slot);
    free(todo);
    return -1;
  }
  if (S->nrank == 1) {
    /* this machine's cores */
    while (next < ntodo || P.running > 0) {
      while (P.running < jobs && next < ntodo) start(&P, todo[next++]);
      if (P.running > 0 && !reap(&P, 1) && errno != EINTR) break;
    }
  }
#ifdef MG_HAVE_MPI
  else if (S->rank == 0) {
    /* the queue, and runs of its own */
    int stopped = 0;
    while (next < ntodo || P.running > 0 || stopped < S->nrank - 1) {
      int busy = 0;
      while (P.running < jobs && next < ntodo) busy |= start(&P, todo[next++]) == 0;
      busy |= serve(todo, ntodo, &next, &stopped) > 0;
      busy |= reap(&P, 0);
      if (!busy) nap(1000);
    }
  } else {
    int stopped = 0;
    while (!stopped || P.running > 0) {
      if (!stopped && P.running < jobs) {
        long k = request();
        if (k < 0)
          stopped = 1;
        else
          start(&P, k);
      } else if (!reap(&P, 1) && errno != EINTR) {
        break;
      }
    }
  }
#endif
  int bad = P.bad | (sw_ledger_close(P.L) != 0);
  free(P.slot);
  free(todo);
  return bad ? -1 : 0;
}
