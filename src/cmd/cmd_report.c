/* cmd_report.c - `report FILE.pdf|FILE.html`: a K&C report of the live
 * model in one file.
 *
 * The report computes nothing of its own: each section is another
 * command run on the session as a user would type it (show, geometry,
 * analyze, compliance, corner and forces, compare) and rendered as that
 * command's table, or a chart drawn by plot (its gnuplot terminal lines:
 * pdfcairo for a PDF, svg for the HTML page) into a scratch directory.
 * With a baseline pinned, plot draws the baseline's curves beside the
 * live ones and compare's page says what changed.
 *
 * A PDF's text pages are report_pdf.c's, each chart one landscape page
 * of gnuplot's own; pdfunite (poppler-utils) joins them in order.  The
 * HTML page holds everything: the tables as HTML tables (the table's
 * lines, their columns split where the table leaves two spaces or more),
 * the charts as inline SVG.  Either is written whole and renamed into
 * place (file_replace.h).  The live model is not touched; the cornering
 * result that forces needs is made aside and the session's own put back. */
#include "ay_sweep.h"
#include "commands.h"
#include "file_replace.h"
#include "names.h"
#include "plot.h"
#include "render.h"
#include "report_pdf.h"
#include "sbuf.h"
#include "travel.h"

#include <errno.h>
#include <fcntl.h>
#include <spawn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

#define REPORT_AYMAX 8.0    /* the charts against AY: 0 .. 8 m/s^2 */
#define REPORT_AXMAX 6.0    /* against AX: -6 .. 6 m/s^2 */
#define MAXSECTIONS 32

enum sec_kind { SEC_TABLE, SEC_CHART, SEC_NOTE };

struct section {
	enum sec_kind kind;
	char title[200];
	char *text;        /* SEC_TABLE: the table; SEC_NOTE: why the section is missing */
	char file[64];     /* SEC_CHART: its file in the scratch directory */
};

struct report {
	struct session *s;
	const struct cmd_args *a;
	int html;
	enum report_paper paper;
	double ay;
	char dir[1024];    /* the scratch directory */
	struct section sec[MAXSECTIONS];
	int nsec, step, nsteps, charts;
};

static const char *vname(const struct session *s)
{
	return s->model.veh.name && s->model.veh.name[0] ? s->model.veh.name : "(no name)";
}

/* ---- the steps --------------------------------------------------------------- */

/* run the command id on the session: line is what a user would type
 * (its name first, words parted by spaces), extra the words after it.  Its
 * row comes from the table the report's own is a row of (gram_command),
 * so that the report links to no table of commands. */
static enum ks_status run_line(const struct report *r, int id, const char *line, const char *const *extra,
		int nextra, struct rec **out, struct ks_err *err)
{
	const struct command *c = gram_command(r->a, id);
	char *copy = strdup(line), *argv[G_MAXARGS + 8], *w, *save = NULL;
	struct cmd_args sub;
	int argc = 0;
	enum ks_status st;
	*out = NULL;
	if (!copy)
		return ks_fail(err, KS_ENOMEM, "out of memory");
	if (!c) {
		free(copy);
		return ks_fail(err, KS_EINPUT, "%s: no table of commands at hand", r->a->cmd->name);
	}
	for (w = strtok_r(copy, " ", &save); w && argc < G_MAXARGS; w = strtok_r(NULL, " ", &save))
		argv[argc++] = w;
	for (int i = 0; i < nextra; i++)
		argv[argc++] = (char *)extra[i];
	argv[argc] = NULL;
	if ((st = gram_parse(c, r->s, argc, argv, &sub, err)) == KS_OK) {
		sub.table = r->a->table;
		sub.ntable = r->a->ntable;
		st = (sub.form->run ? sub.form->run : c->run)(r->s, &sub, out, err);
	}
	free(copy);
	if (st == KS_OK && session_interrupted(r->s)) { /* a run that keeps what it did (a sweep) */
		rec_free(*out);
		*out = NULL;
		st = ks_fail(err, KS_EINTR, "interrupted (Ctrl-C)");
	}
	return st;
}

