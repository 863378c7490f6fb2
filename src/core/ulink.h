/* ulink.h - a spring (its lower point N1) on a link held to the body by a
 * universal joint and to the wheel carrier by a ball joint
 * (man/guide/link-springs.md).
 *
 * The link is one of the corner's SS rods: carrier point a (the ball),
 * body point b (the universal joint's centre).  For the carrier it stays a
 * rod (its constraint wrench is the line a-b); the joint's two axes, one
 * fixed in the body (chassis) and one in the link (link), kept at their
 * design angle (normal in a real joint), set the link's turn about its own
 * line.  In a configuration the link's rotation relative to the body is
 *
 *     R = Rot(d, psi) R1,
 *
 * R1 the least rotation taking the design direction d0 = (a - b)/|a - b|
 * to the present one d, psi the roll about d that keeps (R link).chassis at
 * its design value (of the two roots, the one nearer 0: the design's
 * branch).  A point q of the link (design position) is b + R (q - b).
 *
 * Its velocity under a twist S of the body relative to the carrier (as
 * S_H, carrier held): the body's field v + w x q plus the link's turn
 * relative to the body, Omega x (q - b), Omega the rate that stops the ball
 * (Omega x r = -(v + w x a), r = a - b) and keeps the joint's axes at their
 * angle (Omega . (l x c) = 0, l the link's axis and c the chassis's, both
 * placed): Omega = (r x u)/|r|^2 + lambda d with u = -(v + w x a). */
#ifndef KS_ULINK_H
#define KS_ULINK_H

#include "suspension.h"

/* the axes' angle may be off 90 deg by at most this (deg) */
#define ULINK_NORMAL_TOL 0.5

/* The link is the rod chain ch of c's layout.  Its point q (design position) placed in st (body points by the
 * body's pose, the ball as st has it).  0, or -1 when the joint cannot hold
 * the axes' angle there (the link has turned out of the joint's reach). */
int ulink_place(const struct corner *c, const struct susp_chain *ch, const vec3 q, const struct corner_state *st,
		vec3 out);
/* The velocity of the link's point q_now (placed in st) under the twist S
 * of the body relative to the carrier (carrier held).  0, or -1 when the
 * link lies in the plane of the joint's axes (its roll is not held). */
int ulink_velocity(const struct corner *c, const struct susp_chain *ch, const vec3 q_now,
		const struct corner_state *st, const screw6 S, vec3 out);
/* Omega above: the link's angular velocity relative to the body under the
 * twist S of the body relative to the carrier (carrier held).  0, or -1 as
 * ulink_velocity. */
int ulink_rate(const struct corner *c, const struct susp_chain *ch, const struct corner_state *st, const screw6 S,
		vec3 om);
/* The statics of the link in st under the loads P[i] at its points X[i]
 * (placed; N): the link's force F on the carrier at its ball a, normal to
 * the link (its part along the link is the rod's own axial force, which
 * the carrier's solve finds), the body's force F_joint on the link at the
 * joint's centre b and the joint's couple on the link (N mm), along
 * n = l x c (l the link's axis, c the chassis's, placed: the one turn a
 * universal joint does not let through).  From the link's balance about b,
 * r x F = m + M n (r = a - b, m the loads' moment about b), whose M makes
 * the right side normal to r: M = -(m.r)/(n.r), F = (m + M n) x r / |r|^2;
 * and F_joint = F - sum P (plus the rod's axial force, which goes through
 * both ends).  0, or -1 when the link lies in the plane of the joint's
 * axes or no roll holds them. */
int ulink_transfer(const struct corner *c, const struct susp_chain *ch, const struct corner_state *st, int n,
		const vec3 *X, const vec3 *P, vec3 F, vec3 F_joint, vec3 couple);
/* The design's checks, naming the field: spring_link one of the type's
 * rods (of its layout L), the axes finite, not zero, normal (within ULINK_NORMAL_TOL), the
 * link not in the plane of the two axes. */
enum ks_status ulink_check(const struct susp_layout *L, const struct corner *c, struct ks_err *err);

#endif
