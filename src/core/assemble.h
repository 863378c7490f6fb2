/* assemble.h - a corner as a plant builds it: its parts (the links, the
 * arms, the wheel carrier) made to their own dimensions, bolted to the
 * body's mounting points where those are, and the whole closed exactly
 * with the wheel centre at its design height.
 *
 * A corner's design fixes where its points are.  A built corner fixes
 * instead
 *   - each body point: where the body's mount is (vehicle coordinates);
 *   - each point of the wheel carrier (the wheel centre W and the spindle S
 *     among them) where it sits on the carrier, given in the design
 *     position's frame; for a joint of the carrier to the body (spherical,
 *     revolute) and a strut whose tube is on the carrier, the carrier's own
 *     copy of the body point (its ball, its pivot axis, the strut's axis);
 *   - each link's dimensions, in the order of susp_links: a rod's length;
 *     an arm's two, the distance of its ball joint from its first pivot
 *     and from its pivot axis (the arm, a rigid part, turns about the axis
 *     through its two mounts, held along it at the first).
 * Assembling finds the carrier's pose that closes every chain with these
 * parts and holds the height of W at the design's (the body in its design
 * pose); the built corner is then the design corner with its body points
 * at the mounts and the carrier's points carried by that pose: static toe,
 * camber, caster, KPI and the roll centre follow from it as from any
 * design.  With the design's parts and mounts the pose is the identity.
 *
 * The strut's lower joint on the lower arm and an anti-roll bar's drop-link
 * point on the lower arm turn with the arm (its frame of ball joint and
 * pivots); one on the carrier moves with the carrier; the contact point
 * moves with the carrier and stays on the ground (its design height).
 *
 * A spring through a rocker (rocker.h): the rocker is a part, its bearing
 * axis on the body's mounts A, B, its points (the rod's, the spring's, a
 * heave spring's, a bar's drop link's) where they sit on the rocker; the
 * pushrod (or pullrod) a link of given length; the spring's body point a
 * mount.  The rocker does not constrain the wheel, so the carrier is
 * assembled as without it; then the rocker, set on its axis as made (its
 * design carried by the least rotation that takes the design axis to the
 * mounts' and A to its mount), turns about that axis until the rod closes
 * at its length (rocker_place, the design's branch), and its points turn
 * with it: the spring's installed length and the motion ratio follow.
 * The built corner is a new design: its rocker's points are where the
 * assembly put them, so the kinematics' rocker angle (0 in the design
 * position) is measured from the assembled rocker, and the rocker's turn
 * from its design is asm_info.rocker_angle.
 *
 * A spring on a link (spring_on = link, ulink.h): the link is a part, its
 * universal joint's centre on the body's mount and its ball on the
 * carrier; it keeps its shape as it moves to the assembled position (the
 * link's rotation of ulink.h, which holds its joint axis at its design
 * angle to the body's), so the spring's seat N1 on it, a bar's drop-link
 * point on it and the joint's axis fixed in the link turn with it. */
#ifndef KS_ASSEMBLE_H
#define KS_ASSEMBLE_H

#include "study.h"
#include "vehicle.h"

struct asm_parts {
	vec3 mount[SUSP_MAXPTS];  /* body points: the mounts (vehicle coordinates) */
	vec3 part[SUSP_MAXPTS];   /* every point as the carrier holds it (design frame) */
	double len[SUSP_NWRENCH]; /* the links' lengths, mm (susp_links order) */
	int nlinks;
	/* with a rocker: its bearing's mounts A, B and the spring's body point
	 * N (vehicle coordinates), the rod's length (mm); the rocker's own
	 * points and the rod's point on its member are the design's */
	vec3 rocker_axis[2], rocker_mount;
	double rod_len;
	int right; /* 1: the axle's right corner (which heave-spring point is on this rocker) */
};

/* What the assembly found beyond the corner: with a rocker, its turn (rad,
 * right-hand about the built axis A -> B) from the rocker set on that axis
 * as designed, and the spring's installed length (mm); 0 without one. */
struct asm_info {
	double rocker_angle, spring_length;
};

/* The parts of the design itself. */
void asm_parts_design(const struct corner *c, struct asm_parts *p);

/* Assemble: out is c with the parts p, closed at the design height of W
 * (out may be c).  KS_EINPUT for a corner that is not modelled, KS_ECLOSE
 * naming the link that cannot reach; out untouched on failure. */
enum ks_status asm_corner(const struct corner *c, const struct asm_parts *p, struct corner *out,
		struct ks_err *err);
/* The same, with what the assembly found into *info (may be NULL). */
enum ks_status asm_corner_info(const struct corner *c, const struct asm_parts *p, struct corner *out,
		struct asm_info *info, struct ks_err *err);

/* A study's coordinates as deviations of the built parts (study.h):
 * axis 0..2 of a body point moves its mount, of a carrier point the point
 * on the carrier; axis ASM_LENGTH is dimension pt of the links (susp_links
 * order, as asm_parts.len); axes ASM_ON_CARRIER + 0..2 move the carrier's
 * own copy of the body point pt (asm_carrier_copies); axis ASM_ROD_LENGTH
 * is the length of the rod of the corner's rocker (pt unused), ASM_ROCKER
 * ones its body mounts (pt unused; y mirrored on a right corner of an axle
 * coordinate, as a point's).  The corners
 * touched are assembled, then the vehicle is checked (veh_validate).  out
 * is written even on failure. */
#define ASM_LENGTH 3
#define ASM_ON_CARRIER 4
#define ASM_ROD_LENGTH 7
/* axes ASM_ROCKER + 3 m + k: coordinate k of the rocker's body mount m
 * (0, 1: the mounts of its axis; 2: the spring's body mount) */
#define ASM_ROCKER 8
#define ASM_ROCKER_MOUNTS 3
/* The body points of c whose carrier holds a copy of its own (a spherical's
 * ball, a revolute's pivots, a strut's top mount, which sets the axis of
 * its tube): bit i for point i. */
unsigned asm_carrier_copies(const struct corner *c);
enum ks_status asm_study_apply(const struct vehicle *base, const struct study_coord *c, const double *delta,
		int n, struct vehicle *out, struct ks_err *err);

/* Whether every corner the coordinates touch can be assembled with the
 * design's parts: KS_OK, or the first refusal naming its corner. */
enum ks_status asm_study_check(const struct vehicle *v, const struct study_coord *c, int n, struct ks_err *err);

/* Move the body point `point` of target (an axle: both sides, the right
 * mirrored) to xyz with every part kept, reassembled.  A carrier point is
 * refused (its part would change).  Validates; *out untouched on failure. */
enum ks_status asm_set_mount(const struct vehicle *v, int target, const char *point, const double xyz[3],
		struct vehicle *out, struct ks_err *err);

#endif
