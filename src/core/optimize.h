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
 * (spring_on = "lower_arm", man/guide/geometry.md, a spring on an arm) N1 moves with the arm, which turns
 * about its pivot axis (through B along e) at the rate r that keeps its ball
 * joint with the carrier; the strut's rate of lengthening is then
 * s . (v_N3 - v_N1) = s . (dv + dw x N1) with the twist of the body
 * relative to the arm, [dv; dw] = [r e x B; -r e], which takes the place of
 * S_H in u and in the gradient above (r does not depend on N1).  With the
 * spring on a link held by a universal joint (spring_on = "link", ulink.h)
 * N1 is a point of the link, which turns relative to the body at the rate
 * Omega its ball and its joint's axes set (nor does Omega depend on N1):
 * the twist [Omega x B; -Omega], B the joint's centre, takes the place of
 * S_H the same way, and the box moves N1 as a point of the link.
 *
 * A strut that constrains the carrier (a MacPherson: the strut chain of
 * man/guide/macpherson.md, layout strut_chain >= 0) is different: its two wrenches pass
 * through N3 normal to the axis N1 -> N3, so S_H itself moves with the
 * mounts.  There K(N1, N3) is recomputed from the full kinematics of the
 * corner at every evaluation: S_H = B c, B a basis of the twists reciprocal
 * to the three wrenches the strut does not move (the lower arm's two and
 * the tie rod's, found once), c such that the strut's two wrenches at the
 * moved mounts are reciprocal too (N3 moves along the strut's axis).  This
 * is the S_H of susp_kinematics with the mounts moved, to round-off, at a
 * fraction of its cost; its gradient is taken by central differences.  Its strut box moves N1 as
 * a point of the carrier, anywhere in its box (the tube is fixed to the
 * carrier along the new line N1 -> N3), and N3 on the body.  Only the line
 * and N3 matter: N1 moved along the strut's line changes neither S_H nor K.
 * A mount at which the linkage is singular (rank below five, or a wheel
 * that cannot move vertically) gives K = 0, so the search stays away.
 *
 * The maximum of K over the feasible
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

/* K of one corner as a function of its strut joints: S_H and r_H fixed
 * (a strut that adds no constraint), or from the full kinematics.
 *
 * The joints are given as the vehicle file gives them, in the design
 * position (the box's coordinates), and K is the corner's at rest, as
 * analyze computes it.  A steered corner (a rack travel) rests elsewhere:
 * N3 stays with the body, in its design pose, but N1 moves with the
 * carrier (or the lower arm) to N1_rest = M N1 + m, the map of the rest
 * pose, so u and the gradient take N1 there (dK/dN1 = M^T dK/dN1_rest).  A
 * steered strut that constrains the carrier moves the rest pose itself with
 * the mounts: there each evaluation closes the corner anew (susp_rest), as
 * analyze does after the mounts are applied. */
struct opt_kfun {
	screw6 S_H;
	screw6 T;     /* the twist whose field at N1 gives u: S_H (N1 on the carrier),
	               * the body's relative to the lower arm (N1 on the arm) */
	double rHS;   /* r_H . S_H > 0 */
	double ks;    /* spring rate used for K */
	double M[9];  /* N1 at rest = M N1 + m (row-major; the identity and 0 unless steered) */
	vec3 m;
	int full;     /* the strut constrains the carrier: S_H moves with N1, N3 */
	screw6 B[3];  /* full: the twists reciprocal to the other three wrenches */
	screw6 r_H;   /* full: the vertical line through P */
	int closed;   /* full and steered: K from a closure of the corner with the mounts moved */
	struct corner c; /* closed: the corner */
};

/* S_H and r_H of the corner at rest (the design position unless steered),
 * T for its spring mount, the map of N1 to its place at rest, and its rate. */
enum ks_status opt_kfun_init(const struct corner *c, struct opt_kfun *f, struct ks_err *err);
/* K at (N1, N3); grad (may be NULL) gets dK/dN1 (0..2) and dK/dN3 (3..5)
 * (derived, or by central differences when f->full).  The motion ratio
 * (r_s.S_H)/(r_H.S_H) goes to *ratio if not NULL (0 where the linkage is
 * singular).  N1 and N3 must differ. */
/* Halton point i (from 0) in dimension k < OPT_HALTON_DIMS (the first
 * primes as bases): the quasi-random screening of the multi-starts */
#define OPT_HALTON_DIMS 16
double opt_halton(int i, int k);
double opt_kfun_eval(const struct opt_kfun *f, const vec3 N1, const vec3 N3, double grad[6],
		double *ratio);

/* The mounts of one axle, before and after. */
struct opt_axle {
	int axle;                  /* KS_FRONT or KS_REAR */
	vec3 N1_before, N3_before; /* left side */
	vec3 N1, N3;               /* the optimum (left side) */
	double K_before, K_after;  /* N/mm, left corner */
	double ratio_before, ratio_after;
	double gain_pct;           /* 100 (K_after - K_before) / K_before */
	signed char on_bound[2][3];  /* [N1|N3][x|y|z]: -1 at min, 1 at max, 0 inside */
	int full_kinematics;       /* 1: the strut constrains the carrier (MacPherson), so
	                            * K came from the full kinematics at each evaluation */
};

/* The coordinates of an optimum on its box: "N1.x=max N3.y=min", "none". */
void opt_bounds_text(const struct opt_axle *a, char *buf, size_t n);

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
