/* vehicle.h - the full vehicle as a 6-DOF parallel mechanism held by four
 * virtual springs along r_H1..r_H4 (paper eqs. 16-35). */
#ifndef KS_VEHICLE_H
#define KS_VEHICLE_H

#include "names.h"
#include "suspension.h"

/* Feasible box of the strut joints N1 and N3 of an axle (left side). */
struct strut_box {
	int set;
	double lo[2][3], hi[2][3]; /* [0]: N1, [1]: N3 */
};

/* Beyond the paper: what the load cases need of the car besides its
 * hardpoints (man/guide/loadcases.md).  A field the vehicle file leaves out
 * keeps its default (the veh_* accessors below): bias 0.6, rear drive (an
 * all-wheel drive's front share 0.5), outboard brakes, no gravity. */
#define KS_G 9.80665 /* m/s^2: the standard gravity, one g everywhere in the program */
#define VEH_BRAKE_BIAS 0.6
#define VEH_DRIVE_FRONT_ALL 0.5
struct driveline {
	int has_bias;             /* 1: brake_bias given */
	double brake_bias;        /* front share of the braking force, 0 .. 1 */
	enum ks_drive drive;      /* the driven axle(s) */
	int has_drive_front;      /* 1: drive_front given (KS_DRIVE_ALL only) */
	double drive_front;       /* front share of the traction force, 0 .. 1 */
	enum ks_brakes brakes[KS_NAXLES]; /* each axle's brakes: outboard (at P) or inboard (at W) */
	int gravity;              /* 1: the weight and the springs' preload take part */
};

struct vehicle {
	const char *name;                  /* from veh_name: shared by every copy */
	double mass;                       /* kg */
	vec3 cg;                           /* mm, design position */
	double tyre_radius;                /* mm, for corners that give none; 0: not given */
	struct corner corner[KS_NCORNERS]; /* FL FR RL RR */
	struct strut_box box[KS_NAXLES];
	struct driveline drive;            /* zeroes: the defaults */
};

/* The front share of the braking force (VEH_BRAKE_BIAS unless given). */
double veh_brake_bias(const struct vehicle *v);
/* The front share of the traction force: 0 (rear drive), 1 (front), the
 * given share or VEH_DRIVE_FRONT_ALL (all). */
double veh_drive_front(const struct vehicle *v);

/* A configuration: the body's pose and each wheel carrier's pose, and
 * where each wheel stands on the ground (the point its r_H passes through,
 * suspension.h). */
struct vehicle_config {
	struct pose body;
	struct pose carrier[KS_NCORNERS];
	enum susp_contact contact[KS_NCORNERS];
};
/* Every pose the identity: the design position, the contact points the
 * corners' own (CONTACT_CARRIER).  It closes every corner that is not
 * steered; a steered one (rack != 0) closes at veh_config_rest. */
void veh_config_design(struct vehicle_config *cfg);
/* The configuration at rest: the body in its design pose, every carrier at
 * its susp_rest pose (the design pose unless the corner is steered).  A
 * steered wheel stands on its contact point of susp_wheel, which the road
 * holds (CONTACT_WHEEL).  On failure (a rack beyond the linkage's reach)
 * err names the corner. */
enum ks_status veh_config_rest(const struct vehicle *v, struct vehicle_config *cfg, struct ks_err *err);

/* Jacobians of the full vehicle in one configuration. */
struct vehicle_kin {
	struct corner_kin c[KS_NCORNERS];
	double n[3];           /* r_H4 = n1 r_H1 + n2 r_H2 + n3 r_H3 (eq. 27) */
	screw6 Jp[3];          /* columns r_H1, r_H2, r_H3 (eq. 29) */
	screw6 Jrp[3];         /* columns R_H1..R_H3 in span{S3,S4,S5}, |w| = 1 */
	double rR[3];          /* r_Hi . R_Hi */
	double Kmat[3][3];     /* stiffness matrix (eq. 32); with bars and tyres T^T Ktot T, T = [I; n^T] */
	/* beyond the paper (man/guide/rollstiff.md, vehicle_springs.c): the four virtual springs
	 * FL FR RL RR with the anti-roll bars between the two of an axle, in
	 * series with the tyres */
	int elastic;           /* 1: a bar or a tyre rate is given (else Ks = diag K, Ktot = Ks) */
	double Ks[4][4];       /* the suspension's: diag(K_i) + each bar's kt [g_L^2 -g_L g_R; -g_L g_R g_R^2], N/mm */
	double Kt[4];          /* tyre rates, N/mm; 0: rigid */
	double Ktot[4][4];     /* Ks in series with the tyres: Ks (I + Ct Ks)^-1, Ct = diag(1/Kt), N/mm */
	double bar_kt[KS_NAXLES];     /* each axle's bar rate, N mm/rad; 0: no bar */
	double bar_theta[KS_NCORNERS]; /* each bar arm's exact angle in this configuration, rad */
	double bar_gain[KS_NCORNERS];  /* its rate d theta / d l_i, rad/mm */
	double heave_k[KS_NAXLES];     /* each axle's heave spring rate, N/mm; 0: none */
	double heave_dlen[KS_NAXLES];  /* its exact length change from the design in this configuration, mm */
	double heave_gain[KS_NCORNERS]; /* its rate of lengthening d len / d l_i through corner i's rocker */
};