/* what to type for the command id with the words of fmt */
static const char *cmdline(const struct report *r, char *buf, size_t n, int id, const char *fmt, ...)
	__attribute__((format(printf, 5, 6)));
static const char *cmdline(const struct report *r, char *buf, size_t n, int id, const char *fmt, ...)
{
	va_list ap;
	int k = snprintf(buf, n, "%s ", gram_command_name(r->a, id));
	size_t len;
	va_start(ap, fmt);
	if (k >= 0 && (size_t)k < n)
		vsnprintf(buf + k, n - (size_t)k, fmt, ap);
	va_end(ap);
	len = strlen(buf);
	if (len && buf[len - 1] == ' ') /* (no words) */
		buf[len - 1] = 0;
	return buf;
}

/* the poll before each step: Ctrl-C stops the report there */
static enum ks_status step_poll(struct report *r, const char *line, struct ks_err *err)
{
	char what[160];
	snprintf(what, sizeof what, "%s: %d of %d: %s", r->a->cmd->name, r->step + 1, r->nsteps, line);
	if (session_poll(r->s, NULL, (double)r->step / r->nsteps, what))
		return ks_fail(err, KS_EINTR, "%s: interrupted (Ctrl-C) at %d of %d sections: nothing was written; the "
			"model is unchanged", r->a->cmd->name, r->step + 1, r->nsteps);
	r->step++;
	return KS_OK;
}

static struct section *new_section(struct report *r, enum sec_kind kind, const char *title)
{
	struct section *c = &r->sec[r->nsec < MAXSECTIONS ? r->nsec++ : MAXSECTIONS - 1];
	free(c->text);
	memset(c, 0, sizeof *c);
	c->kind = kind;
	snprintf(c->title, sizeof c->title, "%s", title);
	return c;
}

/* a failure that leaves the section out (a note says why) and one that
 * stops the report */
static int fatal(enum ks_status st)
{
	return st == KS_EINTR || st == KS_ENOMEM;
}

static void note(struct report *r, const char *title, const char *line, const struct ks_err *why)
{
	struct section *c = new_section(r, SEC_NOTE, title);
	struct sbuf b = { 0 };
	sb_printf(&b, "not in this report: %s failed: %s", line, why->msg);
	c->text = sb_take(&b);
}

/* a section that is a command's table */
static enum ks_status table(struct report *r, const char *title, int id, const char *line, struct ks_err *err)
{
	struct rec *out = NULL;
	struct ks_err why = { "" };
	enum ks_status st;
	if ((st = step_poll(r, line, err)))
		return st;
	if ((st = run_line(r, id, line, NULL, 0, &out, &why))) {
		if (fatal(st)) {
			*err = why;
			return st;
		}
		note(r, title, line, &why);
		return KS_OK;
	}
	{
		struct section *c = new_section(r, SEC_TABLE, title);
		struct sbuf b = { 0 };
		char *t = rec_to_table(out);
		sb_printf(&b, "$ %s\n\n%s", line, t ? t : "");
		free(t);
		c->text = sb_take(&b);
	}
	rec_free(out);
	return KS_OK;
}

/* a section that is a chart of plot, drawn into the scratch directory;
 * its title says what it shows (the chart's own is on the chart) */
static enum ks_status chart(struct report *r, const char *title, const char *line, struct ks_err *err)
{
	char path[1200], size[32];
	const char *extra[4];
	struct rec *out = NULL;
	struct ks_err why = { "" };
	enum ks_status st;
	struct section *c;
	if ((st = step_poll(r, line, err)))
		return st;
	c = new_section(r, SEC_CHART, title);
	snprintf(c->file, sizeof c->file, "chart%02d.%s", r->charts++, r->html ? "svg" : "pdf");
	snprintf(path, sizeof path, "%s/%s", r->dir, c->file);
	if (r->html) /* a page's width; a PDF's chart fills a landscape page (100 pixels an inch) */
		snprintf(size, sizeof size, "900x600");
	else
		snprintf(size, sizeof size, r->paper == PAPER_LETTER ? "1100x850" : "1169x827");
	extra[0] = "to";
	extra[1] = path;
	extra[2] = "size";
	extra[3] = size;
	if ((st = run_line(r, KC_PLOT, line, extra, 4, &out, &why))) {
		r->nsec--;
		if (fatal(st)) {
			*err = why;
			return st;
		}
		note(r, title, line, &why);
		return KS_OK;
	}
	rec_free(out);
	return KS_OK;
}

