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

#endif
