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
/* the rows of the table, by what they are: code that names a command in its
 * messages or runs one takes its name from its row (ks_commands[KC_LOAD].name;
 * a command's code through gram_command, grammar.h) */
enum ks_command {
	KC_LOAD, KC_SAVE, KC_IMPORT, KC_SHOW, KC_SET, KC_SELECT, KC_ZOOM, KC_ANALYZE, KC_CORNER, KC_BRAKE, KC_ACCEL, KC_SPRING, KC_COMPLIANCE,
	KC_FORCES, KC_OPT, KC_SWEEP, KC_GEOMETRY, KC_TRAVEL, KC_STEER, KC_SENS, KC_MC, KC_DOE, KC_PLOT, KC_EXPORT, KC_REPORT, KC_UNDO,
	KC_REDO, KC_BASELINE, KC_COMPARE, KC_EXPLAIN, KC_RUN, KC_HELP, KC_QUIT, KC_QUIT_NOW /* quit! */,
	KC_NCOMMANDS
};
const struct command *cmd_find(const char *name);
/* the command a mistyped word most likely meant (within two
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
/* 1 if the line starts with a command name (else the REPL runs it as Lua):
 * not when the name is followed by '=', '(', ':', '[' or a '.' that starts
 * no number and no path ("corner = 3", "corner .x" are Lua; "corner .5",
 * "load ../v.lua" the commands) */
int  cmd_is_command(const char *line);
/* help's list: each command's usage and summary, an object "commands" added
 * to parent (NULL: a new record); returns it */
struct rec *cmd_list(struct rec *parent);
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
	/* import chrono FILE.json [axle=front|rear] [tyre_radius=MM] */
	A_TYRE_RADIUS,
	/* geometry, travel and steer: wheel geometry, travel and steering */
	A_RACK, A_MODE, A_QUANTITY,  /* (A_QUANTITY: sens's too) */
	/* sens, mc, doe, and the threads of sweep and the studies */
	A_SIDE, A_TOP, A_COUNT, A_TOL, A_DIST, A_SEED, A_POINTS, A_QUANTITIES, A_ROWS, A_THREADS,
	A_DESIGN, A_LHS, A_FACTOR,
	A_KEEP, /* set, mc, doe keep=parts|points: the parts kept (assembled) or the other points */
	/* set POINT dx= dy= dz=, baseline clear, corner history, save force,
	 * plot geometry view= */
	A_DX, A_DY, A_DZ, A_BASELINE_CLEAR, A_HISTORY, A_FORCE, A_VIEW,
	A_CHANGED, /* compare changed */
	/* the load cases: corner AY ax= bias= drive= brakes= gravity=, brake DECEL, accel AX */
	A_AX, A_BIAS, A_DRIVE, A_BRAKES, A_GRAVITY,
	A_CORNER, A_FX, A_FY, A_FZ, /* forces CORNER fx= fy= fz= */
	/* sweep ax AX0 AX1, plot pitch AX0 AX1, plot gg AXMAX AYMAX, plot forces CORNER ay|ax */
	A_AX0, A_AX1, A_AXMAX, A_AYMAX, A_ALONG,
	A_TARGETS, A_OVER, A_CONSTRAINTS, /* opt points= targets= over= keep= */
	A_ZOOM, /* zoom on|off */
	A_PAPER, /* report FILE paper=a4|letter */
};

/* the value sets (vocab.c) */
/* show TOPIC */
enum show_topic { SHOW_HARDPOINTS, SHOW_CORNERS, SHOW_VEHICLE, SHOW_RESULT, SHOW_ITERATIONS /* the cornering iterations */,
	SHOW_NTOPICS };
extern const char *const ks_show_topics[SHOW_NTOPICS];
/* the charts of plot and export */
enum chart_kind { CH_ROLL, CH_SPRINGS, CH_CG, CH_GRADIENT, CH_GEOMETRY, CH_SWEEP,
	CH_LOADS, /* roll stiffness and load transfer against AY */
	CH_TRAVEL, CH_STEER, /* the columns of travel and of steer curve */
	CH_MC, /* the histogram of the last mc */
	CH_PITCH, CH_GG, /* pitch and heave against AX; roll and pitch over the g-g grid of AX and AY */
	CH_FORCES, /* the forces in one corner's links and spring against AY or AX */
	CH_SCREW, /* one corner's constraint wrenches and screw axis (plot_screw.c) */
	CH_OPT, /* the targets of the last opt points=... before and after */
	CH_NKINDS };
