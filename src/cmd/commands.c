/* commands.c - the command table (the grammar of every command, see
 * grammar.h), dispatch, help, completion and the man page list.  The words
 * a user can type are spelled here or in the arrays these rows point to
 * (vocab.c, names.c). */
#include "chrono.h"
#include "commands.h"
#include "datadir.h"
#include "link_forces.h"
#include "parallel.h"
#include "quantities.h"
#include "report_pdf.h"
#include "sbuf.h"
#include "travel.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- the vocabulary ------------------------------------------------------- */


struct rec *cmd_list(struct rec *parent)
{
	struct rec *cs = rec_label(rec_obj(parent, "commands"), "commands");
	for (int i = 0; i < ks_ncommands; i++)
		rec_label(rec_str(cs, ks_commands[i].name, ks_commands[i].summary), cmd_usage(&ks_commands[i], -1));
	return cs;
}

static enum ks_status cmd_help(struct session *, const struct cmd_args *, struct rec **, struct ks_err *);
static enum ks_status cmd_quit(struct session *, const struct cmd_args *, struct rec **, struct ks_err *);
static enum ks_status cmd_run(struct session *, const struct cmd_args *, struct rec **, struct ks_err *);

#define NVALS(a) (int)(sizeof(a) / sizeof((a)[0]))
#define WORDS(id, name, vals, flags) { name, G_WORD, vals, NVALS(vals), 0, 0, NULL, flags, NULL, id }
#define NUMBER(id, name, unit, flags) { name, G_NUMBER, NULL, 0, 0, 0, unit, flags, NULL, id }
#define MM(id, name) NUMBER(id, name, "mm", 0)
#define ACC(id, name, flags) NUMBER(id, name, "m/s^2", flags)
#define TARGET(flags) { "AXLE_OR_CORNER", G_TARGET, NULL, 0, 0, 0, NULL, flags, NULL, A_TARGET }
#define POINT { "POINT", G_POINT, NULL, 0, 0, 0, NULL, 0, NULL, A_POINT }
/* a hardpoint, or an elastic part of the target (as in set front.tyre_rate RATE) */
#define POINT_OR_PART { "POINT", G_POINT, NULL, 0, 0, 0, NULL, G_PARTS, NULL, A_POINT }
#define FILE_(id, name, flags) { name, G_FILE, NULL, 0, 0, 0, NULL, flags, NULL, id }
#define FLAG(id) { NULL, G_TEXT, NULL, 0, 0, 0, NULL, 0, NULL, id }

static const struct gopt opt_model = { "model", O_VALUE, WORDS(A_MODEL, "MODEL", ks_load_model_names, 0),
	"the load model: paper, tyre forces on the body at the contact points (eq. 12); linkage, on the "
	"wheel carriers (jacking forces)", 0 };
static const struct gopt opt_check = { "check", O_FLAG, FLAG(A_CHECK),
	"also solve by Newton on the virtual work and show both answers and their difference", 0 };
static const struct gopt opt_maxiter = { "maxiter", O_VALUE,
	{ "N", G_COUNT, NULL, 0, 1, CORN_MAXITER, NULL, 0, NULL, A_MAXITER }, "stop after N linear steps", 0 };
/* the load cases' options (corner, brake, accel) */
static const struct gopt opt_ax = { "ax", O_VALUE, ACC(A_AX, "AX", 0),
	"the longitudinal acceleration with AY: > 0 accelerating, < 0 braking (default 0)", 0 };
static const struct gopt opt_bias = { "bias", O_VALUE, { "P", G_NUMBER, NULL, 0, 0, 1, NULL, 0, NULL, A_BIAS },
	"the brake bias, the front share of the braking force (default the vehicle's brake_bias, else 0.6)", 0 };
static const struct gopt opt_drive = { "drive", O_VALUE,
	{ "SHARE", G_WORD, ks_drive_names, NVALS(ks_drive_names), 0, 1, NULL, G_OR_NUMBER, NULL, A_DRIVE },
	"the driven axle: rear, front, all (half each), or the front share of the traction force, 0 .. 1 "
	"(default the vehicle's drive, else rear)", 0 };
static const struct gopt opt_brakes = { "brakes", O_VALUE, WORDS(A_BRAKES, "BRAKES", ks_brakes_names, 0),
	"both axles' brakes: outboard (the braking force on the carrier at the contact point) or inboard (at the "
	"wheel centre, the shaft's moment on the body) (default the vehicle's brakes, else outboard)", 0 };
static const struct gopt opt_gravity = { "gravity", O_VALUE, WORDS(A_GRAVITY, "GRAVITY", ks_switch_names, 0),
	"on: the weight m g at the CG and the springs' static preloads take part (default the vehicle's "
	"gravity, else off, the paper's model)", 0 };
#define LOAD_OPTS &opt_model, &opt_bias, &opt_drive, &opt_brakes, &opt_gravity, &opt_check, &opt_maxiter, &opt_history
static const struct gopt opt_ay = { "ay", O_VALUE, ACC(A_AY, "AY", 0), "the AY of the roll", 0 };
/* the load case of sweep ax and of the charts against AX (plot pitch, gg, forces) */
static const struct gopt opt_lc_ay = { "ay", O_VALUE, ACC(A_AY, "AY", 0),
	"a constant lateral acceleration beside AX (default 0)", 0 };
#define LC_OPTS &opt_model, &opt_bias, &opt_drive, &opt_brakes, &opt_gravity
static const struct gopt opt_objective = { "objective", O_VALUE, WORDS(A_OBJECTIVE, "OBJECTIVE", ks_objective_names, 0),
	"K: the stiffest virtual springs (eq. 36); roll: the least cornering roll at AY", 0 };
static const struct gopt opt_apply = { "apply", O_FLAG, FLAG(A_APPLY), "write the optimum into the live model", 0 };
static const struct gopt opt_equilibrium = { "corner", O_FLAG, FLAG(A_EQUILIBRIUM),
	"add the equilibrium roll and pitch (as corner)", 0 };
static const struct gopt opt_to = { "to", O_KEYWORD, WORDS(A_DEST, "FILE", ks_plot_dests, G_OR_FILE),
	"FILE.png, FILE.svg, FILE.pdf, window or terminal", 0 };
static const struct gopt opt_size = { "size", O_KEYWORD,
	{ "WxH", G_SIZE, NULL, 0, 10, 10000, NULL, 0, NULL, A_SIZE }, "pixels; characters on the terminal", 0 };
static const struct gopt opt_csv_to = { "to", O_FLAG, FLAG(A_CSV_TO), "a word to read well: export roll to FILE.csv", 1 };
/* report's options */
static const struct gopt opt_paper = { "paper", O_VALUE, WORDS(A_PAPER, "PAPER", ks_paper_names, 0),
	"the PDF's paper: a4 (the default) or letter", 0 };
static const struct gopt opt_report_ay = { "ay", O_VALUE, ACC(A_AY, "AY", 0),
	"the lateral acceleration of the tables (analyze, forces, compare; default 3 m/s^2)", 0 };
/* travel's and steer's options: wheel travel and steering */
static const struct gopt opt_mode = { "mode", O_VALUE, WORDS(A_MODE, "MODE", travel_mode_names, 0),
	"bump: both wheels of the axle travel together (the default); roll: the other wheel by minus the travel", 0 };
static const struct gopt opt_steer_axle = { "axle", O_VALUE, WORDS(A_AXLE, "AXLE", ks_axle_names, 0),
	"the axle whose rack moves (default front)", 0 };
#define TRAVEL_RANGE MM(A_FROM, "FROM"), MM(A_TO, "TO"), MM(A_STEP, "STEP")
#define QUANTITIES(set) WORDS(A_QUANTITY, "QUANTITY", set, G_MANY)

/* import chrono's options */
static const struct gopt opt_import_axle = { "axle", O_VALUE, WORDS(A_AXLE, "AXLE", ks_axle_names, 0),
	"the axle a suspension template replaces (a vehicle file brings both)", 0 };
static const struct gopt opt_tyre_radius = { "tyre_radius", O_VALUE,
	{ "MM", G_NUMBER, NULL, 0, 1, CHRONO_MAX_TYRE_RADIUS, "mm", 0, NULL, A_TYRE_RADIUS },
	"the tyre radius (a Chrono file has none); a template given none takes the replaced axle's", 0 };

/* the words of sens, mc, doe and the threads of sweep */
#define QUANTITY WORDS(A_QUANTITY, "QUANTITY", qty_names, 0)
static const struct gopt opt_side = { "side", O_VALUE, WORDS(A_SIDE, "SIDE", ks_side_names, 0),
	"both: an axle's left and right corners moved as mirrors (the default); left: the left corner alone", 0 };
static const struct gopt opt_sens_step = { "step", O_VALUE, { "MM", G_NUMBER, NULL, 0, 1e-4, 100, "mm", 0, NULL, A_STEP },
	"the step of the central differences (default 0.5 mm)", 0 };
static const struct gopt opt_top = { "top", O_VALUE, { "N", G_COUNT, NULL, 0, 1, 100000, NULL, 0, NULL, A_TOP },
	"show the N largest (default 20)", 0 };
static const struct gopt opt_tol = { "tol", O_VALUE, { "MM", G_NUMBER, NULL, 0, 0, 1000, "mm", 0, NULL, A_TOL },
	"every chosen coordinate's tolerance: 3 sigma (normal) or the half-width (uniform); default 0.5 mm", 0 };
static const struct gopt opt_dist = { "dist", O_VALUE, WORDS(A_DIST, "DIST", ks_dist_names, 0),
	"normal (the default) or uniform deviations", 0 };
static const struct gopt opt_seed = { "seed", O_VALUE, { "S", G_COUNT, NULL, 0, 0, 9007199254740992.0, NULL, 0, NULL, A_SEED },
	"the random seed (default 1): a sample's deviations are a function of the seed and its index", 0 };
static const struct gopt opt_points = { "points", O_VALUE,
	{ "POINT[:MM],...", G_POINT, NULL, 0, 0, 0, NULL, G_LIST, NULL, A_POINTS },
	"the hardpoints to scatter (default every joint of every corner), each with its own tolerance after ':'", 0 };
static const struct gopt opt_quantities = { "quantities", O_VALUE,
	WORDS(A_QUANTITIES, "QUANTITY,...", qty_names, G_LIST),
	"the quantities (default roll, pitch, heave and each corner's K)", 0 };
static const struct gopt opt_rows = { "rows", O_VALUE, FILE_(A_ROWS, "FILE.csv|FILE.jsonl", 0),
	"write every sample (variant) as a row: FILE.csv as CSV, FILE.jsonl one JSON object a line (another "
	"name, the vehicle file loaded or a file kinestat did not write is refused)", 0 };
static const struct gopt opt_threads = { "threads", O_VALUE,
	{ "N", G_COUNT, NULL, 0, 1, PAR_MAXTHREADS, NULL, 0, NULL, A_THREADS },
	"the threads to solve on (default: the processors online)", 0 };
static const struct gopt opt_lhs = { "lhs", O_VALUE, { "N", G_COUNT, NULL, 0, 1, 1000000, NULL, 0, NULL, A_LHS },
	"a Latin hypercube of N variants over the factors' ranges instead of the full factorial", 0 };
