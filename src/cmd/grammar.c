/* grammar.c - parse, usage and completion from the command table's
 * description of each command (see grammar.h). */
#include "grammar.h"
#include "compliance.h"
#include "sbuf.h"
#include "session.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

static const char *const axis_names[3] = { "x", "y", "z" };

/* ---- describing a spec ------------------------------------------------------ */

/* "AY (m/s^2)" */
static void spec_label(const struct gspec *sp, char *buf, size_t n)
{
	if (sp->unit)
		snprintf(buf, n, "%s (%s)", sp->name, sp->unit);
	else
		snprintf(buf, n, "%s", sp->name);
}

/* "axle or corner": the spec's name as a noun */
static void spec_noun(const struct gspec *sp, char *buf, size_t n)
{
	size_t k = 0;
	for (const char *p = sp->name; *p && *p != ',' && *p != '[' && k + 1 < n; p++)
		buf[k++] = *p == '_' ? ' ' : (char)tolower((unsigned char)*p);
	buf[k] = 0;
}

/* the values of a word set, "a, b, c" or "a|b|c" */
static void join(struct sbuf *b, const char *const *vals, int n, const char *sep)
{
	for (int i = 0; i < n; i++) {
		if (i)
			sb_puts(b, sep);
		sb_puts(b, vals[i]);
	}
}

static const char *const *spec_vals(const struct gspec *sp, int *n)
{
	switch (sp->kind) {
	case G_WORD: *n = sp->nvals; return sp->vals;
	case G_TARGET: *n = KS_NTARGETS; return ks_target_names;
	case G_AXIS: *n = 3; return axis_names;
	default: *n = 0; return NULL;
	}
}

/* what a value looks like in a usage line: "paper|linkage", "N", "AY" */
static void value_usage(struct sbuf *b, const struct gspec *sp)
{
	int n;
	const char *const *vals = spec_vals(sp, &n);
	if (sp->kind == G_WORD && vals && !(sp->flags & G_LIST) && n <= 12) {
		join(b, vals, n, "|");
		if (sp->flags & (G_OR_NUMBER | G_OR_FILE))
			sb_printf(b, "|%s", sp->name);
	} else {
		sb_puts(b, sp->name);
	}
}

static int npos(const struct gform *f)
{
	int n = 0;
	while (f->pos && n < G_MAXPOS && f->pos[n].name)
		n++;
	return n;
}

static int nopts(const struct gform *f)
{
	int n = 0;
	while (f->opts && n < G_MAXOPTS && f->opts[n])
		n++;
	return n;
}

const char *gram_opt_key(const struct gform *f, int id)
{
	for (int i = 0; f && i < nopts(f); i++)
		if (f->opts[i]->val.id == id)
			return f->opts[i]->key;
	return NULL;
}

const char *gram_lead(const struct gform *f)
{
	return f->lead_of ? *f->lead_of : f->lead;
}

int gram_form_of(const struct command *c, int id)
{
	for (int i = 0; i < gram_nforms(c); i++)
		if (c->forms[i].id == id)
			return i;
	return 0;
}

const struct command *gram_command(const struct cmd_args *a, int id)
{
	return a->table && id >= 0 && id < a->ntable ? &a->table[id] : NULL;
}

const char *gram_command_name(const struct cmd_args *a, int id)
{
	const struct command *c = gram_command(a, id);
	return c ? c->name : "";
}

const char *gram_say(const struct cmd_args *a, int id, int form, char *buf, size_t n)
{
	const struct command *c = gram_command(a, id);
	char *w = c ? gram_form_name(c, gram_form_of(c, form)) : NULL;
	snprintf(buf, n, "%s", w ? w : "");
	free(w);
	return buf;
}

int gram_nforms(const struct command *c)
{
	return c->nforms;
}

/* a form's usage; with its options or without (its name and words only) */
static void form_words(struct sbuf *b, const struct command *c, const struct gform *f, int with_opts)
{
	sb_puts(b, c->name);
	if (gram_lead(f)) {
		sb_putc(b, ' ');
		sb_puts(b, gram_lead(f));
	}
	for (int i = 0; i < npos(f); i++) {
		const struct gspec *sp = &f->pos[i];
		int in_group = (sp->flags & G_TOGETHER) && i > 0 && (f->pos[i - 1].flags & G_TOGETHER);
		int group_ends = !(sp->flags & G_TOGETHER) || i + 1 >= npos(f) || !(f->pos[i + 1].flags & G_TOGETHER);
		if (sp->flags & G_MANY) { /* its words: in completion and in the message of a wrong one */
			sb_printf(b, " [%s...]", sp->name);
			continue;
		}
		sb_puts(b, (sp->flags & G_OPTIONAL) && !in_group ? " [" : " ");
		value_usage(b, sp);
		if (sp->flags & G_REST)
			sb_puts(b, "...");
		if ((sp->flags & G_OPTIONAL) && group_ends)
			sb_putc(b, ']');
	}
	for (int i = 0; i < nopts(f) && with_opts; i++) {
		const struct gopt *o = f->opts[i];
		if (o->hidden)
			continue;
		sb_printf(b, " [%s", o->key);
		if (o->style == O_VALUE) {
			sb_putc(b, '=');
			value_usage(b, &o->val);
		} else if (o->style == O_KEYWORD) {
			sb_putc(b, ' ');
			value_usage(b, &o->val);
		}
		sb_putc(b, ']');
	}
}

static void form_usage(struct sbuf *b, const struct command *c, const struct gform *f)
{
	form_words(b, c, f, 1);
}

/* "plot CHART [ARGS] [to ...] [size WxH]": the synopsis of a command of
 * many forms, with what they all share at the end */
