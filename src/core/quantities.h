/* quantities.h - the scalar results of a vehicle that studies compare,
 * differentiate and scatter (compare, sens, mc, doe): each has a name, a
 * unit and what it takes to compute (the design kinematics, the cornering
 * equilibrium at an AY, the wheel geometry at rest with its anti-features
 * and ride, the roll stiffness, the forces in a corner's parts at the
 * cornering equilibrium, the equilibrium of braking or traction at an AX).
 * qty_eval computes any set of them for one vehicle, sharing the solves
 * they need; it keeps no state, so threads may call it at once. */
#ifndef KS_QUANTITIES_H
#define KS_QUANTITIES_H

#include "cornering.h"

enum qty_source {
	QTY_KIN,     /* the screws at rest (veh_kinematics at veh_config_rest: the design position, or steered) */
	QTY_LINEAR,  /* the paper's linear kinestatics at AY (veh_kinestatic) */
	QTY_CORNER,  /* the cornering equilibrium at AY (corn_solve) */
	QTY_GEO,     /* the wheel geometry at rest (geometry.h: geo_vehicle_rest) */
	QTY_ROLL,    /* the roll stiffness and its split (roll_stiffness.h) */
	QTY_LONG,    /* braking or traction at AX, AY = 0 (corn_solve_lc, as brake and accel) */
	QTY_NSOURCES
};

/* what a quantity is, for qty_eval */
enum qty_kind {
	QK_ROLL, QK_PITCH, QK_HEAVE, QK_ROLL_LINEAR, QK_K, QK_RATIO,
	/* the wheel geometry and the roll stiffness */
	QK_CAMBER_GAIN, QK_BUMP_STEER, QK_CASTER, QK_KPI, QK_SCRUB, QK_RC_HEIGHT, QK_ROLL_GRADIENT,
	QK_FRONT_SHARE,
	/* the wheel's alignment at rest, an axle's roll stiffness, the wheel
	 * loads and each axle's lateral load transfer at the equilibrium */
	QK_CAMBER, QK_TOE, QK_AXLE_ROLL, QK_WHEEL_LOAD, QK_LOAD_TRANSFER,
	/* the K&C sheet at rest: an axle's anti-features, each wheel's roll
	 * steer and roll camber and its ride frequency */
	QK_ANTI_BRAKING, QK_ANTI_TRACTION, QK_ROLL_STEER, QK_ROLL_CAMBER, QK_RIDE_FREQUENCY,
	/* the forces in each corner's parts at the equilibrium at AY, as
	 * `forces` gives them after `corner` (link_forces.h: lf_load_case, the
	 * whole tyre force on the carrier whatever the load model): the
	 * spring's (compression +) and the largest |force| of its links (the
	 * two-force members, tension or compression) */
	QK_SPRING_FORCE, QK_MAX_LINK_FORCE,
	/* the equilibrium of braking (AX < 0) or traction (AX > 0) at AX, as
	 * brake and accel give it: pitch (+ nose down), heave (+ up) and each
	 * wheel's load (static + change) */
	QK_PITCH_AX, QK_HEAVE_AX, QK_WHEEL_LOAD_AX,
};

struct qty_def {
	const char *name;   /* "roll", "K_FL" */
	const char *unit;   /* "deg", "N/mm", NULL for a ratio */
	const char *label;  /* "equilibrium roll at AY" */
	enum qty_source source;
	int corner;         /* for a corner's quantity (an axle's: its axle), else -1 */
	enum qty_kind kind;
	const char *key;    /* the name with its unit, for rows and CSV columns: "roll_deg" */
};

/* every quantity, in qty_table order (qty_names is the grammar's value set) */
#define QTY_COUNT 82
extern const struct qty_def qty_table[QTY_COUNT];
extern const int qty_count;
/* the names, for the grammar's value sets (qty_table order) */
extern const char *const qty_names[QTY_COUNT];

/* Index of a quantity by name, or -1. */
int qty_find(const char *name);

/* What to evaluate with: the AY and load model of the AY quantities, and
 * the AX of the AX quantities (QTY_LONG: the vehicle's own brake bias,
 * drive, brakes and gravity, corn_load_case, with this load model). */
struct qty_case {
	double ay;
	enum load_model model;
	double ax;
};

/* Evaluate the n quantities idx[0..n-1] of v for the case c into out[].
 * work: a cornering buffer (may be NULL: allocated and freed here).  A
 * quantity that cannot be computed fails the call with a message naming
 * it; an equilibrium that does not converge is a failure too. */
enum ks_status qty_eval(const struct vehicle *v, const struct qty_case *c, const int *idx, int n, double *out,
		struct cornering *work, struct ks_err *err);

#endif
