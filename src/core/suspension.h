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
 * name the built-in rows: double wishbone and multi-link (paper Tables 2, 3),
 * MacPherson strut (man/guide/macpherson.md), trailing and semi-trailing
 * arm, three-link (man/guide/trailing-arms.md).  susp_nkinds() counts them
 * all. */
enum susp_kind {
	SUSP_DOUBLE_WISHBONE, SUSP_MULTILINK, SUSP_MACPHERSON, SUSP_TRAILING_ARM, SUSP_SEMI_TRAILING_ARM,
	SUSP_THREE_LINK
};

#define SUSP_MAXPTS 16  /* the contact point, the joints and the wheel's points */
#define SUSP_CONTACT 0  /* pt[0] is the contact point P (on the carrier) */
#define SUSP_NWRENCH 5  /* constraint wrenches of a 1-DOF corner */
#define SUSP_MAXCHAINS 5
#define SUSP_NOPOINT 0xff
/* Moments are scaled by 1/SUSP_SCALE_L (mm) before an SVD or a solve so
 * that forces and moments weigh alike. */
#define SUSP_SCALE_L 1000.0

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
 *                offset from the carrier's axis line, normal to it.
 * The joints a carrier may have to the body itself, at body points (their
 * carrier's copies are the design points carried by the carrier's pose):
 *   CHAIN_SPHERICAL a ball joint a.  Three wrenches, the forces along X, Y, Z
 *                through the carrier's copy of a; residuals: the body's a
 *                minus the carrier's, along X, Y, Z.
 *   CHAIN_REVOLUTE a revolute about the body axis a -> b.  Five wrenches: the
 *                three forces through a (as a spherical) and two couples
 *                normal to the axis, (b - a) x p for the two unit normals p of
 *                the body's axis, scaled to SUSP_SCALE_L N mm (a couple of one
 *                N m weighs as a force of one N); residuals: a's offset (3)
 *                and the offset of b relative to a normal to the axis (2),
 *                p.((b - a)_body - (b - a)_carrier), whose rate is the
 *                couple's. */
enum chain_kind { CHAIN_ROD, CHAIN_ARM, CHAIN_SLIDER, CHAIN_SPHERICAL, CHAIN_REVOLUTE, CHAIN_NKINDS };

struct susp_chain {
	enum chain_kind kind;
	unsigned char a, b, c; /* point indices; c for an arm only */
};

/* how many wrenches a chain gives (1, 2, 3 or 5) */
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
	int lower_arm;                    /* the arm that may carry a drop link, or the spring
	                                   * unless the strut is a chain (then it acts along
	                                   * the strut, N1 on the carrier); -1: none */
	int axis_y;                       /* 1: the revolute chain's axis must be parallel to Y
	                                   * (a trailing arm; within SUSP_AXIS_Y_TOL) */
};
#define SUSP_AXIS_Y_TOL 0.5 /* deg */

int susp_nkinds(void);
/* the row of a type, or NULL */
const struct susp_layout *susp_layout(enum susp_kind kind);
/* the type whose constructor is name ("double_wishbone"), or -1 */
int susp_kind_named(const char *name);
/* Index of a hardpoint by paper name or alias (case-sensitive), or -1. */
int susp_point_index(enum susp_kind kind, const char *name);
/* Every word that names a hardpoint of L, paper names and aliases, into
 * out; their count (what a slip of a name is a slip of). */
int susp_point_words(const struct susp_layout *L, const char *out[2 * SUSP_MAXPTS]);
/* The k-th constraint wrench's name ("N4-N51", "strut N1-N3 at N3"). */
void susp_wrench_name(const struct susp_layout *L, int k, char *buf, size_t n);
/* The links of the chains as pairs of points (carrier, body): a rod's, an
 * arm's two (ball joint to each pivot); a slider has none (it is the
 * strut), nor has a joint (spherical, revolute: no two-force link).
 * Returns their count, at most SUSP_NWRENCH. */