static const struct gopt opt_study_ay = { "ay", O_VALUE, ACC(A_AY, "AY", 0),
	"the AY of the AY quantities (default: the last corner's, else 3 m/s^2)", 0 };
static const struct gopt opt_study_ax = { "ax", O_VALUE,
	{ "AX", G_NUMBER, NULL, 0, -100, 100, "m/s^2", 0, NULL, A_AX },
	"the AX of the AX quantities, < 0 braking, > 0 accelerating (default: the last load case's, brake, accel "
	"or corner AY ax=AX, else -5 m/s^2)", 0 };
/* opt points=... targets=...: the hardpoint synthesis */
static const struct gopt opt_synth_points = { "points", O_VALUE,
	{ "POINT[+POINT...][.AXES][:MM],...", G_TEXT, NULL, 0, 0, 0, NULL, 0, NULL, A_POINTS },
	"the hardpoints to move: front.N7.z (an axle: both sides mirrored; FL.N7.z one corner), the axes it may "
	"move along (default xyz), +-MM its box (default the vehicle file's strut_box for N1 and N3, else +-50 mm); "
	"front.N91+N92.z moves both points' z together", 0 };
static const struct gopt opt_targets = { "targets", O_VALUE,
	{ "QUANTITY=VALUE[+-BAND][@WEIGHT],...", G_TEXT, NULL, 0, 0, 0, NULL, 0, NULL, A_TARGETS },
	"the quantities of sens and their values: bump_steer_FL=0, rc_height_front=100@2 (weight 2), "
	"bump_steer_FL=0+-0.002 (a band)", 0 };
static const struct gopt opt_over = { "over", O_VALUE,
	{ "RANGE", G_WORD, ks_over_names, NVALS(ks_over_names), 0, 0, NULL, 0, NULL, A_OVER },
	"the targets along wheel travel, rack travel or AY, FROM TO STEP after it (least squares over the curve)", 0 };
static const struct gopt opt_keep = { "keep", O_VALUE,
	{ "QUANTITY<=VALUE,...", G_TEXT, NULL, 0, 0, 0, NULL, 0, NULL, A_CONSTRAINTS },
	"constraints that must hold (<= or >=), along the range where they change along it", 0 };

/* the charts' own words, for plot and export: each form's lead is the
 * chart's name (ks_chart_names), its id the chart; extra_pos, positionals
 * after each chart's own, each followed by a comma (CSV_FILE_AND), or
 * nothing */
#define CHART_POS(...) (const struct gspec[]){ __VA_ARGS__ { 0 } }
#define CHART(kind) .lead_of = &ks_chart_names[kind], .id = kind
#define CHART_FORMS(extra_pos, ...) \
	{ CHART(CH_ROLL), .pos = CHART_POS(extra_pos), .opts = OPTS(__VA_ARGS__), \
	  .help = "roll and pitch against the iterations of the last corner (paper Fig. 17)" }, \
	{ CHART(CH_SPRINGS), .pos = CHART_POS(extra_pos), .opts = OPTS(__VA_ARGS__), \
	  .help = "the four virtual-spring length changes against the iterations (Fig. 13)" }, \
	{ CHART(CH_CG), .pos = CHART_POS(extra_pos), .opts = OPTS(__VA_ARGS__), \
	  .help = "the CG position against the iterations (Figs. 14-15)" }, \
	{ CHART(CH_GRADIENT), \
	  .pos = CHART_POS(ACC(A_AY0, "AY0", 0), ACC(A_AY1, "AY1", 0), ACC(A_STEP, "STEP", G_OPTIONAL), extra_pos), \
	  .opts = OPTS(&opt_model, __VA_ARGS__), \
	  .help = "roll and pitch of corner at AY0 .. AY1 (STEP 0.5 m/s^2 by default), the roll gradient " \
		  "in deg/g (least squares, g = 9.80665) in the key" }, \
	{ CHART(CH_GEOMETRY), \
	  .pos = CHART_POS(TARGET(G_OPTIONAL), extra_pos), \
	  .opts = OPTS(GEOMETRY_OPTS __VA_ARGS__), \
	  .help = "hardpoints, links, arms (a trailing or semi-trailing arm's pivot axis NA-NB and its outline " \
		  "to the wheel centre, a three-link's ball joint NA to the wheel centre), struts, contact " \
		  "points, the wheels, the body's outline, the S_H axis " \
		  "of each corner (an arrow towards it when it runs outside the car) and the roll axis S_r, in " \
		  "3-D or seen from the front, the side or the top" }, \
	{ CHART(CH_SWEEP), .pos = CHART_POS(WORDS(A_QUANTITY, "PART", ks_sweep_charts, G_OPTIONAL), extra_pos), \
	  .opts = OPTS(__VA_ARGS__), \
	  .help = "the last sweep: every column but the wheel loads; loads: the four wheel loads of a " \
		  "sweep ay or ax (static + change, N) on one axis from 0, the acceleration where a wheel lifts off " \
		  "marked" }, \
	{ CHART(CH_LOADS), \
	  .pos = CHART_POS(ACC(A_AY0, "AY0", 0), ACC(A_AY1, "AY1", 0), ACC(A_STEP, "STEP", G_OPTIONAL), extra_pos), \
	  .opts = OPTS(&opt_model, __VA_ARGS__), \
	  .help = "each axle's roll stiffness (the roll moment its wheels carry per degree of roll) and " \
		  "lateral load transfer in the cornering equilibrium at AY0 .. AY1 (STEP 0.5 m/s^2 by " \
		  "default), with the bars and tyres; the AY where a wheel lifts off in the key" }, \
	{ CHART(CH_TRAVEL), \
	  .pos = CHART_POS(TARGET(0), TRAVEL_RANGE, QUANTITIES(ks_travel_quantities), extra_pos), \
	  .opts = OPTS(&opt_mode, __VA_ARGS__), \
	  .help = "the K&C sheet of wheel travel: columns of travel's rows against the travel (mm, + bump), " \
		  "QUANTITY by its name without the unit (default camber toe roll_centre)" }, \
	{ CHART(CH_STEER), \
	  .pos = CHART_POS(TRAVEL_RANGE, QUANTITIES(ks_steer_quantities), extra_pos), \
	  .opts = OPTS(&opt_steer_axle, __VA_ARGS__), \
	  .help = "steering: columns of steer curve's rows against the rack travel (mm, + left; default " \
		  "angle_left angle_right ackermann)" }, \
	{ CHART(CH_MC), .pos = CHART_POS(WORDS(A_QUANTITY, "QUANTITY", qty_names, G_OPTIONAL), extra_pos), \
	  .opts = OPTS(__VA_ARGS__), \
	  .help = "the histogram of one quantity of the last mc (its first unless named)" }, \
	{ CHART(CH_PITCH), \
	  .pos = CHART_POS(ACC(A_AX0, "AX0", 0), ACC(A_AX1, "AX1", 0), ACC(A_STEP, "STEP", G_OPTIONAL), extra_pos), \
	  .opts = OPTS(LC_OPTS, &opt_lc_ay, __VA_ARGS__), \
	  .help = "pitch (> 0 nose down) and heave (> 0 up) of the load case at AX0 .. AX1 (> 0 accelerating, " \
		  "< 0 braking; STEP 0.5 m/s^2 by default), as brake and accel solve it, and the roll with ay=; the " \
		  "pitch gradients in braking and in traction (deg/g, least squares) in the key" }, \
	{ CHART(CH_GG), \
	  .pos = CHART_POS(GG_MAX(A_AXMAX, "AXMAX"), GG_MAX(A_AYMAX, "AYMAX"), ACC(A_STEP, "STEP", G_OPTIONAL), extra_pos), \
	  .opts = OPTS(LC_OPTS, __VA_ARGS__), \
	  .help = "the g-g chart: contour lines of roll (> 0 right-hand about +X: a left turn rolls the body to " \
		  "the right) and of pitch (> 0 nose down) over the grid of AY -AYMAX .. AYMAX (across) and AX " \
		  "-AXMAX .. AXMAX (up: accelerating; STEP 0.5 m/s^2 by default)" }, \
	{ CHART(CH_FORCES), \
	  .pos = CHART_POS(WORDS(A_CORNER, "CORNER", ks_corner_names, 0), WORDS(A_ALONG, "ACCELERATION", ks_along_names, 0), \
		ACC(A_FROM, "FROM", 0), ACC(A_TO, "TO", 0), ACC(A_STEP, "STEP", G_OPTIONAL), extra_pos), \
	  .opts = OPTS(LC_OPTS, &opt_lc_ay, &opt_ax, __VA_ARGS__), \
	  .help = "the force in each link of CORNER (tension > 0; each by its points, carrier point first) " \
		  "and in its spring (compression > 0), as forces gives them, in the equilibrium at AY (ay) or AX " \
		  "(ax) from FROM to TO (m/s^2; STEP 0.5 m/s^2 by default), with ax= or ay= for the other one " \
		  "constant" }, \
	{ CHART(CH_SCREW), .pos = CHART_POS(WORDS(A_CORNER, "CORNER", ks_corner_names, 0), extra_pos), \
	  .opts = OPTS(GEOMETRY_OPTS __VA_ARGS__), \
	  .help = "the picture beside show screw CORNER: the corner's five constraint wrenches s1-s5 as their " \
		  "lines (each link's line through its two joints, drawn past both), the joints by name, the " \
		  "screw axis S_H labelled with its pitch (mm/rad) about its point nearest the contact point P, " \
		  "and P with its distance to the axis, to scale in 3-D or seen from the front, the side or the " \
		  "top" }, \
	{ CHART(CH_OPT), .pos = CHART_POS(extra_pos), .opts = OPTS(__VA_ARGS__), \
	  .help = "the targets of the last opt points=... before and after: along its range, or for targets at " \
		  "the design position along wheel travel -50 .. 50 mm, with the target's value" }

/* plot gg's half-widths of the grid, m/s^2 */
#define GG_MAX(id, name) { name, G_NUMBER, NULL, 0, 0, 100, "m/s^2", 0, NULL, id }
#define CSV_FILE FILE_(A_FILE, "FILE.csv", 0)
#define CSV_FILE_AND CSV_FILE,

/* set POINT X Y Z, or set POINT dx=MM dy=MM dz=MM (relative) */
#define SET_XYZ NUMBER(A_X, "X", "mm", G_OPTIONAL | G_TOGETHER), NUMBER(A_Y, "Y", "mm", G_OPTIONAL | G_TOGETHER), \
	NUMBER(A_Z, "Z", "mm", G_OPTIONAL | G_TOGETHER)
static const struct gopt opt_dx = { "dx", O_VALUE, MM(A_DX, "MM"), "move by this much along X (mm; axle: both sides)", 0 };
static const struct gopt opt_dy = { "dy", O_VALUE, MM(A_DY, "MM"), "along Y (the right side mirrored: +dy moves both outward)", 0 };
static const struct gopt opt_force = { "force", O_FLAG, FLAG(A_FORCE),
	"write the file anew, even over one written by hand (its comments go)", 0 };
