/* cmd_synth.c - `opt points=... targets=... [over=travel|steer|ay FROM TO
 * STEP] [keep=...] [apply]`: hardpoint synthesis (synth.h).  This file
 * reads the words into a synth_problem, reports progress, builds the
 * record (points and targets before and after, the curves for plot opt)
 * and writes the optimum into the live model on `apply`. */
#include "optimize.h"
#include "range.h"
#include "study_cmd.h"
#include "synth.h"
#include "synth_cmd.h"
#include "travel.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CURVE_FROM (-50.0) /* mm: plot opt's travel of targets at the design position */
#define CURVE_STEP 5.0
#define CURVE_N 21

/* a point coordinate of the record: which variable moves it */
struct coord_row {
	char point[48];
	int axis, var;
	struct study_coord c;
};

struct parsed {
	struct synth_problem p;
	struct coord_row row[SYNTH_MAXVARS * SYNTH_MAXCOUPLED];
	int nrows;
	int def_target;      /* the first point's axle or corner: a quantity named without one takes it */
	char text[SYNTH_MAXTARGETS + SYNTH_MAXKEEPS][64]; /* each target and keep as typed */
};

static const char *label(const struct cmd_args *a)
{
	return a->cmd->name;
}

/* over='s word for a range */
static const char *over_name(enum synth_over o)
{
	return o >= SYNTH_TRAVEL && o <= SYNTH_AY ? ks_over_names[o - SYNTH_TRAVEL] : "design";
}

/* ---- points=POINT[+POINT...][.AXES][:MM],... -------------------------------- */

static enum ks_status parse_point(struct session *s, const struct cmd_args *a, char *item, struct parsed *P,
		struct ks_err *err)
{
	const struct vehicle *v = &s->model.veh;
	static const struct gspec spec = { "POINT", G_POINT, NULL, 0, 0, 0, NULL, 0, NULL, A_POINTS };
	char *colon = strrchr(item, ':'), *dot, *names, *tok, *save = NULL, axes[4] = "xyz";
	double box = NAN;
	char whole[96];
	int target = -1, pts[SYNTH_MAXCOUPLED], npts = 0;

