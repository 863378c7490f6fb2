/* grammar.h - the command vocabulary as data.
 *
 * Every command is a row of the command table (commands.c): its name, its
 * words and what they may be.  From that one description come the parse
 * (words -> struct cmd_args), the usage lines, the "accepted: ..."
 * messages, completion (only what applies to the form being typed), help,
 * the man page's command list and the Lua module.  A word a user can type
 * is spelled once, in the table or in the arrays it points to (names.h,
 * the load models, the charts).
 *
 * A command has one or more forms (`sweep ay ...` | `sweep POINT ...`).  A
 * form may start with a literal word (its lead: "ay", "strut", a chart's
 * name) and has positional words and options:
 *   positional   AY, FILE, POINT ...: a number, a word of a set, a name
 *   key=VALUE    model=paper, maxiter=200, ay=3
 *   flag         check, apply, corner
 *   keyword      to FILE, size WxH: a word and the word after it
 */
#ifndef KS_GRAMMAR_H
#define KS_GRAMMAR_H

#include "status.h"

#include <stddef.h>

struct session;

enum gkind {
	G_NUMBER,  /* a finite number in [min, max] (min < max), with a unit */
	G_COUNT,   /* a whole number in [min, max] */
	G_WORD,    /* one of the words vals[0 .. nvals-1] */
	G_FILE,    /* a file name (completion: file names) */
	G_TARGET,  /* an axle or a corner: ks_target_names */
	G_POINT,   /* TARGET.POINT: a hardpoint of the live model (or its alias) */
	G_AXIS,    /* x, y or z */
	G_COMMAND, /* the name of a command */
	G_SIZE,    /* WIDTHxHEIGHT, whole numbers in [min, max] each */
	G_TEXT,    /* any word */
};

enum {
	G_OPTIONAL = 1u,  /* a positional that may be left out */
	G_REST = 2u,      /* a positional that takes every word left (G_TEXT) */
	G_OR_NUMBER = 4u, /* G_WORD: or a number in [min, max] (index -1, num) */
	G_OR_FILE = 8u,   /* G_WORD: or a file name (index -1) */
	G_PARTS = 16u,    /* G_POINT: or an elastic part of the target (names.h: ks_part_names);
	                   * the three positionals after it are the point's coordinates, and a part of one
	                   * value (a rate) takes one number, RATE in its unit, in their place (the id of
	                   * the first) */
	G_MANY = 32u,     /* G_WORD: none or more words of the set ([NAME...]), each once, in a form
	                   * without G_OPTIONAL or G_REST positionals; those after it take the last
	                   * words (args_indices) */
	G_LIST = 64u,     /* a comma-separated list of the kind's words (G_WORD, G_POINT); a G_POINT item
	                   * may end in :NUMBER (mm); walk it with args_list_count / args_list_item */
	G_REST_WORDS = 128u, /* with G_REST: the words left that are not options (options still parse) */
	G_WITH_AXIS = 256u,  /* G_POINT: POINT.AXIS (front.N3.z), the axis in garg.axis */
	G_TOGETHER = 512u, /* neighbouring optional positionals given all or none ([X Y Z]):
	                    * a point is three coordinates or none, never one or two */
};

/* what a word is: a positional argument, or the value of an option */
struct gspec {
	const char *name;          /* in usage and messages: "AY", "FILE"; an option's value: "N" */
	enum gkind kind;
	const char *const *vals;   /* G_WORD: the accepted words */
	int nvals;
	double min, max;           /* G_NUMBER / G_COUNT / G_SIZE: the range (min < max), else none */
	const char *unit;          /* "m/s^2": in messages "AY (m/s^2)" */
	unsigned flags;
	const char *help;          /* a few words for help and the man page */
	int id;                    /* how the command asks for it (commands.h: enum arg_id) */
};

enum gstyle {
	O_VALUE,   /* key=VALUE */
	O_FLAG,    /* key */
	O_KEYWORD, /* key VALUE (two words) */
};

struct gopt {
	const char *key;
	enum gstyle style;
	struct gspec val;          /* O_VALUE, O_KEYWORD: what the value is; its id is the option's */
	const char *help;
	int hidden;                /* accepted, not offered (usage, completion) */
};

#define G_MAXPOS 7
#define G_MAXOPTS 12
#define G_MAXFORMS 16

struct cmd_args;
struct rec;
typedef enum ks_status (*cmd_fn)(struct session *s, const struct cmd_args *a, struct rec **out,
		struct ks_err *err);

struct gform {
	const char *lead;          /* the literal first word that selects this form, or NULL */
	const char *const *lead_of; /* or the lead is the word this points to, where a value set spells it
	                            * (a chart's name in ks_chart_names, a command's name): read by gram_lead */
	int id;                    /* handed to the command: which form ran */
	const struct gspec *pos;   /* its positionals, ended by one of no name; NULL: none (at most G_MAXPOS) */
	const struct gopt *const *opts; /* its options, ended by NULL; NULL: none (at most G_MAXOPTS) */
	const char *help;          /* what this form does (help, the man page) */
	cmd_fn run;                /* what runs this form; NULL: the command's run */
};

/* the command table's flags */
enum {
	CMD_NEEDS_VEHICLE = 1u, /* refused before a vehicle is loaded */
	CMD_CHANGES_MODEL = 2u, /* changes the live model (undoable) */
	CMD_SESSION = 4u,       /* of the session, not of a vehicle: not a vehicle object's method in Lua */
};

struct command {
	const char *name;
	const char *summary;       /* one line */
	const char *help;          /* a paragraph: help COMMAND and the man page */
	unsigned flags;
	cmd_fn run;
	const char *lead_noun;     /* what the forms' leads are ("chart"), for messages */
	const struct gform *forms; /* nforms of them, at most G_MAXFORMS */
	int nforms;                /* (commands.c: FORMS gives both) */
};