static const struct gopt opt_history = { "history", O_FLAG, FLAG(A_HISTORY),
	"also the table of every iteration (roll, pitch, heave, CG, spring changes and forces)", 0 };
static const struct gopt opt_changed = { "changed", O_FLAG, FLAG(A_CHANGED),
	"only the results that changed (the others are counted)", 0 };
static const struct gopt opt_clear = { "clear", O_FLAG, FLAG(A_BASELINE_CLEAR), "forget the baseline", 0 };
static const struct gopt opt_view = { "view", O_VALUE, WORDS(A_VIEW, "VIEW", ks_plot_views, 0),
	"3d (the default), or seen from the front, the side or the top", 0 };
static const struct gopt opt_dz = { "dz", O_VALUE, MM(A_DZ, "MM"), "along Z", 0 };
/* set's keep=: the design's points (the default) or the parts, reassembled */
static const struct gopt opt_set_keep = { "keep", O_VALUE, WORDS(A_KEEP, "KEEP", ks_keep_names, 0),
	"points: the hardpoint moves in the design, every other point stays (the default); parts: a body mount "
	"moves with every part kept (the links' lengths, the arms, the wheel carrier's own points) and the "
	"corner is reassembled at the design wheel-centre height, so the carrier moves and static toe, camber, "
	"caster and KPI change as on the car", 0 };
/* mc's and doe's keep=: the parts (the default) or the design's points */
static const struct gopt opt_study_keep = { "keep", O_VALUE, WORDS(A_KEEP, "KEEP", ks_keep_names, 0),
	"parts: each corner is built from its parts and mounts and assembled at the design wheel-centre height "
	"(the default); points: the design's points moved as given, the others where they are", 0 };
/* sens's keep=: the design's points (the default) or the parts */
static const struct gopt opt_sens_keep = { "keep", O_VALUE, WORDS(A_KEEP, "KEEP", ks_keep_names, 0),
	"points (the default): each coordinate moves the design's point, the others where they are; parts: "
	"the corner is built from its parts with the point moved and assembled at the design wheel-centre "
	"height, so a body mount's tolerance moves static toe and camber as on the car", 0 };
/* forces CORNER fx= fy= fz=: the tyre force at the contact point */
#define FORCE_N(id, name) { name, G_NUMBER, NULL, 0, -LF_MAX_FORCE, LF_MAX_FORCE, "N", 0, NULL, id }
static const struct gopt opt_fx = { "fx", O_VALUE, FORCE_N(A_FX, "FX"), "the tyre force along X (N, + forward)", 0 };
static const struct gopt opt_fy = { "fy", O_VALUE, FORCE_N(A_FY, "FY"), "along Y (+ to the left)", 0 };
static const struct gopt opt_fz = { "fz", O_VALUE, FORCE_N(A_FZ, "FZ"), "along Z (+ up: more load on the wheel)", 0 };

/* a command's forms and their count: an array as long as its forms, with
 * no end marker (the table's pointers are relocated at every start, each
 * page of them a page fault: a smaller table starts a process faster) */
/* a form's positionals and options: arrays as long as they are, ended by
 * a spec of no name and by NULL (a form without leaves them NULL) */
#define POS(...) (const struct gspec[]){ __VA_ARGS__, { 0 } }
#define OPTS(...) (const struct gopt *const[]){ __VA_ARGS__, NULL }
#define FORMS(...) (const struct gform[]){ __VA_ARGS__ }, \
	(int)(sizeof (const struct gform[]){ __VA_ARGS__ } / sizeof (struct gform))

