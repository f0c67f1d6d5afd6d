/* maglev: return codes. 0 success, > 0 informational, < 0 failure. */
#ifndef MAGLEV_STATUS_H
#define MAGLEV_STATUS_H

#ifdef __cplusplus
extern "C" {
#endif

/* X-macro list: (enum name, value, short key used in summary.json, message) */
#define MG_STATUS_LIST(X)                                                     \
  X(MG_OK, 0, "ok", "success")                                                \
  X(MG_STOP_KINETIC, 1, "equilibrium", "kinetic energy below stop threshold") \
  X(MG_STOP_EVENT, 2, "event", "stopped by an event")                         \
  X(MG_ERR_INPUT, -1, "input_error", "invalid input")                         \
  X(MG_ERR_MEMORY, -2, "memory_error", "out of memory")                       \
  X(MG_ERR_IO, -3, "io_error", "file input/output failed")                    \
  X(MG_ERR_SOLVER, -4, "solver_failure", "time integrator failed")            \
  X(MG_ERR_NONFINITE, -5, "nonfinite_state", "NaN or Inf in the state")       \
  X(MG_ERR_LEVITATION, -6, "levitation_lost", "a magnet gap left its range")  \
  X(MG_ERR_SINGULAR, -7, "singular_matrix", "a matrix is singular")           \
  X(MG_ERR_NOCONVERGE, -8, "not_converged", "iteration did not converge")     \
  X(MG_ERR_LAPACK, -9, "lapack_error", "LAPACK routine failed")               \
  X(MG_ERR_CALLBACK, -10, "callback_error", "user callback failed")           \
  X(MG_ERR_INTERRUPT, -11, "interrupted", "interrupted by the user")                \
  X(MG_ERR_TOUCHDOWN, -12, "contact_touchdown", "a contact point touched down")      \
  X(MG_ERR_COUPLING, -13, "coupling_not_converged",                                  \
    "the vehicle-structure coupling iteration did not converge")

typedef enum mgtStatus {
#define MG_STATUS_ENUM(name, value, key, msg) name = value,
  MG_STATUS_LIST(MG_STATUS_ENUM)
#undef MG_STATUS_ENUM
} mgtStatus;

/* Human-readable message of a status code. */
const char* mg_strerror(int status);

/* Short machine key of a status code ("levitation_lost", ...). */
const char* mg_status_key(int status);

#ifdef __cplusplus
}
#endif
#endif
