/* roll_report.h - what a ride-and-handling engineer reads off one analysis
 * (man/guide/rollstiff.md), in one struct for the command layer: the roll stiffness split
 * (roll_stiffness.h), the wheel loads and load transfer (wheel_loads.h),
 * each bar's twist and torque and each tyre's deflection, from either the
 * paper's linear step (analyze) or the cornering equilibrium (corner). */
#ifndef KS_ROLL_REPORT_H
#define KS_ROLL_REPORT_H

#include "cornering.h"
#include "roll_stiffness.h"
#include "wheel_loads.h"

struct roll_report {
	double ay;                             /* m/s^2 */
	struct roll_stiffness stiffness;       /* design position */
	struct wheel_loads loads;              /* static, change at AY, transfer, lift-off */
	double roll_deg;                       /* of this result */
	double roll_gradient_deg_per_g;        /* of this result, roll / (AY / g); at AY = 0 the linear one */
	int bar[KS_NAXLES];                    /* 1: the axle has a bar */
	/* an axle's heave spring in the roll stiffness, design position: kh (h_L y_L + h_R y_R)^2,
	 * h_i its rate of lengthening per mm of corner i's virtual spring, y_i that spring's change
	 * per radian of roll (r_H's roll component).  Mirrored rockers have h_L = h_R and y_L = -y_R:
	 * it is 0 there (the rockers turn opposite ways, the spring's length changes only at second
	 * order), and it is already in stiffness's roll stiffness (vehicle_springs.c) */
	int heave[KS_NAXLES];                  /* 1: the axle has a heave spring */
	double heave_Nm_per_deg[KS_NAXLES];
	double bar_twist_deg[KS_NAXLES];       /* theta_L - theta_R */
	double bar_torque_Nm[KS_NAXLES];
	int tyre_rigid[KS_NCORNERS];
	double tyre_dz_mm[KS_NCORNERS];        /* + compressed */
};

/* From the linear kinestatic step ks at AY (k: the design kinematics). */
enum ks_status rrep_linear(const struct vehicle *v, const struct vehicle_kin *k, const struct kinestatic *ks,
		double ay, struct roll_report *out, struct ks_err *err);
/* From a cornering equilibrium (corn_solve or corn_check). */
enum ks_status rrep_cornering(const struct vehicle *v, const struct cornering *c, struct roll_report *out,
		struct ks_err *err);

#endif
