/* geometry.h - wheel geometry of a configuration (man/guide/geometry.md): camber, toe,
 * the kingpin (caster, KPI, scrub radius, trail, kingpin offset), the
 * carrier's instant centres, the kinematic roll centre, and their rates per
 * mm of wheel travel from S_H.
 *
 * A configuration is the body's and the carriers' poses (struct
 * vehicle_config: the design, a travelled, a steered or a cornering
 * position); everything is measured in the vehicle frame, whose z = 0 is the
 * ground.  The contact point P is the wheel's own contact with the road
 * (susp_wheel: the file's contact point in the design position, moved as
 * the lowest point of the wheel circle moves); e = sign(W_y) of the
 * design (+1 on the left).  Definitions and signs (man/guide/geometry.md, ISO 8855):
 *   camber   asin(-a_z), + top of the wheel outboard
 *   toe      atan2(a_x, |a_y|), + toe-in
 *   caster   atan2(-k_x, k_z), + top of the axis rearward
 *   KPI      atan2(-e k_y, k_z), + top of the axis inboard
 *   scrub    e (P_y - G_y), G where the axis meets the ground (P's height)
 *   trail    G_x - P_x, + G ahead of P
 *   kingpin offset at the wheel centre  e (W_y - H_y), H the axis at W's height
 * Rates are per mm of wheel travel (the wheel centre's displacement along
 * the body's z, + bump) with the body held: S_H read as the carrier's twist
 * relative to the body moves the wheel up (r_H.S_H > 0), divided by the
 * wheel centre's vertical speed under it.
 *
 * Angles in rad, lengths in mm.  Like the rest of the core: no printing; a
 * failure returns a status and a message naming the corner and the point;
 * no result holds a NaN. */
#ifndef KS_GEOMETRY_H
#define KS_GEOMETRY_H

#include "vehicle.h"

/* Where the kingpin (steering) axis comes from. */
enum geo_kingpin {
	GEO_KINGPIN_JOINTS,  /* through the layout's two joints: N8 -> N4 (double wishbone), N8 -> N3 (MacPherson) */
	GEO_KINGPIN_INSTANT, /* a layout without ball joints (multi-link): the virtual steering axis, the carrier's
	                      * instantaneous screw axis relative to the body when the tie rod's (toe link's) body
	                      * joint moves along the body's Y with the wheel centre's height held.  This is the
	                      * "instant axis" steer axis of Adams/Car (spring travel locked at the wheel centre,
	                      * the steering moved), what a K&C engineer reads as a multi-link's kingpin; its pitch
	                      * (the carrier also slides along it) is in k_pitch */
	GEO_KINGPIN_NONE,    /* neither ball joints nor a tie rod: no kingpin quantities (all 0) */
};
extern const char *const geo_kingpin_names[3]; /* "joints", "instant axis", "none" */

struct geo_corner {
	/* the wheel */
	vec3 W, a, P;           /* centre, spin axis (unit, outboard), contact point */
	double tyre_radius;     /* mm, W_z - P_z of the design */
	int W_given, S_given;   /* the file gave wheel_center / spindle (else the defaults of man/guide/geometry.md) */
	double camber, toe;     /* rad */
	double wheel_travel;    /* mm: the wheel centre's height relative to the body minus the design's */
	/* the kingpin */
	enum geo_kingpin kingpin;
	vec3 k, k_point;        /* unit direction (pointing up), a point of the axis */
	double k_pitch;         /* mm/rad (0 through joints) */
	double caster, kpi;     /* rad */
	vec3 G, H;              /* the axis at the ground (P's height), at W's height */
	double scrub, trail, kingpin_offset; /* mm */
	/* rates per mm of wheel travel, body held */
	double camber_gain, bump_steer; /* rad/mm (+ toe-in per mm bump) */
	vec3 P_rate;            /* velocity of the carrier's point at P, mm/mm */
	vec3 W_rate;            /* velocity of the carrier's point at W, mm/mm (W_rate_x: the wheel recession, + forward) */
	double track_rate;      /* e P_rate_y: + P moves outboard in bump, mm/mm */
	double contact_rise;    /* the rise of the wheel's contact point P (the wheel circle's, HOLD_WHEEL_CIRCLE), mm/mm */
	/* the side-view slopes tan(theta) = v_x / v_z of the carrier's points P
	 * and W as the wheel rises (+ the point moves forward): the lines along
	 * which a longitudinal force at P (outboard brakes) or at W (inboard
	 * brakes, drive shafts) acts on the body (anti.h) */
	double sv_slope_P, sv_slope_W;
	/* instant centres of the carrier relative to the body: the poles of its
	 * velocities in the front-view plane x = P_x and the side-view plane
	 * y = P_y (where the instant screw axis meets them when its pitch is 0) */
	int fv_finite, sv_finite; /* 0: the centre is at infinity (parallel motion) */
	vec3 fv_ic, sv_ic;      /* (0 when at infinity) */
	double fvsa, svsa;      /* swing-arm lengths, mm: e (P_y - IC_y), + IC inboard; IC_x - P_x, + IC ahead */
	/* the spring (man/guide/paper-example.md; man/guide/geometry.md, a spring on an arm),
	 * r_H through P, the wheel's contact in this position (CONTACT_WHEEL; the file's contact point in the design
	 * position, as analyze's) */
	double motion_ratio, K;
	/* a spring through a rocker (rocker.h; all 0 without one): its angle (rad, right-hand about the rocker's
	 * axis A -> B, 0 in the design position), its turn per mm the wheel rises at P (rad/mm) and the spring's
	 * length (mm; the strut's N1-N3 without a rocker) */
	int rocker;
	double rocker_angle, rocker_rate, spring_length;
	screw6 S_H;
	screw6 T;               /* the carrier's twist per mm of wheel travel, body held: S_H over the wheel
	                         * centre's vertical speed under it (what the rates above come from) */
};