static char *compact_usage(const struct command *c, int n)
{
	struct sbuf b = { 0 };
	const struct gform *f0 = &c->forms[0];
	int last = npos(f0) - 1, common = last >= 0;
	sb_printf(&b, "%s ", c->name);
	for (const char *p = c->lead_noun ? c->lead_noun : "word"; *p; p++)
		sb_putc(&b, (char)toupper((unsigned char)*p));
	sb_puts(&b, " [ARGS]");
	for (int i = 1; i < n && common; i++) {
		int l = npos(&c->forms[i]) - 1;
		common = l >= 0 && !strcmp(c->forms[i].pos[l].name, f0->pos[last].name) &&
			!(f0->pos[last].flags & G_OPTIONAL);
	}
	if (common) {
		sb_putc(&b, ' ');
		value_usage(&b, &f0->pos[last]);
	}
	for (int k = 0; k < nopts(f0); k++) {
		const struct gopt *o = f0->opts[k];
		int all = !o->hidden;
		for (int i = 1; i < n && all; i++) {
			int has = 0;
			for (int j = 0; j < nopts(&c->forms[i]); j++)
				has |= c->forms[i].opts[j] == o;
			all = has;
		}
		if (!all)
			continue;
		sb_printf(&b, " [%s", o->key);
		if (o->style != O_FLAG) {
			sb_putc(&b, o->style == O_VALUE ? '=' : ' ');
			value_usage(&b, &o->val);
		}
		sb_putc(&b, ']');
	}
	return sb_take(&b);
}

char *gram_usage(const struct command *c, int form)
{
	struct sbuf b = { 0 };
	int n = gram_nforms(c);
	if (form < 0 && n > 2)
		return compact_usage(c, n);
	for (int i = 0; i < n; i++) {
		if (form >= 0 && i != form)
			continue;
		if (b.len)
			sb_puts(&b, " | ");
		form_usage(&b, c, &c->forms[i]);
	}
	return sb_take(&b);
}

char *gram_form_name(const struct command *c, int form)
{
	struct sbuf b = { 0 };
	form_words(&b, c, &c->forms[form], 0);
	return sb_take(&b);
}

/* ---- the parse -------------------------------------------------------------- */

/* "opt strut" */
void gram_label(const struct command *c, const struct gform *f, char *buf, size_t n)
{
	const char *lead = f ? gram_lead(f) : NULL;
	snprintf(buf, n, "%s%s%s", c->name, lead ? " " : "", lead ? lead : "");
}

enum ks_status gram_named(const struct cmd_args *a, enum ks_status st, struct ks_err *err)
{
	char lab[64];
	if (st == KS_OK)
		return st;
	gram_label(a->cmd, a->form, lab, sizeof lab);
	ks_err_prefix(err, "%s", lab);
	return st;
}

static enum ks_status usage_fail(const struct command *c, const struct gform *f, struct ks_err *err,
		const char *fmt, const char *word)
{
	char lab[64], what[300];
	struct sbuf b = { 0 };
	char *u;
	gram_label(c, f, lab, sizeof lab);
	snprintf(what, sizeof what, fmt, word);
	if (f)
		form_usage(&b, c, f);
	u = f ? sb_take(&b) : gram_usage(c, -1);
	ks_fail(err, KS_EINPUT, "%s: %s; usage: %s", lab, what, u);
	free(u);
	return KS_EINPUT;
}

/* a word's value refused: the form's usage after the message, as a
 * positional's and an option's value have it (a point's message lists
 * the points instead); returns st */
static enum ks_status with_usage(const struct command *c, const struct gform *f, const struct gspec *sp,
		enum ks_status st, struct ks_err *err)
{
	struct sbuf b = { 0 };
	char *u;
	if (sp->kind == G_POINT)
		return st;
	form_usage(&b, c, f);
	u = sb_take(&b);
	if (strlen(err->msg) + strlen(u) + 10 < sizeof err->msg)
		strcat(strcat(err->msg, "; usage: "), u);
	free(u);
	return st;
}

/* the edits (insert, delete, replace, swap two neighbours) from a to b,
 * at most max + 1: how a mistyped command or word is matched to the one
 * meant, for the "did you mean" of its message */
int gram_edits(const char *a, const char *b, int max)
{
	int la = (int)strlen(a), lb = (int)strlen(b), d[34][34];
	if (la > 32 || lb > 32 || abs(la - lb) > max)
		return max + 1;
	for (int i = 0; i <= la; i++)
		d[i][0] = i;
	for (int j = 0; j <= lb; j++)
		d[0][j] = j;
	for (int i = 1; i <= la; i++)
		for (int j = 1; j <= lb; j++) {
			int c = tolower((unsigned char)a[i - 1]) != tolower((unsigned char)b[j - 1]), v = d[i - 1][j - 1] + c;
			if (d[i - 1][j] + 1 < v)
				v = d[i - 1][j] + 1;
			if (d[i][j - 1] + 1 < v)
				v = d[i][j - 1] + 1;
			if (i > 1 && j > 1 && tolower((unsigned char)a[i - 1]) == tolower((unsigned char)b[j - 2]) &&
			    tolower((unsigned char)a[i - 2]) == tolower((unsigned char)b[j - 1]) && d[i - 2][j - 2] + 1 < v)
				v = d[i - 2][j - 2] + 1;
			d[i][j] = v;
		}
	return d[la][lb];
}

int gram_slip_edits(const char *w)
{
	size_t len = strlen(w);
	/* 'w' is one edit from 'x': no guess from so little */
	return len < 3 ? 0 : len <= 4 ? 1 : 2;
}

const char *gram_suggest(const char *w, const char *const *vals, int n)
{
	int most = gram_slip_edits(w), bestd = most + 1;
	const char *best = NULL;
	int tie = 0;
	if (!most)
		return NULL;
	for (int i = 0; i < n; i++) {
		int d = gram_edits(w, vals[i], most);
		if (d < bestd) {
			bestd = d;
			best = vals[i];
			tie = 0;
		} else if (d == bestd && best && strcmp(best, vals[i])) {
			tie = 1;
		}
	}
	return tie ? NULL : best; /* K_FX: K_FL or K_FR? no guess */
}

