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
 *        ratio 0).  A spring through a rocker (rocker.h): the rocker's
 *        balance about its axis A -> B (unit e) gives the rod's force
 *        f_p = f_s (s_q.(e x (Q - A))) / (s_p.(e x (R - A))) (s_q the unit
 *        line Q -> N, s_p M -> R; compression +), which pushes the member
 *        at M by -f_p s_p: q = -(f_p / f_s) [s_p; M x s_p] for the rod on
 *        the carrier, and through the arm as above (u replaced by the
 *        rod's force per unit f_s) for the rod on an arm.
 *   joints at the body: a spherical's three forces through its centre, a
 *        revolute's through its first pivot and its two couples normal to
 *        the axis; their intensities are unknowns of the solve like the
 *        links', and each joint's resultant (force and couple) is given.
 *        A spring on a link held by a universal joint (ulink.h): the
 *        link's balance about the joint's centre gives the force its ball
 *        passes on to the carrier per N of the spring, normal to the link
 *        (ulink_transfer), q = [F; A x F]; the rod's own line stays a column
 *        of the solve (its axial force), and the joint's force and couple on
 *        the link (the couple about the normal to both its axes) follow.
 *   b    an anti-roll bar's end: b.T is the turn of its arm (antiroll.h),
 *        m_b the bar's moment on that arm (N mm about +Y), a known load.
 * The arm (or the link) that carries the spring or the drop link is then no pair of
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
	unsigned char joint_chain[LF_MAXJOINTS]; /* the chain whose joint it is */
	vec3 joint_force[LF_MAXJOINTS];      /* N: the joint's force on the carrier (a joint at the body: its
	                                      * resultant force through the point) */
	vec3 joint_moment[LF_MAXJOINTS];     /* N mm: a revolute's couple on the carrier, normal to its axis (else 0) */
	int strut;                           /* 1: a strut chain holds the carrier (MacPherson) */
	unsigned char mount;                 /* its top mount's point (N3) */
	vec3 side_load;                      /* N: through N3 on the carrier, normal to the strut's axis */
	vec3 mount_force;                    /* N: the top mount's whole force on the carrier (side load + spring) */
	int rack;                            /* 1: a tie rod (the layout's tie_rod) */
	unsigned char tie_rod[2];            /* its points */
	double rack_force;                   /* N: the tie rod's force on its body joint along the body's +Y */
	int arm_loaded;                      /* 1: an arm carries the spring (or its rocker's rod) or a drop link */
	int arm_chain;                       /* the chain of the arm that carries the spring, else the lower arm */
	unsigned char arm_ball;              /* the ball joint of the spring's arm (else of the lower arm) */
	int pivots;                          /* 1: pivot reactions given (the spring on the arm, no drop link) */
	unsigned char pivot[2];              /* its pivots, B then C */
	vec3 pivot_radial[2];                /* N: the body's force on the arm at each, normal to the axis */
	double pivot_axial;                  /* N: along B -> C, both pivots together */
	int bar;                             /* 1: an anti-roll bar's end on this corner */
	double bar_moment;                   /* N mm: the bar's moment on this end's arm, about +Y */
	int rocker;                          /* 1: the spring acts through a rocker */
	int rod_chain;                       /* the arm chain the rocker's rod is on, -1 the carrier */
	vec3 rod_point;                      /* mm: the rod's end on its member (placed) */
	double rod_force;                    /* N, compression +: the rocker's balance about its axis */
	vec3 rod_member_force;               /* N: the rod's force on its member at rod_point */
	int ujoint;                          /* 1: a link on a universal joint carries the spring or a drop link */
	int ujoint_chain;                    /* its chain (a rod: its force above is not reported, two_force 0) */
	unsigned char ujoint_point;          /* the joint's centre, the link's body point */
	vec3 ujoint_force;                   /* N: the body's force on the link there */
	vec3 ujoint_couple;                  /* N mm: the joint's couple on the link, normal to both its axes */
	int link_nloads;                     /* the loads on the link: the spring's at N1, the drop link's */
	vec3 link_load_point[2], link_load[2]; /* mm (placed), N: where, and the force on the link */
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
