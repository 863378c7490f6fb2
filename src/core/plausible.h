/* plausible.h - warnings, not errors: a vehicle that loads and
 * solves but whose numbers look wrong.  Each warning is one sentence naming
 * the corner, the point and the number, for the records of load, set,
 * analyze and show (every front end shows them). */
#ifndef KS_PLAUSIBLE_H
#define KS_PLAUSIBLE_H

#include "vehicle.h"

/* A linkage is nearly singular when the smallest singular value of its five
 * constraint wrenches (unit lines, moments scaled by 1/SUSP_SCALE_L) is
 * below this: a fifth of the paper's smallest (0.053, its rear multi-link). */
#define PLAUS_SV_MIN 0.01
/* a motion ratio outside [0, PLAUS_RATIO_MAX] */
#define PLAUS_RATIO_MAX 2.0
/* coordinates all below this (mm) look like metres */
#define PLAUS_METRES 10.0
/* a hardpoint farther than this from its wheel centre (mm) lies far outside
 * the wheel's envelope (the paper's farthest is 586 mm) */
#define PLAUS_REACH 1500.0

#define PLAUS_MAX 12
struct plausibility {
	int n;
	char msg[PLAUS_MAX][200];
};

/* The warnings of v, whose design-position kinematics are k (NULL: they
 * are not at hand, and the checks that need them are left out). */
void veh_plausibility(const struct vehicle *v, const struct vehicle_kin *k, struct plausibility *out);

#endif