int susp_links(const struct susp_layout *L, unsigned char link[SUSP_NWRENCH][2]);
/* The chain and its wrench index of the k-th constraint wrench. */
const struct susp_chain *susp_wrench_chain(const struct susp_layout *L, int k, int *sub);

/* Where the strut's lower joint N1 sits: on the wheel carrier (the paper's
 * model), on the lower arm, which turns about its pivot axis, or on one of
 * the corner's rods held to the body by a universal joint (ulink.h). */
enum spring_mount { SPRING_ON_CARRIER, SPRING_ON_LOWER_ARM, SPRING_ON_LINK, SPRING_NMOUNTS };
extern const char *const susp_spring_mounts[SPRING_NMOUNTS]; /* "carrier", "lower_arm", "link" */

/* The link that carries N1 with spring_on = link (ulink.h): the rod chain
 * `chain`, on a universal joint at its body point whose axes are `chassis`
 * (fixed in the body) and `link` (fixed in the link), design position. */
struct susp_ulink {
	int chain;
	vec3 chassis, link;
};

#define SUSP_TYRE_RADIUS 300.0 /* mm: the tyre radius when a file gives none */

/* One end of an axle's anti-roll bar (man/guide/rollstiff.md), as its corner gives it: a
 * torsion bar along Y, its arm turning about the line through `pivot`
 * parallel to Y (a body point), the arm's end `arm` tied by an SS drop link
 * to `link`, a point of the wheel carrier or of the lower arm.  Both ends of
 * an axle give the bar's rate, either as `rate` or as a steel bar's
 * diameter and active length (antiroll.h). */
struct susp_bar {
	int on;                   /* 1: this corner has a bar end */
	vec3 pivot, arm, link;    /* mm, design position */
	enum spring_mount link_on; /* the drop link's lower end: on the carrier or the lower arm */
	int link_rocker;          /* 1: the drop link's lower end is a point of the corner's rocker (link_on
	                           * "rocker"): it turns with the rocker about the rocker's axis */
	double rate;              /* N m per degree of twist; 0 when given by diameter + active_length */
	double diameter, active_length; /* mm: a solid steel bar; 0 when given by rate */
};

/* A spring that acts through a rocker (man/guide/rockers.md): a rod (push or
 * pull) from a point of a member of the corner to a point of a rocker that
 * turns about a body axis, and the spring from another point of the rocker
 * to a body point.  With a rocker the corner's strut N1-N3 is not the
 * spring (rocker.h). */
enum rocker_member { ROCKER_ON_LOWER_ARM, ROCKER_ON_UPPER_ARM, ROCKER_ON_CARRIER, ROCKER_NMEMBERS };
extern const char *const rocker_members[ROCKER_NMEMBERS]; /* "lower_arm", "upper_arm", "carrier" */
struct susp_rocker {
	int on;                    /* 1: the spring acts through this rocker */
	enum rocker_member rod_on; /* the member the rod's first point is on */
	vec3 rod[2];               /* mm, design: the member's point, the rocker's point */
	vec3 axis[2];              /* two body points A, B: the rocker turns about A -> B */
	vec3 spring[2];            /* the rocker's point, the body point */
};

/* An axle's heave (third) spring (man/guide/rockers.md): a spring from a
 * point of the left corner's rocker to a point of the right corner's, its
 * free length its design length.  The axle's two corners hold it as the
 * file gives it (not mirrored: it is the axle's). */
struct susp_heave {
	int on;      /* 1: the axle has a heave spring */
	double rate; /* N/mm */
	vec3 left, right; /* mm, design: its point on the left rocker, on the right rocker */
};