const struct command ks_commands[KC_NCOMMANDS] = {
	[KC_LOAD] = { "load", "load a vehicle file (Lua) as the live model",
	  "Loads FILE in the sandbox for vehicle files and makes it the live model. "
	  "A file that fails to load leaves the model as it was. Undoable.",
	  CMD_CHANGES_MODEL, cmd_load, NULL, FORMS( { .pos = POS(FILE_(A_FILE, "FILE", 0)) } ) },
	[KC_SAVE] = { "save", "save the live model as a vehicle file",
	  "Writes the live model as a Lua vehicle file that loads back to the identical model. "
	  "The file is written anew beside FILE and renamed over it: a symbolic link's target is "
	  "written, the permissions, owner and group are kept, and anything but a regular file is refused, "
	  "as is a read-only file or one whose owner or group the new file cannot keep. "
	  "A vehicle file written by hand keeps its comments and layout: only the numbers that changed are "
	  "rewritten, and a part added or taken away (an anti-roll bar, a tyre rate, bushings) is written "
	  "into its axle's table or taken out of it, and a right corner that no longer mirrors the left is "
	  "written as a corner of its own (FR = TYPE { ... }) after its axle's table, taken out again when "
	  "it mirrors the left once more; when a change has no place in it (or the file is no "
	  "vehicle file), the save is refused and says why, unless force (then the file is written anew); "
	  "so is a file that cannot be read, which cannot be told apart from one of the user's.",
	  CMD_NEEDS_VEHICLE, cmd_save, NULL, FORMS( { .pos = POS(FILE_(A_FILE, "FILE", 0)), .opts = OPTS(&opt_force) } ) },
	[KC_IMPORT] = { "import", "bring in a Project Chrono (Chrono::Vehicle) suspension or vehicle file",
	  "import chrono reads a Chrono::Vehicle JSON file (metres, the suspension's ISO frame, comments "
	  "allowed). A suspension template (DoubleWishbone, MacPhersonStrut, MultiLink, SemiTrailingArm, "
	  "ThreeLinkIRS) replaces the axle "
	  "axle= names (front or rear) of the live model, both sides: its hardpoints in mm, its wheel centre "
	  "keeping the axle's x, its contact points on the ground; the spring rate from Spring Coefficient "
	  "or the slope of Spring Curve Data at the design length; the tyre radius from tyre_radius=MM, else "
	  "the replaced axle's (its tyre_radius or wheel_center), else it is refused. A WheeledVehicle file "
	  "replaces the whole model with both its axles (tyre_radius= is then needed), O below its chassis's "
	  "CG. The record lists per axle what was read, where the rate came from, how it was placed, what is "
	  "approximate and what was not taken (masses, inertias, dampers, bushings, ...). A key given twice "
	  "in an object is refused; a Name that is not UTF-8 gets each such byte as its \\ddd escape, with "
	  "a warning. A file that fails leaves the model as it was; undo takes an import back.",
	  CMD_CHANGES_MODEL, cmd_import, "format",
	  FORMS( { .lead = "chrono", .id = IMPORT_CHRONO, .pos = POS(FILE_(A_FILE, "FILE.json", 0)),
	      .opts = OPTS(&opt_import_axle, &opt_tyre_radius),
	      .help = "a Chrono::Vehicle suspension template (one axle) or WheeledVehicle file (both)" } ) },
	[KC_SHOW] = { "show", "show the model or the last result",
	  "hardpoints: every corner's joints (the JSON and Lua also have each point's alias: aliases.FL.N1), "
	  "and where the corner has them its rocker (rocker.rod_on, rocker.rod1, .rod2, .axis1, .axis2, .spring1, "
	  ".spring2), its axle's heave spring (heave_spring.rate, .left, .right, as the file gives them) and the "
	  "link that carries its spring (spring_link, ujoint.chassis, .link), under the names set takes; "
	  "corners: S_H, r_s, motion ratio and K of each corner "
	  "(a corner whose spring acts through a rocker says so: its strut N1-N3 is not the spring, and the length, "
	  "ratio and K are the rocker's spring's); "
	  "vehicle: name, mass, CG, springs and the load setup (brake bias, drive, brakes, gravity; the default); result: the last cornering result; iterations: "
	  "its iterations; screw CORNER: one corner's screw quantities, explained.",
	  CMD_NEEDS_VEHICLE, cmd_show, NULL, FORMS( { .pos = POS(WORDS(A_TOPIC, "TOPIC", ks_show_topics, G_OPTIONAL)) },
	    { .lead = "screw", .id = SHOW_SCREW_FORM, .run = cmd_show_screw, .pos = POS(TARGET(0)),
	      .help = "one corner's S_H taken apart: v and w, its pitch and axis, the axis's point nearest the "
		      "contact point, the five constraint wrenches with their reciprocal products, and the motion "
		      "ratio and K from them (an axle: its left corner)" } ) },
	[KC_SET] = { "set", "move a hardpoint (mm), or set a tyre, bushing, anti-roll bar, rocker or heave spring",
	  "Moves a hardpoint, named as in the paper (N1, N3, N51, ...) or by its alias, to X Y Z, or by "
	  "dx=, dy=, dz= from where it is (set FL.N1 dy=+10). "
	  "On an axle (front.N3) both sides move, the right mirrored; on a corner (FL.N3) only that corner. "
	  "An axle whose two corners are of different types (a corner table of its own in the vehicle file) "
	  "is refused, naming both: set each corner. "
	  "The change is checked first: a singular linkage or a zero-length strut is refused. Undoable. "
	  "POINT may also be an elastic part, followed by one RATE: front.tyre_rate (N/mm, vertical), "
	  "front.bushing (N/mm on each of the five links), RL.bushings.N7 (one link, by its body joint), "
	  "front.antiroll_bar.rate (N m/deg; the bar is one piece, so FL names both its ends); or by X Y Z: "
	  "front.antiroll_bar.pivot, .arm, .link (the bar's points, the right end mirrored). "
	  "set front.antiroll_bar pivot X Y Z arm X Y Z link X Y Z rate R gives the axle a bar (or a new one: "
	  "the left end's points, the right mirrored, the drop link's lower end on the carrier); "
	  "set TARGET.antiroll_bar none, .tyre_rate none, .bushing none take the part away (a rigid tyre, "
	  "rigid links). A rate must be > 0, and one that leaves a drop link unable to "
	  "close or the carrier's compliance singular is refused, as is a bar whose pivot lies on its arm's end. "
	  "In the dashboard (or after select) a bare name is the selection's: with front selected, "
	  "set strut_upper dz=20 moves front.strut_upper, and Tab completes the selection's points. "
	  "A rocker's points by X Y Z: front.rocker.rod1, .rod2 (the rod's point on its member, on the rocker), "
	  ".axis1, .axis2 (the axis A, B), .spring1, .spring2 (the spring's point on the rocker, on the body), "
	  "the right rocker mirrored; the axle's heave spring: front.heave_spring.rate RATE (N/mm), "
	  ".left, .right X Y Z (its points on the two rockers, as the file gives them: not mirrored, and FL "
	  "names the axle's); a spring on a link: RL.ujoint.chassis, .link (its universal joint's axes). Each "
	  "needs its part in the vehicle file; a point on the rocker's axis, a rod or spring of zero length or "
	  "a rod that cannot turn the rocker is refused naming the point. "
	  "keep=parts moves a body mount as a plant would (set FL.N7 dy=1 keep=parts): every part keeps its "
	  "dimensions (a link's length, an arm about the axis through its mounts, the wheel carrier with its "
	  "points, W and the spindle among them) and the corner is closed again with the wheel centre at its "
	  "design height, so the carrier moves with it and the static toe, camber, caster and KPI change; "
	  "a spring through a rocker has its rocker turned on its axis's mounts until the pushrod closes at "
	  "its length (the spring's installed length and the motion ratio follow; the built rocker is the "
	  "design's from then on, its angle 0 there), a spring on a link rides on the link, which keeps its "
	  "shape; a point of the carrier is refused. keep=points (the default) moves the point in the design "
	  "alone.",
	  CMD_NEEDS_VEHICLE | CMD_CHANGES_MODEL, cmd_set, NULL,
	  FORMS( { .pos = POS(POINT_OR_PART, SET_XYZ), .opts = OPTS(&opt_dx, &opt_dy, &opt_dz, &opt_set_keep) } ) },
	[KC_SELECT] = { "select", "choose the axle or corner the dashboard shows",
	  "Selects front, rear, FL, FR, RL or RR for the dashboard's hardpoint panel.",
	  CMD_NEEDS_VEHICLE | CMD_SESSION, cmd_select, NULL, FORMS( { .pos = POS(TARGET(0)) } ) },
	[KC_ZOOM] = { "zoom", "give the dashboard's output panel the whole screen, and back",
	  "on gives the output panel (what commands print, a chart in the terminal) every row but the title, "
	  "message, status and command lines; off puts the panels back above it; no word turns it over (F3 "
	  "does the same). PgUp and PgDn scroll the panel by its height less a row. A chart in the terminal is "
	  "sized to the output panel; where the panel is too short for one it is drawn as tall as the whole "
	  "screen's panel, which zoom shows at once. Outside the dashboard it only says what it would do.",
	  CMD_SESSION, cmd_zoom, NULL, FORMS( { .pos = POS(WORDS(A_ZOOM, "on|off", ks_switch_names, G_OPTIONAL)) } ) },
	[KC_ANALYZE] = { "analyze", "the paper's linear kinestatics at lateral acceleration AY",
	  "Computes, in the design position, every quantity of the paper's numerical example: each "
	  "corner's constraint-wrench rank, S_H, r_s, r_H, motion ratio and K; Jp, n, Jrp, the stiffness "
	  "matrix; for the cornering wrench of AY (m/s^2, default 0) lambda, dl, D_r and the roll axis S_r.",
	  CMD_NEEDS_VEHICLE, cmd_analyze, NULL, FORMS( { .pos = POS(ACC(A_AY, "AY", G_OPTIONAL)) } ) },
	[KC_CORNER] = { "corner", "steady-state cornering to equilibrium",
	  "Solves the cornering equilibrium at AY (m/s^2, > 0 a left turn) by the paper's procedure: "
	  "apply the load the springs do not yet carry, take the linear kinestatic step, move the body, "
	  "close every corner exactly, update the Jacobians, until every virtual spring moves less than "
	  "1e-6 mm (for a load whose first step is below 1 mm, a millionth of that step, but not below the "
	  "rounding of the closed linkage). model=paper (default) applies the tyre forces to the body at the "
	  "contact points; model=linkage applies them to the wheel carriers (jacking forces). check also solves by "
	  "Newton on the virtual work and prints both answers and their difference. maxiter=N stops "
	  "after N steps (default 200) if the springs still move, and returns the state reached, marked "
	  "converged: no, with a warning (exit status 0). history adds the table of the iterations "
	  "(always in the JSON; show iterations shows the last one's). ax=AX adds a longitudinal "
	  "acceleration (> 0 accelerating, < 0 braking: a combined load case, as brake and accel; bias=, "
	  "drive=, brakes= say where its tyre forces go, always through the links); gravity=on adds the "
	  "weight m g at the CG and the springs' static preloads, which make the design position the "
	  "equilibrium under the weight alone.",
	  CMD_NEEDS_VEHICLE, cmd_corner, NULL,
	  FORMS( { .pos = POS(ACC(A_AY, "AY", 0)), .opts = OPTS(&opt_ax, LOAD_OPTS) } ) },
	[KC_BRAKE] = { "brake", "steady braking to equilibrium: pitch (dive), heave and the springs' forces",
	  "Solves the steady equilibrium under the deceleration DECEL (m/s^2, > 0 braking): corner 0 "
	  "ax=-DECEL. The d'Alembert force m DECEL acts forward at the CG; the braking force m DECEL splits "
	  "front/rear by the brake bias (bias=, the vehicle's brake_bias, else 0.6), equal left and right, "
	  "and always acts through the links: outboard brakes on the carrier at the contact point, inboard "
	  "ones at the wheel centre with the shaft's moment on the body (brakes=). The body is free in "
	  "heave, roll and pitch (pitch > 0 nose down); the springs' forces are the change from static "
	  "(compression > 0). gravity=on adds the weight and the springs' preload. check, maxiter and history "
	  "as for corner.",
	  CMD_NEEDS_VEHICLE, cmd_brake, NULL,
	  FORMS( { .pos = POS({ "DECEL", G_NUMBER, NULL, 0, 0, 100, "m/s^2", 0, NULL, A_AX }), .opts = OPTS(LOAD_OPTS) } ) },
	[KC_ACCEL] = { "accel", "steady acceleration to equilibrium: pitch (squat), heave and the springs' forces",
	  "Solves the steady equilibrium under the acceleration AX (m/s^2, > 0): corner 0 ax=AX. The "
	  "traction force m AX goes to the driven axle (drive=, the vehicle's drive, else rear; all splits it "
	  "by the front share) and acts through the drive shafts: on the carrier at the wheel centre, the "
	  "shaft's moment on the body. pitch < 0 is nose up (squat at the rear). Options as for brake.",
	  CMD_NEEDS_VEHICLE, cmd_accel, NULL,
	  FORMS( { .pos = POS({ "AX", G_NUMBER, NULL, 0, 0, 100, "m/s^2", 0, NULL, A_AX }), .opts = OPTS(LOAD_OPTS) } ) },
	[KC_SPRING] = { "spring", "switch a strut spring off or on, or set its rate",
	  "AXLE_OR_CORNER is FL, FR, RL, RR, or front/rear for both sides. off: the spring carries no "
	  "load; on: back to its rate; RATE: a new rate in N/mm. Undoable.",
	  CMD_NEEDS_VEHICLE | CMD_CHANGES_MODEL, cmd_spring, NULL,
	  FORMS( { .pos = POS(TARGET(0), { "RATE", G_WORD, ks_spring_settings, NVALS(ks_spring_settings), 0, SUSP_MAX_RATE, "N/mm", G_OR_NUMBER, NULL, A_RATE }) } ) },
	/* the lateral compliance of the wheel carriers in their bushings */
	[KC_COMPLIANCE] = { "compliance", "force compliance: toe, camber and the wheel's motion per kN or kN m",
	  "The wheel carrier's small motion under a side force of 1 kN at the contact point, towards the "
	  "vehicle's centreline, the body held: the carrier held by its bushings (bushing or bushings in the "
	  "vehicle file, or set), its strut spring and its anti-roll bar's end. Gives the toe change (deg/kN, "
	  "+ toe-in), the camber change (deg/kN, + top of the wheel outboard) and the contact point's lateral "
	  "motion (mm/kN, + towards the centreline) of every corner, or of AXLE_OR_CORNER's. The same for a "
	  "longitudinal force of 1 kN rearward (braking) at the contact point P (longitudinal_at_P) and at the "
	  "wheel centre W (longitudinal_at_W), with the contact point's motion along the force (mm/kN, + "
	  "rearward), and for an aligning moment of 1 kN m about the vertical that turns the wheel's front "
	  "outboard (aligning: deg per kN m); each with the contact point's motion in vehicle axes. A corner "
	  "without bushings, or whose strut spring is off, has none: the message names it.",
	  CMD_NEEDS_VEHICLE, cmd_compliance, NULL, FORMS( { .pos = POS(TARGET(G_OPTIONAL)) } ) },
	/* the statics dual of S_H: link, spring and joint forces */
	[KC_FORCES] = { "forces", "the forces in a corner's links, spring and joints under a tyre force",
	  "The forces that hold a wheel carrier in equilibrium under the tyre's force, from one 6x6 solve on "
	  "the lines of its five links (an arm as its two legs, from the ball joint to each pivot) and its "
	  "spring. forces CORNER puts the tyre force fx=, fy=, fz= (N, vehicle axes; one left out is 0) at "
	  "the contact point P of the corner at rest (the design position, or the steered rest), the body "
	  "held. forces alone takes every corner in the equilibrium of the last load case (corner, brake, "
	  "accel): its tyre forces, the vertical load the change plus, with gravity, the static load, a "
	  "longitudinal force at the wheel centre W where the load case puts it there (its moment goes to "
	  "the body through the shaft), and the whole tyre force on the carrier also after model=paper (a "
	  "note then says how far the springs' forces differ from the load case's). It gives each link by "
	  "its points, carrier point first (N4-N51), with its axial force, + in tension (it pulls the "
	  "carrier towards the body); the spring's force, + in compression; each link's joint's force on "
	  "the carrier and its magnitude (the ball joints N4 and N8 of a double wishbone: both legs "
	  "together); a MacPherson strut's side load at the top mount; the rack force (the tie rod's force "
	  "on its body joint along +Y; a rear axle's: its toe link's); and the residual of the carrier's equilibrium (force, and moment "
	  "about O). With the spring or an anti-roll bar's drop link on the lower arm, the arm's legs are no "
	  "two-force members: its ball joint's load is given instead, and with the spring the body's "
	  "reactions at the arm's pivots. A joint at the body (a trailing arm's revolute, a three-link's ball "
	  "joint) gives its resultant on the carrier: a force through its point and a revolute's couple normal "
	  "to its axis (N mm). A spring through a rocker acts along the rocker's rod, whose force (+ in "
	  "compression) the rocker's balance about its axis gives. An anti-roll bar's end shares a corner's "
	  "load with the spring by their rates, the bar's other end held.",
	  CMD_NEEDS_VEHICLE, cmd_forces, NULL,
	  FORMS( { .pos = POS(WORDS(A_CORNER, "CORNER", ks_corner_names, G_OPTIONAL)),
	      .opts = OPTS(&opt_fx, &opt_fy, &opt_fz) } ) },
	[KC_OPT] = { "opt", "optimise the strut mounts (paper eq. 36, Table 6), or move any hardpoints until the "
	  "geometry meets its targets",
	  "opt strut searches the strut joints N1 and N3 of an axle (left side; the right mirrors it) inside the "
	  "strut_box of the vehicle file for the largest virtual-spring stiffness K (NLopt LD_SLSQP with the "
	  "analytic gradient, multi-start), and shows the mounts before and after, K, its gain and the "
	  "evaluations; both does each axle. objective=roll minimises instead the cornering roll at AY "
	  "(default 3 m/s^2; model=paper by default) over the mounts (NLopt LN_BOBYQA), beside the roll, "
	  "pitch and K of the max-K optimum. It proposes and leaves the model alone; with apply the optimum "
	  "is written into the live model (one undo step). A long run shows its progress; Ctrl-C stops it "
	  "and leaves the model unchanged. "
	  "opt points=... targets=... synthesises hardpoints: it moves the coordinates points= names (front.N7.z; "
	  "an axle's point on both sides, the right mirrored; front.N91+N92.z moves two points together; "
	  "front.N91.yz two coordinates), each inside its box (:MM for +-MM, else the vehicle file's strut_box "
	  "for N1 and N3, else +-50 mm), until the quantities targets= names (those of sens, by name, by their "
	  "key with the unit, or without the corner, which is then the first point's: bump_steer_deg_per_mm) "
	  "reach their values, in the least squares: each deviation counted in its unit's tolerance (deg/mm "
	  "0.001, mm 1, deg 0.1, % 1, N/mm 1, a ratio 0.01) times its weight (@W); a band VALUE+-B counts only "
	  "outside it. over=travel FROM TO STEP (mm of wheel travel, both wheels in bump), over=steer (mm of "
	  "rack) or over=ay (m/s^2) takes every target that changes along the range at each step (least squares "
	  "over the curve); the others stay at the design position; ay= is the AY of the AY quantities (default: "
	  "the last corner's, else 3 m/s^2), ax= the AX of the AX quantities (default: the last load case's, "
	  "else -5 m/s^2). keep=QUANTITY<=VALUE or >=VALUE must hold "
	  "(along the range where it changes). NLopt LD_SLSQP with bounds and the keeps as inequality "
	  "constraints; its gradients exact through the screws for the wheel geometry, roll centre, roll steer "
	  "and camber, K and ratio at the design position, else by central differences (0.001 mm) of the exact "
	  "closure (curves along a range, the other quantities); from the points "
	  "as they are; when that meets every target it is the answer (the nearest), else the best of further "
	  "runs from a quasi-random screening of the boxes. The record has the rows points {point, axis, before, "
	  "after, move, box_min, box_max, on_box} (mm, an axle's left corner) and targets {quantity, target, "
	  "band, weight, along, before, after, worst_after, met, gradient} (along a range before and after are "
	  "the RMS deviation from the target; gradient exact, differences or none), whether every target was "
	  "met, what it missed by, which box limits bind and which targets none of the points can move "
	  "(independent); plot opt draws the curves before and after. Ctrl-C keeps the best point so far (with apply, "
	  "applied). "
	  "NLopt is opened the first time an optimisation runs; where it is "
	  "not installed, opt says so, naming the library, and the rest of kinestat works.",
	  CMD_NEEDS_VEHICLE | CMD_CHANGES_MODEL, cmd_opt, "kind of optimisation",
	  FORMS( { .lead = "strut", .id = OPT_STRUT,
	      .pos = POS(WORDS(A_AXLE, "AXLE", ks_opt_axle_names, 0), ACC(A_AY, "AY", G_OPTIONAL)),
	      .opts = OPTS(&opt_objective, &opt_model, &opt_apply),
	      .help = "the strut mounts N1 and N3 of an axle inside its strut_box, for the largest K or the least roll" },
	    { .id = OPT_SYNTH,
	      .pos = POS(NUMBER(A_FROM, "FROM", NULL, G_OPTIONAL | G_TOGETHER), NUMBER(A_TO, "TO", NULL, G_OPTIONAL | G_TOGETHER),
		NUMBER(A_STEP, "STEP", NULL, G_OPTIONAL | G_TOGETHER)),
	      .opts = OPTS(&opt_synth_points, &opt_targets, &opt_over, &opt_keep, &opt_study_ay, &opt_study_ax,
			&opt_model, &opt_apply),
	      .help = "hardpoint synthesis: move the points, each inside its box, until the targets are met (least "
		      "squares), at the design position or along over=travel|steer|ay FROM TO STEP, keep= holding" } ) },
	[KC_SWEEP] = { "sweep", "tabulate cornering against AY, a load case against AX, or K and roll against one "
	  "hardpoint coordinate",
	  "sweep ay tabulates the cornering equilibrium (roll, pitch, heave, the four strut forces and the "
	  "four wheel loads load_FL_N ..., static + change as corner gives them, lift_off when one is <= 0) at "
	  "AY0, AY0+STEP, ... AY1 (m/s^2). sweep ax does the same for the steady load case at AX0, "
	  "AX0+STEP, ... AX1 (m/s^2, < 0 braking, > 0 accelerating; pitch > 0 nose down, heave > 0 up), "
	  "each row as brake, accel or corner AY ax=AX solves it, with their options (bias=, drive=, "
	  "brakes=, gravity=, model=) and ay= for a constant AY beside it. sweep front.N3 z 600 750 10 moves "
	  "one coordinate of a hardpoint "
	  "(named as in set: on an axle both sides, the right mirrored) over FROM..TO (mm) in a copy of the "
	  "model and tabulates K and the motion ratio of the corners it moves and the roll and pitch of the "
	  "linear kinestatics (as analyze) at the current AY: ay=AY, else the AY of the last corner, else "
	  "3 m/s^2; corner adds the equilibrium roll and pitch (as corner). The live model is left exactly "
	  "as it was. A long sweep shows its progress; Ctrl-C stops it, keeping the steps finished in order "
	  "and saying where it stopped. plot sweep draws the last sweep (plot sweep loads its wheel loads), "
	  "export sweep writes it.",
	  CMD_NEEDS_VEHICLE, cmd_sweep, NULL,
	  FORMS( { .lead = "ay", .id = SWEEP_AY, .pos = POS(ACC(A_AY0, "AY0", 0), ACC(A_AY1, "AY1", 0), ACC(A_STEP, "STEP", 0)),
	      .opts = OPTS(&opt_model, &opt_threads), .help = "the cornering equilibrium at each AY" },
	    { .lead = "ax", .id = SWEEP_AX, .pos = POS(ACC(A_AX0, "AX0", 0), ACC(A_AX1, "AX1", 0), ACC(A_STEP, "STEP", 0)),
	      .opts = OPTS(LC_OPTS, &opt_lc_ay, &opt_threads),
	      .help = "the equilibrium at each AX (> 0 accelerating, < 0 braking), as brake and accel solve it" },
	    { .id = SWEEP_POINT,
	      .pos = POS(POINT, { "AXIS", G_AXIS, NULL, 0, 0, 0, NULL, 0, NULL, A_AXIS }, MM(A_FROM, "FROM"), MM(A_TO, "TO"),
		       MM(A_STEP, "STEP")),
	      .opts = OPTS(&opt_ay, &opt_model, &opt_equilibrium, &opt_threads),
	      .help = "K, motion ratio and roll with one hardpoint coordinate at each value" } ) },
	/* ---- wheel geometry, travel and steering ---- */
	[KC_GEOMETRY] = { "geometry", "wheel geometry: alignment, kingpin, roll centres, their rates",
	  "For every corner (or those of AXLE_OR_CORNER) in the position at rest (steered if a rack has moved): "
	  "camber, toe, caster, kingpin inclination, scrub radius, mechanical trail, kingpin offset at the wheel "
	  "centre, the spin axis, camber gain and bump steer per mm of wheel travel, the front- and side-view "
	  "instant centres and swing-arm lengths, motion ratio and K (a spring through a rocker: also the rocker's "
	  "rod_on, rocker_deg_per_mm, its turn per mm of bump at the contact point, rocker_angle_deg, + right-hand "
	  "about its axis A -> B from the design, and spring_length_mm); for each axle the kinematic roll centre, "
	  "its migration per mm of parallel travel and the track; for the whole vehicle the roll axis through "
	  "the two roll centres. ISO 8855 axes; camber + top out, toe + in, caster + top rearward, KPI + top "
	  "inboard, scrub + the axis meets the ground inboard of the contact point, trail + ahead of it. It "
	  "says which corners take the default wheel (no wheel_center, spindle or tyre_radius in the file) "
	  "and where a kingpin without ball joints (multi-link) comes from. The rest of a K&C sheet: each "
	  "corner's side-view slopes tan(theta) = v_x / v_z of the contact point P and the wheel centre W as the "
	  "wheel rises (+ forward), the wheelbase change per mm (+ longer), roll camber and roll steer per deg of "
	  "body roll towards the wheel (opposite wheel travel, to the ground), the wheel rate (with the vehicle's "
	  "gravity on, K plus the springs' preload's share F0 d(ratio)/dz, with F0), the ride rate (the wheel rate "
	  "in series with the tyre), the sprung mass (the static load over g) and the ride frequency; each axle's "
	  "roll steer (+ the wheels steer left per deg of roll, left side up) and its anti-features: "
	  "anti_braking_pct (anti-dive at the front, anti-lift at the rear: 100 tan(theta) (L/h) times the axle's "
	  "share of the braking by the brake bias, tan(theta) of P for outboard brakes, of W for inboard ones; "
	  "+ resists the pitch) and anti_traction_pct (anti-lift at the front, anti-squat at the rear, at W "
	  "through the shafts; null when the axle is not driven), each axle's mean of left and right; the "
	  "vehicle's wheelbase L, CG height h, brake bias, drive and brakes, and the body's heave rate (N/mm) "
	  "and pitch rate about the CG (N m/deg) on the four ride rates.",
	  CMD_NEEDS_VEHICLE, cmd_geometry, NULL, FORMS( { .pos = POS(TARGET(G_OPTIONAL)) } ) },
	[KC_TRAVEL] = { "travel", "wheel geometry against wheel travel, each step closed exactly",
	  "Moves the wheel centres of the axle of AXLE_OR_CORNER (an axle: its left corner leads) by FROM, "
	  "FROM+STEP, ... TO mm of wheel travel relative to the body (+ bump), both wheels together "
	  "(mode=bump) or the other by minus the travel (mode=roll), closes each carrier exactly at each "
	  "step and tabulates the lead wheel's alignment, kingpin, motion ratio and K with the axle's roll "
	  "centre and track change, measured against the ground, and the K&C sheet's figures of geometry in "
	  "each position: the lead wheel's side-view slopes, roll camber, roll steer and wheelbase change, the "
	  "axle's anti-braking and anti-traction percentages (- when the axle is not driven); an axle whose springs act "
	  "through rockers adds the rocker's rate (deg/mm), its angle (deg, + right-hand about its axis) and the "
	  "spring's length, the rocker's angle closed exactly from its rod's length. A travel beyond the linkage's reach ends "
	  "the rows with a note naming the travel and the link (the rows before it are kept). The model is "
	  "left as it was; Ctrl-C stops it.",
	  CMD_NEEDS_VEHICLE, cmd_travel, NULL,
	  FORMS( { .pos = POS(TARGET(0), TRAVEL_RANGE), .opts = OPTS(&opt_mode) } ) },
	[KC_STEER] = { "steer", "move the steering rack, or tabulate steering against rack travel",
	  "steer RACK_MM moves the rack of an axle (default front) by RACK_MM mm (+ to the left: the tie rods' "
	  "body joints move along Y), each carrier closed exactly with the wheel held on the road, and shows "
	  "the road-wheel steer angles left and right (+ to the left), the Ackermann percentage (100 "
	  "Ackermann, 0 parallel steer) and the steer ratio in degrees of road wheel per mm of rack. geometry, "
	  "corner and analyze then work in the steered position. Undoable; steer -RACK_MM comes back. steer "
	  "curve tabulates the same at rack travels FROM..TO (mm from straight ahead) and leaves the model "
	  "alone.",
	  CMD_NEEDS_VEHICLE | CMD_CHANGES_MODEL, cmd_steer, NULL,
	  FORMS( { .lead = "curve", .id = STEER_CURVE, .pos = POS(TRAVEL_RANGE), .opts = OPTS(&opt_steer_axle),
	      .help = "steer angles, Ackermann and steer ratio at each rack travel; the model is left alone" },
	    { .id = STEER_MOVE, .pos = POS(MM(A_RACK, "RACK_MM")), .opts = OPTS(&opt_steer_axle),
	      .help = "move the rack by RACK_MM mm (relative, undoable)" } ) },
	/* ---- the studies: which hardpoint matters, and how much it can vary ---- */
	[KC_SENS] = { "sens", "the derivative of a quantity with respect to every hardpoint coordinate, ranked",
	  "Moves every hardpoint coordinate of every corner by +-step (default 0.5 mm) in a copy of the model, "
	  "solves each exactly, and ranks the central differences of QUANTITY by their magnitude, with their "
	  "units (deg/mm, N/mm per mm, ...). side=both (default) moves an axle's left and right point as "
	  "mirrors, side=left the left corner's alone. keep=parts assembles each moved corner from its parts "
	  "(as mc and doe do) instead of moving the design's point. AY (default the last corner's, else 3 m/s^2) is that of "
	  "the AY quantities (roll, pitch, heave, roll_linear, wheel_load_FL ..., load_transfer_front and _rear, "
	  "spring_force_FL ..., max_link_force_FL ...). The JSON has rows {point, axis, derivative, unit}. "
	  "The quantities (of mc and doe too): roll, pitch, heave (the equilibrium at AY), roll_linear (the linear "
	  "kinestatics at AY), each corner's K_FL and ratio_FL, roll_gradient (deg/g), front_roll_share (%), "
	  "rc_height_front and rc_height_rear, each corner's camber_gain_FL and bump_steer_FL (deg/mm), caster_FL, "
	  "kpi_FL, camber_FL and toe_FL (deg) and scrub_FL (mm), roll_stiffness_front and roll_stiffness_rear "
	  "(N m/deg), and at the equilibrium at AY each wheel's wheel_load_FL (N, static + change) and each axle's "
	  "load_transfer_front and load_transfer_rear (N, + towards the right wheel); the K&C sheet at rest: "
	  "anti_braking_front (anti-dive) and anti_braking_rear (anti-lift under braking), anti_traction_front "
	  "(anti-lift) and anti_traction_rear (anti-squat) under traction (%, 0 for an axle that is not driven), "
	  "each wheel's roll_steer_FL (deg of toe, + in) and roll_camber_FL (deg, + top outboard, to the ground) per "
	  "deg of body roll towards that wheel, and its ride_frequency_FL (Hz); and at the equilibrium at AY, as "
	  "forces gives them after corner AY (the whole tyre force on the carrier), each corner's spring_force_FL "
	  "(N, compression +) and max_link_force_FL (N, the largest |force| of its two-force links, tension or "
	  "compression; a corner held by joints at the body alone has none); and at the equilibrium of braking "
	  "(AX < 0) or traction (AX > 0) at AX, as brake and accel give it (AY 0, the vehicle's brake bias, "
	  "drive, brakes and gravity), pitch_ax (deg, + nose down), heave_ax (mm, + up) and each wheel's "
	  "wheel_load_ax_FL (N, static + change). ax= is the AX of these: else the last load case's (brake, "
	  "accel, corner AY ax=AX), else -5 m/s^2.",
	  CMD_NEEDS_VEHICLE, cmd_sens, NULL,
	  FORMS( { .pos = POS(QUANTITY, ACC(A_AY, "AY", G_OPTIONAL)),
	      .opts = OPTS(&opt_study_ax, &opt_side, &opt_sens_step, &opt_top, &opt_model, &opt_sens_keep,
			&opt_threads) } ) },
	[KC_MC] = { "mc", "Monte Carlo tolerance analysis: the scatter of the results under hardpoint tolerances",
	  "Solves N samples of the model, each with every chosen coordinate (points=, default "
	  "every point of every corner but the contact point and each link's dimensions, each corner apart) "
	  "moved by a random deviation: normal with tol = "
	  "3 sigma (default 0.5 mm), or uniform on +-tol. With keep=parts (the default) a sample is built as a "
	  "plant builds it: a body point's deviation moves its mount, a carrier point's (W and the spindle "
	  "among them) the point on the carrier, a link's its length (d_FL_N6-N7_l_mm; an arm's ball joint "
	  "from its first pivot, N8-N91, and from its pivot axis, N8-N91-N92), a body point's copy on the "
	  "carrier where the carrier holds a joint of its own (a revolute arm's pivots on the arm, a strut's "
	  "top mount for its tube's axis: RL.NA@carrier), and each corner is assembled "
	  "by exact closure with the wheel centre at its design height, so static toe, camber, caster, KPI "
	  "and the roll centre scatter; a spring's rocker turns until its pushrod closes at its length (which "
	  "scatters too: d_FL_rocker.rod_l_mm), so the motion ratio scatters, and a spring's link keeps its "
	  "shape. keep=points moves the design's joints as given (static toe and camber then stay). A sample's deviations depend on the seed and its "
	  "index only, so a seed gives the same samples whatever the threads or the shards. Shows each "
	  "quantity's mean, standard deviation, 1/5/50/95/99 percentiles, min and max, and the coordinates "
	  "that move it most (Spearman's rank correlation). The quantities are those of sens; the AY of the "
	  "AY quantities is ay=, else the last corner's, else 3 m/s^2, and the AX of the AX quantities "
	  "(pitch_ax, heave_ax, wheel_load_ax_FL ...) ax=, else the last load case's, else -5 m/s^2. A sample "
	  "that cannot be solved is "
	  "counted and "
	  "left out; if all fail, mc fails. rows= keeps every sample. With kinestat --shard K/N it solves "
	  "the K-th of N contiguous shares of the samples. mc summary FILE gives the statistics of a rows "
	  "file (of merged shards). Ctrl-C keeps the finished samples and says so: the record has the samples "
	  "asked and those done (solved + failed). plot mc draws a histogram.",
	  CMD_NEEDS_VEHICLE, cmd_mc, "form",
	  FORMS( { .lead = "summary", .id = MC_SUMMARY, .pos = POS(FILE_(A_FILE, "FILE", 0)),
	      .help = "the statistics and contributions of a rows file of mc (CSV or JSON lines); a quantity "
		      "without a value is unknown; at most mc's 527 columns, lines of 67456 bytes" },
	    { .id = MC_RUN, .pos = POS({ "N", G_COUNT, NULL, 0, 1, 100000000, NULL, 0, NULL, A_COUNT }),
	      .opts = OPTS(&opt_tol, &opt_dist, &opt_seed, &opt_points, &opt_quantities, &opt_rows, &opt_threads,
			&opt_study_ay, &opt_study_ax, &opt_model, &opt_study_keep),
	      .help = "solve N samples and give their statistics" } ) },
	[KC_DOE] = { "doe", "a design of experiments over hardpoint coordinates: one row per variant",
	  "doe front.N3.z 650 700 10 rear.N3.x -1500 -1400 50 solves every combination (full factorial) "
	  "of the factors' values FROM, FROM+STEP, ... TO; with lhs=N a Latin hypercube of N variants over "
	  "the factors' ranges (STEP may be left out), drawn with seed=S. With keep=parts (the default) a "
	  "factor on a body point moves its mount with the parts kept and one on a carrier point the point on "
	  "the carrier, each corner assembled at the design wheel-centre height, its rocker or spring link "
	  "with it (as set POINT keep=parts); "
	  "keep=points moves the design's point as given. A factor on an axle moves both "
	  "sides, mirrored; a coordinate may be a factor once (FL.N3.z twice, or front.N3.z and FL.N3.z, "
	  "is refused, as a point given twice in mc's points=). doe FILE.lua reads the design from a Lua "
	  "file of data (run in the vehicle-file sandbox): return { factors = { {\"front.N3.z\", 650, 700, "
	  "10}, ... }, lhs = N, seed = S, quantities = {...} }. Each row has the variant, its factor values "
	  "and the quantities (those of sens); a variant that cannot be solved has none. The AY of the AY "
	  "quantities is ay=, else the last corner's, else 3 m/s^2; the AX of the AX quantities ax=, else the "
	  "last load case's, else -5 m/s^2. rows= writes them; kinestat "
	  "--shard K/N solves one share. Ctrl-C keeps the variants finished in order and says so (the "
	  "variants asked and those done).",
	  CMD_NEEDS_VEHICLE, cmd_doe, NULL,
	  FORMS( { .pos = POS({ "FILE.lua|POINT.AXIS FROM TO STEP", G_TEXT, NULL, 0, 0, 0, NULL, G_REST | G_REST_WORDS, NULL, A_DESIGN }),
	      .opts = OPTS(&opt_lhs, &opt_seed, &opt_quantities, &opt_rows, &opt_threads, &opt_study_ay, &opt_study_ax,
			&opt_model, &opt_study_keep) } ) },
	[KC_PLOT] = { "plot", "draw a chart with gnuplot (window, terminal or file)",
	  "Without to, a window opens where one can (DISPLAY or WAYLAND_DISPLAY and a gnuplot window "
	  "terminal), else the chart is drawn in the terminal (sixel where known to work or "
	  "KINESTAT_SIXEL=1, else text). size WxH: pixels (default 800x600; PDF at 100 per inch), "
	  "characters in the terminal (at most 1024x1024). A file is replaced as by save, once gnuplot has "
	  "drawn it whole, and only a PNG, SVG or PDF file (or an empty one). gnuplot must be on PATH; the "
	  "result holds the data drawn. With a baseline pinned, the charts of curves (travel, steer, "
	  "gradient, loads, pitch, forces, sweep) draw the baseline's curves beside the live model's, each "
	  "in its curve's colour, dashed, titled KEY, baseline; their rows hold them as baseline_KEY. So do "
	  "roll, springs and cg (the baseline solved at the last corner's load case) and gg (its contour "
	  "lines at the same levels, dashed, unlabelled); geometry draws the baseline's links, arms and "
	  "struts dashed and faded and its hardpoints as open circles (baseline_x_mm ...); mc marks the "
	  "design's nominal value with a solid line and the baseline's with a dashed one, each named in the "
	  "key with its value (nominal, baseline_nominal).",
#define GEOMETRY_OPTS &opt_view, /* plot geometry view= (not export's: its rows are the same in every view) */
	  CMD_NEEDS_VEHICLE, cmd_plot, "chart", FORMS( CHART_FORMS(, &opt_to, &opt_size) ) },
#undef GEOMETRY_OPTS
#define GEOMETRY_OPTS
	[KC_EXPORT] = { "export", "write the data behind a chart as CSV",
	  "Writes exactly the rows the chart of plot draws: a header of column names with their units "
	  "(roll_deg, dl_FL_mm, ...), numbers with 10 significant digits. Needs no gnuplot. FILE ends in "
	  ".csv; a file is replaced as by save, and only a CSV kinestat wrote (its header tells) or an "
	  "empty one, never the vehicle file loaded; a device, a FIFO or /dev/stdout is written in place.",
	  CMD_NEEDS_VEHICLE, cmd_export, "chart", FORMS( CHART_FORMS(CSV_FILE_AND, &opt_csv_to) ) },
	[KC_REPORT] = { "report", "write a K&C report of the live model: a PDF to circulate or one HTML page",
	  "Writes the vehicle and its hardpoints, the wheel geometry at rest (geometry: camber, toe, caster, "
	  "KPI, scrub, roll centres, anti-features), charts of camber, toe, caster, KPI, scrub and roll centre "
	  "against bump (-50 .. 50 mm) and roll travel of each axle and of the steer angles against the rack "
	  "(-40 .. 40 mm), the linear kinestatics with the roll-stiffness split (analyze AY), roll and pitch "
	  "against AY (plot gradient 0 8), each axle's roll stiffness and load transfer (plot loads 0 8), pitch "
	  "and heave against AX (plot pitch -6 6), the compliance, the forces in the links and struts at the "
	  "cornering equilibrium of AY (forces) and against AY (plot forces FL ay 0 8), the four struts' forces "
	  "with roll, pitch and heave against AY and AX (sweep ay 0 8 0.5, sweep ax -6 6 0.5, plot sweep); with "
	  "a baseline pinned every chart draws the baseline's curves beside the live ones (dashed) and a last "
	  "page gives compare AY (the results and the hardpoints moved). Each table is the command's own, each "
	  "chart plot's; a section whose command fails (compliance without bushings) is left out with its "
	  "message on its page and in left_out. FILE.pdf: text pages on A4 (or paper=letter) and a landscape "
	  "page a chart, drawn by gnuplot (pdfcairo) and joined by pdfunite (poppler-utils); FILE.html: one page "
	  "with nothing outside it, the tables as HTML tables and the charts as inline SVG (paper= does not "
	  "apply). AY: the tables' lateral acceleration (default 3 m/s^2). The file is written whole and renamed "
	  "into place, and only over a PDF or a report kinestat wrote (or an empty file), never the vehicle file "
	  "loaded. The live model and the last results (corner's, sweep's) are unchanged; Ctrl-C stops it and "
	  "writes nothing. gnuplot must be on PATH.",
	  CMD_NEEDS_VEHICLE, cmd_report, NULL,
	  FORMS( { .pos = POS(FILE_(A_FILE, "FILE.pdf|FILE.html", 0)), .opts = OPTS(&opt_paper, &opt_report_ay) } ) },
	[KC_UNDO] = { "undo", "take back the last change of the model",
	  "Restores the model exactly as it was before the last load, set, spring or applied optimisation. "
	  "The history keeps 16 MiB of changes (3393); the change that finds it full drops the oldest "
	  "quarter and says so (undo history, in the JSON undo_history).",
	  CMD_NEEDS_VEHICLE | CMD_CHANGES_MODEL, cmd_undo, NULL, FORMS( { 0 } ) },
	[KC_REDO] = { "redo", "redo the last change taken back", "Re-applies the last undone change.",
	  CMD_NEEDS_VEHICLE | CMD_CHANGES_MODEL, cmd_redo, NULL, FORMS( { 0 } ) },
	/* ---- what-if, teaching ---- */
	[KC_BASELINE] = { "baseline", "pin the design as it is, to compare against",
	  "Keeps a copy of the live model as the baseline: compare then shows every result of the baseline "
	  "beside the live model's, and the dashboard each figure's change since it. clear forgets it. "
	  "The model is left alone. A load of another file or the import of a whole Chrono vehicle clears it "
	  "(in a terminal kinestat asks first; y keeps it), and undo of that load pins it again; the same file "
	  "loaded again keeps it.",
	  CMD_NEEDS_VEHICLE | CMD_SESSION, cmd_baseline, NULL, FORMS( { .opts = OPTS(&opt_clear) } ) },
	[KC_COMPARE] = { "compare", "the baseline's results beside the live model's, with their change",
	  "Computes every named result (the quantities of sens: roll, pitch and heave at the cornering "
	  "equilibrium of AY, the linear roll, each corner's K and motion ratio, the wheel geometry, the roll "
	  "stiffness, the wheel loads and load transfer, and pitch, heave and the wheel loads under braking or "
	  "traction at AX) for the baseline and for the live model, and lists "
	  "them with their change, then what was moved or changed between the two; changed lists only the "
	  "results that changed. AY: the last corner's, else 3 m/s^2; ax=: the AX of the AX results, else the "
	  "last load case's (brake, accel, corner AY ax=AX), else -5 m/s^2; model= as for corner. Needs a "
	  "baseline.",
	  CMD_NEEDS_VEHICLE | CMD_SESSION, cmd_compare, NULL,
	  FORMS( { .pos = POS(ACC(A_AY, "AY", G_OPTIONAL)), .opts = OPTS(&opt_study_ax, &opt_model, &opt_changed) } ) },
	[KC_EXPLAIN] = { "explain", "walk through the paper's equations with the live vehicle's numbers",
	  "Each step of the computation in the paper's order: what it means in words, its formula and the "
	  "live vehicle's numbers. analyze: eqs. 12-35 at AY (default 3 m/s^2), the front-left corner for "
	  "the corner steps; corner: the iterations of the cornering at AY; opt: eq. 36 and its gradient for "
	  "the first axle with a strut_box; anti: the anti-features of geometry, from the front-left and "
	  "rear-left S_H to the side-view slopes of P and W, the load transfer and the percentages.",
	  CMD_NEEDS_VEHICLE, cmd_explain, "topic",
	  FORMS( { .lead_of = &ks_commands[KC_ANALYZE].name, .id = EXPLAIN_ANALYZE, .pos = POS(ACC(A_AY, "AY", G_OPTIONAL)),
	      .help = "the linear kinestatics, eqs. 12-35" },
	    { .lead_of = &ks_commands[KC_CORNER].name, .id = EXPLAIN_CORNER, .pos = POS(ACC(A_AY, "AY", G_OPTIONAL)),
	      .help = "the cornering iteration (Fig. 11)" },
	    { .lead_of = &ks_commands[KC_OPT].name, .id = EXPLAIN_OPT, .help = "the strut-mount optimisation, eq. 36" },
	    { .lead = "anti", .id = EXPLAIN_ANTI,
	      .help = "anti-dive, anti-lift and anti-squat from each corner's S_H (geometry's anti-features)" } ) },
	[KC_RUN] = { "run", "run a Lua study on the live model",
	  "Runs SCRIPT.lua with the standard Lua library and the kinestat API; ARGS are in `arg`.",
	  CMD_SESSION, cmd_run, NULL,
	  FORMS( { .pos = POS(FILE_(A_SCRIPT, "SCRIPT.lua", 0), { "ARGS", G_TEXT, NULL, 0, 0, 0, NULL, G_REST, NULL, A_ARGS }) } ) },
	[KC_HELP] = { "help", "list the commands, or explain one",
	  "Without an argument lists every command; with one shows its synopsis and description; help terms "
	  "is the glossary of the paper's symbols and the engineering words.",
	  0, cmd_help, NULL,
	  FORMS( { .pos = POS({ "COMMAND", G_COMMAND, NULL, 0, 0, 0, NULL, G_OPTIONAL, NULL, A_COMMAND }) },
	    { .lead = "terms", .id = HELP_TERMS_FORM, .run = cmd_help_terms, .help = "the glossary: twist, wrench, reciprocal product, "
	      "pitch, screw axis, S_H, motion ratio, wheel rate, roll axis, roll centre, jacking force, the signs" } ) },
	[KC_QUIT] = { "quit", "leave the workbench", "Ends the session (also Ctrl-D at an empty prompt). While the model "
	  "differs from its file (a * in the dashboard's title), the workbench asks first; quit! does not.",
	  CMD_SESSION, cmd_quit, NULL, FORMS( { 0 } ) },
	[KC_QUIT_NOW] = { "quit!", "leave the workbench without asking", "Ends the session at once, unsaved changes or not.",
	  CMD_SESSION, cmd_quit, NULL, FORMS( { 0 } ) },
};
const int ks_ncommands = KC_NCOMMANDS;