/* "; did you mean 'roll'?" after an unknown word w of vals, or "" */
static const char *did_you_mean(char *buf, size_t n, const char *w, const char *const *vals, int nv)
{
	const char *s = gram_suggest(w, vals, nv);
	if (!s)
		return "";
	snprintf(buf, n, "; did you mean '%s'?", s);
	return buf;
}

static int word_index(const char *const *vals, int n, const char *w)
{
	for (int i = 0; i < n; i++)
		if (!strcmp(vals[i], w))
			return i;
	for (int i = 0; i < n; i++) /* objective=k as objective=K */
		if (!strcasecmp(vals[i], w))
			return i;
	return -1;
}

/* the elastic part TARGET.NAME names (names.h), or -1 */
static int point_part(const char *w)
{
	const char *dot = strchr(w, '.'), *key;
	return dot ? ks_part_find(dot + 1, &key) : -1;
}

static enum ks_status value(const struct command *c, const struct gform *f, struct session *s,
		const struct gspec *sp, const char *label, const char *w, struct garg *g, struct ks_err *err);

/* G_LIST: every item of the comma-separated word as the kind says (the studies take their
 * points= and quantities= as one word: FR.N3:0.2,front.N3 or roll,pitch) */
static enum ks_status list_value(const struct command *c, const struct gform *f, struct session *s,
		const struct gspec *sp, const char *label, const char *w, struct garg *g, struct ks_err *err)
{
	struct gspec one = *sp;
	const char *p = w;
	char lab[64];
	gram_label(c, f, lab, sizeof lab);
	one.flags &= ~(unsigned)G_LIST;
	if (!*w)
		return ks_fail(err, KS_EINPUT, "%s: %s wants a comma-separated list", lab, label);
	for (;;) {
		const char *e = strchr(p, ','), *colon;
		size_t len = e ? (size_t)(e - p) : strlen(p);
		char item[128];
		struct garg tmp;
		enum ks_status st;
		if (len == 0 || len >= sizeof item)
			return ks_fail(err, KS_EINPUT, "%s: %s: an empty or overlong item in '%s'", lab, label, w);
		memcpy(item, p, len);
		item[len] = 0;
		if (sp->kind == G_POINT && (colon = strchr(item, ':'))) {
			char *end;
			double x = strtod(colon + 1, &end);
			if (!colon[1] || *end || !isfinite(x) || x < 0)
				return ks_fail(err, KS_EINPUT, "%s: %s: the tolerance after ':' in '%s' must be a finite "
					"number >= 0 (mm)", lab, label, item);
			item[colon - item] = 0;
		}
		memset(&tmp, 0, sizeof tmp);
		if ((st = value(c, f, s, &one, label, item, &tmp, err)))
			return st;
		if (!e)
			break;
		p = e + 1;
	}
	g->word = w;
	return KS_OK;
}

/* G_POINT with G_WITH_AXIS: POINT.AXIS (front.N3.z) */
static enum ks_status point_axis(const struct command *c, const struct gform *f, struct session *s,
		const struct gspec *sp, const char *w, struct garg *g, struct ks_err *err)
{
	struct gspec one = *sp;
	const char *dot = strrchr(w, '.');
	char lab[64], point[128];
	enum ks_status st;
	gram_label(c, f, lab, sizeof lab);
	one.flags &= ~(unsigned)G_WITH_AXIS;
	if (!dot || dot[1] < 'x' || dot[1] > 'z' || dot[2] || strchr(w, '.') == dot || (size_t)(dot - w) >= sizeof point)
		return ks_fail(err, KS_EINPUT, "%s: %s must be AXLE_OR_CORNER.POINT.AXIS (e.g. front.N3.z), not '%s'",
			lab, sp->name, w);
	memcpy(point, w, (size_t)(dot - w));
	point[dot - w] = 0;
	if ((st = value(c, f, s, &one, sp->name, point, g, err)))
		return st;
	/* g->point points into point[]: to the same place in w */
	g->point = w + (g->point - point);
	g->word = w;
	g->axis = dot[1] - 'x';
	return KS_OK;
}

enum ks_status gram_word(const struct command *c, struct session *s, const struct gspec *sp, const char *w,
		struct garg *g, struct ks_err *err)
{
	char lab[96];
	memset(g, 0, sizeof *g);
	g->id = sp->id;
	g->name = sp->name;
	spec_label(sp, lab, sizeof lab);
	return value(c, NULL, s, sp, lab, w, g, err);
}

int args_list_count(const struct cmd_args *a, int id)
{
	const struct garg *g = args_get(a, id);
	int n = 1;
	if (!g)
		return 0;
	for (const char *p = g->word; *p; p++)
		n += *p == ',';
	return n;
}

enum ks_status args_list_item(const struct cmd_args *a, struct session *s, int id, int k, struct garg *g,
		double *num, char *buf, size_t n, struct ks_err *err)
{
	const struct garg *l = args_get(a, id);
	const char *p = l ? l->word : "", *e;
	struct gspec one;
	size_t len;
	char *colon;
	for (int i = 0; i < k && p; i++)
		p = (p = strchr(p, ',')) ? p + 1 : NULL;
	if (!l || !p || !l->spec)
		return ks_fail(err, KS_EINPUT, "no item %d", k);
	e = strchr(p, ',');
	len = e ? (size_t)(e - p) : strlen(p);
	if (len >= n)
		len = n - 1;
	memcpy(buf, p, len);
	buf[len] = 0;
	*num = NAN;
	if (l->spec->kind == G_POINT && (colon = strchr(buf, ':'))) {
		*num = strtod(colon + 1, NULL);
		*colon = 0;
	}
	one = *l->spec;
	one.flags &= ~(unsigned)G_LIST;
	return value(a->cmd, a->form, s, &one, l->name, buf, g, err);
}

