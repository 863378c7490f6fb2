/* synth_grad.h - exact derivatives of the design position's wheel geometry
 * by hardpoint coordinates, for the synthesis (synth.h).
 *
 * In the design position (every pose the identity) a corner's carrier
 * twist per mm of wheel travel T is the solution of six linear equations:
 * reciprocal to the five constraint wrenches, W_i . T = 0, and a unit rise
 * of the wheel centre, row . T = 1 (susp_hold_row, HOLD_WHEEL_CENTRE).
 * Moving a hardpoint moves the wrench lines through it (a rod's or an arm's
 * line a -> b, a slider's forces through its top mount, a joint's forces
 * and couples), each a closed function of the points, and with them T:
 *
 *     [W; row] dT = -[dW; drow] T
 *
 * The quantities below are closed functions of T and the points, and their
 * derivatives follow by the chain rule in forward mode (a value and its
 * rate along one direction of the coordinates, carried through every
 * operation): no difference quotient anywhere.
 *
 * Exact here, at the design position:
 *   camber gain, bump steer  geo_angle_rates of the spin axis (W - S) and T
 *   camber, toe              of the spin axis
 *   caster, KPI, scrub       of the kingpin through its two joints and P, or
 *                            of the instant axis of the carrier's twist as
 *                            the tie rod's body joint moves along Y (a
 *                            multi-link: the same six equations with the tie
 *                            rod's right-hand side); 0 without a kingpin
 *   rc_height                of both corners' P and P's velocity under T
 *   roll steer, roll camber  of both corners' T, spin axes, contact points
 *                            and the rise of the wheel circle's lowest point
 *   K, ratio                 ks (rate / (r_H.T))^2, the strut's rate of
 *                            lengthening with N1 on the carrier (r_s.T) or
 *                            on the lower arm (turning about its pivots)
 * Not here (the synthesis differences the closure for them): a steered
 * corner at rest (the rest is a closure), K and ratio through a rocker or
 * with N1 on a link, roll centres at infinity, every other quantity (the
 * cornering equilibrium's, the anti-features, the roll stiffness, the
 * forces) and every quantity along a range.
 *
 * A direction is a set of coordinates moved by one offset: the coordinates
 * coord[i] with var_of[i] == j for variable j (an axle's point moves both
 * corners, the right one's y the other way, as study_move moves them).
 *
 * Like the rest of the core: no printing; no state (threads may call it). */
#ifndef KS_SYNTH_GRAD_H
#define KS_SYNTH_GRAD_H

#include "study.h"

/* Whether quantity q of v may depend at all on the coordinates coord[0..n)
 * (0: it cannot, whatever they are: a corner's wheel geometry, K or ratio
 * moved only by other corners' points, an axle's roll centre by the other
 * axle's); 1 when it may (every quantity of the whole vehicle). */
int sgrad_depends(int q, const struct study_coord *coord, int n);

/* The derivatives of the quantities idx[0..n) of v at the design position
 * (in their units per mm) by the nvar variables of the coordinates coord
 * (var_of as above) into jac[i * nvar + j], ok[i] = 1 where they are exact
 * (the list above), 0 where they are not (jac left 0 there: the caller
 * differences those). */
void sgrad_eval(const struct vehicle *v, const struct study_coord *coord, const int *var_of, int ncoord, int nvar,
		const int *idx, int n, double *jac, int *ok);

#endif
