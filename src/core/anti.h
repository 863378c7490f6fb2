/* anti.h - anti-dive, anti-lift and anti-squat (man/guide/anti.md): how much
 * of the pitch that braking or traction would give the body its suspension
 * geometry holds off, from each corner's S_H.
 *
 * A longitudinal tyre force F_x acting on the wheel carrier at a point Q
 * does the virtual work F_x v_x against the body when the wheel rises with
 * S_H (the carrier's point at Q moving with v, body held), and the road's
 * vertical load F_z does F_z v_z: the linkage turns a part tan(theta) =
 * v_x / v_z of F_x into a vertical force between the body and the wheel.
 * Q is the contact point P for outboard brakes (the caliper on the
 * carrier) and the wheel centre W for inboard brakes and for traction,
 * which reach the wheel through the drive shafts (geometry.h: sv_slope_P,
 * sv_slope_W).
 *
 * Braking with the deceleration a moves m a h / L of load from the rear
 * axle to the front (h the CG's height, L the wheelbase); the front
 * brakes' share p of m a lifts the front body by p m a tan(theta_f), the
 * rear's (1 - p) m a pulls the rear down by (1 - p) m a (-tan(theta_r)).
 * As percentages of the transfer, each axle's mean of left and right:
 *   anti-dive (front, braking)   100 tan(theta_f) (L/h) p
 *   anti-lift (rear, braking)    100 (-tan(theta_r)) (L/h) (1 - p)
 *   anti-lift (front, traction)  100 tan(theta_f) (L/h) s_f
 *   anti-squat (rear, traction)  100 (-tan(theta_r)) (L/h) (1 - s_f)
 * (s_f the front share of the traction, vehicle.h).  100 % holds the body
 * level on that axle; + resists the pitch, - adds to it.  L is the mean x
 * of the design's front contact points minus the rear's, h the CG's height
 * above the design ground (z = 0): the vehicle's, in any position. */
#ifndef KS_ANTI_H
#define KS_ANTI_H

#include "geometry.h"

struct anti_axle {
	int brakes_at_W;        /* 1: inboard brakes, the braking force at W (else at P) */
	double brake_share;     /* the axle's share of the braking force: p (front), 1 - p (rear) */
	double drive_share;     /* its share of the traction force; 0: not driven */
	double slope_brake;     /* tan(theta) of the braking point, the mean of left and right */
	double slope_drive;     /* tan(theta) of W, the mean of left and right */
	double braking_pct;     /* anti-dive (front), anti-lift (rear) */
	double traction_pct;    /* anti-lift (front), anti-squat (rear); 0 when not driven */
};

struct anti {
	double wheelbase, cg_height; /* L and h, mm */
	double brake_bias;           /* p, the front share of the braking force */
	double drive_front;          /* s_f, the front share of the traction force */
	struct anti_axle axle[KS_NAXLES];
};

/* Each axle's x: the mean of its design contact points' (mm). */
void anti_axle_x(const struct vehicle *v, double x[KS_NAXLES]);
/* L and h of the vehicle (mm); fails, naming the CG or the axles, when
 * h <= 0 (no pitch from a longitudinal force) or the front axle is not
 * ahead of the rear (L <= 0). */
enum ks_status anti_lever(const struct vehicle *v, double *wheelbase, double *cg_height, struct ks_err *err);
/* One axle's figures from its two corners' geometry (left, right) in any
 * position, with the vehicle's L, h and load setup. */
void anti_axle(const struct vehicle *v, int axle, const struct geo_corner c[2], double wheelbase, double cg_height,
		struct anti_axle *out);
/* Both axles from the wheel geometry g of a position (geo_vehicle). */
enum ks_status anti_vehicle(const struct vehicle *v, const struct geo_vehicle *g, struct anti *out,
		struct ks_err *err);

#endif
