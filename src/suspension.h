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

/* The corner types are the rows of the layout table (suspension.c); these
 * name the built-in rows.  susp_nkinds() counts them all. */
enum susp_kind { SUSP_DOUBLE_WISHBONE, SUSP_MULTILINK };

#define SUSP_MAXPTS 16  /* the contact point, the joints and the wheel's points */
#define SUSP_CONTACT 0  /* pt[0] is the contact point P (on the carrier) */
#define SUSP_NWRENCH 5  /* constraint wrenches of a 1-DOF corner */
#define SUSP_MAXCHAINS 5
#define SUSP_NOPOINT 0xff

/* The chains that hold a wheel carrier to the body, as kinds of
 * constraint.  Each gives its constraint wrenches (unit lines, ray
 * coordinates) in a configuration, and as many closure residuals e with
 * de = -w.T for a small displacement twist T of the carrier (body held):
 * the closure's Jacobian rows are the wrenches themselves.
 *   CHAIN_ROD    an SS link: carrier point a, body point b.  One wrench, the
 *                line a -> b; residual |a - b| - L.
 *   CHAIN_ARM    an RS arm: ball joint a on the carrier, revolute axis
 *                through the body points b and c.  Two wrenches, the lines
 *                a -> b and a -> c (their span is the plane that holds the
 *                axis); residuals as for two rods a-b, a-c.
 *   CHAIN_SLIDER a strut whose tube is fixed to the carrier through its
 *                lower point a, its rod ending in a spherical joint b on the
 *                body (a top mount).  Two wrenches: forces through b normal
 *                to the axis a -> b; residuals: the two components of b's
 *                offset from the carrier's axis line, normal to it. */
enum chain_kind { CHAIN_ROD, CHAIN_ARM, CHAIN_SLIDER, CHAIN_NKINDS };

struct susp_chain {
	enum chain_kind kind;
	unsigned char a, b, c; /* point indices; c for an arm only */
};

/* how many wrenches a chain gives (1 or 2) */
int susp_chain_nwrenches(enum chain_kind kind);

/* A corner type: a table row (suspension.c).  Adding a type is adding a
 * row: its points, which lie on the body, its chains and its strut. */
struct susp_layout {
	const char *name;                 /* vehicle-file constructor: "double_wishbone" */
	const char *title;                /* "double wishbone" */
	int npts;                         /* including the contact point */
	const char *pt[SUSP_MAXPTS];      /* paper names: "contact", "N1", ... */
	const char *alias[SUSP_MAXPTS];   /* descriptive aliases */
	unsigned char on_body[SUSP_MAXPTS];
	unsigned char optional[SUSP_MAXPTS]; /* a file may leave it out: a default is placed */
	unsigned char wheel_center, spindle; /* the wheel's points W and S (optional) */
	int nchains;                      /* their wrenches add up to five */
	struct susp_chain chain[SUSP_MAXCHAINS];
	unsigned char strut[2];           /* N1 (carrier), N3 (body): the spring's line */
	int strut_chain;                  /* the chain the strut is (its joints move S_H), or -1 */
	unsigned char kingpin[2];         /* the steering axis: lower, upper joint (SUSP_NOPOINT: none) */
	int tie_rod;                      /* the chain that steers (a rod), or -1 */
	int lower_arm;                    /* the arm that may carry a spring or a drop link, or -1 */
};

int susp_nkinds(void);
/* the row of a type, or NULL */
const struct susp_layout *susp_layout(enum susp_kind kind);
/* the type whose constructor is name ("double_wishbone"), or -1 */
int susp_kind_named(const char *name);
/* Index of a hardpoint by paper name or alias (case-sensitive), or -1. */
int susp_point_index(enum susp_kind kind, const char *name);
/* The k-th constraint wrench's name ("N4-N51", "strut N1-N3 at N3"). */
void susp_wrench_name(const struct susp_layout *L, int k, char *buf, size_t n);
/* The links of the chains as pairs of points (carrier, body): a rod's, an
 * arm's two (ball joint to each pivot); a slider has none (it is the
 * strut).  Returns their count, at most SUSP_NWRENCH. */
int susp_links(const struct susp_layout *L, unsigned char link[SUSP_NWRENCH][2]);
/* The chain and its wrench index of the k-th constraint wrench. */
const struct susp_chain *susp_wrench_chain(const struct susp_layout *L, int k, int *sub);

