/* commands.c - the command table (the grammar of every command, see
 * grammar.h), dispatch, help, completion and the man page list.  The words
 * a user can type are spelled here or in the arrays these rows point to
 * (vocab.c, names.c). */
#include "commands.h"
#include "sbuf.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- the vocabulary ------------------------------------------------------- */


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
#define FILE_(id, name, flags) { name, G_FILE, NULL, 0, 0, 0, NULL, flags, NULL, id }
#define FLAG(id) { NULL, G_TEXT, NULL, 0, 0, 0, NULL, 0, NULL, id }

static const struct gopt opt_model = { "model", O_VALUE, WORDS(A_MODEL, "MODEL", corn_model_names, 0),
	"the load model: paper, tyre forces on the body at the contact points (eq. 12); linkage, on the "
	"wheel carriers (jacking forces)", 0 };
static const struct gopt opt_check = { "check", O_FLAG, FLAG(A_CHECK),
	"also solve by Newton on the virtual work and show both answers and their difference", 0 };
static const struct gopt opt_maxiter = { "maxiter", O_VALUE,
	{ "N", G_COUNT, NULL, 0, 1, CORN_MAXITER, NULL, 0, NULL, A_MAXITER }, "stop after N linear steps", 0 };
static const struct gopt opt_ay = { "ay", O_VALUE, ACC(A_AY, "AY", 0), "the AY of the roll", 0 };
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

/* the charts' own words, for plot and export */
#define CHART_FORMS(extra_pos, ...) \
	{ .lead = "roll", .id = CH_ROLL, .pos = { extra_pos }, .opts = { __VA_ARGS__ }, \
	  .help = "roll and pitch against the iterations of the last corner (paper Fig. 17)" }, \
	{ .lead = "springs", .id = CH_SPRINGS, .pos = { extra_pos }, .opts = { __VA_ARGS__ }, \
	  .help = "the four virtual-spring length changes against the iterations (Fig. 13)" }, \
	{ .lead = "cg", .id = CH_CG, .pos = { extra_pos }, .opts = { __VA_ARGS__ }, \
	  .help = "the CG position against the iterations (Figs. 14-15)" }, \
	{ .lead = "gradient", .id = CH_GRADIENT, \
	  .pos = { ACC(A_AY0, "AY0", 0), ACC(A_AY1, "AY1", 0), ACC(A_STEP, "STEP", G_OPTIONAL), extra_pos }, \
	  .opts = { &opt_model, __VA_ARGS__ }, \
	  .help = "roll and pitch of corner at AY0 .. AY1 (STEP 0.5 m/s^2 by default), the roll gradient " \
		  "in deg/g (least squares, g = 9.80665) in the key" }, \
	{ .lead = "geometry", .id = CH_GEOMETRY, \
	  .pos = { TARGET(G_OPTIONAL), extra_pos }, \
	  .opts = { __VA_ARGS__ }, \
	  .help = "hardpoints, links, struts, contact points, the S_H axis of each corner and the roll " \
		  "axis S_r in 3-D" }, \
	{ .lead = "sweep", .id = CH_SWEEP, .pos = { extra_pos }, .opts = { __VA_ARGS__ }, \
	  .help = "the last sweep" }

#define CSV_FILE FILE_(A_FILE, "FILE.csv", 0)

