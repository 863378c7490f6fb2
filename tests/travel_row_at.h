/* travel_row_at.h - what the C tests of a spring path share: the code's
 * geometry row of corner i at travel s of its axle (both wheels in bump),
 * or the test stops. */
#ifndef KS_TRAVEL_ROW_AT_H
#define KS_TRAVEL_ROW_AT_H

#include "travel.h"

#include <stdio.h>
#include <stdlib.h>

static inline struct geo_corner row_at(const struct vehicle *v, int i, double s)
{
	struct travel_row row;
	struct ks_err err;
	if (travel_at(v, i, TRAVEL_BUMP, s, &row, &err)) {
		printf("travel %g: %s\n", s, err.msg);
		exit(1);
	}
	return row.c[ks_is_right(i)];
}

#endif
