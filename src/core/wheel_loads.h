/* wheel_loads.h - the wheels' vertical loads: static ones from the mass and
 * the CG (g = 9.80665 m/s^2), their change in cornering, the lateral load
 * transfer of each axle and lift-off (man/guide/rollstiff.md).
 *
 * Static loads: the axles share m g by the lever rule along X (the design
 * contact points' mean x per axle), each axle's load is shared by its two
 * wheels by the lever rule along Y; with four wheels the split is
 * statically indeterminate, and this is the split without cross weight.
 * The change of each wheel's load comes from a solver: the vertical force
 * of the wheel on the body along r_H (cornering.h: fz; vehicle.h:
 * kinestatic.force). */
#ifndef KS_WHEEL_LOADS_H
#define KS_WHEEL_LOADS_H

#include "vehicle.h"

#define WLOAD_G KS_G /* m/s^2 */

struct wheel_loads {
	double static_N[KS_NCORNERS];   /* FL FR RL RR */
	double change_N[KS_NCORNERS];   /* + more load */
	double load_N[KS_NCORNERS];     /* static + change */
	double transfer_N[KS_NAXLES];   /* (change_R - change_L) / 2: + towards the right wheel, the outer one of a left turn (AY > 0) */
	int lift_off[KS_NCORNERS];      /* 1: the wheel's load has reached zero: beyond this the result is not physical */
	int lifted;                     /* how many wheels lift off */
};

/* Static loads FL FR RL RR, N; they add up to m g. */
enum ks_status wload_static(const struct vehicle *v, double out[KS_NCORNERS], struct ks_err *err);
/* Static loads, the given change and what follows from them. */
enum ks_status wload_fill(const struct vehicle *v, const double change[KS_NCORNERS], struct wheel_loads *out,
		struct ks_err *err);
/* The warning for the wheels that lift off, one sentence ("" when none);
 * returns their count. */
int wload_warning(const struct wheel_loads *w, char *buf, size_t n);

#endif