/* forces' table in the equilibrium of corner AY, made aside: the
 * session's own cornering result is put back after */
static enum ks_status forces(struct report *r, struct ks_err *err)
{
	struct cornering *kept = r->s->cornering;
	struct rec *out = NULL;
	struct ks_err why = { "" };
	char line[64], fl[64];
	enum ks_status st;
	cmdline(r, line, sizeof line, KC_CORNER, "%g", r->ay);
	if ((st = step_poll(r, line, err)))
		return st;
	r->s->cornering = NULL;
	st = run_line(r, KC_CORNER, line, NULL, 0, &out, &why);
	rec_free(out);
	if (st == KS_OK)
		st = table(r, "The links' and struts' forces at the cornering equilibrium", KC_FORCES,
			cmdline(r, fl, sizeof fl, KC_FORCES, "%s", ""), err);
	else if (!fatal(st))
		note(r, "The links' and struts' forces", line, &why), st = KS_OK;
	else
		*err = why;
	free(r->s->cornering);
	r->s->cornering = kept;
	return st;
}

/* the charts of plot sweep and plot sweep loads (titled title and
 * loads_title) after the sweep of words, made aside: the session's own
 * last sweep is put back after */
static enum ks_status sweep_chart(struct report *r, const char *title, const char *loads_title, const char *words,
		struct ks_err *err)
{
	struct rec *kept = r->s->sweep, *out = NULL;
	struct ks_err why = { "" };
	char line[160];
	enum ks_status st;
	cmdline(r, line, sizeof line, KC_SWEEP, "%s", words);
	if ((st = step_poll(r, line, err)))
		return st;
	r->s->sweep = NULL;
	st = run_line(r, KC_SWEEP, line, NULL, 0, &out, &why);
	rec_free(out);
	if (st == KS_OK) {
		char plot[64];
		st = chart(r, title, cmdline(r, plot, sizeof plot, KC_PLOT, "%s", ks_chart_names[CH_SWEEP]), err);
		if (st == KS_OK)
			st = chart(r, loads_title, cmdline(r, plot, sizeof plot, KC_PLOT, "%s %s", ks_chart_names[CH_SWEEP],
				ks_sweep_charts[0]), err);
	} else if (!fatal(st)) {
		note(r, title, line, &why);
		note(r, loads_title, line, &why);
		st = KS_OK;
	} else {
		*err = why;
	}
	rec_free(r->s->sweep);
	r->s->sweep = kept;
	return st;
}

/* the lead of form id of the command cmd ("ay" of sweep ay) */
static const char *lead_of(const struct report *r, int cmd, int id)
{
	const struct command *c = gram_command(r->a, cmd);
	const char *w = c ? gram_lead(&c->forms[gram_form_of(c, id)]) : NULL;
	return w ? w : "";
}

/* every section, in the report's order; each command line's words from
 * the grammar's tables */