/* A corner in its design position, vehicle coordinates (mm, N/mm). */
struct corner {
	enum susp_kind kind;
	vec3 pt[SUSP_MAXPTS];
	unsigned given;   /* bit i: the file gave optional point i (else a default is placed) */
	double ks;        /* strut spring rate */
	int spring_off;   /* 1: the spring carries no load (rate 0) */
	enum spring_mount spring_on;
	double tyre_radius; /* mm; 0: not given for this corner */
	/* beyond the paper (man/guide/rollstiff.md): the elastic parts of a real corner */
	double tyre_rate;   /* N/mm, vertical, in series with the suspension; 0: a rigid tyre (the paper) */
	double bushing[SUSP_NWRENCH]; /* N/mm along each constraint line (compliance.h); 0: not given */
	int bushing_each;   /* 1: given link by link (bushings = {...}), 0: one rate for all (bushing = ...) */
	struct susp_bar bar; /* this corner's end of its axle's anti-roll bar (antiroll.h) */
	struct susp_rocker rocker; /* the spring through a rocker (rocker.h); rocker.on 0: none */
	struct susp_heave heave;   /* the axle's heave spring between its two rockers; heave.on 0: none */
	struct susp_ulink ulink;   /* the link N1 sits on with spring_on = link (ulink.h) */
	double rack;      /* mm, + left: the steering rack's travel.  The tie rod's
	                   * body joint (N7) sits rack mm along the body's +Y from
	                   * its design point; the tie rod keeps its design length.
	                   * A position, not a hardpoint: 0 in the design position,
	                   * the same on both corners of an axle (susp_mirror keeps
	                   * it), set by steer_set (steering.h). */
};

double susp_rate(const struct corner *c); /* ks, or 0 when off */
/* y -> -y: the right corner from the left (the rack stays: it is the axle's) */
void   susp_mirror(const struct corner *c, struct corner *out);
/* 1 if a and b are of one type and have its points to the bit */
int    susp_corner_same_points(const struct corner *a, const struct corner *b);
/* 1 if a and b are the same corner to the bit: every field a vehicle file
 * holds (type, the layout's points, spring, tyre, bushings, bar, rack) */
int    susp_corner_equal(const struct corner *a, const struct corner *b);
/* Place the optional points a corner does not give: the wheel centre W the
 * contact point raised by the tyre radius R (the corner's, else
 * vehicle_radius, else SUSP_TYRE_RADIUS), the spindle S 100 mm inboard of
 * W along Y.  (A given W gives the radius: susp_tyre_radius.) */
void   susp_wheel_defaults(struct corner *c, double vehicle_radius);
/* The tyre radius of a corner: W_z - P_z in the design position. */
double susp_tyre_radius(const struct corner *c);

/* A rocker in a configuration (rocker.h) */
struct rocker_pos {
	double angle;          /* rad, right-hand about A -> B */
	int turned;            /* 1: ca, sa hold cos(angle), sin(angle), by which its other points turn (rocker_pos_turn) */
	double ca, sa;
	double spring_length;  /* mm, Q - N */
	vec3 M, R, Q, N, A, e; /* placed: the member's and the rocker's rod ends, the spring's ends, A, the unit axis */
	vec3 eb;               /* the unit axis in the body's frame (the design's) */
};

/* Hardpoints placed in one configuration: carrier points by the carrier's
 * pose, body points by the body's (the tie rod's body joint offset by the
 * rack), a strut joint on the lower arm by the arm's turn; and the rocker,
 * closed once here for everything that reads it in this configuration (the
 * spring's length and rate, the bar's drop link, the heave spring). */
struct corner_state {
	vec3 pt[SUSP_MAXPTS];
	struct pose body, carrier;
	int rocker_ok;            /* 1: rocker placed; -1: the rod cannot reach the rocker here; 0: no rocker, or
	                           * not placed (susp_rocker closes it then) */
	struct rocker_pos rocker;
};
void susp_place(const struct corner *c, const struct pose *body, const struct pose *carrier,
		struct corner_state *out);

