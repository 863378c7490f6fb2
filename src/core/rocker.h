/* rocker.h - a corner's spring acting through a rocker (man/guide/rockers.md).
 *
 * A rod (a pushrod or a pullrod, an SS link) joins a point M of a member of
 * the corner (the lower arm, the upper arm or the wheel carrier) to a point R
 * of a rocker, which turns about the body axis through A and B; the spring
 * joins another point Q of the rocker to a body point N.  The rocker adds no
 * constraint to the wheel: its angle follows from the rod's length.
 *
 * The rocker angle theta is right-hand about A -> B, 0 in the design
 * position.  In any position it is found by exact closure: R on its circle
 * about the axis at the rod's design length from M (of the two points of the
 * circle at that distance, the one of the design's branch).  Its rate under
 * a twist T of the body relative to the carrier (as S_H):
 *
 *     theta' = (s_p . T_m) / (s_p . T_r),
 *
 * s_p the rod's line M -> R, T_m the twist of the member relative to the
 * body (an arm's: its turn about its pivot axis at the rate that keeps its
 * ball joint on the carrier; the carrier's: -T), T_r the rocker's unit twist
 * about A -> B.  The spring's lengthening rate is -theta' s_q . (T_r at Q),
 * s_q the unit line Q -> N; the motion ratio is that over r_H.S_H, as for a
 * strut, and K = ks ratio^2. */
#ifndef KS_ROCKER_H
#define KS_ROCKER_H

#include "suspension.h"

/* (struct rocker_pos, a rocker in a configuration, is in suspension.h: a
 * corner_state keeps its rocker's) */

/* The rocker's own checks (the member and the corner's: susp_validate),
 * messages naming the field (rocker.rod, rocker.axis, rocker.spring): a
 * coordinate out of range, a rod or a spring of zero length, an axis of
 * coincident points, a rocker point on the axis, a rod that cannot turn the
 * rocker (normal to the rocker point's path). */
enum ks_status rocker_check(const struct susp_rocker *r, struct ks_err *err);

/* The rocker with the body at `body` and the rod's member point at M
 * (placed): its angle by exact closure and the spring's length.  0, or -1
 * when the rod cannot reach the rocker's circle there. */
int rocker_place(const struct susp_rocker *r, const struct pose *body, const vec3 M, struct rocker_pos *out);

/* theta' and the spring's lengthening rate in the position p, the member
 * point's velocity relative to the body vm (under a twist of the body
 * relative to the carrier, as S_H: susp_rocker).  0, or -1 when the rod is
 * normal to the rocker point's path (the rocker locks). */
int rocker_rates(const struct rocker_pos *p, const vec3 vm, double *turn, double *spring_rate);

/* A point p of the rocker (design position, vehicle coordinates) with the
 * rocker turned by `angle` and the body at `body`, placed. */
void rocker_point(const struct susp_rocker *r, const struct pose *body, double angle, const vec3 p, vec3 out);
/* The same for the rocker placed at p (rocker_place) with the body at
 * `body`: rocker_point at p's angle, to the bit; without its trigonometry
 * once rocker_pos_turn has kept the angle's cosine and sine in p (for a
 * rocker that carries more points than its rod's and its spring's). */
void rocker_pos_turn(struct rocker_pos *p);
void rocker_pos_point(const struct susp_rocker *r, const struct rocker_pos *p, const struct pose *body, const vec3 q,
		vec3 out);
/* The velocity relative to the body of the placed rocker point q of the
 * rocker at p turning at `turn` (rad per unit twist): turn e x (q - A). */
void rocker_point_velocity(const struct rocker_pos *p, double turn, const vec3 q, vec3 out);

/* y -> -y of a rocker (its angle keeps its sense about the mirrored A -> B
 * turned: mirroring reverses handedness, so the right side's angle is the
 * left's with the opposite sign) */
void rocker_mirror(struct susp_rocker *r);
int rocker_equal(const struct susp_rocker *a, const struct susp_rocker *b);

#endif
