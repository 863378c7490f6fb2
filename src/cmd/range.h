/* range.h - the values FROM, FROM + STEP, ... TO of a sweep or a chart. */
#ifndef KS_RANGE_H
#define KS_RANGE_H

#include "status.h"

#define RANGE_MAXSTEPS 10001 /* values of one range at most */

/* The count of the values FROM, FROM + STEP, ... up to TO (included when
 * it is hit), at most RANGE_MAXSTEPS.  The message names the range. */
enum ks_status range_steps(double from, double to, double step, int *n, struct ks_err *err);
/* FROM + i STEP, rid of the last bits of rounding (0.1 * 3 is 0.3) when
 * the rounded value lies within a few units of the last place. */
double range_value(double from, double step, int i);

#endif
