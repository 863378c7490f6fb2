/* commands.c - the command table, dispatch, help and the man page list. */
#include "commands.h"
#include "sbuf.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static enum ks_status cmd_help(struct session *, int, char **, struct rec **, struct ks_err *);
static enum ks_status cmd_quit(struct session *, int, char **, struct rec **, struct ks_err *);
static enum ks_status cmd_run(struct session *, int, char **, struct rec **, struct ks_err *);

const struct command ks_commands[] = {
	{ "load", "load FILE", "load a vehicle file (Lua) as the live model",
	  "Loads FILE in the sandbox for vehicle files and makes it the live model. "
	  "A file that fails to load leaves the model as it was. Undoable.",
	  cmd_load, { ARG_FILE }, NULL, 0 },
	{ "save", "save FILE", "save the live model as a vehicle file",
	  "Writes the live model as a Lua vehicle file that loads back to the identical model. "
	  "The file is written anew beside FILE and renamed over it: a symbolic link's target is "
	  "written, the permissions, owner and group are kept, and anything but a regular file is refused, "
	  "as is a read-only file or one whose owner or group the new file cannot keep.",
	  cmd_save, { ARG_FILE }, NULL, 1 },
	{ "show", "show [hardpoints|corners|vehicle|result]", "show the model or the last result",
	  "hardpoints: every corner's joints; corners: S_H, r_s, motion ratio and K of each corner; "
	  "vehicle: name, mass, CG, springs (the default); result: the last cornering result.",
	  cmd_show, { ARG_WORD }, "hardpoints corners vehicle result", 1 },
	{ "set", "set AXLE_OR_CORNER.POINT X Y Z", "move a hardpoint (mm)",
	  "Moves a hardpoint, named as in the paper (N1, N3, N51, ...) or by its alias. "
	  "On an axle (front.N3) both sides move, the right mirrored; on a corner (FL.N3) only that corner. "
	  "The change is checked first: a singular linkage or a zero-length strut is refused. Undoable.",
	  cmd_set, { ARG_POINT, ARG_NUMBER, ARG_NUMBER, ARG_NUMBER }, NULL, 1 },
	{ "select", "select AXLE_OR_CORNER", "choose the axle or corner the dashboard shows",
	  "Selects front, rear, FL, FR, RL or RR for the dashboard's hardpoint panel.",
	  cmd_select, { ARG_TARGET }, NULL, 1 },
	{ "analyze", "analyze [AY]", "the paper's linear kinestatics at lateral acceleration AY",
	  "Computes, in the design position, every quantity of the paper's numerical example: each "
	  "corner's constraint-wrench rank, S_H, r_s, r_H, motion ratio and K; Jp, n, Jrp, the stiffness "
	  "matrix; for the cornering wrench of AY (m/s^2, default 0) lambda, dl, D_r and the roll axis S_r.",
	  cmd_analyze, { ARG_NUMBER }, NULL, 1 },
	{ "corner", "corner AY [model=paper|linkage] [check] [maxiter=N]", "steady-state cornering to equilibrium",
	  "Solves the cornering equilibrium at AY (m/s^2, > 0 a left turn) by the paper's procedure: "
	  "apply the load the springs do not yet carry, take the linear kinestatic step, move the body, "
	  "close every corner exactly, update the Jacobians, until every virtual spring moves less than "
	  "1e-6 mm. model=paper (default) applies the tyre forces to the body at the contact points; "
	  "model=linkage applies them to the wheel carriers (jacking forces). check also solves by "
	  "Newton on the virtual work and prints both answers and their difference. maxiter=N stops "
	  "after N steps (default 200) if the springs still move.",
	  cmd_corner, { ARG_NUMBER, ARG_WORD, ARG_WORD }, "model=paper model=linkage check maxiter=", 1 },
	{ "spring", "spring CORNER off|on|RATE", "switch a strut spring off or on, or set its rate",
	  "CORNER is FL, FR, RL, RR, or front/rear for both sides. off: the spring carries no load; "
	  "on: back to its rate; RATE: a new rate in N/mm. Undoable.",
	  cmd_spring, { ARG_TARGET, ARG_WORD }, "off on", 1 },
	{ "opt", "opt strut front|rear|both [objective=K|roll] [AY] [model=paper|linkage] [apply]",
	  "optimise the strut mounts inside their boxes (paper eq. 36, Table 6)",
	  "Searches the strut joints N1 and N3 of an axle (left side; the right mirrors it) inside the "
	  "strut_box of the vehicle file for the largest virtual-spring stiffness K (NLopt LD_SLSQP with the "
	  "analytic gradient, multi-start), and shows the mounts before and after, K, its gain and the "
	  "evaluations; both does each axle. objective=roll minimises instead the cornering roll at AY "
	  "(default 3 m/s^2; model=paper by default) over the mounts (NLopt LN_BOBYQA), beside the roll, "
	  "pitch and K of the max-K optimum. It proposes and leaves the model alone; with apply the optimum "
	  "is written into the live model (one undo step). A long run shows its progress; Ctrl-C stops it "
	  "and leaves the model unchanged.",
	  cmd_opt, { ARG_WORD, ARG_WORD, ARG_WORD, ARG_WORD }, "strut front rear both objective=K objective=roll apply model=paper model=linkage", 1 },
	{ "sweep", "sweep ay AY0 AY1 STEP | sweep POINT AXIS FROM TO STEP [ay=AY]",
	  "tabulate cornering against AY, or K and roll against one hardpoint coordinate",
	  "sweep ay AY0 AY1 STEP [model=paper|linkage] | sweep POINT AXIS FROM TO STEP [ay=AY] [corner]. "
	  "sweep ay tabulates the cornering equilibrium (roll, pitch, heave and the four strut forces) at "
	  "AY0, AY0+STEP, ... AY1 (m/s^2). sweep front.N3 z 600 750 10 moves one coordinate of a hardpoint "
	  "(named as in set: on an axle both sides, the right mirrored) over FROM..TO (mm) in a copy of the "
	  "model and tabulates K and the motion ratio of the corners it moves and the roll and pitch of the "
	  "linear kinestatics (as analyze) at the current AY: ay=AY, else the AY of the last corner, else "
	  "3 m/s^2; corner adds the equilibrium roll and pitch (as corner). The live model is left exactly "
	  "as it was. A long sweep shows its progress; Ctrl-C stops it. plot sweep draws the last sweep, "
	  "export sweep writes it.",
	  cmd_sweep, { ARG_POINT, ARG_WORD, ARG_NUMBER, ARG_NUMBER, ARG_NUMBER },
	  "ay x y z ay= model=paper model=linkage corner", 1 },
	{ "plot", "plot CHART [ARGS] [to FILE|window|terminal] [size WxH]",
	  "draw a chart with gnuplot (window, terminal or file)",
	  "CHART is roll, springs, cg, gradient AY0 AY1 [STEP], geometry [AXLE|CORNER] or sweep. "
	  "roll: roll and pitch against the iterations of the last corner (paper Fig. 17); springs: the four "
	  "virtual-spring length changes (Fig. 13); cg: the CG position (Figs. 14-15); gradient AY0 AY1 "
	  "[STEP]: roll and pitch of corner at AY0..AY1 (STEP default 0.5 m/s^2, model=paper|linkage) with "
	  "the roll gradient in deg/g (least squares, g = 9.80665) in the key; geometry [AXLE|CORNER]: "
	  "hardpoints, links, struts, contact points, the S_H axis of each corner and the roll axis S_r in "
	  "3-D; sweep: the last sweep. to takes FILE.png, FILE.svg, FILE.pdf, window or terminal; without "
	  "to a window opens where one can (DISPLAY or WAYLAND_DISPLAY and a gnuplot window terminal), "
	  "else the chart is drawn in the terminal (sixel where known to work or KINESTAT_SIXEL=1, else text). size WxH: "
	  "pixels (default 800x600; PDF at 100 per inch), characters in the terminal (at most 1024x1024). "
	  "A file is replaced as by save, once gnuplot has drawn it whole. gnuplot must be on "
	  "PATH; the result holds the data drawn.",
	  cmd_plot, { ARG_WORD, ARG_WORD, ARG_WORD, ARG_WORD },
	  "roll springs cg gradient geometry sweep to size window terminal front rear FL FR RL RR", 1 },
	{ "export", "export WHAT [ARGS] FILE.csv", "write the data behind a chart as CSV",
	  "WHAT and ARGS as for plot (roll, springs, cg, gradient AY0 AY1 [STEP], geometry [AXLE|CORNER], "
	  "sweep): writes exactly the rows the chart draws, a header of column names with their units "
	  "(roll_deg, dl_FL_mm, ...), numbers with 10 significant digits. Needs no gnuplot. A file is "
	  "replaced as by save; a device, a FIFO or /dev/stdout is written in place.",
	  cmd_export, { ARG_WORD, ARG_FILE }, "roll springs cg gradient geometry sweep", 1 },
	{ "undo", "undo", "take back the last change of the model",
	  "Restores the model exactly as it was before the last load, set, spring or applied optimisation. "
	  "The history keeps 16 MiB of changes (6114); the change that finds it full drops the oldest "
	  "quarter and says so (undo history, in the JSON undo_history).",
	  cmd_undo, { ARG_NONE }, NULL, 1 },
	{ "redo", "redo", "redo the last change taken back", "Re-applies the last undone change.",
	  cmd_redo, { ARG_NONE }, NULL, 1 },
	{ "run", "run SCRIPT.lua [ARGS]", "run a Lua study on the live model",
	  "Runs SCRIPT.lua with the standard Lua library and the kinestat API; ARGS are in `arg`.",
	  cmd_run, { ARG_FILE }, NULL, 0 },
	{ "help", "help [COMMAND]", "list the commands, or explain one",
	  "Without an argument lists every command; with one shows its synopsis and description.",
	  cmd_help, { ARG_COMMAND }, NULL, 0 },
	{ "quit", "quit", "leave the workbench", "Ends the session (also Ctrl-D at an empty prompt).",
	  cmd_quit, { ARG_NONE }, NULL, 0 },
};
const int ks_ncommands = (int)(sizeof ks_commands / sizeof ks_commands[0]);