static enum ks_status value(const struct command *c, const struct gform *f, struct session *s,
		const struct gspec *sp, const char *label, const char *w, struct garg *g, struct ks_err *err)
{
	char lab[64], noun[64];
	gram_label(c, f, lab, sizeof lab);
	g->word = w;
	g->spec = sp;
	if (sp->flags & G_LIST)
		return list_value(c, f, s, sp, label, w, g, err);
	switch (sp->kind) {
	case G_NUMBER:
	case G_COUNT:
	number: {
		char *end;
		double x = strtod(w, &end);
		int ranged = sp->min < sp->max;
		if (!*w || *end || !isfinite(x)) {
			if (sp->kind == G_WORD) { /* a word or a number */
				struct sbuf b = { 0 };
				char *list;
				join(&b, sp->vals, sp->nvals, ", ");
				list = sb_take(&b);
				ks_fail(err, KS_EINPUT, "%s: %s must be %s or a finite number, not '%s'", lab, label, list, w);
				free(list);
				return KS_EINPUT;
			}
			return ks_fail(err, KS_EINPUT, "%s: %s must be a finite number, not '%s'", lab, label, w);
		}
		if (sp->kind == G_COUNT && (x != floor(x) || (ranged && (x < sp->min || x > sp->max))))
			return ks_fail(err, KS_EINPUT, "%s: %s must be a whole number from %g to %g, not '%s'", lab,
				label, sp->min, sp->max, w);
		if (ranged && (x < sp->min || x > sp->max))
			return ks_fail(err, KS_EINPUT, "%s: %s must be from %g to %g, not '%s'", lab, label, sp->min,
				sp->max, w);
		g->num = x;
		return KS_OK;
	}
	case G_WORD:
	case G_TARGET:
	case G_AXIS: {
		int n;
		const char *const *vals = spec_vals(sp, &n);
		struct sbuf b = { 0 };
		char *list;
		if ((g->index = word_index(vals, n, w)) >= 0)
			return KS_OK;
		if (sp->flags & G_OR_FILE)
			return KS_OK;
		if (sp->flags & G_OR_NUMBER)
			goto number;
		join(&b, vals, n, ", ");
		list = sb_take(&b);
		spec_noun(sp, noun, sizeof noun);
		{
			char dym[80];
			ks_fail(err, KS_EINPUT, "%s: unknown %s '%s'%s (accepted: %s)", lab, noun, w,
				did_you_mean(dym, sizeof dym, w, vals, n), list);
		}
		free(list);
		return KS_EINPUT;
	}
	case G_POINT: {
		const char *dot = strchr(w, '.');
		char target[32];
		int t;
		if (sp->flags & G_WITH_AXIS)
			return point_axis(c, f, s, sp, w, g, err);
		if (!dot || dot == w || (size_t)(dot - w) >= sizeof target)
			return ks_fail(err, KS_EINPUT, "%s: %s must be AXLE_OR_CORNER.POINT (e.g. front.N3), not '%s'",
				lab, sp->name, w);
		snprintf(target, sizeof target, "%.*s", (int)(dot - w), w);
		if ((t = word_index(ks_target_names, KS_NTARGETS, target)) < 0 || strcmp(ks_target_names[t], target)) {
			char dym[80];
			return ks_fail(err, KS_EINPUT, "%s: unknown axle or corner '%s' in '%s'%s (accepted: front, rear, "
				"FL, FR, RL, RR)", lab, target, w, did_you_mean(dym, sizeof dym, target, ks_target_names,
				KS_NTARGETS));
		}
		g->index = t;
		g->point = dot + 1;
		g->pt = -1;
		g->part = -1;
		if ((sp->flags & G_PARTS) && (g->part = point_part(w)) >= 0)
			return KS_OK;
		if (s && s->model.loaded) {
			int cs[2], nc = ks_target_corners(t, cs);
			for (int k = 0; k < nc; k++) {
				const struct corner *cn = &s->model.veh.corner[cs[k]];
				int idx = susp_point_index(cn->kind, dot + 1);
				if (idx < 0) {
					const struct susp_layout *L = susp_layout(cn->kind);
					struct sbuf b = { 0 };
					char *names, dbuf[80];
					const char *known[2 * SUSP_MAXPTS], *dym;
					int nk = susp_point_words(L, known); /* a slip of a paper name or of an alias */
					join(&b, L->pt, L->npts, ", ");
					names = sb_take(&b);
					dym = did_you_mean(dbuf, sizeof dbuf, dot + 1, known, nk);
					if (sp->flags & G_PARTS) {
						struct sbuf pb = { 0 };
						char *parts;
						for (int q = 0; q < KS_NPARTS; q++)
							sb_printf(&pb, "%s%s%s", q ? ", " : "", ks_part_names[q],
								q == KS_PART_BUSHINGS ? ".JOINT" : "");
						parts = sb_take(&pb);
						ks_fail(err, KS_EINPUT, "%s %s: unknown hardpoint '%s'%s (a %s has %s; the other "
							"parts are %s)", lab, w, dot + 1, dym, L->title, names, parts ? parts : "");
						free(parts);
					} else
						ks_fail(err, KS_EINPUT, "%s %s: unknown hardpoint '%s'%s (a %s has %s)", lab, w,
							dot + 1, dym, L->title, names);
					free(names);
					return KS_EINPUT;
				}
				if (k == 0)
					g->pt = idx;
			}
		}
		return KS_OK;
	}
	case G_SIZE: {
		char *end;
		long a = strtol(w, &end, 10), b2;
		if (end == w || (*end != 'x' && *end != 'X' && *end != ','))
			return ks_fail(err, KS_EINPUT, "%s: %s must be WIDTHxHEIGHT (e.g. 800x600), not '%s'", lab,
				label, w);
		b2 = strtol(end + 1, &end, 10);
		if (*end || a < sp->min || b2 < sp->min / 2 || a > sp->max || b2 > sp->max)
			return ks_fail(err, KS_EINPUT, "%s: %s must be WIDTHxHEIGHT, %gx%g to %gx%g, not '%s'", lab,
				label, sp->min, sp->min / 2, sp->max, sp->max, w);
		g->num = (double)a;
		g->num2 = (double)b2;
		return KS_OK;
	}
	case G_FILE:
	case G_COMMAND:
	case G_TEXT:
		return KS_OK;
	}
	return KS_OK;
}

