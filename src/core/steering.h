/* steering.h - steering by the rack.
 *
 * The rack travel r (mm, + to the left) moves the tie rods' body joints N7
 * of an axle along the body's Y, both by r (struct corner's rack; the tie
 * rods keep their lengths).  What holds the wheel vertically while it
 * steers: the body, held in its design pose, and the road, which holds each
 * wheel's contact point (susp_wheel) at its design height, as the turntables
 * of a K&C rig do; each carrier closes exactly with those (susp_rest,
 * HOLD_WHEEL_CIRCLE), so the jacking of caster and KPI shows as wheel
 * travel.  The geometry of the steered position (geometry.h) and the
 * cornering solver (cornering.h) start from that same rest position.
 *
 * Angles: a wheel's road-wheel steer angle is the change of its heading
 * (the horizontal direction normal to its spin axis) about +z from the
 * design, + to the left: delta_L = -(toe_L - toe_L0), delta_R = toe_R - toe_R0.
 * The inner wheel is the one on the side the axle turns to (left for a
 * positive mean angle).  Ackermann percentage (the usual K&C figure):
 *     100 (d_i - d_o) / (d_i - d_oA),  cot d_oA - cot d_i = t / L,
 * d_i, d_o the inner and outer angles, d_oA the outer angle of perfect
 * Ackermann for d_i, t the axle's design track and L the wheelbase (the
 * design contact points): 100 is Ackermann, 0 parallel steer.  Straight
 * ahead (|d_i| < STEER_ACKERMANN_MIN) it is not defined and given as 0.
 * The steer ratio is d(delta)/dr in rad per mm of rack, from the rack's
 * twist of each carrier (geo_rack_twist), exact to first order. */
#ifndef KS_STEERING_H
#define KS_STEERING_H

#include "geometry.h"

#define STEER_ACKERMANN_MIN 1e-3 /* rad */

struct steer_row {
	double rack;             /* mm */
	double angle[2];         /* rad: road-wheel steer angles of the left and the right wheel */
	double inner, outer;     /* rad: |angle| of the inner and the outer wheel */
	double ackermann;        /* percent (0 when not defined) */
	int ackermann_defined;
	double ratio[2];         /* rad per mm of rack, left and right */
	double ratio_mean;
	struct geo_corner c[2];  /* the left and the right corner, steered */
	struct geo_axle axle;
	struct pose carrier[2];  /* the body in its design pose */
};

typedef int (*steer_row_fn)(void *ctx, const struct steer_row *row);

/* Move the rack of an axle by delta mm (steer +R then -R comes back): out is
 * the vehicle with both corners' rack travel changed, checked to close; on
 * failure (no tie rod, a rack beyond the linkage's reach) out is untouched
 * and err names the axle, the corner, the rack travel and the link. */
enum ks_status steer_set(const struct vehicle *v, int axle, double delta, struct vehicle *out, struct ks_err *err);

/* The axle with the rack at `rack` mm (absolute, from the design). */
enum ks_status steer_at(const struct vehicle *v, int axle, double rack, struct steer_row *out, struct ks_err *err);

/* One row per rack travel (mm, absolute) in the order given, each closed
 * from the row before; KS_OK with out->stopped and its note when the rows
 * end at the linkage's reach (geo_sweep_run), KS_ECLOSE when not even the
 * first can be reached. */
enum ks_status steer_sweep(const struct vehicle *v, int axle, int n, const double *rack, steer_row_fn fn,
		void *ctx, struct geo_sweep *out, struct ks_err *err);

#endif