struct geo_axle {
	/* the kinematic roll centre: in the front view, where the lines through
	 * each contact point normal to its velocity (P_rate) meet.  By Kennedy's
	 * theorem it is the body's instant centre relative to the ground, so an
	 * asymmetric axle (steered, rolled) gives it off the centreline; for a
	 * symmetric axle it lies on y = 0, the vertical through the axle's
	 * middle (man/guide/geometry.md).  Lines that coincide (both the ground
	 * line) give it on the ground at the middle; parallel lines fail (at
	 * infinity). */
	vec3 rc;                /* x: the mean of the contact points' */
	double rc_height;       /* mm above the ground line through the two contact points */
	double rc_lateral;      /* mm: rc_y minus the axle middle's y (+ left) */
	double track, track_change; /* mm: P_L,y - P_R,y; minus the design's */
	double rc_migration;    /* mm of height per mm of parallel travel (geo_vehicle; geo_axle leaves 0) */
	/* Opposite travel (roll), left and right: the left wheel by s, the right
	 * by -s, and the whole car turned about X (and heaved) so that both
	 * contact points stay on the ground: the body's roll relative to the
	 * ground is rho = -s (rise_L + rise_R) / track (rise: contact_rise).
	 * Each wheel's figures, relative to the ground, per rad of the body's
	 * roll towards that wheel (its side down, the wheel in bump: the outer
	 * wheel of a turn), so that a mirrored axle gives the right wheel the
	 * left's figures: */
	double roll_camber[2];  /* its camber (+ top outboard), rad/rad */
	double roll_steer[2];   /* its toe (+ toe-in), rad/rad */
	/* the road wheels' mean steer angle (+ to the left: -toe_L, +toe_R) per
	 * rad of the body's roll + left side up (right-hand about +X, as in a
	 * left turn): + steers into the turn the roll comes from, rad/rad */
	double roll_steer_axle;
	double wheelbase_rate[2]; /* the wheelbase's change per mm of each wheel's travel (+ longer: a front W
	                           * moving forward, a rear one rearward), mm/mm */
};

struct geo_vehicle {
	struct geo_corner c[KS_NCORNERS];
	struct geo_axle axle[KS_NAXLES];
	/* the roll axis through the front and the rear roll centre */
	vec3 roll_axis_point;   /* the front roll centre */
	vec3 roll_axis_dir;     /* unit, rear to front */
	double roll_axis_incl;  /* rad, + front end higher */
	double roll_axis_height_cg; /* mm above the ground at the CG's x */
};

/* One corner in the configuration st with its kinematics kin (susp_kinematics
 * of the same st). */
enum ks_status geo_corner(const struct corner *c, const struct corner_state *st, const struct corner_kin *kin,
		struct geo_corner *out, struct ks_err *err);
/* The axle's roll centre and track from its two corners (left, right). */
enum ks_status geo_axle(const struct vehicle *v, int axle, const struct geo_corner *left,
		const struct geo_corner *right, struct geo_axle *out, struct ks_err *err);
/* Both corners of an axle and the axle in one configuration (the body's
 * pose and the axle's two carriers' poses): what travel and steer rows hold. */
enum ks_status geo_axle_at(const struct vehicle *v, int axle, const struct pose *body, const struct pose carrier[2],
		struct geo_corner c[2], struct geo_axle *out, struct ks_err *err);
/* The roll centre's migration in cfg: mm of height per mm of parallel
 * travel, by central differences along the first-order motion of both
 * carriers (S_H, +-GEO_MIGRATION_STEP mm of travel, the body held): exact
 * to second order in the step, no closure needed. */
#define GEO_MIGRATION_STEP 0.05
enum ks_status geo_rc_migration(const struct vehicle *v, int axle, const struct vehicle_config *cfg,
		double *out, struct ks_err *err);
/* Everything above for the whole vehicle in cfg, with the roll axis. */
enum ks_status geo_vehicle(const struct vehicle *v, const struct vehicle_config *cfg, struct geo_vehicle *out,
		struct ks_err *err);
/* geo_vehicle at rest (veh_config_rest: the design position, or steered). */
enum ks_status geo_vehicle_rest(const struct vehicle *v, struct geo_vehicle *out, struct ks_err *err);

/* Rows along a closure path (travel.h, steering.h): one per value, in the
 * order given, each position reached from the one before.  go moves the
 * position `pos` to the value x and fills `row`; emit delivers it (a
 * non-zero return stops the rows: KS_EINTR).  A value the linkage cannot
 * reach ends the rows: KS_OK with out->stopped and the note when rows came
 * before it, go's status and message when none did. */
struct geo_sweep {
	int nrows;          /* rows delivered */
	int stopped;        /* 1: a value beyond the linkage's reach ended the rows */
	double stop_at;     /* that value */
	char note[sizeof ((struct ks_err *)0)->msg];     /* why, naming the value and the link */
};
enum ks_status geo_sweep_run(const char *what, int n, const double *x, void *pos, void *row,
		enum ks_status (*go)(void *pos, double x, void *row, struct ks_err *err),
		int (*emit)(void *ctx, const void *row), void *ctx, struct geo_sweep *out, struct ks_err *err);

/* The rates of camber and toe (rad per unit of T) of the spin axis a as
 * the carrier moves by the twist T. */
void geo_angle_rates(const vec3 a, const screw6 T, double *camber_rate, double *toe_rate);

#endif