struct corner_kin {
	screw6 wrench[SUSP_NWRENCH]; /* constraint wrenches s1..s5, unit lines */
	int rank;          /* of the five wrenches (the SVD's rank): 5 for a sound linkage */
	screw6 S_H;        /* instantaneous twist, |w| = 1, r_H.S_H > 0 */
	screw6 r_s;        /* strut line through N1 along N1 -> N3 */
	screw6 r_H;        /* [0 0 1; Py -Px 0], P the contact point (enum susp_contact) */
	double ratio;      /* motion ratio (r_s.S_H)/(r_H.S_H) */
	double K;          /* virtual spring, eq. 25 */
	double strut_length;
	double strut_rate; /* the strut's rate of lengthening under S_H (r_s.S_H on the carrier) */
	/* with a rocker (rocker.h) strut_length and strut_rate are the spring's, which acts through the rocker,
	 * and r_s stays the line N1-N3 */
	double rocker_angle; /* rad, right-hand about the rocker's axis A -> B from the design; 0 without a rocker */
	double rocker_rate;  /* rad per mm the wheel rises at P (+ the rocker turns right-hand about A -> B) */
	double rocker_turn;  /* the rocker's turn under S_H, rad (susp_rocker's), for what else rides on it */
};

/* The wheel in a configuration (man/guide/geometry.md): the centre W, the
 * spin axis a (unit, spindle -> W, outboard) and the contact point P.
 *
 * The wheel circle is the circle of radius R = susp_tyre_radius (W_z - P_z
 * of the design) about W normal to a; its lowest point is W + R d, d the
 * unit vector normal to a with the most negative z.  In the design position
 * the wheel stands on the file's contact point P0, the paper's; that is the
 * circle's lowest point only when a is level and W lies straight above P0
 * (with W above P0 and a camber g, the circle reaches down to R (1 - cos g)
 * above P0, R sin g beside it).  In any position P is P0 moved as the
 * lowest point moves:
 *
 *     P = P0 + (lowest point here - lowest point of the design),
 *
 * the design's offset P0 - lowest point kept in the ground's frame (the
 * frame of st): the tyre's patch stays where the file puts it beside the
 * circle, on the road, as the wheel travels, steers and turns.  So P is P0
 * to the bit in the design position, and the lowest point itself when the
 * offset is 0 (a level spin axis, W straight above P0: the defaults, the
 * paper's vehicle).  Its height moves as the lowest point's, whose rate is
 * susp_hold_row's HOLD_WHEEL_CIRCLE.  Returns 0, or -1 when the spin axis is
 * vertical (the circle has no lowest point; W - R z is taken for it). */
int susp_wheel(const struct corner *c, const struct corner_state *st, vec3 W, vec3 a, vec3 P);

/* N1's place in st for a point q of its member (design position): the
 * carrier's, the lower arm's or the link's (spring_on), and its velocity
 * under the twist S of the body relative to the carrier (carrier held).
 * 0, or -1 when a link's joint cannot hold it (ulink.h). */
int susp_strut_point(const struct corner *c, const vec3 q, const struct corner_state *st, vec3 out);
int susp_strut_point_velocity(const struct corner *c, const vec3 q_now, const struct corner_state *st,
		const screw6 S, vec3 out);

/* The strut's length in a configuration (N1 on the carrier, the arm or a link). */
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

/* A spring through a rocker (rocker.h): the arm chain the rod sits on for
 * the member m (lower_arm, upper_arm: the layout's other arm), -1 on the
 * carrier, -2 when the type has no such member. */
int susp_rocker_chain(enum susp_kind kind, enum rocker_member m);
/* The corner's rocker in st (*out; rocker.h: as susp_place closed it), and with T not NULL its turn
 * and the spring's lengthening rate under T (the body's twist relative to
 * the carrier, as S_H).  0; -1 when the rod cannot reach the rocker there;
 * -2 when the rod is normal to its rocker point's path (the rocker locks). */
int susp_rocker(const struct corner *c, const struct corner_state *st, const screw6 T, struct rocker_pos *out,
		double *turn, double *spring_rate);