extern const char *const ks_chart_names[CH_NKINDS];
/* opt strut AXLE: an axle or both */
enum { OPT_BOTH = KS_NAXLES };
/* opt strut ... | opt points=... targets=... */
enum { OPT_STRUT, OPT_SYNTH };
/* opt over=travel|steer|ay: the ranges of synth.h, SYNTH_TRAVEL .. SYNTH_AY in order */
extern const char *const ks_over_names[3];
extern const char *const ks_opt_axle_names[KS_NAXLES + 1];
/* opt objective=... */
enum opt_objective { OBJ_K, OBJ_ROLL, OBJ_N };
extern const char *const ks_objective_names[OBJ_N];
/* spring TARGET off|on|RATE */
enum { SPRING_OFF, SPRING_ON, SPRING_NSETTINGS };
extern const char *const ks_spring_settings[SPRING_NSETTINGS];
/* gravity=off|on */
enum { SWITCH_OFF, SWITCH_ON, SWITCH_N };
extern const char *const ks_switch_names[SWITCH_N];
/* plot ... to window|terminal|FILE */
enum { DEST_WINDOW, DEST_TERMINAL, DEST_N };
extern const char *const ks_plot_dests[DEST_N];
/* sweep ay ... | sweep POINT ... | sweep ax ... */
enum { SWEEP_AY, SWEEP_POINT, SWEEP_AX };
/* import chrono ...: the forms of import, by what they read */
enum { IMPORT_CHRONO };
/* the columns of travel rows and of steer curves, by the words
 * plot and export take for them (QUANTITY...) */
enum travel_quantity {
	TQ_CAMBER, TQ_TOE, TQ_CASTER, TQ_KPI, TQ_SCRUB, TQ_TRAIL, TQ_KINGPIN_OFFSET, TQ_CAMBER_GAIN, TQ_BUMP_STEER,
	TQ_MOTION_RATIO, TQ_K, TQ_ROLL_CENTRE, TQ_RC_LATERAL, TQ_TRACK_CHANGE, TQ_OTHER_TRAVEL, TQ_OTHER_CAMBER,
	TQ_OTHER_TOE, TQ_BODY_ROLL,
	TQ_RC_BODY, /* the roll centre's height in the body frame (TQ_ROLL_CENTRE's is the ground's) */
	/* the K&C sheet's: the lead wheel's side-view slopes, roll camber, roll
	 * steer and wheelbase change, the axle's anti-features */
	TQ_SV_SLOPE_P, TQ_SV_SLOPE_W, TQ_ROLL_CAMBER, TQ_ROLL_STEER, TQ_WHEELBASE_CHANGE, TQ_ANTI_BRAKING,
	TQ_ANTI_TRACTION,
	/* a spring through a rocker: the rocker's rate and angle, the spring's length (`travel` shows them for an
	 * axle with rockers) */
	TQ_ROCKER_RATE, TQ_ROCKER_ANGLE, TQ_SPRING_LENGTH,
	TQ_N
};
extern const char *const ks_travel_quantities[TQ_N];
enum steer_quantity {
	SQ_ANGLE_LEFT, SQ_ANGLE_RIGHT, SQ_INNER, SQ_OUTER, SQ_ACKERMANN, SQ_RATIO, SQ_RATIO_LEFT, SQ_RATIO_RIGHT,
	SQ_CAMBER_LEFT, SQ_CAMBER_RIGHT, SQ_CASTER_LEFT, SQ_CASTER_RIGHT, SQ_JACKING_LEFT, SQ_JACKING_RIGHT,
	SQ_ROLL_CENTRE, SQ_N
};
extern const char *const ks_steer_quantities[SQ_N];
/* steer RACK_MM | steer curve ... */
enum { STEER_MOVE, STEER_CURVE };
/* sens side=both|left, mc dist=normal|uniform, mc N | mc summary FILE */
enum { SIDE_BOTH, SIDE_LEFT, SIDE_N };
extern const char *const ks_side_names[SIDE_N];
enum { DIST_NORMAL, DIST_UNIFORM, DIST_N };
extern const char *const ks_dist_names[DIST_N];
enum { MC_RUN, MC_SUMMARY };
/* set, mc and doe keep=: parts (the corner reassembled from its parts) or points (the design's points moved as given) */
enum { KEEP_PARTS, KEEP_POINTS, KEEP_N };
extern const char *const ks_keep_names[KEEP_N];
/* doe's factor words: POINT.AXIS FROM TO [STEP], as the grammar parses them */
extern const struct gspec ks_doe_factor[4];
/* the forms of show and help; explain analyze|corner|opt (its
 * leads the names of those commands) and explain anti */
