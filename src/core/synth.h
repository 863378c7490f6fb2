/* synth.h - hardpoint synthesis: move chosen hardpoint coordinates, each
 * inside its box, until the vehicle's quantities (quantities.h) meet their
 * targets, at the design position or along a range of wheel travel, rack
 * travel or lateral acceleration, while constraints hold.
 *
 * The variables.  A variable is an offset d (mm) from the coordinate as it
 * is now, shared by one or more coordinates that move together (a point of
 * an axle moves on both corners as mirrors, study.h; front.N91+N92.z moves
 * the two pivots' z by the same d), inside [lo, hi].
 *
 * The objective.  Each target i has a value t_i, a half-width b_i >= 0 (a
 * band t +- b; 0: the value itself), a weight w_i and the tolerance s_i of
 * its unit (synth_unit_scale).  Its deviation at one evaluation is
 * e = q - t outside the band (q - (t + b) above it, q - (t - b) below it,
 * 0 inside); along a range of n steps q_k, the objective is the least
 * squares over the curve:
 *
 *     F(d) = sum_i w_i (1/n_i) sum_k (e_ik / s_i)^2
 *
 * (n_i = 1 for a target at the design position).  A constraint (keep)
 * q <= v or q >= v must hold at every step (its quantity along the range)
 * or at the design position (one that the range does not move).
 *
 * The search.  NLopt's LD_SLSQP (bounds and inequality constraints) on F
 * and the constraints, with their gradients.  A quantity at the design
 * position that synth_grad.h differentiates exactly (the wheel geometry,
 * the roll centre's height, K and ratio of the usual layouts) takes its
 * derivatives from there, at no solve; one that none of the coordinates can
 * move (a corner's geometry by another corner's points, an axle's roll
 * centre by the other axle's) has a gradient of 0 and is reported as such;
 * every other quantity, and every quantity along a range, by central
 * differences of the exact closure (SYNTH_FD_STEP) for the variables it
 * may depend on: each evaluation solves the moved vehicle as the commands
 * do (qty_eval, travel_sweep, steer_sweep), so the derivative is that of
 * the figures the user reads, to second order in the step.  A
 * local run starts from the coordinates as they are; when it meets every
 * target the search ends there (the nearest solution), else it goes on
 * from the best points of a quasi-random (Halton) screening of the box and
 * keeps the best optimum (of equal ones, the smallest move).
 *
 * Like the rest of the core: no printing, status codes and a message. */
#ifndef KS_SYNTH_H
#define KS_SYNTH_H

#include "anti.h"
#include "optimize.h"
#include "quantities.h"
#include "study.h"

#define SYNTH_MAXVARS OPT_HALTON_DIMS /* variables (offsets): one screening dimension each */
#define SYNTH_MAXCOUPLED 8   /* coordinates one variable moves */
#define SYNTH_MAXTARGETS 12
#define SYNTH_MAXKEEPS 8
#define SYNTH_MAXSTEPS 101   /* values of a range */
#define SYNTH_DEFAULT_BOX 50.0 /* mm: +- of a point without a box of its own */
#define SYNTH_FD_STEP 1e-3   /* mm: the central differences of the gradients */

struct synth_var {
	struct study_coord c[SYNTH_MAXCOUPLED]; /* the coordinates moved by the offset */
	int nc;
	double lo, hi;       /* mm: the offset's box (lo <= 0 <= hi unless a file's box excludes the point) */
	int file_box;        /* 1: the box is the vehicle file's (strut_box) */
};

/* what a range runs along */
enum synth_over { SYNTH_DESIGN, SYNTH_TRAVEL, SYNTH_STEER, SYNTH_AY, SYNTH_NOVER };

enum synth_goal { SYNTH_EQ, SYNTH_LE, SYNTH_GE };