static enum ks_status sections(struct report *r, struct ks_err *err)
{
	const char *const *ch = ks_chart_names, *const *tq = ks_travel_quantities;
	const struct command *plot = gram_command(r->a, KC_PLOT);
	const char *mode = plot ? gram_opt_key(&plot->forms[gram_form_of(plot, CH_TRAVEL)], A_MODE) : NULL;
	char line[200];
	enum ks_status st = KS_OK;
	const size_t n = sizeof line;
	r->nsteps = 24 + (r->s->baseline ? 1 : 0); /* the steps below, each polled once */
#define DO(x) do { if ((st = (x))) return st; } while (0)
	DO(table(r, "The vehicle", KC_SHOW, cmdline(r, line, n, KC_SHOW, "%s", ks_show_topics[SHOW_VEHICLE]), err));
	DO(table(r, "Hardpoints", KC_SHOW, cmdline(r, line, n, KC_SHOW, "%s", ks_show_topics[SHOW_HARDPOINTS]), err));
	DO(table(r, "Wheel geometry at rest (alignment, kingpin, roll centres, anti-features)", KC_GEOMETRY,
		cmdline(r, line, n, KC_GEOMETRY, "%s", ""), err));
	for (int i = 0; i < KS_NAXLES; i++) {
		const char *axle = ks_axle_names[i];
		char t[3][96];
		snprintf(t[0], sizeof t[0], "The %s axle: camber, toe, caster and KPI against bump", axle);
		snprintf(t[1], sizeof t[1], "The %s axle: scrub radius and roll centre against bump", axle);
		snprintf(t[2], sizeof t[2], "The %s axle: camber, toe and roll centre against roll travel", axle);
		DO(chart(r, t[0], cmdline(r, line, n, KC_PLOT, "%s %s -50 50 5 %s %s %s %s", ch[CH_TRAVEL], axle,
			tq[TQ_CAMBER], tq[TQ_TOE], tq[TQ_CASTER], tq[TQ_KPI]), err));
		DO(chart(r, t[1], cmdline(r, line, n, KC_PLOT, "%s %s -50 50 5 %s %s", ch[CH_TRAVEL], axle, tq[TQ_SCRUB],
			tq[TQ_ROLL_CENTRE]), err));
		DO(chart(r, t[2], cmdline(r, line, n, KC_PLOT, "%s %s -50 50 5 %s %s %s %s=%s", ch[CH_TRAVEL], axle,
			tq[TQ_CAMBER], tq[TQ_TOE], tq[TQ_ROLL_CENTRE], mode ? mode : "", travel_mode_names[TRAVEL_ROLL]), err));
	}
	DO(chart(r, "Steering: the steer angles and the Ackermann against the rack", cmdline(r, line, n, KC_PLOT,
		"%s -40 40 5", ch[CH_STEER]), err));
	DO(table(r, "Linear kinestatics and the roll-stiffness split", KC_ANALYZE,
		cmdline(r, line, n, KC_ANALYZE, "%g", r->ay), err));
	DO(chart(r, "Roll and pitch against AY", cmdline(r, line, n, KC_PLOT, "%s 0 %g", ch[CH_GRADIENT], REPORT_AYMAX),
		err));
	DO(chart(r, "The roll-stiffness split and the lateral load transfer against AY", cmdline(r, line, n, KC_PLOT,
		"%s 0 %g", ch[CH_LOADS], REPORT_AYMAX), err));
	DO(chart(r, "Pitch and heave against AX", cmdline(r, line, n, KC_PLOT, "%s %g %g", ch[CH_PITCH], -REPORT_AXMAX,
		REPORT_AXMAX), err));
	DO(table(r, "Compliance", KC_COMPLIANCE, cmdline(r, line, n, KC_COMPLIANCE, "%s", ""), err));
	DO(forces(r, err));
	DO(chart(r, "FL: the links' and the strut's forces against AY", cmdline(r, line, n, KC_PLOT, "%s %s %s 0 %g",
		ch[CH_FORCES], ks_corner_names[0], ks_along_names[ALONG_AY], REPORT_AYMAX), err));
	snprintf(line, n, "%s 0 %g 0.5", lead_of(r, KC_SWEEP, SWEEP_AY), REPORT_AYMAX);
	DO(sweep_chart(r, "The four struts' forces, roll, pitch and heave against AY",
		"The four wheel loads against AY", line, err));
	snprintf(line, n, "%s %g %g 0.5", lead_of(r, KC_SWEEP, SWEEP_AX), -REPORT_AXMAX, REPORT_AXMAX);
	DO(sweep_chart(r, "The four struts' forces, roll, pitch and heave against AX",
		"The four wheel loads against AX", line, err));
	if (r->s->baseline)
		DO(table(r, "What changed since the baseline", KC_COMPARE, cmdline(r, line, n, KC_COMPARE, "%g", r->ay),
			err));
#undef DO
	return st;
}

/* ---- the PDF ----------------------------------------------------------------- */

static int copy_file(FILE *f, void *path)
{
	size_t len;
	char *data = sb_read_file(path, &len);
	int bad;
	if (!data)
		return -1;
	bad = fwrite(data, 1, len, f) != len;
	free(data);
	return bad;
}