	snprintf(whole, sizeof whole, "%s", item);
	if (colon) {
		char *end;
		*colon = 0;
		box = strtod(colon + 1, &end);
		if (end == colon + 1 || *end || !(box > 0) || !isfinite(box))
			return ks_fail(err, KS_EINPUT, "%s: points: '%s': the box after ':' must be a number of mm > 0 "
				"(the point moves +-MM)", label(a), whole);
	}
	/* the axes: the last part after a dot, of x, y and z */
	dot = strrchr(item, '.');
	if (dot && dot[1] && strspn(dot + 1, "xyz") == strlen(dot + 1) && strlen(dot + 1) <= 3 &&
			strchr(item, '.') != dot) {
		snprintf(axes, sizeof axes, "%s", dot + 1);
		for (int i = 0; axes[i]; i++)
			if (strchr(axes + i + 1, axes[i]))
				return ks_fail(err, KS_EINPUT, "%s: points: '%s': axis %c is given twice", label(a), whole, axes[i]);
		*dot = 0;
	}
	dot = strchr(item, '.');
	if (!dot || dot == item || !dot[1])
		return ks_fail(err, KS_EINPUT, "%s: points: '%s' must be AXLE_OR_CORNER.POINT[+POINT...][.AXES][:MM] "
			"(e.g. front.N7.z, front.N91+N92.z:20)", label(a), whole);
	*dot = 0;
	names = dot + 1;
	for (tok = strtok_r(names, "+", &save); tok; tok = strtok_r(NULL, "+", &save)) {
		char w[96];
		struct garg g;
		enum ks_status st;
		memset(&g, 0, sizeof g);
		snprintf(w, sizeof w, "%s.%s", item, tok);
		if ((st = gram_word(a->cmd, s, &spec, w, &g, err)))
			return st;
		if (g.pt < 0)
			return ks_fail(err, KS_EINPUT, "%s: points: '%s': not a hardpoint", label(a), w);
		if (target >= 0 && g.index != target)
			return ks_fail(err, KS_EINPUT, "%s: points: '%s': coupled points are of one axle or corner", label(a), whole);
		target = g.index;
		if (npts >= SYNTH_MAXCOUPLED)
			return ks_fail(err, KS_EINPUT, "%s: points: '%s': at most %d points move together", label(a), whole,
				SYNTH_MAXCOUPLED);
		pts[npts++] = g.pt;
	}
	if (!npts)
		return ks_fail(err, KS_EINPUT, "%s: points: '%s' names no point", label(a), whole);
	{
		int cs[2], nc = ks_target_corners(target, cs);
		if (nc == 2 && v->corner[cs[0]].kind != v->corner[cs[1]].kind)
			return ks_fail(err, KS_EINPUT, "%s: points: %s: the %s axle's corners are of two types: they cannot be "
				"moved as mirrors (name a corner, FL or FR)", label(a), whole, ks_target_names[target]);
		if (P->def_target < 0)
			P->def_target = target;
		for (int ai = 0; axes[ai]; ai++) {
			struct synth_var *x;
			int axis = axes[ai] - 'x';
			if (P->p.nvar >= SYNTH_MAXVARS)
				return ks_fail(err, KS_EINPUT, "%s: points: at most %d coordinates (a point's axes each count)",
					label(a), SYNTH_MAXVARS);
			x = &P->p.var[P->p.nvar];
			memset(x, 0, sizeof *x);
			x->lo = -(isnan(box) ? SYNTH_DEFAULT_BOX : box);
			x->hi = isnan(box) ? SYNTH_DEFAULT_BOX : box;
			for (int k = 0; k < npts; k++) {
				struct study_coord c;
				struct coord_row *r;
				enum ks_status st;
				const struct susp_layout *L = susp_layout(v->corner[cs[0]].kind);
				int axle = ks_axle_of(cs[0]);
				memset(&c, 0, sizeof c);
				c.corner[0] = cs[0];
				c.corner[1] = nc == 2 ? cs[1] : cs[0];
				c.ncorners = nc;
				c.pt = pts[k];
				c.axis = axis;
				for (int j = 0; j < P->nrows; j++)
					if ((st = study_coord_once(a, "points", v, &P->row[j].c, 1, &c, 0, err)))
						return st;
				/* the vehicle file's box of a strut joint (the left side's; mirrored for a right corner) */
				if (isnan(box) && v->box[axle].set && (pts[k] == L->strut[0] || pts[k] == L->strut[1])) {
					int j = pts[k] == L->strut[1];
					double now = v->corner[cs[0]].pt[pts[k]][axis], lo = v->box[axle].lo[j][axis],
						hi = v->box[axle].hi[j][axis];
					if (axis == 1 && ks_is_right(cs[0])) {
						double t = lo;
						lo = -hi;
						hi = -t;
					}
					if (!x->file_box) {
						x->lo = lo - now;
						x->hi = hi - now;
					} else {
						x->lo = fmax(x->lo, lo - now);
						x->hi = fmin(x->hi, hi - now);
					}
					x->file_box = 1;
					if (x->lo > x->hi)
						return ks_fail(err, KS_EINPUT, "%s: points: %s: the strut boxes of the points moved together "
							"do not meet on %c", label(a), whole, 'x' + axis);
				}
				x->c[x->nc++] = c;
				r = &P->row[P->nrows++];
				r->c = c;
				r->axis = axis;
				r->var = P->p.nvar;
				study_point_name(v, &c, r->point, sizeof r->point);
			}
			P->p.nvar++;
		}
	}
	return KS_OK;
}

/* ---- QUANTITY names ------------------------------------------------------------ */

/* the quantity named w: its name or its key with the unit (bump_steer_FL,
 * bump_steer_FL_deg_per_mm), or either without the corner or axle, which
 * is then the first point's (bump_steer_deg_per_mm) */
