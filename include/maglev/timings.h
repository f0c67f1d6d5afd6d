/* maglev: passage times of vehicles over the structure (seed 000 §5.1). */
#ifndef MAGLEV_TIMINGS_H
#define MAGLEV_TIMINGS_H

#include <stddef.h>

#include "maglev/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Format the JSON member
 *   "timings": {"<vehicle>": {"<car>": {"t_in": .., "t_out": ..}, ..}, "t_meet": ..}
 * for a model with a structure: t_in when a car's first magnet enters the
 * structure, t_out when its last magnet leaves it, t_meet when the centres of
 * the first two vehicles pass each other (null if not within [0, t_end]).
 * Cars are the top-level include instances (mgSpec.group); a vehicle without
 * them is one car named after the vehicle. Times come from the prescribed
 * vehicle motion by bisection (tolerance 1e-9 s). Returns the length written
 * (snprintf style), 0 when the model has no structure. */
int mg_timings_json(const mgModel* m, double t_end, char* buf, size_t bufsz);

#ifdef __cplusplus
}
#endif
#endif