/* pdfunite FILES... OUT, its messages in the scratch directory */
static enum ks_status unite(struct report *r, char **files, int n, const char *out, struct ks_err *err)
{
	char **argv = calloc((size_t)n + 3, sizeof *argv), msgs[1100];
	posix_spawn_file_actions_t fa;
	pid_t pid;
	int rc, status = 0;
	if (!argv)
		return ks_fail(err, KS_ENOMEM, "out of memory");
	argv[0] = "pdfunite";
	memcpy(argv + 1, files, (size_t)n * sizeof *argv);
	argv[n + 1] = (char *)out;
	snprintf(msgs, sizeof msgs, "%s/pdfunite.txt", r->dir);
	posix_spawn_file_actions_init(&fa);
	posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
	posix_spawn_file_actions_addopen(&fa, 2, msgs, O_WRONLY | O_CREAT | O_TRUNC, 0600);
	rc = posix_spawnp(&pid, "pdfunite", &fa, NULL, argv, environ);
	posix_spawn_file_actions_destroy(&fa);
	free(argv);
	if (rc)
		return ks_fail(err, KS_EIO, "%s: cannot run pdfunite (%s), which joins a PDF report's pages: install "
			"Debian's poppler-utils, or write FILE.html (nothing was written)", r->a->cmd->name,
			rc == ENOENT ? "it is not on PATH" : strerror(rc));
	while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
		;
	if (session_interrupted(r->s))
		return ks_fail(err, KS_EINTR, "%s: interrupted (Ctrl-C) while the pages were joined: nothing was "
			"written; the model is unchanged", r->a->cmd->name);
	if (!WIFEXITED(status) || WEXITSTATUS(status)) {
		size_t len = 0;
		char *m = sb_read_file(msgs, &len);
		if (m && len && m[len - 1] == '\n')
			m[len - 1] = 0;
		ks_fail(err, KS_EIO, "%s: pdfunite failed joining the pages (%s): nothing was written",
			r->a->cmd->name, m && *m ? m : "no message");
		free(m);
		return KS_EIO;
	}
	return KS_OK;
}

#define SIGNS "ISO 8855 axes (X forward, Y left, Z up); camber + top outboard, toe + in, caster + top " \
	"rearward, KPI + top inboard; wheel travel + bump; steer angle + to the left; roll + right-hand about +X " \
	"(a left turn rolls the body to the right); pitch + nose down."
#define BASELINE_DASHED "On every chart the baseline's curves are dashed, in the colour of the live model's."

/* the title page: what the report holds and what it left out */
static char *contents(const struct report *r)
{
	struct sbuf b = { 0 };
	const struct session *s = r->s;
	sb_printf(&b, "vehicle          %s\n", vname(s));
	sb_printf(&b, "file             %s\n", s->model.path[0] ? s->model.path : "(none)");
	sb_printf(&b, "baseline         %s\n", s->baseline ? s->baseline_what : "none pinned (every curve the live "
		"model's alone)");
	sb_printf(&b, "tables at AY     %g m/s^2\n\n", r->ay);
	sb_puts(&b, "contents\n");
	for (int i = 0; i < r->nsec; i++)
		sb_printf(&b, "  %2d  %s%s\n", i + 1, r->sec[i].title, r->sec[i].kind == SEC_NOTE ? " (left out: see "
			"its page)" : r->sec[i].kind == SEC_CHART ? " (chart)" : "");
	sb_puts(&b, "\nsigns: " SIGNS "\n");
	if (s->baseline)
		sb_puts(&b, "\n" BASELINE_DASHED "\n");
	return sb_take(&b);
}