const struct command ks_commands[] = {
	{ "load", "load a vehicle file (Lua) as the live model",
	  "Loads FILE in the sandbox for vehicle files and makes it the live model. "
	  "A file that fails to load leaves the model as it was. Undoable.",
	  CMD_CHANGES_MODEL, cmd_load, NULL, { { .pos = { FILE_(A_FILE, "FILE", 0) } } } },
	{ "save", "save the live model as a vehicle file",
	  "Writes the live model as a Lua vehicle file that loads back to the identical model. "
	  "The file is written anew beside FILE and renamed over it: a symbolic link's target is "
	  "written, the permissions, owner and group are kept, and anything but a regular file is refused, "
	  "as is a read-only file or one whose owner or group the new file cannot keep.",
	  CMD_NEEDS_VEHICLE, cmd_save, NULL, { { .pos = { FILE_(A_FILE, "FILE", 0) } } } },
	{ "show", "show the model or the last result",
	  "hardpoints: every corner's joints; corners: S_H, r_s, motion ratio and K of each corner; "
	  "vehicle: name, mass, CG, springs (the default); result: the last cornering result.",
	  CMD_NEEDS_VEHICLE, cmd_show, NULL, { { .pos = { WORDS(A_TOPIC, "TOPIC", ks_show_topics, G_OPTIONAL) } } } },
	{ "set", "move a hardpoint (mm)",
	  "Moves a hardpoint, named as in the paper (N1, N3, N51, ...) or by its alias. "
	  "On an axle (front.N3) both sides move, the right mirrored; on a corner (FL.N3) only that corner. "
	  "The change is checked first: a singular linkage or a zero-length strut is refused. Undoable.",
	  CMD_NEEDS_VEHICLE | CMD_CHANGES_MODEL, cmd_set, NULL,
	  { { .pos = { POINT, MM(A_X, "X"), MM(A_Y, "Y"), MM(A_Z, "Z") } } } },
	{ "select", "choose the axle or corner the dashboard shows",
	  "Selects front, rear, FL, FR, RL or RR for the dashboard's hardpoint panel.",
	  CMD_NEEDS_VEHICLE | CMD_SESSION, cmd_select, NULL, { { .pos = { TARGET(0) } } } },
	{ "analyze", "the paper's linear kinestatics at lateral acceleration AY",
	  "Computes, in the design position, every quantity of the paper's numerical example: each "
	  "corner's constraint-wrench rank, S_H, r_s, r_H, motion ratio and K; Jp, n, Jrp, the stiffness "
	  "matrix; for the cornering wrench of AY (m/s^2, default 0) lambda, dl, D_r and the roll axis S_r.",
	  CMD_NEEDS_VEHICLE, cmd_analyze, NULL, { { .pos = { ACC(A_AY, "AY", G_OPTIONAL) } } } },
	{ "corner", "steady-state cornering to equilibrium",
	  "Solves the cornering equilibrium at AY (m/s^2, > 0 a left turn) by the paper's procedure: "
	  "apply the load the springs do not yet carry, take the linear kinestatic step, move the body, "
	  "close every corner exactly, update the Jacobians, until every virtual spring moves less than "
	  "1e-6 mm (for a load whose first step is below 1 mm, a millionth of that step, but not below the "
	  "rounding of the closed linkage). model=paper (default) applies the tyre forces to the body at the "
	  "contact points; model=linkage applies them to the wheel carriers (jacking forces). check also solves by "
	  "Newton on the virtual work and prints both answers and their difference. maxiter=N stops "
	  "after N steps (default 200) if the springs still move, and returns the state reached, marked "
	  "converged: no, with a warning (exit status 0).",
	  CMD_NEEDS_VEHICLE, cmd_corner, NULL,
	  { { .pos = { ACC(A_AY, "AY", 0) }, .opts = { &opt_model, &opt_check, &opt_maxiter } } } },
	{ "spring", "switch a strut spring off or on, or set its rate",
	  "AXLE_OR_CORNER is FL, FR, RL, RR, or front/rear for both sides. off: the spring carries no "
	  "load; on: back to its rate; RATE: a new rate in N/mm. Undoable.",
	  CMD_NEEDS_VEHICLE | CMD_CHANGES_MODEL, cmd_spring, NULL,
	  { { .pos = { TARGET(0), { "RATE", G_WORD, ks_spring_settings, NVALS(ks_spring_settings), 0, SUSP_MAX_RATE, "N/mm", G_OR_NUMBER, NULL, A_RATE } } } } },
	{ "opt", "optimise the strut mounts inside their boxes (paper eq. 36, Table 6)",
	  "Searches the strut joints N1 and N3 of an axle (left side; the right mirrors it) inside the "
	  "strut_box of the vehicle file for the largest virtual-spring stiffness K (NLopt LD_SLSQP with the "
	  "analytic gradient, multi-start), and shows the mounts before and after, K, its gain and the "
	  "evaluations; both does each axle. objective=roll minimises instead the cornering roll at AY "
	  "(default 3 m/s^2; model=paper by default) over the mounts (NLopt LN_BOBYQA), beside the roll, "
	  "pitch and K of the max-K optimum. It proposes and leaves the model alone; with apply the optimum "
	  "is written into the live model (one undo step). A long run shows its progress; Ctrl-C stops it "
	  "and leaves the model unchanged.",
	  CMD_NEEDS_VEHICLE | CMD_CHANGES_MODEL, cmd_opt, "kind of optimisation",
	  { { .lead = "strut", .pos = { WORDS(A_AXLE, "AXLE", ks_opt_axle_names, 0), ACC(A_AY, "AY", G_OPTIONAL) },
	      .opts = { &opt_objective, &opt_model, &opt_apply } } } },
	{ "sweep", "tabulate cornering against AY, or K and roll against one hardpoint coordinate",
	  "sweep ay tabulates the cornering equilibrium (roll, pitch, heave and the four strut forces) at "
	  "AY0, AY0+STEP, ... AY1 (m/s^2). sweep front.N3 z 600 750 10 moves one coordinate of a hardpoint "
	  "(named as in set: on an axle both sides, the right mirrored) over FROM..TO (mm) in a copy of the "
	  "model and tabulates K and the motion ratio of the corners it moves and the roll and pitch of the "
	  "linear kinestatics (as analyze) at the current AY: ay=AY, else the AY of the last corner, else "
	  "3 m/s^2; corner adds the equilibrium roll and pitch (as corner). The live model is left exactly "
	  "as it was. A long sweep shows its progress; Ctrl-C stops it. plot sweep draws the last sweep, "
	  "export sweep writes it.",
	  CMD_NEEDS_VEHICLE, cmd_sweep, NULL,
	  { { .lead = "ay", .id = SWEEP_AY, .pos = { ACC(A_AY0, "AY0", 0), ACC(A_AY1, "AY1", 0), ACC(A_STEP, "STEP", 0) },
	      .opts = { &opt_model }, .help = "the cornering equilibrium at each AY" },
	    { .id = SWEEP_POINT,
	      .pos = { POINT, { "AXIS", G_AXIS, NULL, 0, 0, 0, NULL, 0, NULL, A_AXIS }, MM(A_FROM, "FROM"), MM(A_TO, "TO"),
		       MM(A_STEP, "STEP") },
	      .opts = { &opt_ay, &opt_model, &opt_equilibrium },
	      .help = "K, motion ratio and roll with one hardpoint coordinate at each value" } } },
	{ "plot", "draw a chart with gnuplot (window, terminal or file)",
	  "Without to, a window opens where one can (DISPLAY or WAYLAND_DISPLAY and a gnuplot window "
	  "terminal), else the chart is drawn in the terminal (sixel where known to work or "
	  "KINESTAT_SIXEL=1, else text). size WxH: pixels (default 800x600; PDF at 100 per inch), "
	  "characters in the terminal (at most 1024x1024). A file is replaced as by save, once gnuplot has "
	  "drawn it whole. gnuplot must be on PATH; the result holds the data drawn.",
	  CMD_NEEDS_VEHICLE, cmd_plot, "chart", { CHART_FORMS(, &opt_to, &opt_size) } },
	{ "export", "write the data behind a chart as CSV",
	  "Writes exactly the rows the chart of plot draws: a header of column names with their units "
	  "(roll_deg, dl_FL_mm, ...), numbers with 10 significant digits. Needs no gnuplot. A file is "
	  "replaced as by save; a device, a FIFO or /dev/stdout is written in place.",
	  CMD_NEEDS_VEHICLE, cmd_export, "chart", { CHART_FORMS(CSV_FILE, &opt_csv_to) } },
	{ "undo", "take back the last change of the model",
	  "Restores the model exactly as it was before the last load, set, spring or applied optimisation. "
	  "The history keeps 16 MiB of changes (4405); the change that finds it full drops the oldest "
	  "quarter and says so (undo history, in the JSON undo_history).",
	  CMD_NEEDS_VEHICLE | CMD_CHANGES_MODEL, cmd_undo, NULL, { { 0 } } },
	{ "redo", "redo the last change taken back", "Re-applies the last undone change.",
	  CMD_NEEDS_VEHICLE | CMD_CHANGES_MODEL, cmd_redo, NULL, { { 0 } } },
	{ "run", "run a Lua study on the live model",
	  "Runs SCRIPT.lua with the standard Lua library and the kinestat API; ARGS are in `arg`.",
	  CMD_SESSION, cmd_run, NULL,
	  { { .pos = { FILE_(A_SCRIPT, "SCRIPT.lua", 0), { "ARGS", G_TEXT, NULL, 0, 0, 0, NULL, G_REST, NULL, A_ARGS } } } } },
	{ "help", "list the commands, or explain one",
	  "Without an argument lists every command; with one shows its synopsis and description.",
	  0, cmd_help, NULL,
	  { { .pos = { { "COMMAND", G_COMMAND, NULL, 0, 0, 0, NULL, G_OPTIONAL, NULL, A_COMMAND } } } } },
	{ "quit", "leave the workbench", "Ends the session (also Ctrl-D at an empty prompt).",
	  CMD_SESSION, cmd_quit, NULL, { { 0 } } },
};
const int ks_ncommands = (int)(sizeof ks_commands / sizeof ks_commands[0]);

