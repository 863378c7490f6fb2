/* cmd_plot.c - `plot` and `export`.
 *
 * Every chart is first a chart record (chart_record.h): its title, the row key of
 * the abscissa, a few figures (the roll gradient, the roll axis) and
 * `rows`, an array of objects of scalars.  `plot` hands those rows to
 * gnuplot (plot.c) and returns the record with where the chart went;
 * `export` writes the very same rows as CSV; a sweep's record (cmd_sweep.c)
 * is itself a chart record, kept in the session for `plot sweep` and
 * `export sweep`. */
#include "ay_sweep.h"
#include "file_replace.h"
#include "plot.h"
#include "plot_screw.h"
#include "quantities.h"
#include "range.h"
#include "roll_stiffness.h"
#include "synth_cmd.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define G_STD ROLL_G      /* m/s^2 per g: the g of the roll gradient of analyze and corner */

static const char *const dl_key[KS_NCORNERS] = { "dl_FL_mm", "dl_FR_mm", "dl_RL_mm", "dl_RR_mm" };

/* least-squares slope of y against x, over the rows whose x has the sign
 * of side (or is 0; side 0: all rows) */
static double slope_of(const struct rec *rows, const char *xk, const char *yk, double xscale, int side)
{
	double sx = 0, sy = 0, sxx = 0, sxy = 0;
	int n = 0;
	for (const struct rec *r = rows->first; r; r = r->next) {
		double x = rec_get_num(r, xk, NAN) / xscale, y = rec_get_num(r, yk, NAN);
		if (side * x < 0)
			continue;
		sx += x;
		sy += y;
		sxx += x * x;
		sxy += x * y;
		n++;
	}
	if (n < 2 || n * sxx - sx * sx == 0)
		return n == 1 && sx != 0 ? sy / sx : NAN;
	return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

static double slope(const struct rec *rows, const char *xk, const char *yk, double xscale)
{
	return slope_of(rows, xk, yk, xscale, 0);
}

/* ---- chart records and their specs ------------------------------------------- */

static const char *unit_axis(const char *unit)
{
	static const struct { const char *unit, *axis; } names[] = {
		{ "deg", "angle (deg)" }, { "mm", "length (mm)" }, { "N", "force (N)" },
		{ "N/mm", "stiffness (N/mm)" }, { "m/s^2", "acceleration (m/s^2)" }, { "%", "percentage (%)" },
		{ "deg/mm", "angle per mm of travel (deg/mm)" }, { "N m/deg", "roll stiffness (N m/deg)" },
	};
	for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
		if (unit && !strcmp(unit, names[i].unit))
			return names[i].axis;
	return unit ? unit : "ratio (-)";
}

/* A series whose values are less than a fifth of the largest of its
 * panel's (the pitch beside the roll, camber and toe beside caster and
 * KPI) goes on the panel's second axis, autoscaled to itself, so that a
 * small change stays visible; the series of the largest values keep the
 * first.  A series with no value at all (the anti-traction of an axle not
 * driven) stays on the first axis: a second axis of no values is one
 * gnuplot cannot draw; so does a constant (the roll of a straight-line
 * sweep), which an axis of its own would not show better.  Decided anew for the panels as they are (a chart
 * that moves a series to a panel of its own asks again). */
static void second_axes_panel(const struct rec *rows, struct plot_spec *sp, int p)
{
	double size[PLOT_MAXSERIES], most = 0;
	int in = 0;
	for (int i = 0; i < sp->nseries; i++) {
		double lo = INFINITY, hi = -INFINITY;
		size[i] = NAN;
		if (sp->series[i].panel != p)
			continue;
		plot_series_range(&sp->series[i], rows, &lo, &hi);
		if (!(lo <= hi))
			continue;
		/* (a constant, to rounding: nothing to see on an axis of its own) */
		size[i] = hi - lo > 1e-9 * fmax(1, fmax(fabs(lo), fabs(hi))) ? fmax(fabs(lo), fabs(hi)) : NAN;
		most = fmax(most, fmax(fabs(lo), fabs(hi)));
		in++;
	}
	for (int i = 0; i < sp->nseries && in > 1; i++)
		if (sp->series[i].panel == p && size[i] < 0.2 * most)
			sp->series[i].y2 = 1;
}

/* the series of panel p on its axis y2 (0 the first, 1 the second) by
 * name, and their unit: "camber, toe (+ in) (deg)" (the unit's axis alone,
 * "angle (deg)", when the names are longer than most); 0 when there are
 * none */
static int axis_names(const struct rec *rows, const struct plot_spec *sp, int p, int y2, size_t most, char *lab,
		size_t n)
{
	const struct rec *first = rows && rows->first ? rows->first : NULL;
	const char *unit = NULL;
	size_t len = 0;
	int k = 0;
	lab[0] = 0;
	for (int i = 0; i < sp->nseries; i++) {
		const struct plot_series *s = &sp->series[i];
		const struct rec *m = first ? rec_get(first, s->column) : NULL;
		if (s->panel != p || !s->y2 != !y2 || s->mirror)
			continue;
		if (!unit && m && m->unit)
			unit = m->unit;
		if (len < n)
			len += (size_t)snprintf(lab + len, n - len, "%s%s", k++ ? ", " : "", s->title ? s->title : s->column);
	}
	if (!k)
		return 0;
	if (len + strlen(unit ? unit : "-") + 3 >= n || len > most)
		snprintf(lab, n, "%s", unit_axis(unit));
	else
		snprintf(lab + len, n - len, " (%s)", unit ? unit : "-");
	return 1;
}

/* a panel of two axes has each labelled with the series on it, so that
 * the reader knows which curve to read against which */
static void axis_labels(const struct rec *rows, struct plot_spec *sp, int p)
{
	char lab[96];
	if (!axis_names(rows, sp, p, 1, 60, lab, sizeof lab))
		return;
	snprintf(sp->y2label[p], sizeof sp->y2label[p], "%s", lab);
	if (axis_names(rows, sp, p, 0, 60, lab, sizeof lab))
		snprintf(sp->ylabel[p], sizeof sp->ylabel[p], "%s", lab);
}

static void second_axes(const struct rec *rows, struct plot_spec *sp)
{
	for (int i = 0; i < sp->nseries; i++)
		sp->series[i].y2 = 0;
	for (int p = 0; rows && p < sp->npanels; p++)
		second_axes_panel(rows, sp, p);
}

/* The 2-D spec of a chart record: every numeric member of the rows but the
 * abscissa is a series; series of one unit share a panel. */
static void spec_2d(const struct rec *chart, struct plot_spec *sp)
{
	const struct rec *rows = rec_get(chart, "rows");
	const char *units[PLOT_MAXPANELS];
	int count[PLOT_MAXPANELS] = { 0 };
	memset(sp, 0, sizeof *sp);
	snprintf(sp->name, sizeof sp->name, "%s", rec_get_str(chart, "chart", "chart"));
	snprintf(sp->title, sizeof sp->title, "%s", rec_get_str(chart, "title", ""));
	snprintf(sp->xlabel, sizeof sp->xlabel, "%s", rec_get_str(chart, "xlabel", ""));
	sp->x = rec_get_str(chart, "x", "");
	if (!rows || !rows->first)
		return;
	for (const struct rec *c = rows->first->first; c && sp->nseries < PLOT_MAXSERIES; c = c->next) {
		struct plot_series *s;
		int p;
		if (!strcmp(c->key, sp->x) || (c->type != REC_NUM && c->type != REC_INT) ||
		    !strncmp(c->key, CHART_BASELINE_PREFIX, strlen(CHART_BASELINE_PREFIX)))
			continue; /* (the baseline's curves are drawn beside their own: baseline_series) */
		for (p = 0; p < sp->npanels; p++)
			if ((!units[p] && !c->unit) || (units[p] && c->unit && !strcmp(units[p], c->unit)))
				break;
		if (p == sp->npanels) {
			if (sp->npanels < PLOT_MAXPANELS)
				units[sp->npanels++] = c->unit;
			else
				p = PLOT_MAXPANELS - 1;
		}
		s = &sp->series[sp->nseries++];
		s->column = c->key;
		s->title = c->label ? c->label : c->key;
		s->panel = p;
		count[p]++;
	}
	second_axes(rows, sp);
	for (int p = 0; p < sp->npanels; p++) {
		const struct plot_series *only = NULL;
		for (int i = 0; i < sp->nseries; i++)
			if (sp->series[i].panel == p)
				only = &sp->series[i];
		if (count[p] == 1 && units[p])
			snprintf(sp->ylabel[p], sizeof sp->ylabel[p], "%s (%s)", only->title, units[p]);
		else if (!units[p] || !axis_names(rows, sp, p, 0, 40, sp->ylabel[p], sizeof sp->ylabel[p]))
			snprintf(sp->ylabel[p], sizeof sp->ylabel[p], "%s", unit_axis(units[p])); /* (its curves by name
			                                                       * where they fit: "roll, pitch (deg)") */
		axis_labels(rows, sp, p);
	}
}

struct chart {
	struct rec *rec;        /* the chart record */
	struct plot_spec spec;
};

static void corner_title(const struct session *s, char *buf, size_t n, const char *what, const char *fig)
{
	snprintf(buf, n, "%s during steady-state cornering, AY = %g m/s^2, model %s (cf. paper %s)", what,
		s->cornering->ay, corn_model_names[s->cornering->model], fig);
}

static enum ks_status chart_history(struct session *s, const struct cmd_args *a, enum chart_kind kind,
		struct chart *ch, struct ks_err *err)
{
	static const char *const fig[] = { "Fig. 17", "Fig. 13", "Figs. 14-15" };
	static const char *const what[] = { "Roll and pitch", "Virtual-spring length changes",
		"Position of the mass centre" };
	char title[200];
	struct rec *rows;
	enum ks_status st;
	if ((st = need_cornering(s, a, ks_chart_names[kind], err)))
		return st;
	corner_title(s, title, sizeof title, what[kind], fig[kind]);
	ch->rec = chart_record(ks_chart_names[kind], title, "iteration", "iteration");
	rec_label(rec_num(ch->rec, "ay", s->cornering->ay, "m/s^2"), "lateral acceleration AY");
	rec_label(rec_str(ch->rec, "model", corn_model_names[s->cornering->model]), "load model");
	rows = rec_label(rec_arr(ch->rec, "rows"), "data");
	for (int i = 0; i < s->cornering->nhist; i++) {
		const struct corn_state *h = &s->cornering->hist[i];
		struct rec *row = rec_obj(rows, NULL);
		rec_label(rec_int(row, "iteration", i), "iteration");
		if (kind == CH_ROLL) {
			chart_num(row, "roll_deg", h->roll * DEG, "deg", "roll");
			chart_num(row, "pitch_deg", h->pitch * DEG, "deg", "pitch");
		} else if (kind == CH_SPRINGS) {
			for (int k = 0; k < KS_NCORNERS; k++)
				chart_num(row, dl_key[k], h->dl[k], "mm", ks_corner_names[k]);
		} else {
			chart_num(row, "cg_x_mm", h->cg[0], "mm", "CG x");
			chart_num(row, "cg_y_mm", h->cg[1], "mm", "CG y");
			chart_num(row, "cg_z_mm", h->cg[2], "mm", "CG height z");
		}
	}
	spec_2d(ch->rec, &ch->spec);
	if (kind == CH_SPRINGS)
		snprintf(ch->spec.ylabel[0], sizeof ch->spec.ylabel[0], "virtual-spring length change (mm)");
	if (kind == CH_CG) { /* the height apart: 900 mm would flatten x and y */
		ch->spec.npanels = 2;
		ch->spec.series[2].panel = 1;
		second_axes(rec_get(ch->rec, "rows"), &ch->spec);
		snprintf(ch->spec.ylabel[0], sizeof ch->spec.ylabel[0], "CG x, y (mm)");
		snprintf(ch->spec.ylabel[1], sizeof ch->spec.ylabel[1], "CG height z (mm)");
	}
	for (int p = 0; p < ch->spec.npanels; p++)
		axis_labels(rec_get(ch->rec, "rows"), &ch->spec, p);
	return KS_OK;
}

static enum ks_status chart_gradient(struct session *s, const struct cmd_args *a, struct chart *ch,
		struct ks_err *err)
{
	char title[200], lab[64];
	enum load_model model = (enum load_model)args_index(a, A_MODEL, LOAD_PAPER);
	double a0 = args_num(a, A_AY0, 0), a1 = args_num(a, A_AY1, 0), step = args_num(a, A_STEP, LCS_STEP);
	double rg, pg;
	struct lc_sweep w;
	struct rec *rows;
	enum ks_status st;
	if (a1 < a0 && step > 0)
		step = -step;
	gram_label(a->cmd, a->form, lab, sizeof lab);
	snprintf(title, sizeof title, "Roll and pitch against lateral acceleration, load model %s", corn_model_names[model]);
	ch->rec = chart_record(ks_chart_names[CH_GRADIENT], title, "ay", "lateral acceleration AY (m/s^2)");
	rec_label(rec_str(ch->rec, "model", corn_model_names[model]), "load model");
	rows = rec_arr(NULL, "rows");
	lc_sweep_ay(&s->model.veh, a0, a1, step, model, LCS_ROLL | LCS_PITCH, &w);
	if ((st = lc_sweep_rows(s, &w, NULL, rows, err)) && !chart_stopped(ch->rec, rows, st, err)) {
		ks_err_prefix(err, "%s", a->cmd->name);
		rec_free(rows);
		rec_free(ch->rec);
		ch->rec = NULL;
		return st;
	}
	rg = slope(rows, "ay", "roll_deg", G_STD);
	pg = slope(rows, "ay", "pitch_deg", G_STD);
	if (st && (!isfinite(rg) || !isfinite(pg))) { /* stopped after one row: no gradient of it */
		rec_free(rows);
		rec_free(ch->rec);
		ch->rec = NULL;
		ks_err_prefix(err, "%s: no gradient of the one AY before the failing step", lab);
		return st;
	}
	if (!isfinite(rg) || !isfinite(pg)) {
		/* one value, AY = 0 (a range shorter than its step), or values
		 * too close for a slope: no gradient, never NaN */
		int one = rows->first && !rows->first->next;
		rec_free(rows);
		rec_free(ch->rec);
		ch->rec = NULL;
		if (!one)
			return ks_fail(err, KS_EINPUT, "%s: the AY from %g to %g by %g are too close together "
				"for a gradient", lab, a0, a1, step);
		if (a1 != a0)
			return ks_fail(err, KS_EINPUT, "%s: the range from %g to %g by %g holds AY = %g alone, "
				"where the vehicle does not roll: no gradient (a STEP of at most %g gives two values)",
				lab, a0, a1, step, a0, fabs(a1 - a0));
		return ks_fail(err, KS_EINPUT, "%s: the range from %g to %g holds AY = %g alone, where the "
			"vehicle does not roll: no gradient (give AY1 other than AY0)", lab, a0, a1, a0);
	}
	rec_label(rec_num(ch->rec, "roll_gradient", rg, "deg/g"), "roll gradient (least squares, g = 9.80665)");
	rec_label(rec_num(ch->rec, "pitch_gradient", pg, "deg/g"), "pitch gradient (least squares)");
	rec_move_members(rec_label(rec_arr(ch->rec, "rows"), "data"), rows);
	spec_2d(ch->rec, &ch->spec);
	snprintf(ch->spec.note, sizeof ch->spec.note, "roll gradient %.3f deg/g", rg);
	ch->spec.key_below = 1; /* (beside the plot it takes a third of the width) */
	return KS_OK;
}

/* the acceleration lift (NAN: none) where a wheel lifts off, marked on the
 * chart at the first step of rows (abscissa x) with a wheel off the ground
 * and labelled with the step before it too: the load reaches 0 between
 * the two */
static void lift_off_mark(struct plot_spec *sp, const struct rec *rows, const char *x, double lift)
{
	double before = NAN;
	if (isnan(lift)) {
		snprintf(sp->note, sizeof sp->note, "no wheel lifts off");
		return;
	}
	for (const struct rec *r = rows ? rows->first : NULL; r; r = r->next) {
		const struct rec *off = rec_get(r, "lift_off");
		if (off && off->ival)
			break;
		before = rec_get_num(r, x, NAN);
	}
	sp->xmark = lift;
	if (isnan(before))
		snprintf(sp->xmark_label, sizeof sp->xmark_label, "lift-off at %g m/s^2: not physical beyond", lift);
	else
		snprintf(sp->xmark_label, sizeof sp->xmark_label, "lift-off between %g and %g m/s^2: not physical beyond",
			before, lift);
}

/* plot loads: each axle's roll stiffness and load transfer against AY */
static enum ks_status chart_loads(struct session *s, const struct cmd_args *a, struct chart *ch,
		struct ks_err *err)
{
	char title[200], note[160] = "";
	double lift = NAN;
	enum load_model model = (enum load_model)args_index(a, A_MODEL, LOAD_PAPER);
	double a0 = args_num(a, A_AY0, 0), a1 = args_num(a, A_AY1, 0), step = args_num(a, A_STEP, LCS_STEP);
	struct lc_sweep w;
	struct rec *rows;
	enum ks_status st;
	if (a1 < a0 && step > 0)
		step = -step;
	snprintf(title, sizeof title, "Roll stiffness and lateral load transfer of each axle against lateral "
		"acceleration, load model %s", corn_model_names[model]);
	ch->rec = chart_record(ks_chart_names[CH_LOADS], title, "ay", "lateral acceleration AY (m/s^2)");
	rec_label(rec_str(ch->rec, "model", corn_model_names[model]), "load model");
	rows = rec_label(rec_arr(ch->rec, "rows"), "data");
	lc_sweep_ay(&s->model.veh, a0, a1, step, model, LCS_LOADS, &w);
	if ((st = lc_sweep_rows(s, &w, NULL, rows, err))) {
		ks_err_prefix(err, "%s", a->cmd->name);
		rec_free(ch->rec);
		ch->rec = NULL;
		return st;
	}
	for (const struct rec *r = rows->first; r && isnan(lift); r = r->next)
		if (rec_get(r, "lift_off")->ival)
			lift = rec_get_num(r, "ay", 0);
	if (!isnan(lift)) {
		snprintf(note, sizeof note, "a wheel lifts off from AY = %g m/s^2: beyond it the result is not physical",
			lift);
		rec_label(rec_str(ch->rec, "lift_off_warning", note), "warning");
		rec_label(rec_num(ch->rec, "lift_off_ay", lift, "m/s^2"), "a wheel lifts off from AY (marked)");
	}
	spec_2d(ch->rec, &ch->spec);
	/* the axles' roll stiffness on one axis from 0, so that their sizes
	 * compare (a second axis autoscaled apart could cross them) */
	for (int i = 0; i < ch->spec.nseries; i++)
		ch->spec.series[i].y2 = 0;
	second_axes_panel(rec_get(ch->rec, "rows"), &ch->spec, 1);
	ch->spec.from_zero[0] = 1;
	snprintf(ch->spec.ylabel[0], sizeof ch->spec.ylabel[0], "roll stiffness (N m/deg)");
	snprintf(ch->spec.ylabel[1], sizeof ch->spec.ylabel[1], "lateral load transfer (N)");
	axis_labels(rec_get(ch->rec, "rows"), &ch->spec, 1);
	lift_off_mark(&ch->spec, rec_get(ch->rec, "rows"), "ay", lift);
	return KS_OK;
}

/* the load case of plot pitch and gg at AY, AX 0 (their options) into w,
 * and the title (of n bytes) that says it, what[] against where[] */
static void chart_load_case(struct session *s, const struct cmd_args *a, double ay, struct lc_sweep *w,
		const char *what, char *title, size_t n)
{
	memset(w, 0, sizeof *w);
	args_load_case(s, a, ay, 0.0, &w->lc);
	lc_sweep_title(w, what, title, n);
}

/* the chart record of a load case: its model and assumptions */
static void chart_load_rec(struct chart *ch, const struct lc_sweep *w)
{
	rec_label(rec_str(ch->rec, "model", corn_model_names[w->lc.model]), "load model");
	rec_load_case(ch->rec, &w->lc);
}

/* a chart of the load case of w whose rows failed (st, err): the rows
 * before the failing step are kept (1), else the chart is gone (0) */
static int chart_kept(struct chart *ch, const struct rec *rows, enum ks_status st, const struct cmd_args *a,
		struct ks_err *err)
{
	char lab[64];
	if (chart_stopped(ch->rec, rows, st, err))
		return 1;
	gram_label(a->cmd, a->form, lab, sizeof lab);
	ks_err_prefix(err, "%s", lab);
	rec_free(ch->rec);
	ch->rec = NULL;
	return 0;
}

/* plot pitch: pitch and heave of the load case against AX (and the roll with
 * ay=), the pitch gradients of braking and of traction in the key */
static enum ks_status chart_pitch(struct session *s, const struct cmd_args *a, struct chart *ch, struct ks_err *err)
{
	static const char *const side_key[2] = { "pitch_gradient_braking", "pitch_gradient_traction" };
	static const char *const side_label[2] = { "pitch gradient in braking (AX <= 0, least squares)",
		"pitch gradient in traction (AX >= 0, least squares)" };
	static const struct { const char *key, *title; } sign[] = { { "pitch_deg", "pitch, > 0 nose down" },
		{ "heave_mm", "heave, > 0 up" }, { "roll_deg", "roll, > 0 right-hand about +X" } };
	double ay = args_num(a, A_AY, 0), a0 = args_num(a, A_AX0, 0), a1 = args_num(a, A_AX1, 0);
	double step = args_num(a, A_STEP, LCS_STEP), g[2];
	char title[200], what[96] = "Pitch and heave against longitudinal acceleration";
	struct lc_sweep w;
	struct rec *rows;
	enum ks_status st;
	size_t len;
	if (a1 < a0 && step > 0)
		step = -step;
	if (ay != 0)
		snprintf(what, sizeof what, "Pitch, heave and roll against longitudinal acceleration at AY = %g m/s^2", ay);
	chart_load_case(s, a, ay, &w, what, title, sizeof title);
	ch->rec = chart_record(ks_chart_names[CH_PITCH], title, "ax", "longitudinal acceleration AX (m/s^2, < 0 braking)");
	chart_load_rec(ch, &w);
	rec_label(rec_num(ch->rec, "ay", ay, "m/s^2"), "lateral acceleration AY");
	w.ax = (struct acc_range){ a0, a1, step };
	w.ay = (struct acc_range){ ay, ay, 1 };
	w.columns = LCS_AX | (ay != 0 ? LCS_ROLL : 0) | LCS_PITCH | LCS_HEAVE;
	rows = rec_label(rec_arr(ch->rec, "rows"), "data");
	if ((st = lc_sweep_rows(s, &w, NULL, rows, err)) && !chart_kept(ch, rows, st, a, err))
		return st;
	spec_2d(ch->rec, &ch->spec);
	ch->spec.key_below = 1;
	for (int i = 0; i < ch->spec.nseries; i++) /* the signs in the key */
		for (size_t k = 0; k < sizeof sign / sizeof sign[0]; k++)
			if (!strcmp(ch->spec.series[i].column, sign[k].key))
				ch->spec.series[i].title = sign[k].title;
	for (int p = 0; p < ch->spec.npanels; p++) /* (the axes named by the titles with their signs) */
		axis_labels(rec_get(ch->rec, "rows"), &ch->spec, p);
	len = (size_t)snprintf(ch->spec.note, sizeof ch->spec.note, "pitch gradient");
	for (int k = 0; k < 2; k++) {
		g[k] = slope_of(rows, "ax", "pitch_deg", G_STD, k ? 1 : -1);
		if (!isfinite(g[k]) || len >= sizeof ch->spec.note)
			continue;
		rec_label(rec_num(ch->rec, side_key[k], g[k], "deg/g"), side_label[k]);
		len += (size_t)snprintf(ch->spec.note + len, sizeof ch->spec.note - len, "%s %s %.3f deg/g",
			len > 14 ? "," : "", k ? "traction" : "braking", g[k]);
	}
	if (len == 14)
		ch->spec.note[0] = 0;
	return KS_OK;
}

/* plot gg: the contour lines of roll and pitch over the grid of AY
 * (across) and AX (up) */
static enum ks_status chart_gg(struct session *s, const struct cmd_args *a, struct chart *ch, struct ks_err *err)
{
	double axm = args_num(a, A_AXMAX, 0), aym = args_num(a, A_AYMAX, 0), step = args_num(a, A_STEP, LCS_STEP);
	char title[200], lab[64];
	struct lc_sweep w;
	struct rec *rows, *grid;
	enum ks_status st;
	int nay, n = 0;
	gram_label(a->cmd, a->form, lab, sizeof lab);
	if (!(axm > 0) || !(aym > 0))
		return ks_fail(err, KS_EINPUT, "%s: AXMAX and AYMAX must be > 0 (the grid runs from -AXMAX to AXMAX and "
			"from -AYMAX to AYMAX)", lab);
	if (!(step > 0))
		return ks_fail(err, KS_EINPUT, "%s: STEP must be > 0 m/s^2", lab);
	if (step > 2 * axm || step > 2 * aym)
		return ks_fail(err, KS_EINPUT, "%s: STEP %g leaves one value of AX or AY: no grid to draw contours on "
			"(a STEP of at most %g gives two)", lab, step, 2 * fmin(axm, aym));
	chart_load_case(s, a, 0.0, &w, "Roll and pitch over the g-g grid", title, sizeof title);
	ch->rec = chart_record(ks_chart_names[CH_GG], title, "ay", "lateral acceleration AY (m/s^2, > 0 a left turn)");
	chart_load_rec(ch, &w);
	rec_label(rec_str(ch->rec, "y", "ax"), "ordinate (row key)");
	rec_label(rec_str(ch->rec, "ylabel", "longitudinal acceleration AX (m/s^2, > 0 accelerating)"), "ordinate");
	w.ax = (struct acc_range){ -axm, axm, step };
	w.ay = (struct acc_range){ -aym, aym, step };
	w.columns = LCS_AX | LCS_AY | LCS_ROLL | LCS_PITCH;
	if ((st = lc_sweep_steps(&w, &n, err)) || (st = range_steps(-aym, aym, step, &nay, err))) {
		ks_err_prefix(err, "%s", lab);
		rec_free(ch->rec);
		ch->rec = NULL;
		return st;
	}
	grid = rec_arr(NULL, "rows");
	rows = rec_label(rec_arr(ch->rec, "rows"), "data");
	st = lc_sweep_rows(s, &w, NULL, grid, err);
	/* a grid cut short keeps its whole lines of AX (contours need a grid) */
	n = grid->n / nay >= 2 ? grid->n / nay * nay : 0;
	for (const struct rec *r = grid->first; r && rows->n < n; r = r->next)
		rec_clone(r, rows);
	rec_free(grid);
	if (st && !chart_kept(ch, rows, st, a, err))
		return st;
	memset(&ch->spec, 0, sizeof ch->spec);
	snprintf(ch->spec.name, sizeof ch->spec.name, "%s", ks_chart_names[CH_GG]);
	snprintf(ch->spec.title, sizeof ch->spec.title, "%s", title);
	snprintf(ch->spec.xlabel, sizeof ch->spec.xlabel, "%s", rec_get_str(ch->rec, "xlabel", ""));
	snprintf(ch->spec.ylabel[0], sizeof ch->spec.ylabel[0], "%s", rec_get_str(ch->rec, "ylabel", ""));
	ch->spec.contour = 1;
	ch->spec.key_below = 1;
	ch->spec.x = "ay";
	ch->spec.y = "ax";
	ch->spec.npanels = 1;
	ch->spec.nseries = 2;
	ch->spec.series[0] = (struct plot_series){ .column = "roll_deg",
		.title = "roll (deg; > 0 right-hand about +X: a left turn rolls the body to the right)" };
	ch->spec.series[1] = (struct plot_series){ .column = "pitch_deg", .title = "pitch (deg; > 0 nose down)" };
	return KS_OK;
}

/* plot forces CORNER ay|ax FROM TO [STEP]: the forces in one corner's links
 * and spring against AY or AX, the other acceleration constant */
static enum ks_status chart_forces(struct session *s, const struct cmd_args *a, struct chart *ch, struct ks_err *err)
{
	int i = args_get(a, A_CORNER)->index, along_ax = args_index(a, A_ALONG, ALONG_AY) == ALONG_AX;
	int other_id = along_ax ? A_AY : A_AX;
	double a0 = args_num(a, A_FROM, 0), a1 = args_num(a, A_TO, 0), step = args_num(a, A_STEP, LCS_STEP);
	double other = args_num(a, other_id, 0);
	char title[240], what[160], at[48] = "", lab[64];
	struct lc_sweep w;
	struct rec *rows;
	enum ks_status st;
	gram_label(a->cmd, a->form, lab, sizeof lab);
	if (args_has(a, along_ax ? A_AX : A_AY))
		return ks_fail(err, KS_EINPUT, "%s: %s= is the acceleration swept (FROM .. TO); %s= sets the other one",
			lab, gram_opt_key(a->form, along_ax ? A_AX : A_AY), gram_opt_key(a->form, other_id));
	if (a1 < a0 && step > 0)
		step = -step;
	if (other != 0)
		snprintf(at, sizeof at, " at %s = %g m/s^2", along_ax ? "AY" : "AX", other);
	/* (the signs in the title: a note would widen the key to one column) */
	snprintf(what, sizeof what, "Forces in the links (tension > 0) and the spring (compression > 0) of %s "
		"against %s acceleration%s", ks_corner_names[i], along_ax ? "longitudinal" : "lateral", at);
	chart_load_case(s, a, 0.0, &w, what, title, sizeof title);
	ch->rec = chart_record(ks_chart_names[CH_FORCES], title, ks_along_names[along_ax ? ALONG_AX : ALONG_AY],
		along_ax ? "longitudinal acceleration AX (m/s^2, < 0 braking)" :
		"lateral acceleration AY (m/s^2, > 0 a left turn)");
	rec_label(rec_str(ch->rec, "corner", ks_corner_names[i]), "corner");
	rec_label(rec_num(ch->rec, ks_along_names[along_ax ? ALONG_AY : ALONG_AX], other, "m/s^2"),
		along_ax ? "lateral acceleration AY" : "longitudinal acceleration AX");
	chart_load_rec(ch, &w);
	if (w.lc.model == LOAD_PAPER && (!along_ax || other != 0))
		rec_label(rec_str(ch->rec, "note", "the whole tyre force acts on the carrier here (what the parts carry), "
			"also where the load model puts the side forces on the body"), "note");
	w.ax = along_ax ? (struct acc_range){ a0, a1, step } : (struct acc_range){ other, other, 1 };
	w.ay = along_ax ? (struct acc_range){ other, other, 1 } : (struct acc_range){ a0, a1, step };
	w.columns = (along_ax ? LCS_AX : LCS_AY) | LCS_LINKS;
	w.corner = i;
	rows = rec_label(rec_arr(ch->rec, "rows"), "data");
	if ((st = lc_sweep_rows(s, &w, NULL, rows, err)) && !chart_kept(ch, rows, st, a, err))
		return st;
	spec_2d(ch->rec, &ch->spec);
	/* every force on one axis, so that their sizes compare */
	for (int k = 0; k < ch->spec.nseries; k++)
		ch->spec.series[k].y2 = 0;
	snprintf(ch->spec.ylabel[0], sizeof ch->spec.ylabel[0], "force (N)");
	ch->spec.key_below = 1;
	return KS_OK;
}

/* ---- geometry ------------------------------------------------------------- */

/* the part of a line through p along unit d that lies at lo <= x <= hi, or
 * half a length each side of the foot nearest near */
static void line_part(const vec3 p, const vec3 d, const vec3 near, double lo, double hi, double half,
		vec3 a, vec3 b)
{
	if (fabs(d[0]) > 0.3 && hi > lo) {
		double ta = (lo - p[0]) / d[0], tb = (hi - p[0]) / d[0];
		for (int j = 0; j < 3; j++) {
			a[j] = p[j] + ta * d[j];
			b[j] = p[j] + tb * d[j];
		}
	} else {
		vec3 foot;
		scr_line_nearest(p, d, near, foot);
		for (int j = 0; j < 3; j++) {
			a[j] = foot[j] - half * d[j];
			b[j] = foot[j] + half * d[j];
		}
	}
}

/* the wheel of a corner as a closed polyline: the circle of its
 * tyre radius about the wheel centre W, normal to the spin axis */
static void geo_wheel(struct rec *rows, const struct corner *c, int corner)
{
	const struct susp_layout *L = susp_layout(c->kind);
	const double *W = c->pt[L->wheel_center], *S = c->pt[L->spindle];
	vec3 a, u, w, z = { 0, 0, 1 }, p;
	double R = susp_tyre_radius(c);
	int seg = rows->n;
	v3_sub(W, S, a);
	if (v3_normalize(a, a) || !(R > 0))
		return;
	v3_scale(a, v3_dot(z, a), u);
	v3_sub(z, u, u);
	if (v3_normalize(u, u))
		return;
	v3_cross(a, u, w);
	for (int k = 0; k <= 36; k++) {
		double t = 2 * M_PI * k / 36;
		for (int j = 0; j < 3; j++)
			p[j] = W[j] + R * (cos(t) * u[j] + sin(t) * w[j]);
		geo_row(rows, "wheels", corner, "", seg, p);
	}
}

/* A carrier that is itself an arm on the body, which susp_links leaves out
 * (its joints are no links): a revolute arm's pivot axis NA-NB and its
 * outline from each pivot to the wheel centre W; a ball-jointed arm's
 * (a three-link's) line from the ball joint to W. */
static void geo_arms(struct rec *rows, const struct corner *c, int corner)
{
	const struct susp_layout *L = susp_layout(c->kind);
	const char *w = L->pt[L->wheel_center];
	const double *W = c->pt[L->wheel_center];
	for (int k = 0; k < L->nchains; k++) {
		const struct susp_chain *ch = &L->chain[k];
		if (ch->kind == CHAIN_REVOLUTE) {
			geo_segment(rows, "arms", corner, L->pt[ch->a], c->pt[ch->a], L->pt[ch->b], c->pt[ch->b]);
			geo_segment(rows, "arms", corner, L->pt[ch->b], c->pt[ch->b], w, W);
		}
		if (ch->kind == CHAIN_REVOLUTE || ch->kind == CHAIN_SPHERICAL)
			geo_segment(rows, "arms", corner, L->pt[ch->a], c->pt[ch->a], w, W);
	}
}

/* the body as a wire box about its hardpoints (both sides) */
static void geo_body(struct rec *rows, const struct vehicle *v, const int *cs, int n)
{
	double lo[3] = { INFINITY, INFINITY, INFINITY }, hi[3] = { -INFINITY, -INFINITY, -INFINITY }, ymax = 0;
	for (int i = 0; i < n; i++) {
		const struct corner *c = &v->corner[cs[i]];
		const struct susp_layout *L = susp_layout(c->kind);
		for (int j = 0; j < L->npts; j++)
			if (L->on_body[j])
				for (int k = 0; k < 3; k++) {
					lo[k] = fmin(lo[k], c->pt[j][k]);
					hi[k] = fmax(hi[k], c->pt[j][k]);
				}
	}
	if (!(lo[0] <= hi[0]))
		return;
	ymax = fmax(fabs(lo[1]), fabs(hi[1]));
	lo[1] = -ymax;
	hi[1] = ymax;
	for (int e = 0; e < 12; e++) { /* the 12 edges: along x, y or z, at the 4 corners of the other two */
		int ax = e / 4, m = e % 4, o1 = (ax + 1) % 3, o2 = (ax + 2) % 3;
		vec3 a, b;
		a[ax] = lo[ax];
		b[ax] = hi[ax];
		a[o1] = b[o1] = m & 1 ? hi[o1] : lo[o1];
		a[o2] = b[o2] = m & 2 ? hi[o2] : lo[o2];
		geo_segment(rows, "body", -1, "", a, "", b);
	}
}

static enum ks_status chart_geometry(struct session *s, const struct cmd_args *args, struct chart *ch,
		struct ks_err *err)
{
	static const struct { const char *element, *with; } styles[] = {
		{ "body", "lines lw 1 dt 2 lc rgb '#8c564b'" },
		{ "wheels", "lines lw 1.5 lc rgb '#555555'" },
		{ "links", "lines lw 2 lc rgb '#1f77b4'" },
		{ "arms", "lines lw 3 lc rgb '#17becf'" },
		{ "struts", "lines lw 5 lc rgb '#d62728'" },
		{ "hardpoints", "points pt 7 ps 0.8 lc rgb '#333333'" },
		{ "contact points", "points pt 5 ps 1.5 lc rgb '#2ca02c'" },
		{ "S_H axes", "lines lw 2.5 lc rgb '#9467bd'" },
		{ "P to S_H", "lines lw 1 dt 3 lc rgb '#999999'" },
		{ "S_H directions", "lw 2 lc rgb '#9467bd'" },
		{ "roll axis S_r", "lines lw 2.5 lc rgb '#ff7f0e'" },
		{ "CG", "points pt 9 ps 2.5 lc rgb '#000000'" },
	};
	const struct vehicle *v = &s->model.veh;
	const struct garg *t = args_get(args, A_TARGET);
	const char *sel = t ? t->word : "all";
	int cs[KS_NCORNERS], n = KS_NCORNERS, with_axis, axis_fail = 0, labels;
	double xlo = INFINITY, xhi = -INFINITY, car_lo[3], car_hi[3];
	struct vehicle_config cfg;
	struct vehicle_kin k;
	struct kinestatic kst;
	struct ks_err why = { "" };
	screw6 w;
	struct rec *rows, *axes;
	char title[200];
	enum ks_status st;

	if (t)
		n = ks_target_corners(t->index, cs);
	else
		for (int i = 0; i < KS_NCORNERS; i++)
			cs[i] = i;
	with_axis = n > 1;
	labels = n == 1;
	/* the car's box: its corners' points and wheels, 150 mm around (the
	 * screw axes are drawn inside it, or as arrows towards them) */
	for (int j = 0; j < 3; j++) {
		car_lo[j] = INFINITY;
		car_hi[j] = -INFINITY;
	}
	for (int i = 0; i < n; i++) {
		const struct corner *c = &v->corner[cs[i]];
		const struct susp_layout *L = susp_layout(c->kind);
		double R = susp_tyre_radius(c);
		for (int j = 0; j < L->npts; j++)
			for (int d = 0; d < 3; d++) {
				car_lo[d] = fmin(car_lo[d], c->pt[j][d] - (j == L->wheel_center ? R : 0) - 150);
				car_hi[d] = fmax(car_hi[d], c->pt[j][d] + (j == L->wheel_center ? R : 0) + 150);
			}
	}
	car_lo[2] = fmax(car_lo[2], -150);
	if ((st = veh_config_rest(v, &cfg, err)) || (st = veh_kinematics(v, &cfg, &k, err)))
		return st;
	veh_cornering_wrench(v, 1.0, w);
	if (with_axis) /* (a failure here leaves the linkage to draw, and a note why) */
		axis_fail = veh_kinestatic(&k, w, &kst, &why) != KS_OK;
	snprintf(title, sizeof title, "%s: %s linkage in the design position, S_H of each corner%s", v->name,
		n == 4 ? "the" : sel, with_axis && !axis_fail && kst.axis_kind == 0 ? " and the roll axis S_r" : "");
	ch->rec = chart_record(ks_chart_names[CH_GEOMETRY], title, "", "X (mm)");
	rec_label(rec_str(ch->rec, "selection", sel), "axle or corner");
	rec_label(rec_str(ch->rec, "view", ks_plot_views[args_index(args, A_VIEW, PLOT_VIEW_3D)]), "view");
	rows = rec_label(rec_arr(ch->rec, "rows"), "data");
	axes = rec_label(rec_obj(ch->rec, "screw_axes"), "S_H axes");
	if (n > 1)
		geo_body(rows, v, cs, n);
	for (int i = 0; i < n; i++) {
		const struct corner *c = &v->corner[cs[i]];
		const struct susp_layout *L = susp_layout(c->kind);
		const struct corner_kin *ck = &k.c[cs[i]];
		vec3 dir, pt, a, b;
		double pitch;
		int kind;
		for (int j = 0; j < L->npts; j++) {
			xlo = fmin(xlo, c->pt[j][0]);
			xhi = fmax(xhi, c->pt[j][0]);
		}
		unsigned char link[SUSP_NWRENCH][2];
		int nl = susp_links(L, link);
		for (int l = 0; l < nl; l++)
			geo_segment(rows, "links", cs[i], L->pt[link[l][0]], c->pt[link[l][0]],
				L->pt[link[l][1]], c->pt[link[l][1]]);
		geo_arms(rows, c, cs[i]);
		geo_segment(rows, "struts", cs[i], L->pt[L->strut[0]], c->pt[L->strut[0]],
			L->pt[L->strut[1]], c->pt[L->strut[1]]);
		for (int j = 0; j < L->npts; j++)
			if (j != SUSP_CONTACT)
				geo_row(rows, "hardpoints", cs[i], L->pt[j], rows->n, c->pt[j]);
		geo_row(rows, "contact points", cs[i], L->pt[SUSP_CONTACT], rows->n, c->pt[SUSP_CONTACT]);
		geo_wheel(rows, c, cs[i]);
		kind = scr_twist_axis(ck->S_H, dir, pt, &pitch);
		if (kind == 1)
			v3_copy(c->pt[SUSP_CONTACT], pt);
		if (kind >= 0) { /* S_H near the car, and the shortest way to it from P */
			vec3 foot;
			const double *P = c->pt[SUSP_CONTACT];
			double dist = scr_line_nearest(pt, dir, P, foot);
			int drawn = geo_clip_line(pt, dir, car_lo, car_hi, a, b);
			{ /* the axis itself in the record, wherever it runs */
				struct rec *ax = rec_obj(axes, ks_corner_names[cs[i]]);
				rec_label(rec_vec(ax, "direction", dir, 3, NULL), "direction");
				rec_label(rec_vec(ax, "nearest_P", foot, 3, "mm"), "point nearest P");
				rec_label(rec_num(ax, "distance_P", dist, "mm"), "distance from P");
				if (kind == 0)
					rec_label(rec_num(ax, "pitch", pitch, "mm/rad"), "pitch");
				rec_label(rec_bool(ax, "drawn", drawn),
					"drawn (else an arrow towards it)");
			}
			if (drawn) { /* it runs through the car: its part there */
				geo_segment(rows, "S_H axes", cs[i], ks_corner_names[cs[i]], a, "", b);
				geo_segment(rows, "P to S_H", cs[i], "", P, "", foot);
			} else { /* far away: an arrow from P towards it, as long as the car is wide */
				char lab[48];
				double len = fmin(dist, 0.5 * (car_hi[1] - car_lo[1]));
				vec3 tip;
				for (int j = 0; j < 3; j++)
					tip[j] = P[j] + (foot[j] - P[j]) * len / dist;
				snprintf(lab, sizeof lab, "%s S_H %.2f m", ks_corner_names[cs[i]], dist / 1000);
				geo_segment(rows, "S_H directions", cs[i], "", P, lab, tip);
			}
		}
	}
	if (with_axis && axis_fail) {
		rec_null(ch->rec, "roll_axis");
		rec_label(rec_str(ch->rec, "note", why.msg), "no roll axis S_r");
	} else if (with_axis && kst.axis_kind != 0) {
		rec_null(ch->rec, "roll_axis");
		rec_label(rec_str(ch->rec, "note", kst.axis_kind > 0 ? "the body translates under a lateral load: "
			"S_r is a pure translation, no axis to draw" : "the body does not move under a lateral load"),
			"no roll axis S_r");
	} else if (with_axis) {
		vec3 a, b, cg;
		struct rec *ax = rec_label(rec_obj(ch->rec, "roll_axis"), "roll axis S_r");
		v3_copy(v->cg, cg);
		rec_label(rec_vec(ax, "direction", kst.axis_dir, 3, NULL), "direction");
		rec_label(rec_vec(ax, "point", kst.axis_point, 3, "mm"), "point nearest O");
		line_part(kst.axis_point, kst.axis_dir, cg, xlo - 300, xhi + 300, 1500, a, b);
		geo_segment(rows, "roll axis S_r", -1, "", a, "", b);
		if (n == KS_NCORNERS)
			geo_row(rows, "CG", -1, "CG", rows->n, cg);
	}
	memset(&ch->spec, 0, sizeof ch->spec);
	snprintf(ch->spec.name, sizeof ch->spec.name, "%s", ks_chart_names[CH_GEOMETRY]);
	snprintf(ch->spec.title, sizeof ch->spec.title, "%s", title);
	ch->spec.three_d = 1;
	ch->spec.view = (enum plot_view)args_index(args, A_VIEW, PLOT_VIEW_3D);
	for (size_t i = 0; i < sizeof styles / sizeof styles[0]; i++) {
		int used = 0;
		for (const struct rec *r = rows->first; r && !used; r = r->next)
			used = !strcmp(rec_get_str(r, "element", ""), styles[i].element);
		if (!used)
			continue;
		ch->spec.series[ch->spec.nseries].column = styles[i].element;
		ch->spec.series[ch->spec.nseries].title = styles[i].element;
		ch->spec.series[ch->spec.nseries].arrows = !strcmp(styles[i].element, "S_H directions");
		ch->spec.series[ch->spec.nseries++].with = styles[i].with;
		if ((labels && !strcmp(styles[i].element, "hardpoints")) || !strcmp(styles[i].element, "S_H axes") ||
		    !strcmp(styles[i].element, "S_H directions")) {
			ch->spec.series[ch->spec.nseries].column = styles[i].element;
			ch->spec.series[ch->spec.nseries++].labels = 1;
		}
	}
	return KS_OK;
}

/* "plot sweep: no sweep yet (run sweep ay AY0 AY1 STEP or ... first)": what
 * makes the session's result of the command id (forms: its forms' ids) */
static enum ks_status none_yet(const struct cmd_args *a, int id, const int *forms, int nforms, struct ks_err *err)
{
	char lab[64], run[200] = "", say[96];
	size_t len = 0;
	gram_label(a->cmd, a->form, lab, sizeof lab);
	for (int i = 0; i < nforms && len < sizeof run; i++)
		len += (size_t)snprintf(run + len, sizeof run - len, "%s%s", i ? " or " : "",
			gram_say(a, id, forms[i], say, sizeof say));
	return ks_fail(err, KS_EINPUT, "%s: no %s yet (run %s first)", lab, gram_command_name(a, id), run);
}

/* a member of a sweep's row that plot sweep loads keeps: the abscissa x,
 * the wheel loads (load_FL_N ...) and lift_off */
static int wheel_column(const char *key, const char *x)
{
	size_t n = strlen(key);
	return !strcmp(key, x) || !strcmp(key, "lift_off") || (!strncmp(key, "load_", 5) && n > 2 &&
		!strcmp(key + n - 2, "_N"));
}

/* a copy of rows (its key and label) under parent, each row with the
 * members of plot sweep loads only; NULL when a row has no wheel load */
static struct rec *wheel_rows(const struct rec *rows, const char *x, struct rec *parent)
{
	struct rec *out = rec_label(rec_arr(parent, rows->key), rows->label);
	for (const struct rec *r = rows->first; r; r = r->next) {
		struct rec *o = rec_obj(out, NULL);
		for (const struct rec *c = r->first; c; c = c->next)
			if (wheel_column(c->key, x))
				rec_clone(c, o);
		if (!rec_get(o, "load_FL_N"))
			return NULL;
	}
	return out;
}

/* a copy of the baseline's sweep kept by sweep (its baseline_gen and its
 * rows), its rows those of plot sweep loads */
static struct rec *wheel_baseline(const struct rec *kept, const char *x)
{
	struct rec *k = rec_obj(NULL, NULL);
	const struct rec *rows = rec_get(kept, "rows");
	rec_clone(rec_get(kept, "baseline_gen"), k);
	if (rows && rows->type == REC_ARR)
		wheel_rows(rows, x, k);
	return k;
}

/* plot sweep: the last sweep's columns but the wheel loads (those of the
 * rows, which export writes whole); plot sweep loads: the four wheel loads
 * alone, on one axis from 0, the acceleration where a wheel lifts off
 * marked */
static enum ks_status chart_sweep(struct session *s, const struct cmd_args *a, struct chart *ch, struct ks_err *err)
{
	static const int forms[] = { SWEEP_AY, SWEEP_POINT };
	int loads = args_has(a, A_QUANTITY);
	const char *x;
	char key[32];
	double lift;
	if (!s->sweep)
		return none_yet(a, KC_SWEEP, forms, 2, err);
	x = rec_get_str(s->sweep, "x", "");
	ch->rec = rec_obj(NULL, NULL);
	for (const struct rec *c = s->sweep->first; c; c = c->next) {
		if (c->key && !strcmp(c->key, CHART_BASELINE_SWEEP)) /* (the baseline's: chart_build) */
			continue;
		if (!loads || !c->key || strcmp(c->key, "rows") || c->type != REC_ARR) {
			rec_clone(c, ch->rec);
		} else if (!wheel_rows(c, x, ch->rec)) {
			char lab[64], say[2][96];
			static const int with[] = { SWEEP_AY, SWEEP_AX };
			gram_label(a->cmd, a->form, lab, sizeof lab);
			rec_free(ch->rec);
			ch->rec = NULL;
			return ks_fail(err, KS_EINPUT, "%s: the last %s has no wheel loads (run %s or %s first)", lab,
				gram_command_name(a, KC_SWEEP), gram_say(a, KC_SWEEP, with[0], say[0], sizeof say[0]),
				gram_say(a, KC_SWEEP, with[1], say[1], sizeof say[1]));
		}
	}
	if (loads) {
		struct rec *t = (struct rec *)rec_get(ch->rec, "title");
		if (t && t->type == REC_STR && t->str) {
			char buf[400];
			snprintf(buf, sizeof buf, "The four wheel loads (static + change) in the %c%s",
				tolower((unsigned char)t->str[0]), t->str[0] ? t->str + 1 : "");
			free(t->str);
			t->str = strdup(buf);
		}
	}
	spec_2d(ch->rec, &ch->spec);
	if (!loads) { /* (the wheel loads have a chart of their own) */
		int n = 0;
		for (int i = 0; i < ch->spec.nseries; i++)
			if (!wheel_column(ch->spec.series[i].column, x))
				ch->spec.series[n++] = ch->spec.series[i];
		ch->spec.nseries = n;
		second_axes(rec_get(ch->rec, "rows"), &ch->spec);
		return KS_OK;
	}
	/* the four on one axis from 0, so that their sizes compare */
	for (int i = 0; i < ch->spec.nseries; i++)
		ch->spec.series[i].y2 = 0;
	ch->spec.from_zero[0] = 1;
	snprintf(ch->spec.ylabel[0], sizeof ch->spec.ylabel[0], "wheel load, static + change (N)");
	ch->spec.key_below = 1; /* (beside the plot it takes a third of the width) */
	snprintf(key, sizeof key, "lift_off_%s", x);
	lift = rec_get_num(ch->rec, key, NAN);
	lift_off_mark(&ch->spec, rec_get(ch->rec, "rows"), x, lift);
	return KS_OK;
}

/* plot mc: the histogram of one quantity of the last mc */
static enum ks_status chart_mc(struct session *s, const struct cmd_args *a, struct chart *ch, struct ks_err *err)
{
	static const int forms[] = { MC_RUN };
	const struct rec *hist = s->mc ? rec_get(s->mc, "histograms") : NULL, *h = NULL, *st;
	const char *name = args_word(a, A_QUANTITY, NULL), *unit = NULL;
	char title[200], xlabel[96];
	struct rec *rows;
	if (!hist || !hist->first)
		return none_yet(a, KC_MC, forms, 1, err);
	for (const struct rec *c = hist->first; c; c = c->next)
		if (!name || !strcmp(c->key, name))
			if (!h)
				h = c;
	if (!h) {
		char lab[64];
		gram_label(a->cmd, a->form, lab, sizeof lab);
		return ks_fail(err, KS_EINPUT, "%s: the last %s has no quantity '%s'", lab, gram_command_name(a, KC_MC),
			name);
	}
	if (!h->first) { /* (mc summary of a column without a value) */
		char lab[64];
		gram_label(a->cmd, a->form, lab, sizeof lab);
		return ks_fail(err, KS_EINPUT, "%s: %s has no value in the last %s: no histogram", lab, h->key,
			gram_command_name(a, KC_MC));
	}
	st = rec_get(rec_get(s->mc, "statistics"), h->key);
	if (h->first && h->first->first)
		unit = h->first->first->unit;
	{ /* (a mean or sd beyond a double is unknown, as the table and the JSON say) */
		double mean = st ? rec_get_num(st, "mean", NAN) : NAN, sd = st ? rec_get_num(st, "sd", NAN) : NAN;
		char m[32] = "unknown", d[32] = "unknown";
		if (isfinite(mean))
			snprintf(m, sizeof m, "%.6g", mean);
		if (isfinite(sd))
			snprintf(d, sizeof d, "%.4g", sd);
		snprintf(title, sizeof title, "%s of %lld samples: mean %s, sd %s %s", h->key,
			(long long)(rec_get(s->mc, "solved") ? rec_get(s->mc, "solved")->ival : 0), m, d, unit ? unit : "");
	}
	snprintf(xlabel, sizeof xlabel, "%s (%s)", h->key, unit ? unit : "-");
	ch->rec = chart_record(ks_chart_names[CH_MC], title, "value", xlabel);
	rec_label(rec_str(ch->rec, "quantity", h->key), "quantity");
	rows = rec_label(rec_arr(ch->rec, "rows"), "data");
	for (const struct rec *b = h->first; b; b = b->next) {
		struct rec *row = rec_obj(rows, NULL);
		chart_num(row, "value", rec_get_num(b, "x", NAN), unit, "bin centre");
		rec_label(rec_int(row, "count", rec_get(b, "count") ? rec_get(b, "count")->ival : 0), "samples");
	}
	spec_2d(ch->rec, &ch->spec);
	snprintf(ch->spec.ylabel[0], sizeof ch->spec.ylabel[0], "samples");
	for (int i = 0; i < ch->spec.nseries; i++)
		ch->spec.series[i].with = "boxes fs solid 0.5";
	return KS_OK;
}

/* the chart of the form that was parsed */
static enum ks_status chart_make(struct session *s, const struct cmd_args *a, struct chart *ch, struct ks_err *err)
{
	memset(ch, 0, sizeof *ch);
	switch (a->form->id) {
	case CH_GRADIENT: return chart_gradient(s, a, ch, err);
	case CH_GEOMETRY: return chart_geometry(s, a, ch, err);
	case CH_SWEEP: return chart_sweep(s, a, ch, err);
	case CH_LOADS: return chart_loads(s, a, ch, err);
	case CH_TRAVEL:
	case CH_STEER: {
		char note[160] = "";
		enum ks_status st = (a->form->id == CH_TRAVEL ? chart_travel : chart_steer)(s, a, &ch->rec, note,
			sizeof note, err);
		if (!st) {
			spec_2d(ch->rec, &ch->spec);
			snprintf(ch->spec.note, sizeof ch->spec.note, "%s", note);
		}
		return st;
	}
	case CH_MC: return chart_mc(s, a, ch, err);
	case CH_PITCH: return chart_pitch(s, a, ch, err);
	case CH_GG: return chart_gg(s, a, ch, err);
	case CH_FORCES: return chart_forces(s, a, ch, err);
	case CH_SCREW: return chart_screw(s, a, &ch->rec, &ch->spec, err);
	case CH_OPT: { /* plot_opt.c */
		enum ks_status st = chart_opt(s, a, &ch->rec, err);
		if (!st)
			spec_2d(ch->rec, &ch->spec);
		for (int i = 0; !st && i < ch->spec.nseries; i++)
			ch->spec.series[i].y2 = 0; /* (a target is a constant: on its quantity's axis) */
		return st;
	}
	default: return chart_history(s, a, (enum chart_kind)a->form->id, ch, err);
	}
}

/* every chart's title says which vehicle it is of: "NAME: what" (unless it
 * says so already), in the record and on the chart */
static void chart_named(struct chart *ch, const char *name)
{
	struct rec *t = (struct rec *)rec_get(ch->rec, "title");
	char buf[sizeof ch->spec.title];
	if (!name || !name[0] || !t || t->type != REC_STR || !t->str || strstr(t->str, name))
		return;
	snprintf(buf, sizeof buf, "%s: %c%s", name, t->str[0] && islower((unsigned char)t->str[1]) ?
		tolower((unsigned char)t->str[0]) : t->str[0], t->str[0] ? t->str + 1 : "");
	free(t->str);
	t->str = strdup(buf);
	snprintf(ch->spec.title, sizeof ch->spec.title, "%s", buf);
}

/* the charts of curves the baseline's own are drawn beside: those made anew
 * here from the model (and the sweep's, kept by sweep; the cornering
 * iterations' of the baseline solved at the same load case: history_chart) */
static int baseline_chart(int id)
{
	return id == CH_GRADIENT || id == CH_LOADS || id == CH_TRAVEL || id == CH_STEER || id == CH_PITCH ||
		id == CH_FORCES || id == CH_GG;
}

static int history_chart(int id)
{
	return id == CH_ROLL || id == CH_SPRINGS || id == CH_CG;
}

/* the baseline's cornering at the live result's load case (its AY, AX,
 * model, bias, drive, brakes and gravity, as it was solved), as many steps
 * at most as the live one was allowed: heap, or NULL and err */
static struct cornering *baseline_cornering(const struct session *s, struct ks_err *err)
{
	const struct cornering *live = s->cornering;
	struct cornering *c = malloc(sizeof *c);
	if (!c) {
		ks_fail(err, KS_ENOMEM, "out of memory");
		return NULL;
	}
	if (corn_solve_lc(s->baseline, &live->lc, live->converged ? CORN_MAXITER : live->iterations, c, err)) {
		free(c);
		return NULL;
	}
	return c;
}

/* plot geometry: the baseline's linkage beside the live one, each part in
 * a faded shade of its colour, dashed, over it (light dashes on a line:
 * that part did not move; alone: where it was), the hardpoints as open
 * circles, so that what moved shows */
static void geometry_baseline_series(struct chart *ch)
{
	static const struct { const char *element, *with; } styles[] = {
		{ "links", "lines lw 1.5 dt 2 lc rgb '#8fc1ea'" },
		{ "arms", "lines lw 1.5 dt 2 lc rgb '#9be7ef'" },
		{ "struts", "lines lw 2 dt 2 lc rgb '#f2a3a3'" },
		{ "hardpoints", "points pt 6 ps 1.3 lc rgb '#777777'" },
	};
	struct plot_spec *sp = &ch->spec;
	int n = sp->nseries;
	for (size_t k = 0; k < sizeof styles / sizeof styles[0]; k++)
		for (int i = 0; i < n && sp->nseries < PLOT_MAXSERIES; i++)
			if (!sp->series[i].labels && !strcmp(sp->series[i].column, styles[k].element)) {
				static char titles[4][32];
				snprintf(titles[k], sizeof titles[k], "%s, baseline", styles[k].element);
				sp->series[sp->nseries++] = (struct plot_series){ .column = styles[k].element,
					.title = titles[k], .with = styles[k].with, .mirror = i + 1 };
				break;
			}
}

/* plot mc: the design's nominal value of the quantity (the live model,
 * unscattered) and, with a baseline, the baseline's, each a vertical
 * line named in the key with its value and in the record (nominal,
 * baseline_nominal); with a baseline in every row too, so that export
 * writes them as it writes the other charts' baseline columns.  None for
 * the statistics of a rows file (mc summary), whose design is not known,
 * and no live one once the model has changed since the mc (its samples
 * scatter the design as it was then): the record says so. */
static void mc_nominals(struct session *s, struct chart *ch)
{
	const char *q = rec_get_str(ch->rec, "quantity", ""), *model = rec_get_str(s->mc, "model", "");
	const struct rec *first = rec_get(ch->rec, "rows") ? rec_get(ch->rec, "rows")->first : NULL;
	const char *unit = first && first->first ? first->first->unit : NULL;
	int idx = qty_find(q);
	struct qty_case qc = { rec_get_num(s->mc, "ay", 0), LOAD_PAPER, rec_get_num(s->mc, "ax", 0) };
	double v[2] = { NAN, NAN };
	const struct vehicle *veh[2] = { &s->model.veh, s->baseline };
	static const char *const key[2] = { "nominal", CHART_BASELINE_PREFIX "nominal" };
	static const char *const what[2] = { "nominal (the design, unscattered)", "nominal of the baseline" };
	struct plot_spec *sp = &ch->spec;
	if (idx < 0 || rec_get(s->mc, "file"))
		return;
	for (int m = 0; m < LOAD_NMODELS; m++)
		if (!strcmp(model, corn_model_names[m]))
			qc.model = (enum load_model)m;
	for (int k = 0; k < 2; k++) {
		struct ks_err e = { "" };
		if (!veh[k])
			continue;
		if (k == 0 && s->mc_gen != s->model.gen) {
			rec_label(rec_str(ch->rec, "nominal_failed", "the model has changed since the mc: its samples "
				"scatter the design as it was then"), "the nominal (not drawn)");
			continue;
		}
		if (qty_eval(veh[k], &qc, &idx, 1, &v[k], NULL, &e)) {
			rec_label(rec_str(ch->rec, k ? "baseline_nominal_failed" : "nominal_failed", e.msg),
				k ? "the baseline's nominal (not drawn)" : "the nominal (not drawn)");
			continue;
		}
		rec_label(rec_num(ch->rec, key[k], v[k], unit), what[k]);
		for (struct rec *r = (struct rec *)first; r && s->baseline; r = r->next)
			rec_label(rec_num(r, key[k], v[k], unit), what[k]);
		if (sp->nvlines < 2) {
			struct plot_vline *l = &sp->vline[sp->nvlines++];
			l->x = v[k];
			l->dashed = k;
			l->colour = k ? "#d62728" : "#000000";
			snprintf(l->title, sizeof l->title, "%s %.5g %s", k ? "baseline, nominal" : "nominal", v[k],
				unit ? unit : "");
		}
	}
	if (veh[1])
		rec_label(rec_str(ch->rec, "baseline", s->baseline_what), "baseline (dashed)");
}

/* a series for each baseline_KEY column of the rows: drawn after the
 * series of KEY, in its panel, on its axis, its key entry its title and
 * "(baseline)" */
static void baseline_series(struct chart *ch)
{
	const struct rec *rows = rec_get(ch->rec, "rows");
	struct plot_spec *sp = &ch->spec;
	int n = sp->nseries;
	if (!rows || !rows->first)
		return;
	for (int i = 0; i < n && sp->nseries < PLOT_MAXSERIES; i++) {
		char key[128], title[200];
		struct rec *m = NULL;
		snprintf(key, sizeof key, "%s%s", CHART_BASELINE_PREFIX, sp->series[i].column);
		for (struct rec *c = rows->first->first; c && !m; c = c->next)
			if (!strcmp(c->key, key))
				m = c;
		if (!m)
			continue;
		snprintf(title, sizeof title, "%s, baseline", sp->series[i].title ? sp->series[i].title : sp->series[i].column);
		rec_label(m, title); /* (the key entry's text, kept as long as the chart) */
		sp->series[sp->nseries++] = (struct plot_series){ .column = m->key, .title = m->label,
			.panel = sp->series[i].panel, .y2 = sp->series[i].y2, .mirror = i + 1 };
	}
}

/* whether panel p of a steering chart holds the steer angles alone, on one axis */
static int steer_angles_alone(const struct plot_spec *sp, int p)
{
	int n = 0;
	for (int i = 0; i < sp->nseries; i++)
		if (sp->series[i].panel == p) {
			if (strncmp(sp->series[i].column, "angle_", 6) || sp->series[i].y2)
				return 0;
			n++;
		}
	return n > 0;
}

/* The chart, and with a baseline pinned the baseline's curves beside the
 * live model's: the same chart made of the baseline (a sweep's when the
 * sweep was run), its columns merged into the rows (chart_merge_baseline).
 * A baseline whose chart cannot be made leaves the live one, and a note
 * why. */
static enum ks_status chart_build(struct session *s, const struct cmd_args *a, struct chart *ch, struct ks_err *err)
{
	enum ks_status st = chart_make(s, a, ch, err);
	const struct rec *kept;
	if (st)
		return st;
	chart_named(ch, s->model.veh.name);
	if (a->form->id == CH_STEER) /* the sign of the steer angles on their axis (of them alone) */
		for (int p = 0; p < ch->spec.npanels; p++)
			if (steer_angles_alone(&ch->spec, p))
				snprintf(ch->spec.ylabel[p], sizeof ch->spec.ylabel[p], "steer angle (deg, > 0 to the left)");
	if (a->form->id == CH_MC)
		mc_nominals(s, ch);
	if (!s->baseline)
		return KS_OK;
	if (baseline_chart(a->form->id) || history_chart(a->form->id) || a->form->id == CH_GEOMETRY) {
		struct session *b = chart_baseline_session(s);
		struct cornering *corn = NULL;
		struct chart bc;
		struct ks_err berr = { "" };
		if (!b)
			return KS_OK;
		if (history_chart(a->form->id) && !(corn = baseline_cornering(s, &berr))) {
			rec_label(rec_str(ch->rec, "baseline_failed", berr.msg), "the baseline's curves (not drawn)");
			free(b);
			return KS_OK;
		}
		if (corn)
			b->cornering = corn;
		if (chart_make(b, a, &bc, &berr) == KS_OK) {
			if (a->form->id == CH_GEOMETRY)
				chart_merge_points(ch->rec, bc.rec, s->baseline_what);
			else
				chart_merge_baseline(ch->rec, bc.rec, s->baseline_what);
			rec_free(bc.rec);
		} else {
			rec_label(rec_str(ch->rec, "baseline_failed", berr.msg), "the baseline's curves (not drawn)");
		}
		free(corn);
		free(b);
		if (a->form->id == CH_GEOMETRY) {
			geometry_baseline_series(ch);
			return KS_OK;
		}
	} else if (a->form->id == CH_SWEEP && (kept = rec_get(s->sweep, CHART_BASELINE_SWEEP)) &&
		   rec_get_num(kept, "baseline_gen", -1) == (double)s->baseline_gen) {
		if (args_has(a, A_QUANTITY)) { /* plot sweep loads: the baseline's wheel loads alone */
			struct rec *k = wheel_baseline(kept, rec_get_str(ch->rec, "x", ""));
			chart_merge_baseline(ch->rec, k, s->baseline_what);
			rec_free(k);
		} else {
			chart_merge_baseline(ch->rec, kept, s->baseline_what);
		}
	} else {
		return KS_OK;
	}
	baseline_series(ch);
	if (a->form->id == CH_GG) /* (the signs are in the live entries: these say which they are) */
		for (int i = 0; i < ch->spec.nseries; i++)
			if (ch->spec.series[i].mirror)
				ch->spec.series[i].title = !strcmp(ch->spec.series[i].column, "baseline_roll_deg") ?
					"roll, baseline (same levels, dashed)" : "pitch, baseline (same levels, dashed)";
	return KS_OK;
}

/* ---- plot ------------------------------------------------------------------- */

enum ks_status cmd_plot(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	struct plot_target t = { .dest = PLOT_AUTO, .term_cols = s->chart_cols, .term_rows = s->chart_rows,
		.interrupted = s->interrupted };
	const struct garg *dest = args_get(a, A_DEST), *size = args_get(a, A_SIZE);
	struct plot_done done;
	struct chart ch;
	struct rec *r;
	enum ks_status st;

	if (size) {
		t.width = (int)size->num;
		t.height = (int)size->num2;
	}
	if (dest && dest->index == DEST_WINDOW)
		t.dest = PLOT_WINDOW;
	else if (dest && dest->index == DEST_TERMINAL)
		t.dest = PLOT_TERMINAL;
	else if (dest && plot_file_format(dest->word)) {
		t.dest = PLOT_FILE;
		t.file = dest->word;
	} else if (dest) {
		return ks_fail(err, KS_EINPUT, "%s: cannot tell the format of '%s' (accepted: FILE.png, "
			"FILE.svg, FILE.pdf, %s, %s)", a->cmd->name, dest->word, ks_plot_dests[DEST_WINDOW],
			ks_plot_dests[DEST_TERMINAL]);
	}
	if (t.file && (st = file_may_write(t.file, FILE_CHART, s->model.path, err))) {
		ks_err_prefix(err, "%s", a->cmd->name);
		return st;
	}
	if ((st = chart_build(s, a, &ch, err)))
		return st;
	if ((st = plot_draw(&ch.spec, rec_get(ch.rec, "rows"), &t, &done, err))) {
		size_t n = strlen(err->msg);
		if (done.no_gnuplot && n < sizeof err->msg) { /* the chart's export needs none */
			const struct command *ex = gram_command(a, KC_EXPORT);
			char *w = ex ? gram_form_name(ex, gram_form_of(ex, a->form->id)) : NULL;
			if (w)
				snprintf(err->msg + n, sizeof err->msg - n, "; %s still writes the data", w);
			free(w);
		}
		ks_err_prefix(err, "%s", a->cmd->name);
		rec_free(ch.rec);
		return st;
	}
	r = rec_obj(NULL, NULL);
	rec_label(rec_str(r, "output", t.file ? t.file : done.dest), "written to");
	rec_label(rec_str(r, "terminal", done.terminal), "gnuplot terminal");
	if (done.instead[0])
		rec_label(rec_str(r, "instead", done.instead), "instead");
	{
		int wh[2] = { done.width, done.height };
		struct rec *sz = rec_label(rec_arr(r, "size"), strcmp(done.dest, "terminal") ? "size (pixels)" :
			"size (characters)");
		for (int i = 0; i < 2; i++)
			rec_int(sz, NULL, wh[i]);
	}
	if (done.text) {
		struct rec *tx;
		size_t len = strlen(done.text);
		char *t2 = malloc(len + 2);
		if (t2) {
			t2[0] = '\n';
			memcpy(t2 + 1, done.text, len + 1);
			tx = rec_str(r, "text", t2);
			rec_label(tx, "chart");
			tx->verbatim = 1; /* plot.c leaves no control character in dumb text */
			free(t2);
		}
		free(done.text);
	}
	rec_move_members(r, ch.rec);
	*out = r;
	return KS_OK;
}

/* ---- export ----------------------------------------------------------------- */

enum ks_status cmd_export(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const char *file = args_word(a, A_FILE, "");
	struct chart ch;
	const struct rec *rows;
	struct rec *r, *cols;
	enum ks_status st;

	/* the name first: nothing is computed for a file that cannot take it */
	if ((st = file_may_write(file, FILE_CSV, s->model.path, err))) {
		ks_err_prefix(err, "%s", a->cmd->name);
		return st;
	}
	if ((st = chart_build(s, a, &ch, err)))
		return st;
	rows = rec_get(ch.rec, "rows");
	if ((st = plot_csv(rows, file, s->model.path, err))) {
		ks_err_prefix(err, "%s", a->cmd->name);
		rec_free(ch.rec);
		return st;
	}
	r = rec_obj(NULL, NULL);
	rec_label(rec_str(r, "exported", ks_chart_names[a->form->id]), "chart");
	rec_label(rec_str(r, "file", file), "written to");
	rec_label(rec_int(r, "rows", rows ? rows->n : 0), "rows");
	cols = rec_label(rec_arr(r, "columns"), "columns");
	for (const struct rec *c = rows && rows->first ? rows->first->first : NULL; c; c = c->next)
		rec_str(cols, NULL, c->key);
	for (const struct rec *c = ch.rec->first; c; c = c->next) { /* the chart's warnings (a lift-off) */
		size_t n = c->key ? strlen(c->key) : 0;
		if (c->type == REC_STR && n >= 7 && !strcmp(c->key + n - 7, "warning"))
			rec_clone(c, r);
	}
	rec_free(ch.rec);
	*out = r;
	return KS_OK;
}