/* The linear kinestatic step for a wrench w on the body (eqs. 31-35). */
struct kinestatic {
	double lambda[3];      /* virtual-spring forces, N */
	double dl[4];          /* virtual-spring length changes, mm (dl[3] = r_H4.D_r) */
	screw6 Dr;             /* infinitesimal displacement [0 0 q3; q4 q5 0] */
	vec3 axis_dir, axis_point; /* instantaneous screw axis S_r */
	double axis_pitch;
	int axis_kind;         /* 0 rotation, 1 translation, -1 none */
	/* beyond the paper (man/guide/rollstiff.md) */
	double force[4];       /* change of each wheel's vertical load, N: -(Ktot dl)_i (+ more load) */
	double tyre_dz[4];     /* change of each tyre's deflection, mm (+ compressed; 0 for a rigid tyre) */
	double bar_twist[KS_NAXLES];  /* each bar's twist theta_L - theta_R, rad */
	double bar_torque[KS_NAXLES]; /* kt times the twist, N mm */
};

/* The checks of a vehicle: mass, CG, every corner (susp_validate), the
 * strut boxes given, a sound full vehicle.  veh_check also says where the
 * fault is (a corner, an axle's box; -1 for neither). */
struct veh_fault {
	int corner, axle;
};
enum ks_status veh_check(const struct vehicle *v, struct veh_fault *where, struct ks_err *err);
/* The vehicle's name as kept for the process: each distinct text once, never
 * changed or freed before veh_names_free, so that struct vehicle copies by
 * value (the undo history, vehicle objects) and every copy shares it.  Any
 * length; aborts only if memory runs out. */
const char *veh_name(const char *text, size_t len);
/* Free every kept name (at the very end of the process). */
void veh_names_free(void);

enum ks_status veh_validate(const struct vehicle *v, struct ks_err *err);
/* A strut box is usable: finite, within the coordinate limits, min <= max
 * on every axis, and the boxes of N1 and N3 disjoint on one axis at least
 * (else the strut could have zero length).  Messages name the axle, the
 * joint and the axis. */
enum ks_status veh_box_check(const struct strut_box *b, int axle, struct ks_err *err);
enum ks_status veh_kinematics(const struct vehicle *v, const struct vehicle_config *cfg,
		struct vehicle_kin *out, struct ks_err *err);
/* veh_kinematics in the design position (veh_config_design). */
enum ks_status veh_kinematics_design(const struct vehicle *v, struct vehicle_kin *out, struct ks_err *err);
enum ks_status veh_kinestatic(const struct vehicle_kin *k, const screw6 w, struct kinestatic *out,
		struct ks_err *err);
/* The same step with the tyres' out-of-balance forces rho_i = F_i - Kt_i dz_i
 * (N; the wheel's vertical load F_i on the suspension side, the tyre's
 * Kt_i dz_i; NULL: none), for the iteration of cornering.c: solves
 *   T^T Ktot T dl = lambda - T^T Ktot Ct rho,   ddz = (I + Ct Ks)^-1 Ct (rho - Ks T dl)
 * and gives ddz in out->tyre_dz. */
enum ks_status veh_kinestatic_tyres(const struct vehicle_kin *k, const screw6 w, const double rho[4],
		struct kinestatic *out, struct ks_err *err);

/* An axle's heave spring (suspension.h): its rate (0: none), and its checks:
 * both corners give the same one, both have a rocker, neither point on its
 * rocker's axis, a rate > 0, a length > 0. */
double veh_heave_rate(const struct vehicle *v, int axle);
enum ks_status veh_heave_check(const struct vehicle *v, int axle, struct ks_err *err);
/* Its length in cfg, each end turned with its rocker's exact angle, and
 * with kin (not NULL) its rate of lengthening per mm of each corner's
 * virtual spring (gain[2], left and right).  Fails where a rocker cannot
 * close. */
enum ks_status veh_heave_length(const struct vehicle *v, int axle, const struct vehicle_config *cfg,
		const struct vehicle_kin *kin, double *len, double gain[2], struct ks_err *err);

/* vehicle_springs.c: the bars and tyres in the stiffness (called by
 * veh_kinematics, which fills the corners first), st the corners placed in
 * the configuration (susp_place: each rocker closed there once). */
enum ks_status veh_springs(const struct vehicle *v, const struct corner_state st[KS_NCORNERS], struct vehicle_kin *k,
		struct ks_err *err);
/* Ktot and Kmat from k->Ks and k->Kt (the tail of veh_springs, for a
 * caller that changed Ks); fails where the series stiffness is singular. */
enum ks_status veh_springs_series(struct vehicle_kin *k, struct ks_err *err);
/* -T^T Ktot Ct rho added to the generalised load dl (3), and the step's
 * wheel loads, tyre deflections and bar twists (veh_kinestatic_tyres);
 * veh_spring_step returns -1 if (I + Ct Ks) is singular. */
void veh_tyre_load(const struct vehicle_kin *k, const double rho[4], double dl[3]);
int veh_spring_step(const struct vehicle_kin *k, const double rho[4], struct kinestatic *out);
/* An axle's bar rate, N mm/rad; 0 without a bar. */
double veh_bar_kt(const struct vehicle *v, int axle);
/* The exact arm angles of an axle's bar ends in cfg (0, 0 without a bar). */
enum ks_status veh_bar_angles(const struct vehicle *v, int axle, const struct vehicle_config *cfg,
		double theta[2], struct ks_err *err);
/* The two ends of an axle's bar agree: both or neither, one rate. */
enum ks_status veh_bar_check(const struct vehicle *v, int axle, struct ks_err *err);
/* Eq. 12 at the design position: Fc [0 0 0 Zcg 0 0], Fc = m AY. */
void veh_cornering_wrench(const struct vehicle *v, double ay, screw6 w);
/* Body point of the CG in the configuration. */
void veh_cg(const struct vehicle *v, const struct vehicle_config *cfg, vec3 out);

#endif
