/* suspension.h - one corner: a 1-DOF parallel mechanism between the wheel
 * carrier (taken as ground) and the body (paper eqs. 13-25).
 *
 * Names from the paper: S_H is the instantaneous twist of the body with
 * respect to the wheel (reciprocal to the five constraint wrenches), r_s the
 * unit line of the strut (N1 -> N3), r_H the vertical unit line through the
 * contact point P, K = ks ((r_s.S_H)/(r_H.S_H))^2 the virtual spring. */
#ifndef KS_SUSPENSION_H
#define KS_SUSPENSION_H

#include "screw.h"
#include "status.h"

enum susp_kind { SUSP_DOUBLE_WISHBONE, SUSP_MULTILINK, SUSP_NKINDS };

#define SUSP_MAXPTS 13 /* the contact point and up to 12 joints */
#define SUSP_CONTACT 0 /* pt[0] is the contact point P (on the carrier) */

struct susp_layout {
	const char *name;                 /* vehicle-file constructor: "double_wishbone" */
	const char *title;                /* "double wishbone" */
	int npts;                         /* including the contact point */
	const char *pt[SUSP_MAXPTS];      /* paper names: "contact", "N1", ... */
	const char *alias[SUSP_MAXPTS];   /* descriptive aliases */
	unsigned char on_body[SUSP_MAXPTS];
	unsigned char link[5][2];         /* the five constraint lines: carrier, body point */
	unsigned char strut[2];           /* N1 (carrier), N3 (body) */
	int naxes;                        /* R-joint axes that need two distinct points */
	unsigned char axis[2][2];
};

const struct susp_layout *susp_layout(enum susp_kind kind);
/* Index of a hardpoint by paper name or alias (case-sensitive), or -1. */
int susp_point_index(enum susp_kind kind, const char *name);

/* A corner in its design position, vehicle coordinates (mm, N/mm). */
struct corner {
	enum susp_kind kind;
	vec3 pt[SUSP_MAXPTS];
	double ks;        /* strut spring rate */
	int spring_off;   /* 1: the spring carries no load (rate 0) */
};

double corner_rate(const struct corner *c); /* ks, or 0 when off */
void   corner_mirror(const struct corner *c, struct corner *out); /* y -> -y */

/* Hardpoints placed in one configuration: carrier points by the carrier's
 * pose, body points by the body's. */
struct corner_state {
	vec3 pt[SUSP_MAXPTS];
};
void susp_place(const struct corner *c, const struct pose *body, const struct pose *carrier,
		struct corner_state *out);

struct corner_kin {
	screw6 wrench[5];  /* constraint wrenches s1..s5, unit lines */
	int rank;          /* of the five wrenches; 5 for a sound linkage */
	double sv[5];      /* their singular values (moments scaled by 1/1000 mm) */
	screw6 S_H;        /* instantaneous twist, |w| = 1, r_H.S_H > 0 */
	screw6 r_s;        /* strut line through N1 along N1 -> N3 */
	screw6 r_H;        /* [0 0 1; Py -Px 0] */
	double ratio;      /* motion ratio (r_s.S_H)/(r_H.S_H) */
	double K;          /* virtual spring, eq. 25 */
	double strut_length;
};

/* Screw quantities of a corner in the configuration st.  Fails (naming the
 * links) when the constraint wrenches have rank below five or when the
 * wheel cannot move vertically (r_H.S_H = 0). */
enum ks_status susp_kinematics(const struct corner *c, const struct corner_state *st,
		struct corner_kin *out, struct ks_err *err);

/* Limits of the input: coordinates within +-SUSP_MAX_COORD mm, spring
 * rates up to SUSP_MAX_RATE N/mm. */
#define SUSP_MAX_COORD 1e6
#define SUSP_MAX_RATE 1e6

/* Design-position checks: finite coordinates within the limits, distinct
 * joint points, a strut of non-zero length, rank five.  Messages name the
 * hardpoints. */
enum ks_status susp_validate(const struct corner *c, struct ks_err *err);

/* Exact position kinematics: for the body pose, find the carrier pose that
 * keeps the five link lengths of the design and puts P on z = 0 (Newton on
 * the closure equations).  *carrier is the starting guess and the answer;
 * it is left unchanged on failure. */
enum ks_status susp_close(const struct corner *c, const struct pose *body, struct pose *carrier,
		struct ks_err *err);

#endif