static int find_quantity(const char *w, int def_target)
{
	int q = qty_find(w);
	if (q >= 0)
		return q;
	for (int i = 0; i < qty_count; i++)
		if (!strcmp(qty_table[i].key, w))
			return i;
	if (def_target < 0)
		return -1;
	for (int i = 0; i < qty_count; i++) {
		const struct qty_def *d = &qty_table[i];
		int cs[2], nc = ks_target_corners(def_target, cs), axle = ks_axle_of(cs[0]);
		const char *owner;
		char suffix[16], name[96], key[96];
		size_t ls;
		const char *at;
		int axle_q = d->kind == QK_RC_HEIGHT || d->kind == QK_ANTI_BRAKING || d->kind == QK_ANTI_TRACTION ||
			d->kind == QK_AXLE_ROLL || d->kind == QK_LOAD_TRANSFER;
		(void)nc;
		if (d->corner < 0)
			continue;
		if (axle_q ? d->corner != axle : d->corner != cs[0])
			continue;
		owner = axle_q ? ks_axle_names[axle] : ks_corner_names[cs[0]];
		snprintf(suffix, sizeof suffix, "_%s", owner);
		ls = strlen(suffix);
		/* the name and the key with "_FL" taken out */
		at = strstr(d->name, suffix);
		if (!at)
			continue;
		snprintf(name, sizeof name, "%.*s%s", (int)(at - d->name), d->name, at + ls);
		at = strstr(d->key, suffix);
		if (!at)
			continue;
		snprintf(key, sizeof key, "%.*s%s", (int)(at - d->key), d->key, at + ls);
		if (!strcmp(w, name) || !strcmp(w, key))
			return i;
	}
	return -1;
}

static enum ks_status unknown_quantity(const struct cmd_args *a, const char *opt, const char *w, struct ks_err *err)
{
	const char *g = gram_suggest(w, qty_names, qty_count);
	return ks_fail(err, KS_EINPUT, "%s: %s: unknown quantity '%s'%s%s%s (accepted: the quantities of %s)", label(a),
		opt, w, g ? " - did you mean '" : "", g ? g : "", g ? "'?" : "", gram_command_name(a, KC_SENS));
}

/* a number of a target: all of w, finite */
static int number(const char *w, size_t n, double *x)
{
	char buf[64], *end;
	if (!n || n >= sizeof buf)
		return 0;
	memcpy(buf, w, n);
	buf[n] = 0;
	*x = strtod(buf, &end);
	return end != buf && !*end && isfinite(*x);
}

/* the plus-minus sign of the input (U+00B1 in UTF-8), or NULL */
static const char *plus_minus(const char *v)
{
	for (; v[0] && v[1]; v++)
		if (!memcmp(v, "\302\261", 2)) /* input's bytes, never output */
			return v;
	return NULL;
}

/* targets=QUANTITY=VALUE[+-BAND][@WEIGHT] (the band also as VALUE(U+00B1)BAND) */
static enum ks_status parse_target(const struct cmd_args *a, const char *item, struct parsed *P, struct ks_err *err)
{
	const char *eq = strchr(item, '='), *v, *pm, *at;
	char name[64];
	struct synth_target *t;
	size_t pmlen = 2;
	if (P->p.ntarget >= SYNTH_MAXTARGETS)
		return ks_fail(err, KS_EINPUT, "%s: targets: at most %d", label(a), SYNTH_MAXTARGETS);
	if (!eq || eq == item || (size_t)(eq - item) >= sizeof name)
		return ks_fail(err, KS_EINPUT, "%s: targets: '%s' must be QUANTITY=VALUE[+-BAND][@WEIGHT] "
			"(e.g. bump_steer_FL=0, rc_height_front=100@2, bump_steer_FL=0+-0.002)", label(a), item);
	snprintf(name, sizeof name, "%.*s", (int)(eq - item), item);
	t = &P->p.target[P->p.ntarget];
	memset(t, 0, sizeof *t);
	t->goal = SYNTH_EQ;
	t->weight = 1;
	if ((t->q = find_quantity(name, P->def_target)) < 0)
		return unknown_quantity(a, "targets", name, err);
	v = eq + 1;
	at = strchr(v, '@');
	pm = strstr(v, "+-");
	if (!pm)
		pm = plus_minus(v); /* (2 bytes too) */
	if (!number(v, (size_t)((pm ? pm : at ? at : v + strlen(v)) - v), &t->value) ||
			(pm && (!number(pm + pmlen, (size_t)((at ? at : pm + strlen(pm)) - (pm + pmlen)), &t->band) ||
				!(t->band >= 0))) ||
			(at && (!number(at + 1, strlen(at + 1), &t->weight) || !(t->weight > 0))) || (at && pm && at < pm))
		return ks_fail(err, KS_EINPUT, "%s: targets: '%s': expected QUANTITY=VALUE[+-BAND][@WEIGHT], numbers "
			"(BAND >= 0, WEIGHT > 0)", label(a), item);
	for (int i = 0; i < P->p.ntarget; i++)
		if (P->p.target[i].q == t->q)
			return ks_fail(err, KS_EINPUT, "%s: targets: %s is given twice", label(a), qty_table[t->q].name);
	snprintf(P->text[P->p.ntarget], sizeof P->text[0], "%s", item);
	P->p.ntarget++;
	return KS_OK;
}

