/* cornering.h - steady-state cornering equilibrium.
 *
 * Unknowns: body heave z, roll and pitch (R = Ry(pitch) Rx(roll), the body
 * origin O at (0, 0, z)); x, y and yaw held at zero.  Every wheel carrier
 * keeps its five link lengths and its contact point on z = 0.  Springs:
 * force ks (l0 - l).  Loads: Fc = m AY along -Y at the CG, tyre side forces
 * along +Y at the contact points split front/rear for zero yaw moment.
 *
 * A steered vehicle (a rack travel, steering.h) corners in its steered
 * position: both solvers start from veh_config_rest, every closure keeps the
 * tie rods' body joints where the rack put them (susp_place), and the
 * contact point of the paper's model is the carrier's point that touches
 * the road at rest (the steered wheel's contact point, susp_wheel).  The
 * springs' free lengths stay those of the design, so the steering's jacking
 * loads them: the body moves at AY = 0. */
#ifndef KS_CORNERING_H
#define KS_CORNERING_H

#include "vehicle.h"

enum load_model {
	LOAD_PAPER,   /* tyre forces on the body at the contact points (eq. 12) */
	LOAD_LINKAGE, /* tyre forces on the carriers, through the links (jacking) */
	LOAD_NMODELS
};
/* each model's name: ks_load_model_names (names.h, where the model's
 * words are spelled) */
extern const char *const *const corn_model_names;

#define CORN_MAXITER 200
#define CORN_TOL_DL 1e-6 /* mm: every virtual spring's change below this */
/* never finer than this times the vehicle's largest coordinate (mm): 64
 * units of rounding of a closed linkage, 2e-11 mm for the paper's vehicle */
#define CORN_TOL_ROUND (64 * 2.220446049250313e-16)

/* A steady load case (man/guide/loadcases.md): the d'Alembert force
 * -m (AX, AY, 0) at the CG, the tyres holding x, y and yaw, the body free
 * in heave, roll and pitch.  The lateral tyre forces as model says; the
 * longitudinal ones always through the links: braking m AX (AX < 0) split
 * front/rear by bias, equal left/right, on the carrier at P (outboard
 * brakes) or at W with the shaft's moment (P - W) x F on the body
 * (inboard); traction (AX > 0) on the driven axle(s) by drive_front, always
 * at W through the shafts.  gravity: the weight m g at the CG and the
 * springs' static forces F0 (corn_preload) take part. */
struct load_case {
	double ay, ax;            /* m/s^2: AY > 0 a left turn; AX > 0 accelerating, < 0 braking */
	enum load_model model;    /* the lateral tyre forces' path */
	double bias;              /* front share of the braking force, 0 .. 1 */
	double drive_front;       /* front share of the traction force, 0 .. 1 */
	enum ks_brakes brakes[KS_NAXLES];
	int gravity;              /* 1: weight and preload */
};
/* The vehicle's own load case at AY, AX (its bias, drive, brakes and
 * gravity: vehicle.h struct driveline). */
void corn_load_case(const struct vehicle *v, double ay, double ax, enum load_model model, struct load_case *lc);
/* The load case's values are usable (finite accelerations, shares 0 .. 1);
 * messages name the value. */
enum ks_status corn_load_case_check(const struct load_case *lc, struct ks_err *err);

/* The tyre forces of a load case, N, on FL FR RL RR. */
struct tyre_forces {
	double fy[KS_NCORNERS];  /* lateral, along +Y at P (zero moment about Z: corn_tyre_forces) */
	double fx[KS_NCORNERS];  /* longitudinal, along +X (+ traction, - braking) */
	int at_w[KS_NCORNERS];   /* 1: fx on the carrier at W, and (P - W) x F on the body */
};
void corn_tyre_loads(const struct vehicle *v, const struct load_case *lc, struct tyre_forces *t);

/* The springs' static forces F0 (N, compression +) that make cfg (the
 * design position, or the steered rest) the equilibrium under the weight
 * alone: left = right, front and rear from the heave and pitch equations;
 * a spring that is off carries none.  N0: each wheel's static vertical load
 * F0 times its motion ratio, N.  From the kinematics k of cfg. */
enum ks_status corn_preload(const struct vehicle *v, const struct vehicle_kin *k, double F0[KS_NCORNERS],
		double N0[KS_NCORNERS], struct ks_err *err);

