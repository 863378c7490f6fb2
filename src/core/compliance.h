/* compliance.h - the wheel carrier's compliance in its bushings (man/guide/rollstiff.md,
 * paper Appendix 1).
 *
 * Each of a corner's five constraint lines s_i (the links: a rod's line, an
 * arm's two lines from its ball joint to each pivot, a slider's two lines at
 * its top mount) carries a bushing of rate k_i (N/mm).  With the strut
 * spring (rate ks along the strut, through the lower arm if it sits there)
 * and the anti-roll bar's end (its rate, the other end held), the carrier
 * is held to the body by the 6x6 stiffness
 *
 *     K = sum k_i s_i s_i^T + ks q q^T + kt b b^T,     [f; m] = K [v; w]
 *
 * (s_i unit lines in ray coordinates, q.T the strut's lengthening and b.T
 * the bar arm's turn under the carrier's twist T).  The lateral force
 * compliance is the carrier's twist T = K^-1 W under W = 1 kN at the
 * contact point towards the vehicle's centreline, the body held, reported
 * as toe (deg/kN, + toe-in), camber (deg/kN, + top outboard) and the contact
 * point's lateral motion (mm/kN, + towards the centreline), toe and camber
 * of the spin axis spindle -> wheel_center as in man/guide/geometry.md.
 * The same K gives the carrier's twist under the other loads of a K&C
 * sheet (enum cmpl_load): a longitudinal force of 1 kN rearward (braking,
 * -X) at the contact point P (outboard brakes) and at the wheel centre W
 * (inboard brakes, drive shafts), and an aligning moment of 1 kN m about
 * the vertical that turns the front of the wheel outboard (towards toe-out:
 * +Z on the left, -Z on the right, the moment that comes with the side
 * force towards the centreline), each reported as toe, camber and the
 * contact point's motion per kN (kN m). */
#ifndef KS_COMPLIANCE_H
#define KS_COMPLIANCE_H

#include "vehicle.h"

#define CMPL_FORCE 1000.0 /* N: the side force of the lateral force compliance, the longitudinal force */
#define CMPL_MOMENT 1e6   /* N mm: the aligning moment, 1 kN m */

/* the loads of the compliance, each on the carrier, the body held */
enum cmpl_load {
	CMPL_LATERAL,  /* CMPL_FORCE at P towards the centreline */
	CMPL_LONG_P,   /* CMPL_FORCE at P, rearward (braking) */
	CMPL_LONG_W,   /* CMPL_FORCE at W, rearward */
	CMPL_ALIGNING, /* CMPL_MOMENT about Z, the wheel's front outboard */
	CMPL_NLOADS
};

struct cmpl_case {
	screw6 twist;              /* the carrier's twist [v; w]: mm, rad */
	double toe_deg;            /* per kN (kN m): + toe-in */
	double camber_deg;         /* + top of the wheel outboard */
	vec3 P_motion;             /* the contact point's motion, mm, vehicle axes */
};

struct cmpl_corner {
	double K[6][6];            /* the carrier's stiffness against the body: N/mm, N, N mm/rad */
	screw6 twist;              /* the carrier's twist [v; w] under the side force: mm, rad */
	double toe_deg_per_kN;     /* + toe-in */
	double camber_deg_per_kN;  /* + top of the wheel outboard */
	double lateral_mm_per_kN;  /* the contact point, + towards the centreline */
	struct cmpl_case load[CMPL_NLOADS]; /* every load ([CMPL_LATERAL]: the figures above) */
};

/* The wrench [f; m] (N, N mm, moment about O) of a load on corner c in its
 * design position. */
void cmpl_load_wrench(const struct corner *c, enum cmpl_load load, screw6 w);

/* The vehicle-file key of the k-th constraint line's bushing: the link's
 * body joint ("N51" for N4-N51; a slider's two lines share their top mount). */
const char *cmpl_bushing_key(const struct susp_layout *L, int k);
/* 1 if the corner gives bushing rates */
int cmpl_has_bushings(const struct corner *c);

/* The 6x6 stiffness K of a corner in its design position. */
enum ks_status cmpl_stiffness(const struct corner *c, double K[6][6], struct ks_err *err);
/* The compliance of a corner in its design position under every load.  Fails,
 * naming the bushing or the spring, when K is singular. */
enum ks_status cmpl_corner(const struct corner *c, struct cmpl_corner *out, struct ks_err *err);
/* The same for the four corners, FL FR RL RR; messages name the corner. */
enum ks_status cmpl_vehicle(const struct vehicle *v, struct cmpl_corner out[KS_NCORNERS], struct ks_err *err);

/* Design checks: rates finite and > 0, one for every line or none, and (with
 * the spring on) a stiffness that is not singular.  Messages name the
 * bushing by its link. */
enum ks_status cmpl_validate(const struct corner *c, struct ks_err *err);

#endif