/* The point r_H passes through: where the wheel stands on the ground.
 *   CONTACT_CARRIER  the contact point pt[0], a point of the carrier: the
 *                    paper's model, in the design position and in the
 *                    positions whose closures hold that point on the ground
 *                    (HOLD_CONTACT: cornering)
 *   CONTACT_WHEEL    the wheel's contact point P of susp_wheel in any
 *                    position: where the wheel travels or steers (the body
 *                    held, the wheel's height prescribed: travel, steering,
 *                    a steered wheel at rest).
 * Both are the file's contact point in the design position, to the bit, so
 * that every command gives the design position one K.  Either way r_H.S_H
 * is the vertical speed of the carrier's point at P, and the motion ratio
 * (r_s.S_H)/(r_H.S_H) the strut's change per mm the wheel rises there: the
 * virtual work of a vertical load at P, the road's on the tyre. */
enum susp_contact { CONTACT_CARRIER, CONTACT_WHEEL, CONTACT_NKINDS };
/* susp_kinematics with r_H through the contact point `contact`. */
enum ks_status susp_kinematics_at(const struct corner *c, const struct corner_state *st, enum susp_contact contact,
		struct corner_kin *out, struct ks_err *err);
/* The five constraint wrenches alone (unit lines, as in susp_kinematics,
 * without the SVD).  Fails, naming the link, for a chain of zero length. */
enum ks_status susp_wrenches(const struct corner *c, const struct corner_state *st, screw6 out[SUSP_NWRENCH],
		struct ks_err *err);
/* The same from a known non-zero twist T reciprocal to the five wrenches
 * (a closure's or a small solve's: susp_path_twist): no SVD, the rank taken
 * as 5; S_H is T normalised and signed, r_H through `contact`. */
enum ks_status susp_kinematics_twist(const struct corner *c, const struct corner_state *st, const screw6 T,
		enum susp_contact contact, struct corner_kin *out, struct ks_err *err);

/* A kingpin axis more than this far from the vertical is refused: nearly
 * parallel to the ground, it meets the ground far from the wheel and scrub
 * and trail lose their meaning (susp_validate for the joints of the design,
 * geometry.h in any position). */
#define SUSP_KINGPIN_MAX_TILT 80.0 /* deg */
/* The singular values of the five constraint wrenches of k (moments scaled
 * by 1/1000 mm), largest first, on request: susp_kinematics decides the
 * rank without them when they are far from the threshold.  Returns their
 * rank, or -1 if LAPACK failed. */
int susp_wrench_sv(const struct corner_kin *k, double sv[SUSP_NWRENCH]);

/* Limits of the input: coordinates within +-SUSP_MAX_COORD mm, spring
 * rates up to SUSP_MAX_RATE N/mm. */
#define SUSP_MAX_COORD 1e6
#define SUSP_MAX_RATE 1e6

/* The one check of a rate a vehicle gives (a tyre's, a bushing's, a bar's;
 * the vehicle file's and set's): finite, > 0 and at most max, else
 * KS_EINPUT with "NAME: VALUE UNIT is not a rate > 0 up to MAX UNIT". */
enum ks_status susp_rate_check(const char *name, double value, const char *unit, double max, struct ks_err *err);

/* Design-position checks: finite coordinates within the limits, distinct
 * joint points, a strut of non-zero length, the wheel's spin axis, a
 * kingpin through joints within SUSP_KINGPIN_MAX_TILT of the vertical, rank
 * five (at rest: a steered corner must close).  Messages name the
 * hardpoints. */
enum ks_status susp_validate(const struct corner *c, struct ks_err *err);

/* Exact position kinematics: for the body pose, find the carrier pose that
 * keeps the five link lengths of the design and puts P on z = 0 (Newton on
 * the closure equations).  *carrier is the starting guess and the answer;
 * it is left unchanged on failure. */
enum ks_status susp_close(const struct corner *c, const struct pose *body, struct pose *carrier,
		struct ks_err *err);

/* susp_close with the ground at height ground_z (a tyre deflected by
 * -ground_z): closure is the same for the body raised by -ground_z, so this
 * closes that and lowers the carrier back.  *carrier as for susp_close. */
enum ks_status susp_close_ground(const struct corner *c, const struct pose *body, double ground_z,
		struct pose *carrier, struct ks_err *err);
/* What fixes the corner's one degree of freedom in an exact closure: one
 * height held at a given value. */