static enum ks_status write_pdf(struct report *r, const char *file, int *pages, struct ks_err *err)
{
	char **files = calloc((size_t)r->nsec + 1, sizeof *files), out[1100], footer[300];
	int n = 0;
	enum ks_status st = KS_OK;
	char *first = contents(r);
	if (!files) {
		free(first);
		return ks_fail(err, KS_ENOMEM, "out of memory");
	}
	snprintf(footer, sizeof footer, "kinestat report: %s", vname(r->s));
	*pages = 0;
	for (int i = -1; i < r->nsec && !st; i++) {
		char path[1100];
		const struct section *c = i < 0 ? NULL : &r->sec[i];
		if (c && c->kind == SEC_CHART) {
			snprintf(path, sizeof path, "%s/%s", r->dir, c->file);
			(*pages)++;
		} else {
			char title[260];
			FILE *f;
			int np;
			snprintf(path, sizeof path, "%s/text%02d.pdf", r->dir, i + 1);
			if (c)
				snprintf(title, sizeof title, "%d  %s", i + 1, c->title);
			else
				snprintf(title, sizeof title, "%s: K&C report", vname(r->s));
			if (!(f = fopen(path, "w")) || (np = report_pdf_text(f, r->paper, title, c ? c->text : first,
					footer)) < 0 || fclose(f)) {
				st = ks_fail(err, KS_EIO, "%s: cannot write the scratch file '%s': %s", r->a->cmd->name, path,
					strerror(errno));
				break;
			}
			*pages += np;
		}
		files[n++] = strdup(path);
	}
	free(first);
	snprintf(out, sizeof out, "%s/report.pdf", r->dir);
	if (!st)
		st = unite(r, files, n, out, err);
	for (int i = 0; i < n; i++)
		free(files[i]);
	free(files);
	if (!st && (st = file_write_named(file, FILE_REPORT, r->s->model.path, copy_file, out, err)))
		ks_err_prefix(err, "%s", r->a->cmd->name);
	return st;
}

/* ---- the HTML page ---------------------------------------------------------- */

static void html_text(struct sbuf *b, const char *s, size_t n)
{
	for (size_t i = 0; i < n; i++)
		switch (s[i]) {
		case '&': sb_puts(b, "&amp;"); break;
		case '<': sb_puts(b, "&lt;"); break;
		case '>': sb_puts(b, "&gt;"); break;
		case '"': sb_puts(b, "&quot;"); break;
		default: sb_putc(b, s[i]);
		}
}

static int numeric(const char *s, size_t n)
{
	char buf[64], *end;
	if (!n || n >= sizeof buf)
		return 0;
	memcpy(buf, s, n);
	buf[n] = 0;
	strtod(buf, &end);
	return end != buf && !*end;
}

/* where a table's line has its label and its value: the label from
 * *l to *e, the value from *v (n: none) */
static void line_parts(const char *line, size_t n, size_t *l, size_t *e, size_t *v)
{
	size_t i = 0;
	while (i < n && line[i] == ' ')
		i++;
	*l = i;
	while (i < n && !(line[i] == ' ' && i + 1 < n && line[i + 1] == ' '))
		i++;
	*e = i;
	if (numeric(line + *l, *e - *l)) /* a row of figures alone (a vector's next line) */
		*e = *l, i = *l;
	while (i < n && line[i] == ' ')
		i++;
	*v = i;
}

/* a table's lines as rows of two cells: the label (its indent kept) and
 * the rest of the line as the table has it, its spaces kept from the
 * column where the values of its block of lines start, so that the
 * columns of figures stay aligned under each other */
static void html_table(struct sbuf *b, const char *text)
{
	const char *line = text;
	sb_puts(b, "<table class=\"rec\">\n");
	while (*line) {
		const char *blk = line, *next;
		size_t col = (size_t)-1;
		/* a block: the lines up to one without a value */
		for (next = blk; *next;) {
			const char *end = strchr(next, '\n');
			size_t n = end ? (size_t)(end - next) : strlen(next), l, e, v;
			line_parts(next, n, &l, &e, &v);
			next += n + (end ? 1 : 0);
			if (v >= n)
				break;
			if (v < col)
				col = v;
		}
		for (; line < next;) {
			const char *end = strchr(line, '\n');
			size_t n = end ? (size_t)(end - line) : strlen(line), l, e, v, at;
			line_parts(line, n, &l, &e, &v);
			at = v < n && col < v ? (col > e ? col : e) : v;
			sb_printf(b, "<tr><td style=\"padding-left: %.1fem\">", l * 0.6);
			html_text(b, line + l, e - l);
			sb_puts(b, "</td><td>");
			if (at < n)
				html_text(b, line + at, n - at);
			sb_puts(b, "</td></tr>\n");
			line += n + (end ? 1 : 0);
		}
	}
	sb_puts(b, "</table>\n");
}

