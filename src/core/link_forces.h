/* link_forces.h - the forces in a corner's links, its spring and its joints
 * under a load on the wheel carrier: the statics dual of S_H
 * (man/guide/forces.md).
 *
 * The carrier, held to the body by its links and its spring, is in
 * equilibrium under the tyre's wrench w (ray coordinates [f; m], moments
 * about O; N and N mm):
 *
 *     w + sum_k f_k s_k + f_s q + m_b b = 0,
 *
 * one 6 x 6 solve on the lines of the constraint wrenches of S_H and the
 * spring's:
 *   s_k  the unit line of link k from its carrier point towards its body
 *        point (susp_links: a rod, each leg of an arm from its ball joint to
 *        a pivot), a two-force member: f_k > 0 (tension) pulls the carrier
 *        towards the body.  A MacPherson strut's two lines are forces
 *        through the top mount N3 normal to the strut's axis: its side load.
 *   q    the spring's wrench: q.T is the spring's lengthening for a small
 *        twist T of the carrier (body held), so that f_s > 0 (compression)
 *        pushes the carrier away from N3.  N1 on the carrier: q = -r_s.  N1
 *        on the lower arm: a force through the ball joint normal to the
 *        arm's plane, q = k [t; A x t], t = e x (A - B) (A the ball joint, B
 *        and e the pivot axis), k = -(u.(e x (N1 - B))) / |t|^2 (u the unit
 *        vector N1 -> N3): the arm's moment equilibrium about its pivot
 *        axis.  The solve is singular when q is reciprocal to S_H (motion
 *        ratio 0).
 *   b    an anti-roll bar's end: b.T is the turn of its arm (antiroll.h),
 *        m_b the bar's moment on that arm (N mm about +Y), a known load.
 * The arm that carries the spring or the drop link is then no pair of
 * two-force members: its legs' f_k are no axial forces (not reported); its
 * ball joint's load is everything the arm passes on, and the body's
 * reactions at its pivots follow from the arm's equilibrium (normal to the
 * axis at each pivot; along it only the two pivots' sum is determined). */
#ifndef KS_LINK_FORCES_H
#define KS_LINK_FORCES_H

#include "cornering.h"

#define LF_MAXJOINTS SUSP_NWRENCH
/* the largest tyre force accepted, N (forces CORNER) */
#define LF_MAX_FORCE 1e9

struct lf_corner {
	int nlinks;                          /* susp_links: carrier point first */
	unsigned char link[SUSP_NWRENCH][2];
	double force[SUSP_NWRENCH];          /* N, tension + (0 where not two_force) */
	int two_force[SUSP_NWRENCH];         /* 0: a leg of an arm that carries the spring or a drop link */
	double spring;                       /* N, compression + */
	int njoints;                         /* each link's carrier point, once, in the links' order */
	unsigned char joint[LF_MAXJOINTS];
	vec3 joint_force[LF_MAXJOINTS];      /* N: the joint's force on the carrier */
	int strut;                           /* 1: a strut chain holds the carrier (MacPherson) */
	unsigned char mount;                 /* its top mount's point (N3) */
	vec3 side_load;                      /* N: through N3 on the carrier, normal to the strut's axis */
	vec3 mount_force;                    /* N: the top mount's whole force on the carrier (side load + spring) */
	int rack;                            /* 1: a tie rod (the layout's tie_rod) */
	unsigned char tie_rod[2];            /* its points */
	double rack_force;                   /* N: the tie rod's force on its body joint along the body's +Y */
	int arm_loaded;                      /* 1: the lower arm carries the spring or a drop link */
	unsigned char arm_ball;              /* that arm's ball joint */
	int pivots;                          /* 1: pivot reactions given (the spring on the arm, no drop link) */
	unsigned char pivot[2];              /* its pivots, B then C */
	vec3 pivot_radial[2];                /* N: the body's force on the arm at each, normal to the axis */
	double pivot_axial;                  /* N: along B -> C, both pivots together */
	int bar;                             /* 1: an anti-roll bar's end on this corner */
	double bar_moment;                   /* N mm: the bar's moment on this end's arm, about +Y */
	screw6 load;                         /* w */
	double residual_force, residual_moment; /* N, N mm: |w + sum ...|, force and moment about O */
};

/* The wrench [f; p x f] of the force f through the point p. */
void lf_force_wrench(const vec3 f, const vec3 p, screw6 out);

/* The forces of corner c in the configuration (body, carrier) under w.
 * bar_moment: the bar's moment on this corner's arm (N mm about +Y, kt
 * (theta_other - theta_this)), or NULL: the bar's end (if any) shares the
 * load with the spring by their rates, the bar's other end held (the body
 * held: a K&C rig); then a spring that is off with nothing else to hold the
 * wheel against the load is refused.  Fails when the links and the spring
 * cannot hold the carrier (a singular linkage, a motion ratio of 0) or the
 * load is not finite. */
enum ks_status lf_solve(const struct corner *c, const struct pose *body, const struct pose *carrier,
		const screw6 w, const double *bar_moment, struct lf_corner *out, struct ks_err *err);

/* Corner i of v at rest (the design position; a steered corner at its
 * susp_rest pose), the body held, under the tyre force F (N, vehicle axes)
 * at the wheel's contact point, which goes to P. */
enum ks_status lf_rest(const struct vehicle *v, int i, const vec3 F, struct lf_corner *out, vec3 P,
		struct ks_err *err);

/* Corner i in the equilibrium of a solved load case c (of the vehicle v):
 * its configuration, the whole tyre force on the carrier (whatever the
 * load model: what the parts carry), the longitudinal force at W when the
 * load case puts it there (its moment (P - W) x F goes to the body through
 * the shaft), the bar's moment of the equilibrium. */
struct lf_case {
	struct lf_corner f;
	vec3 F;                /* N: the tyre force, vertical load static (gravity) + change */
	vec3 P, W;             /* mm: where the lateral and vertical, and a longitudinal force at W, act */
	int at_w;              /* 1: F_x at W */
	double case_spring;    /* N: the load case's own spring force (F0 + change) */
};
enum ks_status lf_load_case(const struct vehicle *v, const struct cornering *c, int i, struct lf_case *out,
		struct ks_err *err);

#endif