const struct command *cmd_find(const char *name)
{
	for (int i = 0; i < ks_ncommands; i++)
		if (!strcmp(ks_commands[i].name, name))
			return &ks_commands[i];
	return NULL;
}

void session_init(struct session *s)
{
	memset(s, 0, sizeof *s);
	model_init(&s->model);
}

void session_free(struct session *s)
{
	free(s->corner);
	rec_free(s->sweep);
	model_free(&s->model);
	memset(s, 0, sizeof *s);
}

int session_interrupted(const struct session *s)
{
	return s->interrupted && *s->interrupted;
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
	char note[160];
	enum ks_status st;
	*out = NULL;
	if (argc < 1)
		return ks_fail(err, KS_EINPUT, "empty command");
	if (!(c = cmd_find(argv[0])))
		return ks_fail(err, KS_EINPUT, "unknown command '%s' (help lists them)", argv[0]);
	if (c->needs_vehicle && !s->model.loaded)
		return ks_fail(err, KS_EINPUT, "%s: no vehicle loaded (load FILE first)", c->name);
	s->model.dropped = 0;
	if ((st = c->run(s, argc, argv, out, err)) == KS_OK && *out && (*out)->type == REC_OBJ &&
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

static enum ks_status cmd_help(struct session *s, int argc, char **argv, struct rec **out, struct ks_err *err)
{
	struct rec *r;
	(void)s;
	if (argc > 2)
		return ks_fail(err, KS_EINPUT, "usage: help [COMMAND]");
	r = rec_obj(NULL, NULL);
	if (argc == 2) {
		const struct command *c = cmd_find(argv[1]);
		if (!c) {
			rec_free(r);
			return ks_fail(err, KS_EINPUT, "help: unknown command '%s' (help lists them)", argv[1]);
		}
		rec_label(rec_str(r, "usage", c->usage), "usage");
		rec_label(rec_str(r, "summary", c->summary), "summary");
		rec_label(rec_str(r, "help", c->help), "description");
	} else {
		struct rec *cs = rec_label(rec_obj(r, "commands"), "commands");
		for (int i = 0; i < ks_ncommands; i++)
			rec_label(rec_str(cs, ks_commands[i].name, ks_commands[i].summary), ks_commands[i].usage);
	}
	*out = r;
	return KS_OK;
}

static enum ks_status cmd_quit(struct session *s, int argc, char **argv, struct rec **out, struct ks_err *err)
{
	(void)argv;
	if (argc != 1)
		return ks_fail(err, KS_EINPUT, "usage: quit");
	s->quit = 1;
	*out = rec_obj(NULL, NULL);
	rec_bool(*out, "ok", 1);
	rec_bool(*out, "quit", 1);
	return KS_OK;
}

static enum ks_status cmd_run(struct session *s, int argc, char **argv, struct rec **out, struct ks_err *err)
{
	if (argc < 2)
		return ks_fail(err, KS_EINPUT, "usage: run SCRIPT.lua [ARGS]");
	if (!s->run_script)
		return ks_fail(err, KS_EINPUT, "run: scripts are not available here");
	return s->run_script(s, argc - 1, argv + 1, out, err);
}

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
		sb_puts(&b, ".TP\n.B ");
		roff_escape(&b, ks_commands[i].usage);
		sb_putc(&b, '\n');
		roff_escape(&b, ks_commands[i].summary);
		sb_puts(&b, ".\n");
		roff_escape(&b, ks_commands[i].help);
		sb_putc(&b, '\n');
	}
	return sb_take(&b);
}