/* keep=QUANTITY<=VALUE or QUANTITY>=VALUE */
static enum ks_status parse_keep(const struct cmd_args *a, const char *item, struct parsed *P, struct ks_err *err)
{
	const char *op = strpbrk(item, "<>");
	char name[64];
	struct synth_target *t;
	size_t oplen;
	if (P->p.nkeep >= SYNTH_MAXKEEPS)
		return ks_fail(err, KS_EINPUT, "%s: keep: at most %d", label(a), SYNTH_MAXKEEPS);
	if (!op || op == item || (size_t)(op - item) >= sizeof name)
		return ks_fail(err, KS_EINPUT, "%s: keep: '%s' must be QUANTITY<=VALUE or QUANTITY>=VALUE "
			"(e.g. ratio_FL>=0.7)", label(a), item);
	oplen = op[1] == '=' ? 2 : 1;
	snprintf(name, sizeof name, "%.*s", (int)(op - item), item);
	t = &P->p.keep[P->p.nkeep];
	memset(t, 0, sizeof *t);
	t->goal = *op == '<' ? SYNTH_LE : SYNTH_GE;
	t->weight = 1;
	if ((t->q = find_quantity(name, P->def_target)) < 0)
		return unknown_quantity(a, "keep", name, err);
	if (!number(op + oplen, strlen(op + oplen), &t->value))
		return ks_fail(err, KS_EINPUT, "%s: keep: '%s': the bound must be a number", label(a), item);
	snprintf(P->text[SYNTH_MAXTARGETS + P->p.nkeep], sizeof P->text[0], "%s", item);
	P->p.nkeep++;
	return KS_OK;
}

/* each item of a comma-separated option */
static enum ks_status each_item(struct session *s, const struct cmd_args *a, int id, struct parsed *P,
		enum ks_status (*fn)(struct session *, const struct cmd_args *, char *, struct parsed *, struct ks_err *),
		struct ks_err *err)
{
	const char *w = args_word(a, id, NULL);
	char buf[1024], *save = NULL;
	enum ks_status st;
	if (!w)
		return KS_OK;
	if (strlen(w) >= sizeof buf)
		return ks_fail(err, KS_EINPUT, "%s: %s= is too long", label(a), gram_opt_key(a->form, id));
	snprintf(buf, sizeof buf, "%s", w);
	for (char *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save))
		if ((st = fn(s, a, tok, P, err)))
			return st;
	return KS_OK;
}

static enum ks_status target_item(struct session *s, const struct cmd_args *a, char *w, struct parsed *P,
		struct ks_err *err)
{
	(void)s;
	return parse_target(a, w, P, err);
}

static enum ks_status keep_item(struct session *s, const struct cmd_args *a, char *w, struct parsed *P,
		struct ks_err *err)
{
	(void)s;
	return parse_keep(a, w, P, err);
}

/* ---- progress ------------------------------------------------------------------- */

int opt_poll_session(void *ctx, double fraction, const char *what)
{
	const struct opt_poll_ctx *p = ctx;
	char line[256];
	snprintf(line, sizeof line, "%s: %s", p->cmd, what);
	return session_poll(p->s, NULL, fraction, line);
}

/* ---- the record ---------------------------------------------------------------- */

static const char *unit_of(int q)
{
	return qty_table[q].unit;
}

/* the curve of a quantity along travel for plot opt, of v; 0 rows when it
 * has none (or does not close) */
struct tcurve {
	int q, n;
	double y[CURVE_N];
};

static int curve_row(void *ctx, const struct travel_row *row)
{
	struct tcurve *c = ctx;
	if (c->n < CURVE_N)
		c->y[c->n++] = synth_row_value(c->q, row->c, &row->axle, row->anti_ok ? &row->anti : NULL);
	return 0;
}

