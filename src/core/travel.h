/* travel.h - wheel travel of an axle with exact closure (man/guide/geometry.md).
 *
 * Wheel travel is the wheel centre's displacement along the body's z
 * relative to the body, + bump, from the design position.  An axle travels
 * in one of two modes: bump (parallel: both wheels by the same travel) or
 * roll (opposite: the other wheel by minus the lead wheel's travel).  Each
 * carrier is closed exactly with its wheel centre's height prescribed
 * (susp_close_held, HOLD_WHEEL_CENTRE), the body held, reached from the
 * rest position in steps of at most TRAVEL_MAX_STEP mm; a steered axle
 * (rack travel) travels steered.
 *
 * A row is measured against the ground: the body is placed (heave and roll
 * about X, no pitch) so that both wheels' contact points (susp_wheel: each
 * moves as the lowest point of its wheel circle moves) lie on z = 0; camber,
 * toe and the rest of
 * geometry.h are then relative to the ground, as on a K&C rig whose wheel
 * pads carry the tyres.
 *
 * A travel the linkage cannot reach ends the sweep: the rows before it stand
 * and the result's note names the travel and the link that fails. */
#ifndef KS_TRAVEL_H
#define KS_TRAVEL_H

#include "anti.h"

enum travel_mode { TRAVEL_BUMP, TRAVEL_ROLL, TRAVEL_NMODES };
extern const char *const travel_mode_names[TRAVEL_NMODES]; /* "bump", "roll" */

#define TRAVEL_MAX_STEP 2.0     /* mm of travel between two closures */

struct travel_row {
	double travel;          /* mm: the lead corner's wheel travel, the row's coordinate */
	double side_travel[2];  /* mm: the left and the right wheel's travel */
	double roll;            /* rad: the body's roll relative to the ground (right-hand about X) */
	double heave;           /* mm: the body origin's height above the ground */
	struct geo_corner c[2]; /* the left and the right corner of the axle */
	struct geo_axle axle;   /* roll centre (height above the ground), track change */
	int anti_ok;            /* 1: the axle's anti-features in anti (0: the vehicle has no L or h, anti_lever) */
	struct anti_axle anti;  /* from the row's side-view slopes, the design's L and h */
	struct pose body, carrier[2]; /* the configuration, ground frame */
};

/* Called once per row; a non-zero return stops the sweep (KS_EINTR). */
typedef int (*travel_row_fn)(void *ctx, const struct travel_row *row);

/* One row per value of the lead corner's travel (mm; KS_FL ... KS_RR, its
 * axle travels), in the order given, each closed from the row before (the
 * command layer makes the values of FROM TO STEP, rows.h).  Returns KS_OK
 * with out->stopped and its note when the rows end at the linkage's reach
 * (geo_sweep_run), KS_ECLOSE when not even the first row can be reached. */
enum ks_status travel_sweep(const struct vehicle *v, int lead, enum travel_mode mode, int n, const double *travel,
		travel_row_fn fn, void *ctx, struct geo_sweep *out, struct ks_err *err);

/* One row at the lead corner's travel (mm). */
enum ks_status travel_at(const struct vehicle *v, int lead, enum travel_mode mode, double travel,
		struct travel_row *out, struct ks_err *err);

#endif
