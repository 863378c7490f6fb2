/* roll_stiffness.h - the roll stiffness of each axle and its split into the
 * struts, the anti-roll bar and the tyres, and the roll gradient (man/guide/rollstiff.md).
 *
 * An axle's roll stiffness is the moment about the X axis per radian of
 * body roll when its wheels move by y_i phi (y_i the contact points' Y), in
 * the design position, from the stiffness of vehicle_springs.c:
 *   springs  sum K_i y_i^2            (K_i the virtual springs, eq. 25)
 *   bar      kt (g_L y_L - g_R y_R)^2 (the bar's linear form, antiroll.h)
 *   tyres    sum Kt_i y_i^2           (in series with the other two)
 *   total    y^T Ktot y               (springs and bar in series with the tyres)
 * all in N m per degree of roll. */
#ifndef KS_ROLL_STIFFNESS_H
#define KS_ROLL_STIFFNESS_H

#include "vehicle.h"

#define ROLL_G KS_G /* m/s^2: one g */

struct axle_roll {
	double springs_Nm_per_deg;
	double bar_Nm_per_deg;     /* 0 without a bar */
	double tyres_Nm_per_deg;   /* 0 when the tyres are rigid (tyres_rigid) */
	int tyres_rigid;           /* both tyres rigid: nothing in series */
	double total_Nm_per_deg;
};

struct roll_stiffness {
	struct axle_roll axle[KS_NAXLES];
	double total_Nm_per_deg;   /* front + rear */
	double front_share_pct;    /* 100 front / (front + rear) */
	double gradient_deg_per_g; /* roll of the linear kinestatic step at AY = g, design position */
};

/* From the vehicle's kinematics in its design position (k from
 * veh_kinematics with veh_config_design). */
enum ks_status roll_stiffness_kin(const struct vehicle *v, const struct vehicle_kin *k, struct roll_stiffness *out,
		struct ks_err *err);
/* The same, computing the design kinematics. */
enum ks_status roll_stiffness(const struct vehicle *v, struct roll_stiffness *out, struct ks_err *err);

#endif