static const struct gopt *find_opt(const struct gform *f, const char *w, size_t keylen, enum gstyle style)
{
	for (int i = 0; i < nopts(f); i++) {
		const struct gopt *o = f->opts[i];
		if (o->style == style && strlen(o->key) == keylen && !strncmp(o->key, w, keylen))
			return o;
	}
	return NULL;
}

/* the form a command's words select (*used: the lead was consumed) */
static const struct gform *select_form(const struct command *c, int argc, char **argv, int *used)
{
	int n = gram_nforms(c);
	const struct gform *plain = NULL;
	*used = 0;
	for (int i = 0; i < n; i++) {
		if (!gram_lead(&c->forms[i])) {
			if (!plain)
				plain = &c->forms[i];
		} else if (argc > 1 && !strcmp(argv[1], gram_lead(&c->forms[i]))) {
			*used = 1;
			return &c->forms[i];
		}
	}
	/* a form without a lead whose words may all be left out (opt's
	 * [FROM TO STEP] points=...) does not take a first word that is none
	 * of them: no number, no option (opt spring: an unknown kind of opt) */
	if (plain && n > 1 && argc > 1 && plain->pos && plain->pos[0].kind == G_NUMBER &&
	    (plain->pos[0].flags & G_OPTIONAL) && !strchr(argv[1], '=') &&
	    !find_opt(plain, argv[1], strlen(argv[1]), O_FLAG) && !find_opt(plain, argv[1], strlen(argv[1]), O_KEYWORD)) {
		char *end;
		double x = strtod(argv[1], &end);
		if (end == argv[1] || *end || !isfinite(x))
			return NULL;
	}
	return plain;
}

static int has_leads(const struct command *c)
{
	for (int i = 0; i < gram_nforms(c); i++)
		if (gram_lead(&c->forms[i]))
			return 1;
	return 0;
}

static enum ks_status add_arg(struct cmd_args *out, const struct command *c, const struct gform *f,
		const char *name, int id, struct garg **g, struct ks_err *err)
{
	char lab[64];
	for (int i = 0; i < out->n; i++)
		if (out->a[i].id == id) {
			gram_label(c, f, lab, sizeof lab);
			return ks_fail(err, KS_EINPUT, "%s: %s is given twice", lab, name);
		}
	if (out->n >= G_MAXARGS) {
		gram_label(c, f, lab, sizeof lab);
		return ks_fail(err, KS_EINPUT, "%s: too many words", lab);
	}
	*g = &out->a[out->n++];
	memset(*g, 0, sizeof **g);
	(*g)->name = name;
	(*g)->id = id;
	return KS_OK;
}

/* The form f with the three coordinates after its G_PARTS point at pos[i]
 * replaced by the one RATE of a rate part, its positionals in pos (of
 * G_MAXPOS + 1); 0 (and out untouched) when the part is none or a point. */
static int rate_form(const struct gform *f, int i, int part, struct gform *out, struct gspec *pos)
{
	/* (unranged: the model says what a rate may be, naming the part) */
	struct gspec rate = { "RATE", G_NUMBER, NULL, 0, 0, 0, NULL, 0, "a rate > 0", 0 };
	int n = npos(f);
	if (part < 0 || ks_part_values(part) != 1 || i + 3 >= n)
		return 0;
	*out = *f;
	out->opts = NULL; /* (set's dx=, dy=, dz= move points) */
	rate.unit = ks_part_unit(part);
	rate.id = f->pos[i + 1].id;
	memset(pos, 0, (G_MAXPOS + 1) * sizeof *pos);
	for (int j = 0; j <= i; j++)
		pos[j] = f->pos[j];
	pos[i + 1] = rate;
	for (int j = i + 2; j + 2 < n; j++)
		pos[j] = f->pos[j + 2];
	out->pos = pos;
	return 1;
}

/* one word of a G_MANY positional: its own argument, each word once */
static enum ks_status add_many(struct cmd_args *out, const struct command *c, const struct gform *f,
		struct session *s, const struct gspec *sp, const char *w, struct ks_err *err)
{
	struct garg g;
	char lab[64], noun[64];
	enum ks_status st;
	memset(&g, 0, sizeof g);
	g.name = sp->name;
	g.id = sp->id;
	if ((st = value(c, f, s, sp, sp->name, w, &g, err)))
		return st;
	gram_label(c, f, lab, sizeof lab);
	for (int i = 0; i < out->n; i++)
		if (out->a[i].id == sp->id && out->a[i].index == g.index) {
			spec_noun(sp, noun, sizeof noun);
			return ks_fail(err, KS_EINPUT, "%s: %s '%s' is given twice", lab, noun, w);
		}
	if (out->n >= G_MAXARGS)
		return ks_fail(err, KS_EINPUT, "%s: too many words", lab);
	out->a[out->n++] = g;
	return KS_OK;
}

enum ks_status gram_parse(const struct command *c, struct session *s, int argc, char **argv,
		struct cmd_args *out, struct ks_err *err)
{
	const struct gform *f;
	struct gform fx;
	struct gspec fxpos[G_MAXPOS + 1];
	int used, np, nreq = 0, nopt = 0, rest = 0, many = 0, restwords = 0, k = 0;
	int posw[64], npw = 0;
	enum ks_status st;