enum susp_hold {
	HOLD_CONTACT,      /* z of the paper's contact point pt[0], a point of the carrier (man/guide/cornering.md) */
	HOLD_WHEEL_CENTRE, /* the wheel centre's height relative to the body: (body^-1 W)_z (travel) */
	HOLD_WHEEL_CIRCLE, /* z of the wheel's contact point P (susp_wheel), which moves as the lowest point of the wheel
	                    * circle moves (steering) */
	HOLD_NKINDS
};
/* The held height in the configuration st, and its rate under a small twist
 * T = [v; w] of the carrier (body held): d(height) = row . T. */
double susp_hold_height(const struct corner *c, const struct corner_state *st, enum susp_hold hold);
void   susp_hold_row(const struct corner *c, const struct corner_state *st, enum susp_hold hold, screw6 row);
/* susp_close with the height `hold` at `height` instead of P on z = 0
 * (susp_close is HOLD_CONTACT at 0).  A failure names the link that cannot
 * reach or the height; *carrier is left unchanged. */
/* One damped Newton step of a carrier's closure: J t = r solved (6x6,
 * row-major; r overwritten), the twist t (rotation, then translation with
 * moments scaled by SUSP_SCALE_L) applied to *cp, at most 0.2 rad and
 * 200 mm at a time.  -1 (cp untouched) when J is singular. */
int susp_newton_step(const double *J, double *r, struct pose *cp);
enum ks_status susp_close_held(const struct corner *c, const struct pose *body, enum susp_hold hold,
		double height, struct pose *carrier, struct ks_err *err);
/* The five constraint wrenches in the configuration st (unit lines, ray
 * coordinates); 0, or -1 when a link has zero length. */
int susp_constraint_wrenches(const struct corner *c, const struct corner_state *st, screw6 w[SUSP_NWRENCH]);

/* ---- closures along a path (suspension_path.c) ----------------------------
 * A path moves a corner's rack travel and its held height together; the
 * carrier follows it by closures SUSP_PATH_STEP mm (of either) apart, each
 * predicted along the path's twist.  Where the path leaves the linkage's
 * reach, a bisection finds the end of the reach and the link that locks
 * the linkage there (the constraint that weighs most in the dependency of
 * the closure's rows, the smallest singular vector of its Jacobian). */
#define SUSP_PATH_STEP 2.0 /* mm */

/* The carrier's twist relative to the body (body held) in st that changes
 * the rack travel at d_rack and the held height `hold` at d_height (mm per
 * unit) and keeps the links: the first-order motion along a path.  0, or
 * -1 when the linkage is singular there. */
int susp_path_twist(const struct corner *c, const struct corner_state *st, enum susp_hold hold, double d_rack,
		double d_height, screw6 T);

/* Follow the path from c (its rack travel, *carrier closed at some height
 * of `hold`) to the rack travel `rack` and the held height `height`, the
 * body held at `body`.  On success *carrier is the end's pose and *reached
 * 1.  A path beyond the reach fails (KS_ECLOSE), *carrier unchanged,
 * *reached the fraction of the path that closes and err "the reach ends
 * there: link N8-N91 locks the linkage". */
enum ks_status susp_follow(const struct corner *c, const struct pose *body, enum susp_hold hold, double rack,
		double height, struct pose *carrier, double *reached, struct ks_err *err);

/* The carrier's pose at rest, the body in its design pose: the identity for
 * a corner that is not steered; with a rack travel, the closure that holds
 * the wheel's contact point (susp_wheel) at its design height (the body and
 * the road hold the wheel, as on a K&C rig), followed from the design
 * position.  A rack beyond the linkage's reach fails naming the rack
 * travel where the reach ends and the link. */
enum ks_status susp_rest(const struct corner *c, struct pose *carrier, struct ks_err *err);
/* Where the wheel at rest stands: a steered one on its contact point of
 * susp_wheel, which the road holds (CONTACT_WHEEL), else on the contact
 * point of the design (CONTACT_CARRIER, the same point). */
enum susp_contact susp_rest_contact(const struct corner *c);

#endif