/* ---- the session's own commands ---------------------------------------------- */

static enum ks_status cmd_help(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const char *name = args_word(a, A_COMMAND, NULL);
	struct rec *r = rec_obj(NULL, NULL);
	(void)s;
	if (name) {
		const struct command *c = cmd_find(name);
		if (!c) {
			rec_free(r);
			return ks_fail(err, KS_EINPUT, "help: unknown command '%s' (help lists them)", name);
		}
		rec_label(rec_str(r, "usage", cmd_usage(c, -1)), "usage");
		rec_label(rec_str(r, "summary", c->summary), "summary");
		rec_label(rec_str(r, "help", c->help), "description");
		if (gram_nforms(c) > 1 || c->forms[0].help) {
			struct rec *forms = rec_label(rec_obj(r, "forms"), "forms");
			for (int f = 0; f < gram_nforms(c); f++)
				rec_label(rec_str(forms, c->forms[f].lead ? c->forms[f].lead : c->name,
					c->forms[f].help ? c->forms[f].help : ""), cmd_usage(c, f));
		}
	} else {
		struct rec *cs = rec_label(rec_obj(r, "commands"), "commands");
		for (int i = 0; i < ks_ncommands; i++)
			rec_label(rec_str(cs, ks_commands[i].name, ks_commands[i].summary), cmd_usage(&ks_commands[i], -1));
	}
	*out = r;
	return KS_OK;
}

