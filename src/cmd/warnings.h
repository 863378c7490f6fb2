/* warnings.h - a vehicle's plausibility warnings (plausible.h) as the
 * "warnings" of a command's record: load, set, analyze and show give them,
 * and every front end shows them. */
#ifndef KS_WARNINGS_H
#define KS_WARNINGS_H

#include "plausible.h"

struct rec;
/* The warnings as a record's "warnings" (an array of sentences), added to
 * parent only when there are some; k NULL: computed here at rest (left
 * out if that fails: the command's own error says why). */
void rec_plausibility(struct rec *parent, const struct vehicle *v, const struct vehicle_kin *k);

#endif