enum { SHOW_TOPIC_FORM, SHOW_SCREW_FORM };
enum { HELP_COMMAND_FORM, HELP_TERMS_FORM };
enum { EXPLAIN_ANALYZE, EXPLAIN_CORNER, EXPLAIN_OPT, EXPLAIN_ANTI, EXPLAIN_NTOPICS };
/* plot geometry view=3d|front|side|top (plot.h's enum plot_view order) */
extern const char *const ks_plot_views[4];
/* plot forces CORNER ay|ax: the acceleration swept */
enum { ALONG_AY, ALONG_AX, ALONG_N };
extern const char *const ks_along_names[ALONG_N];
extern const char *const ks_sweep_charts[1];

/* ---- the commands (cmd_*.c) ---------------------------------------------------- */

#define CMD(name) enum ks_status cmd_##name(struct session *, const struct cmd_args *, struct rec **, \
		struct ks_err *)
CMD(load); CMD(save); CMD(show); CMD(set); CMD(select); CMD(zoom); CMD(spring); CMD(undo); CMD(redo); /* cmd_model.c */
CMD(analyze);                                                                              /* cmd_analysis.c */
CMD(corner); CMD(brake); CMD(accel);                                                       /* cmd_loadcase.c */
CMD(opt);                                                                                  /* cmd_opt.c */
CMD(sweep);                                                                                /* cmd_sweep.c */
CMD(plot); CMD(export);                                                                    /* cmd_plot.c */
CMD(report);                                                                               /* cmd_report.c */
CMD(import);                                                                               /* cmd_import.c */
CMD(compliance);                                                                           /* cmd_rollstiff.c */
CMD(forces);                                                                               /* cmd_forces.c */
CMD(geometry); CMD(travel); CMD(steer);                                                    /* cmd_geometry.c */
CMD(sens); CMD(mc); CMD(doe);                                                              /* cmd_sens.c cmd_mc.c cmd_doe.c */
CMD(baseline); CMD(compare);                                                               /* cmd_whatif.c */
CMD(show_screw); CMD(help_terms); CMD(explain);                                            /* cmd_teach.c */
#undef CMD

/* set's POINT given bare ("strut_upper", "tyre_rate", "antiroll_bar.rate")
 * while an axle or corner is selected (the dashboard, or `select`): the
 * word with the selection before it ("front.strut_upper"), to free; else
 * NULL (set_words.c) */
char *cmd_set_selected_word(const struct session *s, const char *word);
/* set AXLE.antiroll_bar pivot X Y Z arm X Y Z link X Y Z rate R (a bar
 * added), set TARGET.antiroll_bar|tyre_rate|bushing|bushings.JOINT none (a
 * part taken away): 1 and *st its status if argv is one of these, else 0
 * (the grammar's set) (set_words.c) */
int cmd_set_whole_part(struct session *s, int argc, char **argv, struct rec **out, struct ks_err *err,
		enum ks_status *st);

/* record builders shared by commands and front ends (cmd_loadcase.c) */
struct rec *rec_cornering(const struct vehicle *v, const struct cornering *c);
/* analyze's record of v at lateral acceleration ay (cmd_analysis.c) */
enum ks_status rec_analyze(const struct vehicle *v, double ay, struct rec **out, struct ks_err *err);
/* geometry's record of v: of one target's corners (an index of
 * ks_target_names), or of all four and the roll axis (target -1)
 * (cmd_geometry.c) */
enum ks_status rec_geometry(const struct vehicle *v, int target, struct rec **out, struct ks_err *err);
/* The roll-stiffness sections of a result (cmd_rollstiff.c), from rrep_linear or
 * rrep_cornering and their status: the split per axle (split: with the design position's
 * stiffness, else the result's own figures only), roll gradient, bar twist and torque, wheel
 * loads, tyre deflections, load transfer, a lift-off warning; or a note why there are none. */
struct roll_report;
void rec_roll_sections(struct rec *r, const struct vehicle *v, const struct roll_report *rr, enum ks_status st,
		const struct ks_err *why, int split);
struct rec *rec_corners(struct rec *parent, const struct vehicle *v, const struct vehicle_kin *k);
/* The load case a command asks for at AY, AX: the vehicle's own
 * (corn_load_case) with the changes of its options model=, bias=, drive=,
 * brakes= and gravity= (cmd_loadcase.c). */
void args_load_case(const struct session *s, const struct cmd_args *a, double ay, double ax, struct load_case *lc);
/* What a load case assumes, the object "load" of r: the brake bias, the
 * traction's front share, the brakes, the gravity; returns it (cmd_loadcase.c) */
struct rec *rec_load_case(struct rec *r, const struct load_case *lc);
/* KS_OK when the session has a cornering result, else the message "show
 * result: no cornering result yet (run corner AY first)" (a's command, then
 * what of it needs one) (cmd_loadcase.c) */
enum ks_status need_cornering(const struct session *s, const struct cmd_args *a, const char *what,
		struct ks_err *err);

#endif
