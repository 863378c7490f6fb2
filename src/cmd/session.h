/* session.h - what the commands work on: the live model, the last results
 * that depend on it, the dashboard's selection, and the front end's hooks
 * (interrupt flag, progress, the Lua runner).  The command layer never
 * prints and paces nothing: a long command reports its progress through
 * session_progress at every step, and the front end decides what to show
 * and when (the layer reads the clock only for the vehicle-file sandbox's
 * time limit). */
#ifndef KS_SESSION_H
#define KS_SESSION_H

#include "cornering.h"
#include "model_history.h"

#include <signal.h>

struct rec;

struct session {
	struct model model;
	struct cornering *cornering;   /* the last cornering result, or NULL */
	struct rec *sweep;             /* the last sweep's record (plot sweep), or NULL */
	int selected;                  /* dashboard selection: a target (0 front, 1 rear, 2 + corner) */
	int selection_made;            /* set takes a bare point name of the selection: the dashboard's
	                                  (always one), or after `select` */
	int output_full;               /* zoom: the dashboard's output panel has the whole screen */
	struct rec *mc;                /* the last mc's record (plot mc), or NULL */
	unsigned long mc_gen;          /* the model's generation it was made of (model.gen) */
	int shard_k, shard_n;          /* kinestat --shard K/N: mc and doe solve the K-th of N shares (0 0: all) */
	int quit;                      /* set by `quit` */
	volatile sig_atomic_t *interrupted; /* set by SIGINT; commands poll it */
	/* the front end's hooks, each may be NULL */
	void (*progress)(struct session *s, double fraction, const char *what);
	enum ks_status (*run_script)(struct session *s, int argc, char **argv, struct rec **out,
			struct ks_err *err);
	/* ask the person at the terminal a yes/no question (quit
	 * with unsaved changes); NULL where no one can answer (batch, a pipe) */
	int (*confirm)(struct session *s, const char *question);
	/* the design `baseline` pinned, or NULL, and what it was: what compare
	 * and the dashboard measure the live model's changes against */
	struct vehicle *baseline;
	char baseline_what[160];
	char baseline_file[1024];      /* the live model's file when it was pinned */
	/* counts the baseline's changes: a record made of the baseline is
	 * good while it stays the same (the dashboard's, dash_records.c) */
	unsigned long baseline_gen;
	/* the baseline the last load cleared, and the model's generations
	 * before and after that load: undo back to `before` pins it again,
	 * redo to `after` clears it again (session_baseline_undone); NULL once
	 * another baseline is pinned or cleared by hand */
	struct vehicle *cleared;
	char cleared_what[160], cleared_file[1024];
	unsigned long cleared_before, cleared_after;
	/* the room the front end has for a chart in the terminal (the
	 * dashboard's output panel), characters; 0: the terminal's */
	int chart_cols, chart_rows;
	long polls;                    /* the polls of the long run going on (session_poll) */
	struct rec *opt;               /* the last opt points=...'s record (plot opt), or NULL */
};

void session_init(struct session *s);
void session_free(struct session *s);
/* 1 if a Ctrl-C arrived (and clears nothing). */
int  session_interrupted(const struct session *s);
/* A long command's progress: fraction done (0..1, or 1 and "done" at the
 * end) and what it does; handed to the front end's hook. */
void session_progress(struct session *s, double fraction, const char *what);
/* The poll of a long run (par_run's, an optimiser's, a travel's): 1, and
 * *stopped set (if not NULL), when Ctrl-C asks it to stop; else 0, the
 * progress reported as session_progress.  A run's polls are counted from
 * 1 until its end (session_progress with what NULL), for the test hook
 * below. */
int  session_poll(struct session *s, int *stopped, double fraction, const char *what);
/* A test's hook, armed by the front end (which reads it from the
 * environment): the first long run that reaches its k-th poll raises
 * SIGINT on the process there, so that a test sees the real Ctrl-C path
 * stop a run at a known step; then the hook is spent.  0: none.  A
 * vehicle file's run counts its looks at its own clock as its polls
 * (session_test_poll). */
void session_interrupt_at(long k);
/* the n-th poll of a run: SIGINT if the hook is armed for it */
void session_test_poll(long n);
/* Make next the live model (checked, undoable); results computed on the old
 * model are dropped.  The one way a command changes the model. */
enum ks_status session_commit(struct session *s, const struct vehicle *next, const char *what,
		struct ks_err *err);
/* pin v as the baseline (a copy; NULL: none); the records kept
 * of the old one are dropped */
void session_set_baseline(struct session *s, const struct vehicle *v, const char *what);
/* Another vehicle from file has replaced the live model (load, the import
 * of a whole vehicle; s->model.path still names the old one's file): the
 * baseline, pinned on another car, is cleared, unless file is the live
 * model's own file or the one the baseline was pinned on (a file loaded
 * again after an edit), or the person at the terminal keeps it when asked
 * (s->confirm). Says which in r's "baseline" when one was pinned (pin: the
 * command that pins one, for the message); in cmd_whatif.c. */
void session_vehicle_replaced(struct session *s, const char *file, const char *pin, struct rec *r);
/* After undo or redo: the baseline a load cleared back when the model is
 * back before that load, cleared again when redo loads it again; says so
 * in r's "baseline" (cmd_whatif.c). */
void session_baseline_undone(struct session *s, struct rec *r);
/* After undo/redo or anything else that replaced the model: drop results. */
void session_model_changed(struct session *s);

#endif
