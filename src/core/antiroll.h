/* antiroll.h - one end of an anti-roll bar (man/guide/rollstiff.md, paper Appendix 1).
 *
 * The bar of an axle is a torsion bar along Y.  Its left arm turns about the
 * line through `pivot` parallel to Y (fixed in the body) by the angle theta
 * (right-handed about +Y); the arm's end `arm` is tied by an SS drop link to
 * `link`, a point of the wheel carrier or of the lower arm.  The right end
 * is the mirror.  The drop link keeps its design length, which fixes theta
 * exactly for every position of the corner:
 *
 *   A(theta) = pivot + Ry(theta) (arm - pivot),   |A(theta) - T| = |arm - link|
 *
 * (T the drop link's lower end), an equation a cos(theta) + b sin(theta) = c
 * solved in closed form on the branch through theta = 0 in the design
 * position.  The bar stores 1/2 kt (theta_L - theta_R)^2 (kt the bar's rate);
 * the paper's w_B is the linear form of it: with the arm's rate
 * g = d theta / d l (per unit of the corner's virtual-spring length change
 * r_H.S_H), the bar adds kt [g_L^2, -g_L g_R; -g_L g_R, g_R^2] to the
 * stiffness of the axle's two virtual springs (vehicle.h), and its force on
 * the body along r_H is f_b (r_b.S_H)/(r_H.S_H) = -kt (theta_L - theta_R) g_L
 * on the left, +kt (theta_L - theta_R) g_R on the right.
 *
 * Like the rest of the core: no printing, status codes and a message. */
#ifndef KS_ANTIROLL_H
#define KS_ANTIROLL_H

#include "suspension.h"

/* shear modulus of spring steel, N/mm^2 (79.3 GPa), for diameter + active_length */
#define ARB_STEEL_G 79300.0
/* the largest bar rate accepted, N m/deg */
#define ARB_MAX_RATE 1e5

/* Rate of a solid steel torsion bar, N m per degree of twist:
 * G pi d^4 / (32 L), d the diameter and L the active length in mm. */
double arb_rate_steel(double diameter, double active_length);
/* The bar's rate, N m/deg: its rate, or the steel bar's. */
double arb_rate(const struct susp_bar *b);
/* The same in N mm per radian (what the core computes with). */
double arb_kt(const struct susp_bar *b);

/* The drop link's lower end in the configuration st (placed by susp_place):
 * a carrier point, or a point of the lower arm. */
void arb_link_place(const struct corner *c, const struct corner_state *st, vec3 out);

/* The arm's angle theta (rad, about +Y, 0 in the design position) from the
 * drop link's length, exactly.  Fails, naming the drop link and the wheel
 * travel, when the link cannot reach the arm's circle.  Without a bar end,
 * theta = 0. */
enum ks_status arb_angle(const struct corner *c, const struct corner_state *st, double *theta,
		struct ks_err *err);

/* d theta / d l: the arm's turn per mm of the virtual spring's length change
 * (the body moving by S_H against the carrier), at the angle theta of st.
 * kin is the corner's kinematics in st.  0 without a bar end. */
double arb_gain(const struct corner *c, const struct corner_state *st, const struct corner_kin *kin,
		double theta);

/* The row b with b.T = d theta for a small twist T = [v; w] of the carrier,
 * body held (compliance.c): ray coordinates. */
void arb_carrier_row(const struct corner *c, const struct corner_state *st, double theta, screw6 out);

/* The drop link's force D (N) on its lower end's member at that end T
 * (placed), the bar's moment mb (N mm about +Y) on its arm at the angle
 * theta: along the link, D = (mb / (u.t)) u (u the link's unit vector from
 * T to the arm's end, t the end's velocity per unit turn), so that D.v_T
 * = mb b.T for every twist of the carrier (b of arb_carrier_row). */
void arb_link_force(const struct corner *c, const struct corner_state *st, double theta, double mb, vec3 T,
		vec3 D);

/* Design checks of a bar end: finite points, a rate > 0 (or a diameter and
 * an active length > 0), an arm with length normal to Y, a drop link of
 * non-zero length at least 5.7 deg off the arm's line (else it can hardly
 * turn the arm), a lower arm when the link sits on it.  Messages begin
 * "antiroll_bar". */
enum ks_status arb_validate(const struct corner *c, struct ks_err *err);

#endif
