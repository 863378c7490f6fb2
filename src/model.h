/* model.h - the live model: the vehicle being worked on, with undo and
 * redo of every change.  A change is validated before it is taken, so a
 * refused change leaves the model exactly as it was. */
#ifndef KS_MODEL_H
#define KS_MODEL_H

#include "vehicle.h"

struct model_snapshot {
	struct vehicle veh;
	char path[1024];       /* the file the vehicle came from */
	char what[128];        /* what the change did, for messages */
};

/* The history (undo and redo together) holds at most this many bytes of
 * steps, MODEL_HISTORY_STEPS of them; a change beyond drops the oldest
 * quarter, and says so (model.dropped). */
#define MODEL_HISTORY_BYTES (16u << 20)
#define MODEL_HISTORY_STEPS ((int)(MODEL_HISTORY_BYTES / sizeof(struct model_snapshot)))

struct model {
	struct vehicle veh;
	int loaded;
	char path[1024];       /* the file it came from or was saved to */
	struct model_snapshot *undo, *redo;
	int nundo, nredo, capundo, capredo;
	int dropped;           /* the oldest steps the last change dropped, or 0 */
};

void model_init(struct model *m);
void model_free(struct model *m);
/* Replace the vehicle by next after checking it (undoable: the history
 * full, its oldest steps go, and m->dropped says how many). */
enum ks_status model_commit(struct model *m, const struct vehicle *next, const char *what, struct ks_err *err);
/* 0 and the description of what was undone/redone, or -1 if nothing to do. */
int model_undo(struct model *m, char *what, size_t n);
int model_redo(struct model *m, char *what, size_t n);
/* What the last change dropped from the history, as a sentence in buf;
 * NULL if it dropped nothing. */
const char *model_dropped_note(const struct model *m, char *buf, size_t n);

/* Targets of set/spring: "front", "rear" (both sides, mirrored), "FL" ...
 * Writes the corner indices (1 or 2) and returns their count, 0 if unknown. */
int model_target(const char *name, int corners[2]);
/* Set one hardpoint: on an axle both sides (the right mirrored), on a
 * corner only that corner.  Validates; names the point on error. */
enum ks_status model_set_point(const struct vehicle *v, const char *target, const char *point,
		const double xyz[3], struct vehicle *out, struct ks_err *err);

#endif
