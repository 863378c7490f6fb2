/* commands.h - the workbench commands: one table drives dispatch, help,
 * completion and the man page.  A command parses its words, runs the core
 * and hands back one result record; it never prints. */
#ifndef KS_COMMANDS_H
#define KS_COMMANDS_H

#include "cornering.h"
#include "model.h"
#include "record.h"

#include <signal.h>

#define DEG (180.0 / M_PI) /* the records show angles in degrees */

struct session {
	struct model model;
	struct cornering *corner;      /* last cornering result, or NULL */
	int selected;                  /* dashboard selection: 0 front, 1 rear, 2 + corner */
	volatile sig_atomic_t *interrupted; /* set by SIGINT; commands poll it */
	/* progress of long commands (the front end shows it), may be NULL */
	void (*progress)(struct session *s, double fraction, const char *what);
	/* front-end hooks: the Lua runner for `run`, set by the front end */
	enum ks_status (*run_script)(struct session *s, int argc, char **argv, struct rec **out,
			struct ks_err *err);
	struct rec *sweep;             /* the last sweep's record (plot sweep), or NULL */
	int quit;                      /* set by `quit` */
};

void session_init(struct session *s);
void session_free(struct session *s);
/* 1 if a Ctrl-C arrived (and clears nothing). */
int session_interrupted(const struct session *s);

typedef enum ks_status (*cmd_fn)(struct session *s, int argc, char **argv, struct rec **out,
		struct ks_err *err);

/* what the words after the command name are, for completion */
enum cmd_arg { ARG_NONE, ARG_FILE, ARG_TARGET, ARG_POINT, ARG_COMMAND, ARG_WORD, ARG_NUMBER };

struct command {
	const char *name;
	const char *usage;      /* synopsis: "corner AY [model=paper|linkage] [check]" */
	const char *summary;    /* one line */
	const char *help;       /* a paragraph: help COMMAND and the man page */
	cmd_fn run;
	enum cmd_arg arg[5];    /* kind of each argument position */
	const char *words;      /* option words for completion, space-separated */
	int needs_vehicle;
};

extern const struct command ks_commands[];
extern const int ks_ncommands;
const struct command *cmd_find(const char *name);

/* Split a command line into words (double quotes group); returns the count,
 * -1 on an unterminated quote.  Free with cmd_free_words. */
int cmd_split(const char *line, char ***argv);
void cmd_free_words(int argc, char **argv);
/* 1 if the line starts with a command name (else the REPL runs it as Lua) */
int cmd_is_command(const char *line);
enum ks_status cmd_exec(struct session *s, const char *line, struct rec **out, struct ks_err *err);
enum ks_status cmd_execv(struct session *s, int argc, char **argv, struct rec **out, struct ks_err *err);

/* the man page's COMMANDS section, as roff, from the table */
char *cmd_roff(void);

/* argument parsing shared by the commands */
enum ks_status arg_number(const char *cmd, const char *what, const char *word, double *out,
		struct ks_err *err);
/* a load model by name (paper, linkage); the message names the accepted ones */
enum ks_status arg_model(const char *cmd, const char *word, enum load_model *out, struct ks_err *err);

/* the commands (cmd_*.c) */
enum ks_status cmd_analyze(struct session *, int, char **, struct rec **, struct ks_err *);
enum ks_status cmd_corner(struct session *, int, char **, struct rec **, struct ks_err *);
enum ks_status cmd_spring(struct session *, int, char **, struct rec **, struct ks_err *);
enum ks_status cmd_load(struct session *, int, char **, struct rec **, struct ks_err *);
enum ks_status cmd_save(struct session *, int, char **, struct rec **, struct ks_err *);
enum ks_status cmd_show(struct session *, int, char **, struct rec **, struct ks_err *);
enum ks_status cmd_set(struct session *, int, char **, struct rec **, struct ks_err *);
enum ks_status cmd_select(struct session *, int, char **, struct rec **, struct ks_err *);
enum ks_status cmd_undo(struct session *, int, char **, struct rec **, struct ks_err *);
enum ks_status cmd_redo(struct session *, int, char **, struct rec **, struct ks_err *);
enum ks_status cmd_opt(struct session *, int, char **, struct rec **, struct ks_err *);    /* cmd_opt.c */
enum ks_status cmd_sweep(struct session *, int, char **, struct rec **, struct ks_err *);  /* cmd_sweep.c */
enum ks_status cmd_plot(struct session *, int, char **, struct rec **, struct ks_err *);   /* cmd_plot.c */
enum ks_status cmd_export(struct session *, int, char **, struct rec **, struct ks_err *); /* cmd_plot.c */

/* record builders shared by commands and front ends */
struct rec *rec_cornering(const struct vehicle *v, const struct cornering *c);
struct rec *rec_corners(struct rec *parent, const struct vehicle *v, const struct vehicle_kin *k);

#endif