static int travel_curve(const struct vehicle *v, int q, struct tcurve *c)
{
	const struct qty_def *d = &qty_table[q];
	int axle = d->kind == QK_RC_HEIGHT || d->kind == QK_ANTI_BRAKING || d->kind == QK_ANTI_TRACTION ? d->corner
		: ks_axle_of(d->corner);
	double at[CURVE_N];
	struct geo_sweep gs;
	struct ks_err e;
	c->q = q;
	c->n = 0;
	if (!synth_along(q, SYNTH_TRAVEL))
		return 0;
	for (int k = 0; k < CURVE_N; k++)
		at[k] = CURVE_FROM + k * CURVE_STEP;
	if (travel_sweep(v, ks_corner_at(axle, 0), TRAVEL_BUMP, CURVE_N, at, curve_row, c, &gs, &e) || gs.stopped)
		c->n = 0;
	return c->n == CURVE_N;
}

/* the target as the record shows it: "0", "0 +- 0.002", with its weight */
static void target_text(const struct synth_target *t, char *buf, size_t n)
{
	int len = snprintf(buf, n, "%.10g", t->value);
	if (t->band > 0 && len > 0 && (size_t)len < n)
		len += snprintf(buf + len, n - (size_t)len, " +- %.10g", t->band);
	if (t->weight != 1 && len > 0 && (size_t)len < n)
		snprintf(buf + len, n - (size_t)len, " @ %.10g", t->weight);
}

/* a curve row's target: its value, or its band's ends */
static void target_rows(struct rec *o, const struct synth_target *t)
{
	if (t->band > 0) {
		rec_num(o, "low", t->value - t->band, unit_of(t->q));
		rec_num(o, "high", t->value + t->band, unit_of(t->q));
	} else {
		rec_num(o, "target", t->value, unit_of(t->q));
	}
}

/* how a target's gradient was taken */
static const char *gradient_word(const struct synth_result *R, int i)
{
	return R->independent[i] ? "none (no chosen point moves it)" : R->fd_grads[i] == 0 ? "exact"
		: R->exact_grads[i] == 0 ? "differences" : "exact, differences";
}