/* other words for a command (British and American spellings),
 * accepted as its name and never offered (completion lists the names) */
static const struct { const char *alias, *name; } cmd_aliases[] = {
	{ "analyse", "analyze" }, { "optimise", "opt" }, { "optimize", "opt" },
};
#define NALIASES (int)(sizeof cmd_aliases / sizeof cmd_aliases[0])

/* ---- the session's own commands ---------------------------------------------- */

static enum ks_status cmd_help(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const char *name = args_word(a, A_COMMAND, NULL);
	struct rec *r;
	(void)s;
	r = rec_obj(NULL, NULL);
	if (name) {
		const struct command *c = cmd_find(name);
		if (!c) {
			rec_free(r);
			cmd_unknown(name, err);
			ks_err_prefix(err, "%s", a->cmd->name);
			return KS_EINPUT;
		}
		rec_label(rec_str(r, "usage", cmd_usage(c, -1)), "usage");
		rec_label(rec_str(r, "summary", c->summary), "summary");
		rec_label(rec_str(r, "help", c->help), "description");
		for (int k = 0; k < NALIASES; k++)
			if (!strcmp(cmd_aliases[k].name, c->name)) {
				const struct rec *have = rec_get(r, "aliases");
				struct rec *al = have ? (struct rec *)have : rec_label(rec_arr(r, "aliases"), "also spelled");
				rec_str(al, NULL, cmd_aliases[k].alias);
			}
		if (gram_nforms(c) > 1 || c->forms[0].help) {
			struct rec *forms = rec_label(rec_obj(r, "forms"), "forms");
			for (int f = 0; f < gram_nforms(c); f++)
				rec_label(rec_str(forms, gram_lead(&c->forms[f]) ? gram_lead(&c->forms[f]) : c->name,
					c->forms[f].help ? c->forms[f].help : ""), cmd_usage(c, f));
		}
	} else {
		cmd_list(r);
	}
	*out = r;
	return KS_OK;
}