static enum ks_status cmd_quit(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	(void)a;
	(void)err;
	s->quit = 1;
	*out = rec_obj(NULL, NULL);
	rec_bool(*out, "ok", 1);
	rec_bool(*out, "quit", 1);
	return KS_OK;
}

static enum ks_status cmd_run(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	char *argv[64];
	int argc = 0;
	if (!s->run_script)
		return ks_fail(err, KS_EINPUT, "run: scripts are not available here");
	argv[argc++] = (char *)args_word(a, A_SCRIPT, "");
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
	return NULL;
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
	/* "corner = 3" or "help(...)" is Lua, not a command */
	line += n;
	while (*line == ' ' || *line == '\t')
		line++;
	return !(*line == '=' || *line == '(' || *line == '.' || *line == ':' || *line == '[');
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
	if (!(c = cmd_find(argv[0])))
		return ks_fail(err, KS_EINPUT, "unknown command '%s' (help lists them)", argv[0]);
	if ((c->flags & CMD_NEEDS_VEHICLE) && !s->model.loaded)
		return ks_fail(err, KS_EINPUT, "%s: no vehicle loaded (load FILE first)", c->name);
	if ((st = gram_parse(c, s, argc, argv, &a, err)))
		return st;
	s->model.dropped = 0;
	if ((st = c->run(s, &a, out, err)) == KS_OK && *out && (*out)->type == REC_OBJ &&
	    model_dropped_note(&s->model, note, sizeof note))
		rec_label(rec_str(*out, "undo_history", note), "undo history");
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
	/* help COMMAND: the commands */
	if (c->forms[0].pos[0].kind == G_COMMAND && c->forms[0].pos[0].name)
		return nwords == 1 ? cmd_complete(s, 0, NULL, files) : NULL;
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
				sb_puts(&b, ".br\n");
				if (c->forms[f].lead) {
					sb_puts(&b, "\\fB");
					roff_escape(&b, c->forms[f].lead);
					sb_puts(&b, "\\fR: ");
				}
				roff_escape(&b, c->forms[f].help);
				sb_puts(&b, ".\n");
			}
	}
	return sb_take(&b);
}