static struct rec *build_record(const struct session *s, const struct parsed *P, const struct synth_result *R,
		const char *over_text)
{
	const struct synth_problem *p = &P->p;
	const struct vehicle *v = &s->model.veh;
	struct rec *r = rec_obj(NULL, NULL), *rows, *curves;
	char bind[400] = "";
	size_t bl = 0;

	rec_label(rec_str(r, "kind", "synthesis"), "optimisation");
	rec_label(rec_str(r, "over", over_text), "targets along");
	rows = rec_label(rec_arr(r, "points"), "points (mm; an axle: its left corner, the right mirrored)");
	for (int i = 0; i < P->nrows; i++) {
		const struct coord_row *cr = &P->row[i];
		struct rec *o = rec_obj(rows, NULL);
		char axis[2] = { (char)('x' + cr->axis), 0 };
		int j = cr->var;
		double before = v->corner[cr->c.corner[0]].pt[cr->c.pt][cr->axis];
		double after = R->after.corner[cr->c.corner[0]].pt[cr->c.pt][cr->axis];
		const char *onb = R->on_bound[j] < 0 ? "min" : R->on_bound[j] > 0 ? "max" : "";
		rec_str(o, "point", cr->point);
		rec_str(o, "axis", axis);
		rec_num(o, "before", before, "mm");
		rec_num(o, "after", after, "mm");
		rec_num(o, "move", after - before, "mm");
		rec_num(o, "box_min", before + p->var[j].lo, "mm");
		rec_num(o, "box_max", before + p->var[j].hi, "mm");
		rec_str(o, "box_from", p->var[j].file_box ? "strut_box" : "+-");
		rec_str(o, "on_box", onb);
		if (*onb && bl + 64 < sizeof bind)
			bl += (size_t)snprintf(bind + bl, sizeof bind - bl, "%s%s.%s=%s", bl ? " " : "", cr->point, axis, onb);
	}
	rows = rec_label(rec_arr(r, "targets"), "targets (a curve's before and after: the RMS of its deviation "
		"from the target over the range)");
	for (int i = 0; i < p->ntarget; i++) {
		const struct synth_target *t = &p->target[i];
		const struct synth_curve *c = &R->target[i];
		struct rec *o = rec_obj(rows, NULL);
		char tt[64];
		int curve = c->nsteps > 1 || (p->over != SYNTH_DESIGN && synth_along(t->q, p->over));
		target_text(t, tt, sizeof tt);
		rec_str(o, "quantity", qty_table[t->q].name);
		rec_num(o, "target", t->value, unit_of(t->q));
		rec_num(o, "band", t->band, unit_of(t->q));
		rec_num(o, "weight", t->weight, NULL);
		rec_str(o, "along", curve ? over_name(p->over) : "design");
		rec_num(o, "before", curve ? c->rms_before : c->before[0], unit_of(t->q));
		rec_num(o, "after", curve ? c->rms_after : c->after[0], unit_of(t->q));
		rec_num(o, "worst_after", c->worst_after, unit_of(t->q));
		rec_bool(o, "met", c->met);
		rec_table(rec_str(o, "gradient", gradient_word(R, i)), REC_T_HIDE);
	}
	{
		/* a target that none of the coordinates can move: said, not only missed */
		char ind[400] = "", pts[200] = "";
		size_t il = 0, pl = 0;
		for (int i = 0; i < P->nrows && pl + 64 < sizeof pts; i++)
			pl += (size_t)snprintf(pts + pl, sizeof pts - pl, "%s%s.%c", pl ? ", " : "", P->row[i].point,
				'x' + P->row[i].axis);
		for (int i = 0; i < p->ntarget && il + 100 + pl < sizeof ind; i++)
			if (R->independent[i])
				il += (size_t)snprintf(ind + il, sizeof ind - il, "%s%s does not depend on %s", il ? "; " : "",
					qty_table[p->target[i].q].name, pts);
		if (il)
			rec_label(rec_str(r, "independent", ind), "targets no chosen point moves");
	}
	if (p->nkeep) {
		rows = rec_label(rec_arr(r, "keeps"), "constraints (the worst value over the range)");
		for (int i = 0; i < p->nkeep; i++) {
			const struct synth_target *t = &p->keep[i];
			const struct synth_curve *c = &R->keep[i];
			struct rec *o = rec_obj(rows, NULL);
			double wb = c->before[0], wa = c->after[0];
			for (int k = 1; k < c->nsteps; k++) {
				wb = t->goal == SYNTH_LE ? fmax(wb, c->before[k]) : fmin(wb, c->before[k]);
				wa = t->goal == SYNTH_LE ? fmax(wa, c->after[k]) : fmin(wa, c->after[k]);
			}
			rec_str(o, "quantity", qty_table[t->q].name);
			rec_str(o, "keep", t->goal == SYNTH_LE ? "<=" : ">=");
			rec_num(o, "bound", t->value, unit_of(t->q));
			rec_num(o, "before", wb, unit_of(t->q));
			rec_num(o, "after", wa, unit_of(t->q));
			rec_bool(o, "holds", c->met);
		}
	}
	rec_label(rec_bool(r, "met", R->all_met), "every target met");
	if (p->nkeep)
		rec_label(rec_bool(r, "keeps_hold", R->keeps_hold), "every constraint holds");
	if (!R->all_met) {
		char near[400];
		size_t nl = 0;
		near[0] = 0;
		for (int i = 0; i < p->ntarget && nl + 100 < sizeof near; i++)
			if (!R->target[i].met)
				nl += (size_t)snprintf(near + nl, sizeof near - nl, "%s%s by %.4g %s", nl ? "; " : "",
					qty_table[p->target[i].q].name, R->target[i].worst_after,
					unit_of(p->target[i].q) ? unit_of(p->target[i].q) : "");
		rec_label(rec_str(r, "missed", near), "targets missed (the largest deviation)");
	}
	rec_label(rec_str(r, "on_box", bl ? bind : "none"), "box limits that bind");
	rec_label(rec_num(r, "objective_before", R->F_before, NULL), "objective before");
	rec_label(rec_num(r, "objective_after", R->F_after, NULL), "objective after");
	rec_label(rec_int(r, "starts", R->starts), "local runs");
	rec_label(rec_int(r, "evaluations", R->evaluations), "solves of the moved vehicle");
	rec_label(rec_str(r, "method", "NLopt LD_SLSQP on the least squares, gradients exact through the screws at "
		"the design position (else central differences, 0.001 mm, of the exact closure), from the points as they "
		"are, then from the best of a Halton screening"), "method");
	{
		char gw[400];
		size_t gl = 0;
		gw[0] = 0;
		for (int i = 0; i < p->ntarget && gl + 80 < sizeof gw; i++)
			gl += (size_t)snprintf(gw + gl, sizeof gw - gl, "%s%s %s", gl ? "; " : "", qty_table[p->target[i].q].name,
				gradient_word(R, i));
		rec_label(rec_str(r, "gradients", gw), "each target's gradient");
	}
	if (R->stopped)
		rec_label(rec_str(r, "interrupted", "Ctrl-C: the best point so far"), "interrupted");
	/* the curves, before and after: those of the range, else each target along travel */
	curves = rec_table(rec_label(rec_arr(r, "curves"), "curves before and after (plot opt)"), REC_T_HIDE);
	for (int i = 0; i < p->ntarget; i++) {
		const struct synth_target *t = &p->target[i];
		const struct synth_curve *c = &R->target[i];
		if (c->nsteps > 1) {
			for (int k = 0; k < c->nsteps; k++) {
				struct rec *o = rec_obj(curves, NULL);
				rec_str(o, "quantity", qty_table[t->q].name);
				rec_str(o, "key", qty_table[t->q].key);
				rec_num(o, "at", p->at[k], p->over == SYNTH_AY ? "m/s^2" : "mm");
				rec_num(o, "before", c->before[k], unit_of(t->q));
				rec_num(o, "after", c->after[k], unit_of(t->q));
				target_rows(o, t);
			}
		} else if (p->over == SYNTH_DESIGN) {
			struct tcurve cb, ca;
			if (!travel_curve(v, t->q, &cb) || !travel_curve(&R->after, t->q, &ca))
				continue;
			for (int k = 0; k < CURVE_N; k++) {
				struct rec *o = rec_obj(curves, NULL);
				rec_str(o, "quantity", qty_table[t->q].name);
				rec_str(o, "key", qty_table[t->q].key);
				rec_num(o, "at", CURVE_FROM + k * CURVE_STEP, "mm");
				rec_num(o, "before", cb.y[k], unit_of(t->q));
				rec_num(o, "after", ca.y[k], unit_of(t->q));
				target_rows(o, t);
			}
		}
	}
	rec_table(rec_str(r, "curves_along", p->over == SYNTH_DESIGN || p->over == SYNTH_TRAVEL ? "wheel travel (mm)"
		: p->over == SYNTH_STEER ? "rack travel (mm)" : "AY (m/s^2)"), REC_T_HIDE);
	rec_table(rec_str(r, "curves_x", p->over == SYNTH_DESIGN || p->over == SYNTH_TRAVEL ? "travel_mm"
		: p->over == SYNTH_STEER ? "rack_mm" : "ay_m_per_s2"), REC_T_HIDE);
	return r;
}

