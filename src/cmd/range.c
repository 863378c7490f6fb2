/* range.c - the values of a range (see range.h). */
#include "range.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

enum ks_status range_steps(double from, double to, double step, int *n, struct ks_err *err)
{
	double span = (to - from) / step;
	if (step == 0)
		return ks_fail(err, KS_EINPUT, "STEP must not be zero");
	if (!isfinite(to - from))
		return ks_fail(err, KS_EINPUT, "the range from %g to %g is too large (TO - FROM overflows)", from, to);
	if (span < -1e-9)
		return ks_fail(err, KS_EINPUT, "STEP %g goes away from %g to %g (give it the sign of TO - FROM)",
			step, from, to);
	if (!(span + 1 <= RANGE_MAXSTEPS)) { /* (also a span that overflows) */
		char count[40];
		if (span < 1e15)
			snprintf(count, sizeof count, "%.0f", floor(span + 1e-9) + 1);
		else
			snprintf(count, sizeof count, "more than 10^15");
		return ks_fail(err, KS_EINPUT, "%s steps from %g to %g by %g; at most %d", count, from, to, step,
			RANGE_MAXSTEPS);
	}
	*n = (int)floor(span + 1e-9) + 1;
	return KS_OK;
}

double range_value(double from, double step, int i)
{
	double x = from + step * i, r;
	char buf[40];
	snprintf(buf, sizeof buf, "%.15g", x);
	r = strtod(buf, NULL);
	/* keep the rounded value only where it is the same number to a few
	 * units of the last place: never two steps onto one value */
	return fabs(r - x) <= 4 * fabs(nextafter(x, INFINITY) - x) ? r : x;
}