static enum ks_status cmd_quit(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	(void)err;
	/* unsaved changes and a front end that can ask: ask before leaving (quit! never asks) */
	if (a->cmd != &ks_commands[KC_QUIT_NOW] && model_modified(&s->model) && s->confirm) {
		char q[1200];
		snprintf(q, sizeof q, "the model differs from %s (%d change%s to undo): leave without saving? (y/n)",
			s->model.path[0] ? s->model.path : "its file", s->model.nundo, s->model.nundo == 1 ? "" : "s");
		if (!s->confirm(s, q)) {
			*out = rec_obj(NULL, NULL);
			rec_bool(*out, "ok", 1);
			rec_label(rec_bool(*out, "quit", 0), "quit");
			char stay[160], save[64];
			snprintf(stay, sizeof stay, "%s keeps the changes; %s leaves without asking",
				gram_say(a, KC_SAVE, 0, save, sizeof save), ks_commands[KC_QUIT_NOW].name);
			rec_label(rec_str(*out, "staying", stay), "staying");
			return KS_OK;
		}
	}
	s->quit = 1;
	*out = rec_obj(NULL, NULL);
	rec_bool(*out, "ok", 1);
	rec_bool(*out, "quit", 1);
	return KS_OK;
}

static enum ks_status cmd_run(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	char *argv[64], found[1024];
	int argc = 0;
	if (!s->run_script)
		return ks_fail(err, KS_EINPUT, "%s: scripts are not available here", a->cmd->name);
	/* a shipped script or lesson by name (datadir.h) */
	argv[argc++] = (char *)ks_find_file(args_word(a, A_SCRIPT, ""), KS_FIND_SCRIPT, found, sizeof found);
	for (int i = 0; i < a->nrest && argc < 63; i++)
		argv[argc++] = a->rest[i];
	argv[argc] = NULL;
	return s->run_script(s, argc, argv, out, err);
}

