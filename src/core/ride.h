/* ride.h - the ride figures of a K&C sheet (man/guide/anti.md): each
 * corner's ride rate, sprung mass and ride frequency, the body's heave and
 * pitch rates, and with the springs' preload its share of the wheel rate.
 *
 *   ride rate    K Kt / (K + Kt): the wheel rate K (eq. 25, at the contact
 *                point; with the weight on, plus the preload's share below)
 *                in series with the tyre's Kt; K for a rigid tyre
 *   sprung mass  the corner's static load over g: the mass m shared by the
 *                axles by the lever rule along X (the CG's x between the
 *                axles' design contact points, anti_axle_x), left = right.
 *                The whole mass counts as sprung: a vehicle file gives no
 *                unsprung mass
 *   frequency    sqrt(1000 ride / m_s) / (2 pi), Hz (ride in N/mm, m_s kg)
 *   heave rate   the sum of the four ride rates: the body's vertical force
 *                per mm of heave, roll and pitch held, N/mm
 *   pitch rate   the sum of ride_i (x_i - x_cg)^2 (x_i the contact point's
 *                x): the moment per unit of pitch about the lateral axis
 *                through the CG, heave held; N m/deg
 *   preload      the wheel's vertical load of a spring's force F is F times
 *                the motion ratio (virtual work), so the wheel rate is
 *                ks ratio^2 + F d(ratio)/dz: with the springs' static forces
 *                F0 (the weight on, cornering.h corn_preload) the preload
 *                adds F0 d(ratio)/dz, N/mm, z the contact point's rise
 *                (body held), d(ratio)/dz by central differences of exact
 *                closures RIDE_STEP mm apart. */
#ifndef KS_RIDE_H
#define KS_RIDE_H

#include "geometry.h"

#define RIDE_STEP 0.1 /* mm of the contact point's rise either side, for d(ratio)/dz */

struct ride_corner {
	double spring_rate;    /* K = ks ratio^2, N/mm */
	double static_force;   /* the spring's F0, N (compression +; 0 without gravity) */
	double preload_rate;   /* F0 d(ratio)/dz, N/mm (0 without gravity) */
	double wheel_rate;     /* K + preload_rate, N/mm */
	double tyre_rate;      /* N/mm; 0: rigid */
	double ride_rate;      /* N/mm */
	double static_load;    /* N: m_s g */
	double sprung_mass;    /* kg */
	double frequency;      /* Hz */
};

struct ride {
	int gravity;               /* 1: the weight and the springs' preload take part (vehicle.h) */
	struct ride_corner c[KS_NCORNERS];
	double axle_x[KS_NAXLES];  /* mm: each axle's design contact points' mean x */
	double heave_rate;         /* N/mm */
	double pitch_rate;         /* N m/deg */
};

/* The ride figures at rest from its wheel geometry g (geo_vehicle_rest);
 * with the vehicle's gravity on, F0 from corn_preload and its share.
 * Fails, naming the CG, when it does not lie between the axles (a sprung
 * mass <= 0). */
enum ks_status ride_vehicle(const struct vehicle *v, const struct geo_vehicle *g, struct ride *out,
		struct ks_err *err);

/* d(ratio)/dz of a corner (per mm of the contact point's rise, body held)
 * in the position of its body and carrier poses. */
enum ks_status ride_ratio_rate(const struct corner *c, const struct pose *body, const struct pose *carrier,
		double *out, struct ks_err *err);
/* Each corner's F0[i] d(ratio)/dz in cfg, N/mm; messages name the corner. */
enum ks_status ride_preload_rates(const struct vehicle *v, const struct vehicle_config *cfg,
		const double F0[KS_NCORNERS], double out[KS_NCORNERS], struct ks_err *err);

#endif