	memset(out, 0, sizeof *out);
	out->cmd = c;
	f = select_form(c, argc, argv, &used);
	if (!f) {
		/* no form took the first word: none's lead, nor the words of one without */
		struct sbuf b = { 0 };
		char *list, *u, dym[80];
		const char *leads[G_MAXFORMS];
		int nl = 0;
		for (int i = 0; i < gram_nforms(c); i++) {
			if (!gram_lead(&c->forms[i]))
				continue; /* (a form without a lead that did not take the word) */
			if (nl)
				sb_puts(&b, ", ");
			sb_puts(&b, gram_lead(&c->forms[i]));
			if (nl < G_MAXFORMS)
				leads[nl++] = gram_lead(&c->forms[i]);
		}
		list = sb_take(&b);
		if (argc > 1)
			ks_fail(err, KS_EINPUT, "%s: unknown %s '%s'%s (accepted: %s); usage: %s", c->name,
				c->lead_noun ? c->lead_noun : "word", argv[1], did_you_mean(dym, sizeof dym, argv[1], leads, nl),
				list, u = gram_usage(c, -1));
		else
			ks_fail(err, KS_EINPUT, "%s: which %s? (accepted: %s); usage: %s", c->name,
				c->lead_noun ? c->lead_noun : "word", list, u = gram_usage(c, -1));
		free(u);
		free(list);
		return KS_EINPUT;
	}
	out->form = f;
	np = npos(f);
	for (int i = 0; i < np; i++) {
		if (f->pos[i].flags & G_REST)
			rest = 1, restwords = (f->pos[i].flags & G_REST_WORDS) != 0;
		else if (f->pos[i].flags & G_MANY)
			many = 1;
		else if (f->pos[i].flags & G_OPTIONAL)
			nopt++;
		else
			nreq++;
	}
	/* options out, positionals in order */
	for (int i = 1 + used; i < argc; i++) {
		const char *w = argv[i], *eq = strchr(w, '=');
		const struct gopt *o;
		struct garg *g;
		if (rest && !restwords && npw >= nreq + nopt) { /* a script's words are its own */
			posw[npw++] = i;
			if (npw >= 64)
				break;
			continue;
		}
		/* key=VALUE, and so a two-word option given as one (Lua's { to = "terminal" }) */
		if (eq && eq > w && ((o = find_opt(f, w, (size_t)(eq - w), O_VALUE)) ||
		                     (o = find_opt(f, w, (size_t)(eq - w), O_KEYWORD)))) {
			if ((st = add_arg(out, c, f, o->key, o->val.id, &g, err)))
				return st;
			if (!eq[1])
				return usage_fail(c, f, err, "'%s' wants a value", w);
			if ((st = value(c, f, s, &o->val, o->key, eq + 1, g, err)))
				return with_usage(c, f, &o->val, st, err);
			continue;
		}
		if ((o = find_opt(f, w, eq ? (size_t)(eq - w) : strlen(w), O_FLAG))) {
			if (eq && strcmp(eq + 1, "on") && strcmp(eq + 1, "true") && strcmp(eq + 1, "off") &&
			    strcmp(eq + 1, "false"))
				return usage_fail(c, f, err, "'%s': a flag takes no value but on or off", w);
			if (eq && (!strcmp(eq + 1, "off") || !strcmp(eq + 1, "false")))
				continue;
			if ((st = add_arg(out, c, f, o->key, o->val.id, &g, err)))
				return st;
			g->word = o->key;
			g->index = 1;
			continue;
		}
		if (!eq && (o = find_opt(f, w, strlen(w), O_KEYWORD))) {
			char what[80];
			if (i + 1 >= argc) {
				struct sbuf vb = { 0 };
				char *vu;
				value_usage(&vb, &o->val);
				vu = sb_take(&vb);
				snprintf(what, sizeof what, "'%%s' wants %s after it", vu);
				free(vu);
				return usage_fail(c, f, err, what, w);
			}
			if ((st = add_arg(out, c, f, o->key, o->val.id, &g, err)))
				return st;
			if ((st = value(c, f, s, &o->val, o->key, argv[++i], g, err)))
				return with_usage(c, f, &o->val, st, err);
			continue;
		}
		if (eq && eq > w) {
			int ident = 1;
			for (const char *p = w; p < eq; p++)
				ident &= isalnum((unsigned char)*p) || *p == '_';
			if (ident && !(npw < np && (f->pos[npw].kind == G_FILE || f->pos[npw].kind == G_TEXT))) {
				struct sbuf b = { 0 };
				char *list, lab[64], key[32], dym[80];
				const char *keys[2 * G_MAXOPTS];
				int nk = 0;
				for (int j = 0; j < nopts(f); j++) {
					if (j)
						sb_puts(&b, ", ");
					sb_puts(&b, f->opts[j]->key);
					if (f->opts[j]->style == O_VALUE)
						sb_putc(&b, '=');
				}
				/* a value's key as written, key=, and a flag (chek=on: check) */
				for (int j = 0; j < nopts(f) && nk < G_MAXOPTS; j++)
					keys[nk++] = f->opts[j]->key;
				list = sb_take(&b);
				gram_label(c, f, lab, sizeof lab);
				snprintf(key, sizeof key, "%.*s", (int)(eq - w), w);
				{
					const char *guess = gram_suggest(key, keys, nk);
					int value = 0;
					for (int j = 0; guess && j < nopts(f); j++)
						value |= f->opts[j]->key == guess && f->opts[j]->style == O_VALUE;
					dym[0] = 0;
					if (guess)
						snprintf(dym, sizeof dym, "; did you mean '%s%s'?", guess, value ? "=" : "");
				}
				ks_fail(err, KS_EINPUT, "%s: unknown option '%s'%s (%s%s)", lab, w, dym,
					*list ? "accepted: " : "it takes none", list);
				free(list);
				return KS_EINPUT;
			}
		}
		if (npw >= 64)
			return usage_fail(c, f, err, "too many words%s", "");
		posw[npw++] = i;
	}
	/* a rate in place of a point (G_PARTS): one RATE for its coordinates;
	 * a word that is neither is said before the count of numbers */
	for (int i = 0; i < np && i < npw; i++) {
		struct garg g;
		if (f->pos[i].kind != G_POINT || !(f->pos[i].flags & G_PARTS))
			continue;
		if ((st = value(c, f, s, &f->pos[i], f->pos[i].name, argv[posw[i]], &g, err)))
			return st;
		if (rate_form(f, i, g.part, &fx, fxpos)) {
			f = &fx;
			np = npos(f);
			nreq = nopt = 0;
			for (int j = 0; j < np; j++)
				if (!(f->pos[j].flags & (G_OPTIONAL | G_REST)))
					nreq++;
				else if (f->pos[j].flags & G_OPTIONAL)
					nopt++;
		}
		break;
	}
	if (npw < nreq) {
		char lab[96];
		int miss = 0;
		for (int i = 0, r = 0; i < np; i++)
			if (!(f->pos[i].flags & (G_OPTIONAL | G_REST | G_MANY)) && r++ == npw) {
				miss = i;
				break;
			}
		spec_label(&f->pos[miss], lab, sizeof lab);
		return usage_fail(c, argc == 1 && gram_nforms(c) > 1 ? NULL : f, err, "%s is missing", lab);
	}
	if (!rest && !many && npw > nreq + nopt)
		return usage_fail(c, f, err, "one word too many ('%s')", argv[posw[nreq + nopt]]);
	/* optional positionals that go together: all of a group, or none */
	for (int i = 0, fill = npw - nreq; i < np; i++) {
		int g = 0, first = i;
		if (!(f->pos[i].flags & G_OPTIONAL))
			continue;
		while (i < np && (f->pos[i].flags & G_TOGETHER) && (f->pos[i].flags & G_OPTIONAL))
			g++, i++;
		if (!g) {
			fill--;
			continue;
		}
		if (fill > 0 && fill < g) {
			struct sbuf nb = { 0 };
			char *names;
			for (int j = first; j < first + g; j++)
				sb_printf(&nb, "%s%s", j == first ? "" : j + 1 == first + g ? " and " : ", ", f->pos[j].name);
			names = sb_take(&nb);
			usage_fail(c, f, err, "%s go together (all or none)", names);
			free(names);
			return KS_EINPUT;
		}
		fill -= g;
		i--;
	}
	/* the optional positionals are filled in order, as far as the words go */
	{
		int fill = npw - nreq;
		for (int i = 0; i < np; i++) {
			const struct gspec *sp = &f->pos[i];
			struct garg *g;
			char lab[96];
			if (sp->flags & G_REST) {
				out->nrest = npw - k;
				out->rest = argv + (k < npw ? posw[k] : argc);
				if (sp->flags & G_REST_WORDS) { /* the words between the options */
					out->nrest = 0;
					for (; k < npw && out->nrest < 64; k++)
						out->many[out->nrest++] = argv[posw[k]];
					out->rest = out->many;
				}
				k = npw;
				continue;
			}
			if (sp->flags & G_MANY) { /* the words the positionals after it leave */
				for (int take = npw - nreq; take > 0; take--)
					if ((st = add_many(out, c, f, s, sp, argv[posw[k++]], err)))
						return st;
				continue;
			}
			if ((sp->flags & G_OPTIONAL) && fill-- <= 0)
				continue;
			if (k >= npw)
				break;
			if ((st = add_arg(out, c, f, sp->name, sp->id, &g, err)))
				return st;
			spec_label(sp, lab, sizeof lab);
			if ((st = value(c, f, s, sp, lab, argv[posw[k++]], g, err)))
				return with_usage(c, f, sp, st, err);
		}
	}
	return KS_OK;
}