/* ---- the parse ------------------------------------------------------------ */

#define G_MAXARGS 32 /* (a chart may take every QUANTITY word and its options) */

struct garg {
	int id;                    /* the spec's id */
	const char *name;          /* the spec's name (positional) or the option's key */
	const char *word;          /* as typed (the value's word for options) */
	double num;                /* G_NUMBER, G_COUNT; G_SIZE: width */
	double num2;               /* G_SIZE: height */
	int index;                 /* G_WORD: into vals; G_TARGET: the target; G_POINT: its target; G_AXIS: 0-2 */
	const char *point;         /* G_POINT: the hardpoint's name as typed (after the dot) */
	int pt;                    /* G_POINT: the point's index in the target corner's layout */
	int part;                  /* G_POINT: the elastic part it names (G_PARTS), or -1: a hardpoint */
	int axis;                  /* G_POINT with G_WITH_AXIS: 0-2 */
	const struct gspec *spec;  /* what the word was parsed as */
};

struct cmd_args {
	const struct command *cmd;
	const struct gform *form;
	const struct command *table; /* the table cmd is a row of (set by the dispatch), for gram_command */
	int ntable;
	int n;
	struct garg a[G_MAXARGS];
	int nrest;                 /* G_REST: the words it took */
	char **rest;
	char *many[64];            /* G_REST | G_MANY: the words (rest points here) */
};

/* Parse argv[1..] for the command c (argv[0] its name) on the session's
 * model (G_POINT looks its hardpoints up).  Messages name the command, the
 * word and what is accepted. */
enum ks_status gram_parse(const struct command *c, struct session *s, int argc, char **argv,
		struct cmd_args *out, struct ks_err *err);

/* The parsed value of the argument id (a positional or an option), or
 * NULL if absent. */
const struct garg *args_get(const struct cmd_args *a, int id);
int    args_has(const struct cmd_args *a, int id);
double args_num(const struct cmd_args *a, int id, double dflt);
int    args_index(const struct cmd_args *a, int id, int dflt);
const char *args_word(const struct cmd_args *a, int id, const char *dflt);
/* The indices into its set of every word a G_MANY positional took, in the
 * order typed, at most max; their count. */
int    args_indices(const struct cmd_args *a, int id, int *idx, int max);

/* one word parsed as the spec sp says (messages name the
 * command c), as gram_parse would; g's word and point point into w. */
enum ks_status gram_word(const struct command *c, struct session *s, const struct gspec *sp, const char *w,
		struct garg *g, struct ks_err *err);
/* A G_LIST argument: its count of items (0 when absent), and item k
 * parsed into *g (its word and point in buf), with the number after a ':'
 * in *num (NAN when none). */
int args_list_count(const struct cmd_args *a, int id);
enum ks_status args_list_item(const struct cmd_args *a, struct session *s, int id, int k, struct garg *g,
		double *num, char *buf, size_t n, struct ks_err *err);

/* ---- what the table says -------------------------------------------------- */

/* The edits (insert, delete, replace, swap two neighbours; letters' case
 * aside) from a to b, at most max + 1. */
int gram_edits(const char *a, const char *b, int max);
/* How many edits a slip of the word w may be: 0 (no guess) under three
 * letters, 1 up to four, else 2 (the commands' guess and gram_suggest). */
int gram_slip_edits(const char *w);
/* The word of vals[0..n-1] that w is a slip of (one edit for a word of up
 * to four letters, two for a longer one; none for under three, nor when
 * two words are as near), or NULL: "did you mean" in the messages. */
const char *gram_suggest(const char *w, const char *const *vals, int n);

/* How many forms a command has. */
int gram_nforms(const struct command *c);
/* A form's lead ("ay", "roll"), or NULL. */
const char *gram_lead(const struct gform *f);
/* The first form of c whose id is id (its index), or 0. */
int gram_form_of(const struct command *c, int id);
/* How a message names a command's form: its name and its lead ("opt strut",
 * "mc summary"; f NULL: the name alone). */
void gram_label(const struct command *c, const struct gform *f, char *buf, size_t n);
/* st; a failure's message named by a's command and form ("steer curve:
 * ..."): the command layer gives the core's message its context. */
enum ks_status gram_named(const struct cmd_args *a, enum ks_status st, struct ks_err *err);
/* Another row of the table a's command is a row of (commands.h: enum
 * ks_command), or NULL when the table is not at hand: a command names
 * another in its messages without a link to the table's object. */
const struct command *gram_command(const struct cmd_args *a, int id);
/* That command's name ("" when the table is not at hand). */
const char *gram_command_name(const struct cmd_args *a, int id);
/* What to type to run the form of that command whose id is form ("corner
 * AY", "mc N": gram_form_name) into buf; buf. */
const char *gram_say(const struct cmd_args *a, int id, int form, char *buf, size_t n);
/* The key of form f's option whose value or flag has the id ("model" for
 * A_MODEL), or NULL: a command spells an option in its own messages
 * through the table. */
const char *gram_opt_key(const struct gform *f, int id);
/* The usage of one form ("corner AY [model=paper|linkage] [check]"), or
 * of every form joined by " | " (form < 0); heap. */
char *gram_usage(const struct command *c, int form);
/* A form's name and words without its options ("steer RACK_MM",
 * "mc summary FILE"); heap. */
char *gram_form_name(const struct command *c, int form);
/* The accepted words for the next word after the words typed so far, as a
 * NULL-terminated heap array of heap strings (prefix filtering is the
 * caller's); *files set when file names apply too. */
char **gram_complete(const struct command *c, struct session *s, int nwords, char **words, int *files);
void gram_free_list(char **list);

#endif