/* Where the strut's lower joint N1 sits: on the wheel carrier (the paper's
 * model) or on the lower arm, which turns about its pivot axis. */
enum spring_mount { SPRING_ON_CARRIER, SPRING_ON_LOWER_ARM, SPRING_NMOUNTS };
extern const char *const susp_spring_mounts[SPRING_NMOUNTS]; /* "carrier", "lower_arm" */

#define SUSP_TYRE_RADIUS 300.0 /* mm: the tyre radius when a file gives none */

/* A corner in its design position, vehicle coordinates (mm, N/mm). */
struct corner {
	enum susp_kind kind;
	vec3 pt[SUSP_MAXPTS];
	unsigned given;   /* bit i: the file gave optional point i (else a default is placed) */
	double ks;        /* strut spring rate */
	int spring_off;   /* 1: the spring carries no load (rate 0) */
	enum spring_mount spring_on;
	double tyre_radius; /* mm; 0: not given for this corner */
};

double susp_rate(const struct corner *c); /* ks, or 0 when off */
void   susp_mirror(const struct corner *c, struct corner *out); /* y -> -y */
/* Place the optional points a corner does not give: the wheel centre W the
 * contact point raised by the tyre radius R (the corner's, else
 * vehicle_radius, else SUSP_TYRE_RADIUS), the spindle S 100 mm inboard of
 * W along Y.  (A given W gives the radius: susp_tyre_radius.) */
void   susp_wheel_defaults(struct corner *c, double vehicle_radius);
/* The tyre radius of a corner: W_z - P_z in the design position. */
double susp_tyre_radius(const struct corner *c);

/* Hardpoints placed in one configuration: carrier points by the carrier's
 * pose, body points by the body's, a strut joint on the lower arm by the
 * arm's turn. */
struct corner_state {
	vec3 pt[SUSP_MAXPTS];
	struct pose body, carrier;
};
void susp_place(const struct corner *c, const struct pose *body, const struct pose *carrier,
		struct corner_state *out);

struct corner_kin {
	screw6 wrench[SUSP_NWRENCH]; /* constraint wrenches s1..s5, unit lines */
	int rank;          /* of the five wrenches (the SVD's rank): 5 for a sound linkage */
	screw6 S_H;        /* instantaneous twist, |w| = 1, r_H.S_H > 0 */
	screw6 r_s;        /* strut line through N1 along N1 -> N3 */
	screw6 r_H;        /* [0 0 1; Py -Px 0] */
	double ratio;      /* motion ratio (r_s.S_H)/(r_H.S_H) */
	double K;          /* virtual spring, eq. 25 */
	double strut_length;
	double strut_rate; /* the strut's rate of lengthening under S_H (r_s.S_H on the carrier) */
};

/* The strut's length in a configuration (N1 on the carrier or on the arm). */
double susp_strut_length(const struct corner *c, const struct pose *body, const struct pose *carrier);

/* Screw quantities of a corner in the configuration st.  Fails (naming the
 * links) when the constraint wrenches have rank below five or when the
 * wheel cannot move vertically (r_H.S_H = 0). */
/* Points of an arm (an arm chain: ball joint a, pivots b, c on the body).
 * The arm turns about its pivot axis so that its ball joint stays with the
 * carrier.  susp_arm_place: where the arm's point q (design position) is in
 * the configuration st (placed with the body pose `body`).  susp_arm_velocity:
 * the velocity of the arm's point q_now (placed) when the body moves by the
 * twist S (carrier held, as S_H): v + w x q plus the arm's turn relative to
 * the body, whose rate keeps the ball joint still.  Both need the ball
 * joint placed in st. */
void susp_arm_place(const struct corner *c, int chain, const vec3 q, const struct corner_state *st, vec3 out);
void susp_arm_velocity(const struct corner *c, int chain, const vec3 q_now, const struct corner_state *st,
		const screw6 S, vec3 out);

enum ks_status susp_kinematics(const struct corner *c, const struct corner_state *st,
		struct corner_kin *out, struct ks_err *err);
/* The singular values of the five constraint wrenches of k (moments scaled
 * by 1/1000 mm), largest first, on request: susp_kinematics decides the
 * rank without them when they are far from the threshold.  Returns their
 * rank, or -1 if LAPACK failed. */
int susp_wrench_sv(const struct corner_kin *k, double sv[SUSP_NWRENCH]);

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
