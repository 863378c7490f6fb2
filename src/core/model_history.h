/* model_history.h - the live model: the vehicle being worked on, with undo and
 * redo of every change.  A change is validated before it is taken, so a
 * refused change leaves the model exactly as it was. */
#ifndef KS_MODEL_HISTORY_H
#define KS_MODEL_HISTORY_H

#include "vehicle.h"

struct model_snapshot {
	struct vehicle veh;
	char path[1024];       /* the file the vehicle came from */
	char what[120];        /* what the change did, for messages */
	unsigned long gen;     /* the generation of veh (model.gen), brought back by undo and redo */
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
	/* every state of veh a change makes has a generation of its
	 * own (undo and redo bring theirs back); saved is the one the file
	 * holds (load, save), so the model differs from its file while gen !=
	 * saved, and undoing back to the saved state makes it unmodified again */
	unsigned long gen, saved, ngens;
};

void model_init(struct model *m);
void model_free(struct model *m);
/* Replace the vehicle by next after checking it (undoable: the history
 * full, its oldest steps go, and m->dropped says how many). */
enum ks_status model_commit(struct model *m, const struct vehicle *next, const char *what, struct ks_err *err);
/* 0 and the description of what was undone/redone, or -1 if nothing to do. */
int model_undo(struct model *m, char *what, size_t n);
int model_redo(struct model *m, char *what, size_t n);
/* the file (path) now holds the model as it is (after load or
 * save); 1 while the model differs from its file. */
void model_mark_saved(struct model *m);
int  model_modified(const struct model *m);

/* What the last change dropped from the history, as a sentence in buf;
 * NULL if it dropped nothing. */
const char *model_dropped_note(const struct model *m, char *buf, size_t n);

#endif