/* the first section: the vehicle, the baseline, the contents */
static void html_contents(struct sbuf *b, const struct report *r)
{
	char *head = contents(r), *cut = strstr(head, "\ncontents\n");
	if (cut)
		cut[1] = 0;
	html_table(b, head);
	free(head);
	sb_puts(b, "<h2>Contents</h2>\n<ol>\n");
	for (int i = 0; i < r->nsec; i++) {
		sb_printf(b, "<li><a href=\"#s%d\">", i + 1);
		html_text(b, r->sec[i].title, strlen(r->sec[i].title));
		sb_printf(b, "</a>%s</li>\n", r->sec[i].kind == SEC_NOTE ? " (left out)" : "");
	}
	sb_puts(b, "</ol>\n<p>" SIGNS "</p>\n");
	if (r->s->baseline)
		sb_puts(b, "<p>" BASELINE_DASHED "</p>\n");
}

static int put_html(FILE *f, void *page)
{
	size_t n = strlen(page);
	return fwrite(page, 1, n, f) != n;
}

static enum ks_status write_html(struct report *r, const char *file, struct ks_err *err)
{
	struct sbuf b = { 0 };
	const char *name = vname(r->s);
	char *page;
	enum ks_status st = KS_OK;
	sb_puts(&b, REPORT_HTML_HEAD);
	sb_puts(&b, "<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>");
	html_text(&b, name, strlen(name));
	sb_puts(&b, ": K&amp;C report</title>\n<style>\n"
		"body { font-family: sans-serif; margin: 2em auto; max-width: 960px; color: #111; background: #fff; }\n"
		"h1 { font-size: 1.6em; } h2 { font-size: 1.2em; border-bottom: 1px solid #999; margin-top: 2em; }\n"
		"table.rec { border-collapse: collapse; font-family: monospace; font-size: 0.85em; }\n"
		"table.rec td { padding: 0 0.5em 0 0; white-space: pre; vertical-align: top; }\n"
		"figure { margin: 0; } figure svg { max-width: 100%; height: auto; }\n"
		"p.note { color: #a00; }\n"
		"</style>\n</head>\n<body>\n<h1>");
	html_text(&b, name, strlen(name));
	sb_puts(&b, ": K&amp;C report</h1>\n<section id=\"s0\">\n");
	html_contents(&b, r);
	sb_puts(&b, "</section>\n");
	for (int i = 0; i < r->nsec && !st; i++) {
		const struct section *c = &r->sec[i];
		sb_printf(&b, "<section id=\"s%d\">\n<h2>%d&nbsp; ", i + 1, i + 1);
		html_text(&b, c->title, strlen(c->title));
		sb_puts(&b, "</h2>\n");
		if (c->kind == SEC_TABLE) {
			html_table(&b, c->text);
		} else if (c->kind == SEC_NOTE) {
			sb_puts(&b, "<p class=\"note\">");
			html_text(&b, c->text, strlen(c->text));
			sb_puts(&b, "</p>\n");
		} else {
			char path[1100];
			size_t len;
			char *svg, *at;
			snprintf(path, sizeof path, "%s/%s", r->dir, c->file);
			if (!(svg = sb_read_file(path, &len)) || !(at = strstr(svg, "<svg"))) {
				st = ks_fail(err, KS_EIO, "%s: cannot read the chart '%s' gnuplot drew", r->a->cmd->name, path);
			} else {
				sb_puts(&b, "<figure>\n");
				sb_puts(&b, at);
				sb_puts(&b, "</figure>\n");
			}
			free(svg);
		}
		sb_puts(&b, "</section>\n");
	}
	sb_puts(&b, "</body>\n</html>\n");
	page = sb_take(&b);
	if (!st && (st = file_write_named(file, FILE_REPORT, r->s->model.path, put_html, page, err)))
		ks_err_prefix(err, "%s", r->a->cmd->name);
	free(page);
	return st;
}

/* ---- the command ------------------------------------------------------------- */