const struct garg *args_get(const struct cmd_args *a, int id)
{
	for (int i = 0; i < a->n; i++)
		if (a->a[i].id == id)
			return &a->a[i];
	return NULL;
}

int args_indices(const struct cmd_args *a, int id, int *idx, int max)
{
	int n = 0;
	for (int i = 0; i < a->n && n < max; i++)
		if (a->a[i].id == id)
			idx[n++] = a->a[i].index;
	return n;
}

int args_has(const struct cmd_args *a, int id)
{
	return args_get(a, id) != NULL;
}

double args_num(const struct cmd_args *a, int id, double dflt)
{
	const struct garg *g = args_get(a, id);
	return g ? g->num : dflt;
}

int args_index(const struct cmd_args *a, int id, int dflt)
{
	const struct garg *g = args_get(a, id);
	return g ? g->index : dflt;
}

const char *args_word(const struct cmd_args *a, int id, const char *dflt)
{
	const struct garg *g = args_get(a, id);
	return g ? g->word : dflt;
}

/* ---- completion ------------------------------------------------------------- */

struct list {
	char **v;
	int n, cap;
};

static void list_add(struct list *l, const char *a, const char *b)
{
	size_t n = strlen(a) + (b ? strlen(b) : 0) + 1;
	char *s;
	if (l->n + 2 > l->cap) {
		int cap = l->cap ? 2 * l->cap : 32;
		char **v = realloc(l->v, (size_t)cap * sizeof *v);
		if (!v)
			return;
		l->v = v;
		l->cap = cap;
	}
	if (!(s = malloc(n)))
		return;
	snprintf(s, n, "%s%s", a, b ? b : "");
	l->v[l->n++] = s;
	l->v[l->n] = NULL;
}