/* ---- dispatch ----------------------------------------------------------------- */

const char *cmd_usage(const struct command *c, int form)
{
	/* built once per command and form, kept for the process: labels of
	 * records and Lua's kinestat.commands point to them */
	static char *cache[64][G_MAXFORMS + 1];
	int i = (int)(c - ks_commands), f = form < 0 ? G_MAXFORMS : form;
	if (i < 0 || i >= ks_ncommands || i >= 64 || f > G_MAXFORMS)
		return c->name;
	if (!cache[i][f])
		cache[i][f] = gram_usage(c, form);
	return cache[i][f] ? cache[i][f] : c->name;
}

const struct command *cmd_find(const char *name)
{
	for (int i = 0; i < ks_ncommands; i++)
		if (!strcmp(ks_commands[i].name, name))
			return &ks_commands[i];
	for (int i = 0; i < NALIASES; i++) /* analyse, optimise, optimize */
		if (!strcmp(cmd_aliases[i].alias, name))
			return cmd_find(cmd_aliases[i].name);
	return NULL;
}

const char *cmd_suggest(const char *word)
{
	const char *best = NULL;
	size_t n = strlen(word);
	int most = gram_slip_edits(word), bestd = most + 1;
	if (!most)
		return NULL;
	for (int i = 0; i < ks_ncommands; i++) {
		const struct command *c = &ks_commands[i];
		int d = gram_edits(word, c->name, most);
		/* the start of a single command ("cor" for corner) is one too */
		if (d > most && n >= 3 && !strncmp(c->name, word, n))
			d = most;
		for (int k = 0; k < NALIASES; k++) {
			int da = strcmp(cmd_aliases[k].name, c->name) ? most + 1 : gram_edits(word, cmd_aliases[k].alias, most);
			if (da < d)
				d = da;
		}
		if (d < bestd) {
			bestd = d;
			best = c->name;
		}
	}
	return best;
}