struct corn_state {          /* one configuration of the iteration */
	double roll, pitch, heave; /* rad, rad, mm */
	vec3 cg;                   /* mm */
	double dl[KS_NCORNERS];    /* virtual-spring length changes so far (sum of r_Hi.D_r), mm */
	double force[KS_NCORNERS]; /* strut forces ks (l0 - l), N */
	double strut_dl[KS_NCORNERS]; /* strut length changes l - l0, mm */
	/* beyond the paper (man/guide/rollstiff.md) */
	double tyre_dz[KS_NCORNERS];  /* tyre deflections, mm (+ compressed: P below z = 0); 0 for a rigid tyre */
	double bar_twist[KS_NAXLES];  /* each bar's twist theta_L - theta_R, rad (0 without a bar) */
	double bar_torque[KS_NAXLES]; /* kt times the twist, N mm */
};

struct cornering {
	double ay;                 /* m/s^2 */
	double ax;                 /* m/s^2 */
	enum load_model model;
	struct load_case lc;       /* the whole load case */
	struct tyre_forces tyre;   /* its tyre forces */
	double F0[KS_NCORNERS];    /* the springs' static forces, N (0 without gravity) */
	double N0[KS_NCORNERS];    /* the wheels' static loads, N (0 without gravity) */
	int iterations;            /* linear steps taken */
	int converged;
	double residual;           /* last max |dl| (paper) or |Newton step| (check) */
	struct corn_state final;
	struct vehicle_config cfg; /* the equilibrium configuration */
	int nhist;                 /* hist[0] is the design position */
	struct corn_state hist[CORN_MAXITER + 1];
	double fz[KS_NCORNERS];    /* change of each wheel's vertical load at the equilibrium, N (wheel_loads.h) */
};

/* The paper's procedure (its Fig. 11): apply the load the springs do not yet
 * carry, take the linear kinestatic step, move the body, close every corner
 * exactly, update the Jacobians; repeat until every |dl| <= CORN_TOL_DL (or
 * that share of the first step, for a load whose first step is below 1 mm,
 * but not below CORN_TOL_ROUND times the vehicle's size).  The first step
 * is always taken (unless AY is 0).
 * After CORN_MAXITER (or maxiter) steps the state reached is returned with
 * converged = 0.  Messages name the iteration and the corner, not the AY
 * (the caller knows it). */
enum ks_status corn_solve(const struct vehicle *v, double ay, enum load_model model,
		struct cornering *out, struct ks_err *err);
/* The same with at most maxiter linear steps (1 .. CORN_MAXITER). */
enum ks_status corn_solve_n(const struct vehicle *v, double ay, enum load_model model, int maxiter,
		struct cornering *out, struct ks_err *err);

/* The same for a whole load case (corn_solve_n is the vehicle's own load
 * case at AY, AX = 0: corn_load_case). */
enum ks_status corn_solve_lc(const struct vehicle *v, const struct load_case *lc, int maxiter,
		struct cornering *out, struct ks_err *err);

/* The exact check: Newton on the virtual-work residual of springs and loads
 * for virtual heave, roll and pitch, all derivatives by central differences
 * of positions (no Jacobian of the paper's method is used).
 *
 * The bars and tyres (man/guide/rollstiff.md) in both solvers: a bar stores
 * 1/2 kt (theta_L - theta_R)^2 with its arms' exact angles (antiroll.h); a
 * tyre of rate Kt lets its contact point sink to z = -dz and carries Kt dz.
 * corn_solve adds each bar's force f_b (r_b.S_H)/(r_H.S_H) to the wheel's
 * vertical force on the body and the tyres' out-of-balance forces to the
 * linear step (veh_kinestatic_tyres), which then moves the deflections dz
 * with the body.  corn_check takes each elastic tyre's dz as one more
 * unknown (so up to seven), whose virtual work is the strut's, the bar's and
 * (model linkage) the side force's work on the carrier minus Kt dz. */
enum ks_status corn_check(const struct vehicle *v, double ay, enum load_model model,
		struct cornering *out, struct ks_err *err);

enum ks_status corn_check_lc(const struct vehicle *v, const struct load_case *lc,
		struct cornering *out, struct ks_err *err);

/* Tyre side forces along +Y on FL FR RL RR, N: zero moment about Z. */
void corn_tyre_forces(const struct vehicle *v, double ay, double F[KS_NCORNERS]);

#endif
