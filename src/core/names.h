/* names.h - the model's own words: corners, axles and the targets a
 * command names (the axles, then the corners), with the index arithmetic
 * between them.  The command grammar (commands.c) takes its value sets
 * from these arrays; nothing else spells them. */
#ifndef KS_NAMES_H
#define KS_NAMES_H

enum { KS_FL, KS_FR, KS_RL, KS_RR, KS_NCORNERS };
enum { KS_FRONT, KS_REAR, KS_NAXLES };
extern const char *const ks_corner_names[KS_NCORNERS];  /* "FL" ... */
extern const char *const ks_axle_names[KS_NAXLES];      /* "front", "rear" */

/* what set, spring and select name: the axles, then the corners (index
 * 0 front, 1 rear, 2 + corner) */
#define KS_NTARGETS (KS_NAXLES + KS_NCORNERS)
extern const char *const ks_target_names[KS_NTARGETS];

/* a corner's axle, side (0 left, 1 right), and back */
static inline int ks_axle_of(int corner) { return corner / 2; }
static inline int ks_is_right(int corner) { return corner & 1; }
static inline int ks_corner_at(int axle, int right) { return 2 * axle + (right != 0); }
/* the target of an axle or a corner, and whether a target is an axle */
static inline int ks_target_of_axle(int axle) { return axle; }
static inline int ks_target_of_corner(int corner) { return KS_NAXLES + corner; }
static inline int ks_target_is_axle(int target) { return target < KS_NAXLES; }

/* The corners a target names (an axle: its left and right corner); their
 * count, 0 for an index that is no target. */
int ks_target_corners(int target, int corners[2]);
/* The first (left, for an axle) corner of a target. */
int ks_target_corner(int target);
/* "front corner FL": how messages name a corner */
const char *ks_corner_label(int corner);

/* the cornering's load models by name, in the order of enum load_model
 * (cornering.h): what model= takes */
#define KS_NLOAD_MODELS 2
extern const char *const ks_load_model_names[KS_NLOAD_MODELS]; /* "paper", "linkage" */

/* How the longitudinal tyre forces reach the car (vehicle.h struct
 * driveline): the driven axle(s) and where an axle's brakes sit. */
enum ks_drive { KS_DRIVE_REAR, KS_DRIVE_FRONT, KS_DRIVE_ALL, KS_NDRIVES };
extern const char *const ks_drive_names[KS_NDRIVES];  /* "rear", "front", "all" */
enum ks_brakes { KS_BRAKES_OUTBOARD, KS_BRAKES_INBOARD, KS_NBRAKES };
extern const char *const ks_brakes_names[KS_NBRAKES]; /* "outboard", "inboard" */

/* The parts of a corner beyond its hardpoints (man/guide/rollstiff.md,
 * man/guide/rockers.md) that set names after an axle or a corner, as
 * "front.tyre_rate" names a hardpoint: a rate (one number) or a point (three)
 * of the anti-roll bar's end, the rocker (its rod's, axis's and spring's two
 * points each), the axle's heave spring, or an axis of the universal joint
 * of the link that carries the spring.  "bushings" takes the link's body
 * joint after a dot ("RL.bushings.N7"): ks_part_find gives it in *key. */
enum ks_part {
	KS_PART_TYRE_RATE, KS_PART_BUSHING, KS_PART_BUSHINGS, KS_PART_BAR_RATE, KS_PART_HEAVE_RATE,
	KS_PART_BAR_PIVOT, KS_PART_BAR_ARM, KS_PART_BAR_LINK,
	KS_PART_ROCKER_ROD1, KS_PART_ROCKER_ROD2, KS_PART_ROCKER_AXIS1, KS_PART_ROCKER_AXIS2,
	KS_PART_ROCKER_SPRING1, KS_PART_ROCKER_SPRING2, KS_PART_HEAVE_LEFT, KS_PART_HEAVE_RIGHT,
	KS_PART_UJOINT_CHASSIS, KS_PART_UJOINT_LINK, KS_NPARTS
};
extern const char *const ks_part_names[KS_NPARTS]; /* "tyre_rate", ..., "antiroll_bar.link" */
/* The part a name is (key: after "bushings.", else NULL), or -1. */
int ks_part_find(const char *name, const char **key);
/* How many numbers a part takes: 1 (a rate) or 3 (a point), and their unit. */
static inline int ks_part_values(int part) { return part >= KS_PART_BAR_PIVOT ? 3 : 1; }
const char *ks_part_unit(int part);

#endif