void cmd_unknown(const char *word, struct ks_err *err)
{
	const char *s = cmd_suggest(word);
	if (s)
		ks_fail(err, KS_EINPUT, "unknown command '%s'; did you mean '%s'? (%s lists them)", word, s,
			ks_commands[KC_HELP].name);
	else
		ks_fail(err, KS_EINPUT, "unknown command '%s' (%s lists them)", word, ks_commands[KC_HELP].name);
}

int cmd_split(const char *line, char ***argvp)
{
	int argc = 0, cap = 8;
	char **argv = malloc((size_t)cap * sizeof *argv);
	const char *p = line;
	if (!argv)
		return -1;
	for (;;) {
		struct sbuf w = { 0 };
		int have = 0;
		while (isspace((unsigned char)*p))
			p++;
		if (!*p)
			break;
		while (*p && !isspace((unsigned char)*p)) {
			if (*p == '"') {
				p++;
				while (*p && *p != '"') {
					if (*p == '\\' && p[1])
						p++;
					sb_putc(&w, *p++);
				}
				if (*p != '"') {
					free(sb_take(&w));
					cmd_free_words(argc, argv);
					return -1;
				}
				p++;
				have = 1;
			} else {
				sb_putc(&w, *p++);
				have = 1;
			}
		}
		if (!have)
			continue;
		if (argc + 1 >= cap) {
			char **n = realloc(argv, (size_t)(cap *= 2) * sizeof *argv);
			if (!n)
				abort();
			argv = n;
		}
		argv[argc++] = sb_take(&w);
	}
	argv[argc] = NULL;
	*argvp = argv;
	return argc;
}

void cmd_free_words(int argc, char **argv)
{
	for (int i = 0; i < argc; i++)
		free(argv[i]);
	free(argv);
}

int cmd_is_command(const char *line)
{
	char name[32];
	int n = 0;
	while (isspace((unsigned char)*line))
		line++;
	while (line[n] && !isspace((unsigned char)line[n]) && n < 31) {
		name[n] = line[n];
		n++;
	}
	name[n] = 0;
	if (!cmd_find(name))
		return 0;
	/* "corner = 3", "help(...)", "corner .x" or "corner:m()" is Lua, not a
	 * command; a word that starts with a dot and is a number or a path
	 * ("corner .5", "load ../v.lua") is the command's (in Lua a name is
	 * never followed by a number, and "./" or "../" cannot follow one) */
	line += n;
	while (*line == ' ' || *line == '\t')
		line++;
	if (*line == '.')
		return isdigit((unsigned char)line[1]) || line[1] == '/' || (line[1] == '.' && line[2] == '/');
	return !(*line == '=' || *line == '(' || *line == ':' || *line == '[');
}

enum ks_status cmd_execv(struct session *s, int argc, char **argv, struct rec **out, struct ks_err *err)
{
	const struct command *c;
	struct cmd_args a;
	char note[160];
	enum ks_status st;
	*out = NULL;
	if (argc < 1)
		return ks_fail(err, KS_EINPUT, "empty command");
	if (!(c = cmd_find(argv[0]))) {
		cmd_unknown(argv[0], err);
		return KS_EINPUT;
	}
	if ((c->flags & CMD_NEEDS_VEHICLE) && !s->model.loaded) {
		char *load = gram_form_name(&ks_commands[KC_LOAD], 0);
		ks_fail(err, KS_EINPUT, "%s: no vehicle loaded (%s first)", c->name, load);
		free(load);
		return KS_EINPUT;
	}
	/* set POINT: a bare point name is the selection's (cmd_model.c) */
	char *sel = c == &ks_commands[KC_SET] && argc > 1 ? cmd_set_selected_word(s, argv[1]) : NULL, *given = NULL;
	if (sel) {
		given = argv[1];
		argv[1] = sel;
	}
	if (c == &ks_commands[KC_SET] && cmd_set_whole_part(s, argc, argv, out, err, &st))
		goto done;
	if ((st = gram_parse(c, s, argc, argv, &a, err)))
		goto done;
	a.table = ks_commands;
	a.ntable = ks_ncommands;
	s->model.dropped = 0;
	if ((st = (a.form->run ? a.form->run : c->run)(s, &a, out, err)) == KS_OK && *out && (*out)->type == REC_OBJ &&
	    model_dropped_note(&s->model, note, sizeof note))
		rec_label(rec_str(*out, "undo_history", note), "undo history");
done:
	if (sel) {
		argv[1] = given;
		free(sel);
	}
	return st;
}

enum ks_status cmd_exec(struct session *s, const char *line, struct rec **out, struct ks_err *err)
{
	char **argv;
	int argc = cmd_split(line, &argv);
	enum ks_status st;
	*out = NULL;
	if (argc < 0)
		return ks_fail(err, KS_EINPUT, "unterminated quote in: %s", line);
	st = cmd_execv(s, argc, argv, out, err);
	cmd_free_words(argc, argv);
	return st;
}

char **cmd_complete(struct session *s, int nwords, char **words, int *files)
{
	const struct command *c;
	*files = 0;
	if (nwords == 0) {
		char **v = calloc((size_t)ks_ncommands + 1, sizeof *v);
		for (int i = 0; v && i < ks_ncommands; i++)
			v[i] = strdup(ks_commands[i].name);
		return v;
	}
	if (!(c = cmd_find(words[0])))
		return NULL;
	/* help COMMAND: the commands (and the leads of its other forms: terms) */
	if (c->forms[0].pos && c->forms[0].pos[0].kind == G_COMMAND && c->forms[0].pos[0].name) {
		char **v = nwords == 1 ? cmd_complete(s, 0, NULL, files) : NULL;
		int n = 0, extra = 0;
		for (int f = 1; v && f < gram_nforms(c); f++)
			extra += gram_lead(&c->forms[f]) != NULL;
		while (v && v[n])
			n++;
		if (v && extra) {
			char **w = realloc(v, (size_t)(n + extra + 1) * sizeof *v);
			if (w) {
				v = w;
				for (int f = 1; f < gram_nforms(c); f++)
					if (gram_lead(&c->forms[f]))
						v[n++] = strdup(gram_lead(&c->forms[f]));
				v[n] = NULL;
			}
		}
		return v;
	}
	return gram_complete(c, s, nwords - 1, words + 1, files);
}

/* ---- the man page ------------------------------------------------------------- */

static void roff_escape(struct sbuf *b, const char *t)
{
	for (; *t; t++) {
		if (*t == '\\')
			sb_puts(b, "\\e");
		else if (*t == '-')
			sb_puts(b, "\\-");
		else
			sb_putc(b, *t);
	}
}

char *cmd_roff(void)
{
	struct sbuf b = { 0 };
	for (int i = 0; i < ks_ncommands; i++) {
		const struct command *c = &ks_commands[i];
		int nf = gram_nforms(c);
		for (int f = 0; f < nf; f++) {
			sb_puts(&b, f ? ".TQ\n.B " : ".TP\n.B ");
			roff_escape(&b, cmd_usage(c, f));
			sb_putc(&b, '\n');
		}
		roff_escape(&b, c->summary);
		sb_puts(&b, ".\n");
		roff_escape(&b, c->help);
		sb_putc(&b, '\n');
		for (int f = 0; f < nf; f++)
			if (c->forms[f].help) {
				/* each form's line named by the form ("mc N: ...") */
				char *name = gram_form_name(c, f);
				sb_puts(&b, ".br\n\\fB");
				roff_escape(&b, name);
				sb_puts(&b, "\\fR: ");
				free(name);
				roff_escape(&b, c->forms[f].help);
				sb_puts(&b, ".\n");
			}
		/* each option once (the forms share them), with what it does */
		for (int f = 0; f < nf; f++)
			for (int k = 0; c->forms[f].opts && k < G_MAXOPTS && c->forms[f].opts[k]; k++) {
				const struct gopt *o = c->forms[f].opts[k];
				int seen = o->hidden || !o->help;
				for (int g = 0; g <= f && !seen; g++)
					for (int j = 0; c->forms[g].opts && j < (g < f ? G_MAXOPTS : k) && c->forms[g].opts[j] &&
							!seen; j++)
						seen = c->forms[g].opts[j] == o;
				if (seen)
					continue;
				sb_puts(&b, ".br\n\\fB"); /* (named by the command, as the forms' lines) */
				roff_escape(&b, c->name);
				sb_putc(&b, ' ');
				roff_escape(&b, o->key);
				sb_puts(&b, o->style == O_VALUE ? "=\\fR: " : "\\fR: ");
				roff_escape(&b, o->help);
				sb_puts(&b, ".\n");
			}
	}
	return sb_take(&b);
}