static void remove_dir(const char *dir, const struct report *r)
{
	char path[1100];
	for (int i = 0; i <= r->nsec; i++) {
		snprintf(path, sizeof path, "%s/text%02d.pdf", dir, i);
		unlink(path);
	}
	for (int i = 0; i < r->charts; i++) {
		snprintf(path, sizeof path, "%s/chart%02d.%s", dir, i, r->html ? "svg" : "pdf");
		unlink(path);
	}
	snprintf(path, sizeof path, "%s/report.pdf", dir);
	unlink(path);
	snprintf(path, sizeof path, "%s/pdfunite.txt", dir);
	unlink(path);
	rmdir(dir);
}

/* the directory a new file goes in must be there */
static enum ks_status dir_of(const char *file, const char *cmd, struct ks_err *err)
{
	char dir[1024];
	const char *slash = strrchr(file, '/');
	struct stat st;
	if (!slash)
		return KS_OK;
	snprintf(dir, sizeof dir, "%.*s", (int)(slash - file) + (slash == file), file);
	if (stat(dir, &st) || !S_ISDIR(st.st_mode))
		return ks_fail(err, KS_EINPUT, "%s: cannot write '%s': '%s' is not a directory (nothing was written)", cmd,
			file, dir);
	return KS_OK;
}

enum ks_status cmd_report(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const char *file = args_word(a, A_FILE, "");
	const char *tmp = getenv("TMPDIR");
	size_t n = strlen(file);
	struct report *r;
	enum ks_status st;
	int pages = 0;
	struct rec *o, *list;

	if ((st = file_may_write(file, FILE_REPORT, s->model.path, err))) {
		ks_err_prefix(err, "%s", a->cmd->name);
		return st;
	}
	if ((st = dir_of(file, a->cmd->name, err)))
		return st;
	if (!(r = calloc(1, sizeof *r)))
		return ks_fail(err, KS_ENOMEM, "out of memory");
	r->s = s;
	r->a = a;
	r->html = n >= 5 && !strcasecmp(file + n - 5, ".html");
	r->paper = args_get(a, A_PAPER) ? (enum report_paper)args_get(a, A_PAPER)->index : PAPER_A4;
	r->ay = args_num(a, A_AY, AY_DEFAULT); /* (the tables' AY when none is given: compare's and sens's default) */
	snprintf(r->dir, sizeof r->dir, "%s/kinestat-report.XXXXXX", tmp && *tmp ? tmp : "/tmp");
	if (!mkdtemp(r->dir)) {
		st = ks_fail(err, KS_EIO, "%s: cannot make a scratch directory in %s: %s", a->cmd->name,
			tmp && *tmp ? tmp : "/tmp", strerror(errno));
		free(r);
		return st;
	}
	st = sections(r, err);
	session_progress(s, 1, NULL);
	if (!st)
		st = r->html ? write_html(r, file, err) : write_pdf(r, file, &pages, err);
	if (!st) {
		o = rec_obj(NULL, NULL);
		rec_label(rec_str(o, "output", file), "written to");
		rec_label(rec_str(o, "format", r->html ? "html" : "pdf"), "format");
		if (!r->html) {
			rec_label(rec_str(o, "paper", ks_paper_names[r->paper]), "paper");
			rec_label(rec_int(o, "pages", pages), "pages");
		}
		rec_label(rec_str(o, "vehicle", vname(s)), "vehicle");
		rec_label(rec_str(o, "baseline", s->baseline ? s->baseline_what : "none"), "baseline");
		rec_label(rec_num(o, "ay", r->ay, "m/s^2"), "tables at AY");
		list = rec_label(rec_arr(o, "sections"), "sections");
		for (int i = 0; i < r->nsec; i++)
			rec_str(list, NULL, r->sec[i].title);
		list = rec_label(rec_arr(o, "left_out"), "left out");
		for (int i = 0; i < r->nsec; i++)
			if (r->sec[i].kind == SEC_NOTE)
				rec_str(list, NULL, r->sec[i].text);
		*out = o;
	}
	remove_dir(r->dir, r);
	for (int i = 0; i < MAXSECTIONS; i++)
		free(r->sec[i].text);
	free(r);
	return st;
}