/* ---- the command ------------------------------------------------------------------ */

enum ks_status cmd_opt_synth(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	struct parsed *P = calloc(1, sizeof *P);
	struct synth_result *R = NULL;
	struct opt_poll_ctx pc = { s, a->cmd->name };
	struct opt_monitor mon = { opt_poll_session, &pc };
	const struct garg *over = args_get(a, A_OVER);
	int do_apply = args_has(a, A_APPLY), have_range = args_has(a, A_FROM);
	char over_text[96] = "design position", what[1200];
	enum ks_status st;
	struct rec *r;

	if (!P)
		return ks_fail(err, KS_ENOMEM, "out of memory");
	P->def_target = -1;
	if (!args_has(a, A_POINTS) || !args_has(a, A_TARGETS)) {
		char *u = gram_usage(a->cmd, -1);
		ks_fail(err, KS_EINPUT, "%s: points= and targets= are needed; usage: %s", label(a), u ? u : "");
		free(u);
		free(P);
		return KS_EINPUT;
	}
	P->p.v = &s->model.veh;
	P->p.qc.ay = ay_current(s, a);
	P->p.qc.ax = ax_current(s, a);
	P->p.qc.model = (enum load_model)args_index(a, A_MODEL, LOAD_PAPER);
	if ((st = each_item(s, a, A_POINTS, P, parse_point, err)) ||
	    (st = each_item(s, a, A_TARGETS, P, target_item, err)) ||
	    (st = each_item(s, a, A_CONSTRAINTS, P, keep_item, err))) {
		free(P);
		return st;
	}
	if (!!over != have_range) {
		free(P);
		return ks_fail(err, KS_EINPUT, "%s: over=travel|steer|ay goes with FROM TO STEP (over=travel -40 40 10)",
			label(a));
	}
	if (over) {
		double from = args_num(a, A_FROM, 0), to = args_num(a, A_TO, 0), step = args_num(a, A_STEP, 0);
		int n;
		P->p.over = (enum synth_over)(over->index + 1);
		if ((st = range_steps(from, to, step, &n, err))) {
			ks_err_prefix(err, "%s: over=%s", label(a), over_name(P->p.over));
			free(P);
			return st;
		}
		if (n > SYNTH_MAXSTEPS) {
			ks_fail(err, KS_EINPUT, "%s: over=%s %g %g %g: %d values, at most %d", label(a),
				over_name(P->p.over), from, to, step, n, SYNTH_MAXSTEPS);
			free(P);
			return KS_EINPUT;
		}
		P->p.nsteps = n;
		for (int k = 0; k < n; k++)
			P->p.at[k] = range_value(from, step, k);
		snprintf(over_text, sizeof over_text, "%s %g .. %g %s, %d steps", over_name(P->p.over), from,
			P->p.at[n - 1], P->p.over == SYNTH_AY ? "m/s^2" : "mm", n);
		{
			int any = 0;
			for (int i = 0; i < P->p.ntarget; i++)
				any |= synth_along(P->p.target[i].q, P->p.over);
			if (!any) {
				ks_fail(err, KS_EINPUT, "%s: over=%s: no target changes along it (%s does not)", label(a),
					over_name(P->p.over), qty_table[P->p.target[0].q].name);
				free(P);
				return KS_EINPUT;
			}
		}
	}
	if ((st = synth_check(&P->p, err)) || !(R = malloc(sizeof *R))) {
		free(P);
		if (!st)
			return ks_fail(err, KS_ENOMEM, "out of memory");
		ks_err_prefix(err, "%s", label(a));
		return st;
	}
	st = synth_solve(&P->p, &mon, R, err);
	session_progress(s, 1.0, NULL); /* the run's end, however it ended */
	if (st) {
		ks_err_prefix(err, "%s", label(a));
		if (st == KS_EINTR && strlen(err->msg) + 40 < sizeof err->msg)
			strcat(err->msg, "; the model is unchanged");
		free(P);
		free(R);
		return st;
	}
	r = build_record(s, P, R, over_text);
	/* the command's words: what the undo history calls the change, and how to apply it */
	{
		/* (with the AY, AX and load model it was given: their defaults follow the last load case) */
		const int ids[6] = { A_POINTS, A_TARGETS, A_CONSTRAINTS, A_AY, A_AX, A_MODEL };
		size_t n = 0;
		n += (size_t)snprintf(what + n, sizeof what - n, "%s", label(a));
		for (int i = 0; i < 6 && n < sizeof what; i++)
			if (args_has(a, ids[i]))
				n += (size_t)snprintf(what + n, sizeof what - n, " %s=%s", gram_opt_key(a->form, ids[i]),
					args_word(a, ids[i], ""));
		if (over && n < sizeof what)
			n += (size_t)snprintf(what + n, sizeof what - n, " %s=%s %g %g %g", gram_opt_key(a->form, A_OVER),
				over_name(P->p.over), args_num(a, A_FROM, 0), args_num(a, A_TO, 0), args_num(a, A_STEP, 0));
		if (n < sizeof what)
			snprintf(what + n, sizeof what - n, " %s", gram_opt_key(a->form, A_APPLY));
	}
	if (do_apply) {
		if ((st = session_commit(s, &R->after, what, err))) {
			rec_free(r);
			free(P);
			free(R);
			return st;
		}
	}
	rec_label(rec_bool(r, "applied", do_apply), "applied to the model");
	if (!do_apply)
		rec_label(rec_str(r, "apply_with", what), "to apply it (undo takes it back)");
	synth_keep_record(s, r);
	free(P);
	free(R);
	*out = r;
	return KS_OK;
}
