/* optimize.h - strut-mount optimisation (paper eq. 36, Tables 5 and 6)
 * through NLopt.
 *
 * The strut adds no constraint, so S_H and r_H of a corner do not depend on
 * the strut joints N1 (carrier) and N3 (body); only r_s does.  With
 * s = (N3 - N1)/|N3 - N1|, r_s = [s; N1 x s] and S_H = [v; w]:
 *
 *     r_s . S_H = s . (v + w x N1) = s . u,     u = v + w x N1
 *     K(N1, N3) = ks ((s . u) / (r_H . S_H))^2                  (eq. 36)
 *
 * and, with P = I - s s^T and L = |N3 - N1|, the gradient of g = s . u is
 *
 *     dg/dN3 = P u / L,       dg/dN1 = -P u / L + s x w,
 *
 * so dK = 2 ks g / (r_H . S_H)^2 dg.  With the strut on the lower arm
 * (spring_on = "lower_arm", SPEC 7) N1 moves with the arm, which turns
 * about its pivot axis (through B along e) at the rate r that keeps its ball
 * joint with the carrier; the strut's rate of lengthening is then
 * s . (v_N3 - v_N1) = s . (dv + dw x N1) with the twist of the body
 * relative to the arm, [dv; dw] = [r e x B; -r e], which takes the place of
 * S_H in u and in the gradient above (r does not depend on N1).  The maximum of K over the feasible
 * box of an axle (left side; the right side mirrors it) is found by
 * NLopt's LD_SLSQP with bounds, started from the centre, the 64 corners of
 * the box and the best points of a quasi-random screening.
 *
 * Beyond the paper, opt_strut_roll minimises the steady-state cornering roll
 * (cornering.h) over the mounts of one or both axles directly, with NLopt's
 * derivative-free LN_BOBYQA started from the max-K optimum and from the
 * current mounts.
 *
 * Like the rest of the core: no printing, status codes and a message. */
#ifndef KS_OPTIMIZE_H
#define KS_OPTIMIZE_H

#include "cornering.h"

/* Progress and interruption of a long run.  The core calls poll now and
 * then with the fraction done (0..1) and a short text; a non-zero return
 * stops the run, which then fails with KS_EINTR.  poll may be NULL. */
struct opt_monitor {
	int (*poll)(void *ctx, double fraction, const char *what);
	void *ctx;
};

/* K of one corner as a function of its strut joints, S_H and r_H fixed. */
struct opt_kfun {
	screw6 S_H;
	screw6 T;     /* the twist whose field at N1 gives u: S_H (N1 on the carrier),
	               * the body's relative to the lower arm (N1 on the arm) */
	double rHS;   /* r_H . S_H > 0 */
	double ks;    /* spring rate used for K */
};

/* S_H and r_H of the corner at rest (the design position unless steered),
 * T for its spring mount, and its rate. */
enum ks_status opt_kfun_init(const struct corner *c, struct opt_kfun *f, struct ks_err *err);
/* K at (N1, N3); grad (may be NULL) gets dK/dN1 (0..2) and dK/dN3 (3..5).
 * The motion ratio (r_s.S_H)/(r_H.S_H) goes to *ratio if not NULL.
 * N1 and N3 must differ. */
double opt_kfun_eval(const struct opt_kfun *f, const vec3 N1, const vec3 N3, double grad[6],
		double *ratio);

/* The box of an axle is usable: given, finite, min <= max on every axis,
 * and the boxes of N1 and N3 disjoint (else the strut could have zero
 * length).  Messages name the axle, the joint and the axis. */
enum ks_status opt_box_check(const struct strut_box *b, const char *axle, struct ks_err *err);

/* The mounts of one axle, before and after. */
struct opt_axle {
	int axle;                  /* KS_FRONT or KS_REAR */
	vec3 N1_before, N3_before; /* left side */
	vec3 N1, N3;               /* the optimum (left side) */
	double K_before, K_after;  /* N/mm, left corner */
	double ratio_before, ratio_after;
	double gain_pct;           /* 100 (K_after - K_before) / K_before */
	signed char on_bound[2][3];  /* [N1|N3][x|y|z]: -1 at min, 1 at max, 0 inside */
};

/* Maximise K of an axle inside its box (eq. 36). */
struct opt_k_result {
	struct opt_axle a;
	int evaluations;           /* objective evaluations, screening included */
	int starts;                /* local runs */
};
enum ks_status opt_strut_K(const struct vehicle *v, int axle, const struct opt_monitor *mon,
		struct opt_k_result *out, struct ks_err *err);

/* Write the mounts into both corners of an axle, the right side mirrored. */
void opt_apply(const struct vehicle *v, int axle, const vec3 N1, const vec3 N3, struct vehicle *out);

/* Minimise |roll| of the cornering equilibrium at ay (m/s^2) over the
 * mounts of the axles with use[axle] set, each inside its box. */
struct opt_roll_state {
	double roll, pitch;        /* rad, at AY */
	vec3 cg;                   /* mm */
	double K[KS_NAXLES];       /* left corners */
	vec3 N1[KS_NAXLES], N3[KS_NAXLES];
};
struct opt_roll_result {
	double ay;
	enum load_model model;
	int use[KS_NAXLES];
	struct opt_roll_state before; /* the current mounts */
	struct opt_roll_state max_K;  /* the max-K optimum of the same axles */
	struct opt_roll_state best;   /* the min-roll optimum */
	struct opt_axle a[KS_NAXLES]; /* before/after of the min-roll optimum */
	int evaluations;              /* cornering solves (the K searches not counted) */
	int evaluations_K;            /* of the max-K searches */
};
enum ks_status opt_strut_roll(const struct vehicle *v, const int use[KS_NAXLES], double ay,
		enum load_model model, const struct opt_monitor *mon, struct opt_roll_result *out,
		struct ks_err *err);

#endif