/* the parts of a corner, after "front." (G_PARTS): the rates, a bushing
 * for each link by its body joint, and the bar's, the rocker's, the heave
 * spring's and the universal joint's where the corner has them */
static void part_candidates(struct list *l, const struct corner *c, const char *pre)
{
	const struct susp_layout *L = susp_layout(c->kind);
	for (int p = 0; p < KS_NPARTS; p++) {
		int bar = p == KS_PART_BAR_RATE || (p >= KS_PART_BAR_PIVOT && p <= KS_PART_BAR_LINK);
		int rocker = p >= KS_PART_ROCKER_ROD1 && p <= KS_PART_ROCKER_SPRING2;
		int heave = p == KS_PART_HEAVE_RATE || p == KS_PART_HEAVE_LEFT || p == KS_PART_HEAVE_RIGHT;
		int ujoint = p == KS_PART_UJOINT_CHASSIS || p == KS_PART_UJOINT_LINK;
		if ((bar && !c->bar.on) || (rocker && !c->rocker.on) || (heave && !c->heave.on) ||
		    (ujoint && c->spring_on != SPRING_ON_LINK))
			continue;
		if (p != KS_PART_BUSHINGS) {
			list_add(l, pre, ks_part_names[p]);
			continue;
		}
		for (int k = 0; k < SUSP_NWRENCH; k++) {
			char name[160];
			const char *key = cmpl_bushing_key(L, k);
			int seen = 0;
			for (int j = 0; j < k; j++)
				seen |= !strcmp(cmpl_bushing_key(L, j), key);
			if (seen)
				continue;
			snprintf(name, sizeof name, "%s%s.%s", pre, ks_part_names[p], key);
			list_add(l, name, NULL);
		}
	}
}

static void spec_candidates(struct list *l, const struct gspec *sp, struct session *s, const char *prefix,
		int *files)
{
	int n;
	const char *const *vals = spec_vals(sp, &n);
	for (int i = 0; i < n; i++)
		list_add(l, prefix, vals[i]);
	if (sp->kind == G_FILE)
		*files = 1;
	if (sp->kind == G_POINT) {
		for (int t = 0; t < KS_NTARGETS; t++) {
			const struct susp_layout *L;
			char pre[64];
			if (!s || !s->model.loaded)
				break;
			L = susp_layout(s->model.veh.corner[ks_target_corner(t)].kind);
			snprintf(pre, sizeof pre, "%s%s.", prefix, ks_target_names[t]);
			for (int k = 0; k < L->npts; k++) {
				list_add(l, pre, L->pt[k]);
				list_add(l, pre, L->alias[k]);
			}
			if (sp->flags & G_PARTS)
				part_candidates(l, &s->model.veh.corner[ks_target_corner(t)], pre);
		}
	}
}

char **gram_complete(const struct command *c, struct session *s, int nwords, char **words, int *files)
{
	struct list l = { 0 };
	int used = 0, np, k = 0, pending_kw = 0;
	const struct gform *f;
	char *argv[66];
	int argc = 0;
	*files = 0;
	argv[argc++] = (char *)c->name;
	for (int i = 0; i < nwords && argc < 65; i++)
		argv[argc++] = words[i];
	if (nwords == 0 && has_leads(c)) {
		for (int i = 0; i < gram_nforms(c); i++)
			if (gram_lead(&c->forms[i]))
				list_add(&l, gram_lead(&c->forms[i]), NULL);
	}
	f = select_form(c, argc, argv, &used);
	if (!f)
		return l.v;
	if (nwords == 0 && has_leads(c) && !used && npos(f) == 0 && nopts(f) == 0)
		return l.v;
	np = npos(f);
	/* which positionals and options the typed words took */
	{
		int seen[G_MAXOPTS] = { 0 };
		for (int i = used; i < nwords; i++) {
			const char *w = words[i], *eq = strchr(w, '=');
			int j, hit = 0;
			for (j = 0; j < nopts(f); j++) {
				const struct gopt *o = f->opts[j];
				size_t kl = strlen(o->key);
				if ((o->style == O_VALUE && eq && (size_t)(eq - w) == kl && !strncmp(w, o->key, kl)) ||
				    (o->style != O_VALUE && !strcmp(w, o->key))) {
					seen[j] = 1;
					hit = 1;
					if (o->style == O_KEYWORD) {
						if (i + 1 < nwords)
							i++;
						else
							pending_kw = j + 1;
					}
					break;
				}
			}
			if (!hit)
				k++;
		}
		if (pending_kw) {
			spec_candidates(&l, &f->opts[pending_kw - 1]->val, s, "", files);
			return l.v;
		}
		/* the next positional (optional ones in order); from a G_MANY on,
		 * its words and the positional after it */
		for (int p = 0; p < np && p <= k; p++)
			if (f->pos[p].flags & G_MANY) {
				spec_candidates(&l, &f->pos[p], s, "", files);
				k = p + 1 < np ? p + 1 : np;
				break;
			}
		if (k < np)
			spec_candidates(&l, &f->pos[k], s, "", files);
		else if (np && (f->pos[np - 1].flags & G_REST))
			spec_candidates(&l, &f->pos[np - 1], s, "", files);
		for (int j = 0; j < nopts(f); j++) {
			const struct gopt *o = f->opts[j];
			if (seen[j] || o->hidden)
				continue;
			if (o->style == O_VALUE) {
				char pre[64];
				int n;
				snprintf(pre, sizeof pre, "%s=", o->key);
				if (spec_vals(&o->val, &n) && n)
					spec_candidates(&l, &o->val, s, pre, files);
				else
					list_add(&l, pre, NULL);
			} else {
				list_add(&l, o->key, NULL);
			}
		}
	}
	return l.v;
}

void gram_free_list(char **list)
{
	for (int i = 0; list && list[i]; i++)
		free(list[i]);
	free(list);
}
