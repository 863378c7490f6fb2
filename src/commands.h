/* commands.h - the workbench commands: one table (commands.c) drives
 * dispatch, help, completion, the man page and the Lua module.  Each row
 * says in the grammar of grammar.h what its words are; a command gets its
 * words parsed, runs the core and hands back one result record; it never
 * prints.
 *
 * The command layer (this, grammar, session, records, renderers, plot)
 * knows nothing of curses or readline; the front ends (repl, tui, lua_api,
 * main) sit on top and call only down. */
#ifndef KS_COMMANDS_H
#define KS_COMMANDS_H

#include "grammar.h"
#include "record.h"
#include "session.h"

#define DEG (180.0 / M_PI) /* the records show angles in degrees */

extern const struct command ks_commands[];
extern const int ks_ncommands;
const struct command *cmd_find(const char *name);
/* issue 14: the command a mistyped word most likely meant (within two
 * edits, or the start of its name), or NULL; and the message for a word
 * that is no command ("unknown command 'cornr' - did you mean 'corner'?") */
const char *cmd_suggest(const char *word);
void cmd_unknown(const char *word, struct ks_err *err);
/* The usage of a command's form (form < 0: all forms), from its grammar;
 * a string kept for the process. */
const char *cmd_usage(const struct command *c, int form);

/* Split a command line into words (double quotes group); returns the count,
 * -1 on an unterminated quote.  Free with cmd_free_words. */
int  cmd_split(const char *line, char ***argv);
void cmd_free_words(int argc, char **argv);
/* 1 if the line starts with a command name (else the REPL runs it as Lua) */
int  cmd_is_command(const char *line);
enum ks_status cmd_exec(struct session *s, const char *line, struct rec **out, struct ks_err *err);
enum ks_status cmd_execv(struct session *s, int argc, char **argv, struct rec **out, struct ks_err *err);
/* Completion of the word after the words typed so far of a command line
 * (words[0] the command, or nwords 0 for the command itself): candidates
 * from the table (NULL-terminated, free with gram_free_list); *files when
 * file names apply too. */
char **cmd_complete(struct session *s, int nwords, char **words, int *files);

/* the man page's COMMANDS section, as roff, from the table */
char *cmd_roff(void);

/* ---- the vocabulary the table gives the commands --------------------------- */

/* how a command asks for each of its words (the table names them) */
enum arg_id {
	A_NONE, A_FILE, A_TOPIC, A_POINT, A_X, A_Y, A_Z, A_TARGET, A_AY, A_AY0, A_AY1, A_STEP, A_MODEL,
	A_CHECK, A_MAXITER, A_RATE, A_AXLE, A_OBJECTIVE, A_APPLY, A_AXIS, A_FROM, A_TO, A_EQUILIBRIUM,
	A_DEST, A_SIZE, A_CSV_TO, A_SCRIPT, A_ARGS, A_COMMAND,
	/* issue 14 */
	A_DX, A_DY, A_DZ, A_BASELINE_CLEAR, A_HISTORY, A_FORCE, A_VIEW,
};

/* the value sets (vocab.c) */
/* show TOPIC */
enum show_topic { SHOW_HARDPOINTS, SHOW_CORNERS, SHOW_VEHICLE, SHOW_RESULT, SHOW_ITERATIONS /* issue 14 */,
	SHOW_NTOPICS };
extern const char *const ks_show_topics[SHOW_NTOPICS];
/* the charts of plot and export */
enum chart_kind { CH_ROLL, CH_SPRINGS, CH_CG, CH_GRADIENT, CH_GEOMETRY, CH_SWEEP, CH_NKINDS };
extern const char *const ks_chart_names[CH_NKINDS];
/* opt strut AXLE: an axle or both */
enum { OPT_BOTH = KS_NAXLES };
extern const char *const ks_opt_axle_names[KS_NAXLES + 1];
/* opt objective=... */
enum opt_objective { OBJ_K, OBJ_ROLL, OBJ_N };
extern const char *const ks_objective_names[OBJ_N];
/* spring TARGET off|on|RATE */
enum { SPRING_OFF, SPRING_ON, SPRING_NSETTINGS };
extern const char *const ks_spring_settings[SPRING_NSETTINGS];
/* plot ... to window|terminal|FILE */
enum { DEST_WINDOW, DEST_TERMINAL, DEST_N };
extern const char *const ks_plot_dests[DEST_N];
/* sweep ay ... | sweep POINT ... */
enum { SWEEP_AY, SWEEP_POINT };
/* issue 14: the forms of show and help; explain analyze|corner|opt */
enum { SHOW_TOPIC_FORM, SHOW_SCREW_FORM };
enum { HELP_COMMAND_FORM, HELP_TERMS_FORM };
enum { EXPLAIN_ANALYZE, EXPLAIN_CORNER, EXPLAIN_OPT, EXPLAIN_NTOPICS };
extern const char *const ks_explain_topics[EXPLAIN_NTOPICS];
/* the command the dashboard asks for the wheel geometry (issue 10's) */
extern const char *const ks_geometry_command;
/* plot geometry view=3d|front|side|top (plot.h's enum plot_view order) */
extern const char *const ks_plot_views[4];

/* ---- the commands (cmd_*.c) ---------------------------------------------------- */

#define CMD(name) enum ks_status cmd_##name(struct session *, const struct cmd_args *, struct rec **, \
		struct ks_err *)
CMD(load); CMD(save); CMD(show); CMD(set); CMD(select); CMD(spring); CMD(undo); CMD(redo); /* cmd_model.c */
CMD(analyze); CMD(corner);                                                                 /* cmd_analysis.c */
CMD(opt);                                                                                  /* cmd_opt.c */
CMD(sweep);                                                                                /* cmd_sweep.c */
CMD(plot); CMD(export);                                                                    /* cmd_plot.c */
CMD(baseline); CMD(compare);                                                               /* cmd_whatif.c (issue 14) */
CMD(show_screw); CMD(help_terms); CMD(explain);                                            /* cmd_teach.c (issue 14) */
#undef CMD

/* record builders shared by commands and front ends (cmd_analysis.c) */
struct rec *rec_cornering(const struct vehicle *v, const struct cornering *c);
struct rec *rec_corners(struct rec *parent, const struct vehicle *v, const struct vehicle_kin *k);

#endif