struct synth_target {
	int q;               /* the quantity (qty_table) */
	enum synth_goal goal; /* targets: SYNTH_EQ; keeps: SYNTH_LE or SYNTH_GE */
	double value;        /* t, or the keep's bound v */
	double band;         /* b >= 0 */
	double weight;       /* w > 0 */
};

struct synth_problem {
	const struct vehicle *v;
	struct synth_var var[SYNTH_MAXVARS];
	int nvar;
	struct synth_target target[SYNTH_MAXTARGETS];
	int ntarget;
	struct synth_target keep[SYNTH_MAXKEEPS];
	int nkeep;
	enum synth_over over;
	int nsteps;                    /* the range's values (0 at the design position) */
	double at[SYNTH_MAXSTEPS];     /* mm of travel or rack, or m/s^2 */
	struct qty_case qc;            /* the AY and load model of the AY quantities at the design position */
	int maxstarts;                 /* local runs at most (0: the default) */
};

/* One quantity's values, before and after, at each step (one at the
 * design position). */
struct synth_curve {
	int nsteps;                    /* 1: at the design position */
	double before[SYNTH_MAXSTEPS], after[SYNTH_MAXSTEPS];
	double rms_before, rms_after;  /* RMS of the deviation from the target (band) over the steps */
	double worst_before, worst_after; /* the largest |deviation| */
	int met;                       /* targets: the worst deviation below SYNTH_MET of the unit's tolerance;
	                                * keeps: holds at every step */
};
#define SYNTH_MET 1e-4

struct synth_result {
	double d[SYNTH_MAXVARS];       /* mm: the offsets found */
	signed char on_bound[SYNTH_MAXVARS]; /* -1 at lo, 1 at hi, 0 inside */
	struct synth_curve target[SYNTH_MAXTARGETS], keep[SYNTH_MAXKEEPS];
	double F_before, F_after;      /* the objective */
	int all_met, keeps_hold;
	int evaluations;               /* solves of the moved vehicle (screening and differences included) */
	signed char independent[SYNTH_MAXTARGETS]; /* 1: none of the coordinates can move the target: its
	                                            * gradient is 0 everywhere in the box (synth_grad.h) */
	int exact_grads[SYNTH_MAXTARGETS], fd_grads[SYNTH_MAXTARGETS]; /* the target's gradients taken exactly,
	                                            * by differences of the closure */
	int starts;                    /* local runs */
	int stopped;                   /* 1: interrupted (the monitor); the result is the best so far */
	struct vehicle after;          /* the vehicle with the offsets applied (checked) */
};

/* The tolerance a deviation of a quantity in this unit counts in (deg/mm:
 * 0.001, mm: 1, deg: 0.1, ...; NULL, a ratio: 0.01). */
double synth_unit_scale(const char *unit);
/* Whether quantity q changes along the range (travel and steer: the wheel
 * geometry, K and ratio, roll centre, anti-features of the moved axle; ay:
 * the AY quantities); 0 for one that it does not move (it is then taken at
 * the design position). */
int synth_along(int q, enum synth_over over);
/* A travel or steer row's value of quantity q (synth_along), its axle's
 * left corner c[0] and right c[1], in the unit of the quantity; NAN for
 * one it does not hold (anti NULL: no anti-features). */
double synth_row_value(int q, const struct geo_corner *c, const struct geo_axle *ax, const struct anti_axle *anti);
/* Check the problem (boxes, quantities, the range); 0 or the status with a
 * message naming the variable, target or keep at fault. */
enum ks_status synth_check(const struct synth_problem *p, struct ks_err *err);
/* Solve it.  mon's poll is called after every evaluation of F; a non-zero
 * return ends the search with the best point so far (out->stopped).  A
 * solve that fails at the coordinates as they are fails the call; one that
 * fails elsewhere in the box counts as the worst of objectives. */
enum ks_status synth_solve(const struct synth_problem *p, const struct opt_monitor *mon,
		struct synth_result *out, struct ks_err *err);

#endif
