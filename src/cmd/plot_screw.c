/* plot_screw.c - `plot screw CORNER`: the picture beside `show screw`.
 *
 * One corner in the design position: each of its five constraint wrenches
 * s1 .. s5 as its line (a link's line through its two joints, drawn a
 * quarter of the link's length beyond each; a joint's or the strut tube's
 * wrench as 300 mm of its line through the point show screw names), the
 * joints labelled with their names, the instantaneous screw axis S_H of
 * the wheel (body against carrier) labelled with its pitch, the contact
 * point P and the shortest way from P to the axis.  Every wrench is
 * reciprocal to S_H (s_k . S_H = 0): a line that meets the axis or is
 * parallel to it, when the pitch is zero.  The rows are 3-D chart rows
 * (plot.h): element (s1 .. s5 for the wrenches), corner, point (a label),
 * segment and x_mm, y_mm, z_mm, all to scale.  The rows' writers and the
 * line clipping serve plot geometry too (plot_screw.h). */
#include "plot_screw.h"
#include "chart_record.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* the wrenches' colours, one each (as in the key) */
static const char *const wrench_style[SUSP_NWRENCH] = {
	"lines lw 2.5 lc rgb '#1f77b4'", "lines lw 2.5 lc rgb '#ff7f0e'", "lines lw 2.5 lc rgb '#2ca02c'",
	"lines lw 2.5 lc rgb '#d62728'", "lines lw 2.5 lc rgb '#8c564b'",
};
static const char *const wrench_element[SUSP_NWRENCH] = { "s1", "s2", "s3", "s4", "s5" };

void geo_row(struct rec *rows, const char *element, int corner, const char *point, int seg, const vec3 p)
{
	struct rec *r = rec_obj(rows, NULL);
	rec_str(r, "element", element);
	rec_str(r, "corner", corner >= 0 ? ks_corner_names[corner] : "");
	rec_str(r, "point", point ? point : "");
	rec_int(r, "segment", seg);
	chart_num(r, "x_mm", p[0], "mm", "x");
	chart_num(r, "y_mm", p[1], "mm", "y");
	chart_num(r, "z_mm", p[2], "mm", "z");
}

void geo_segment(struct rec *rows, const char *element, int corner, const char *pa, const vec3 a, const char *pb,
		const vec3 b)
{
	int seg = rows->n;
	geo_row(rows, element, corner, pa, seg, a);
	geo_row(rows, element, corner, pb, seg, b);
}

/* p + t d */
static void along(const double *p, const double *d, double t, vec3 out)
{
	for (int j = 0; j < 3; j++)
		out[j] = p[j] + t * d[j];
}

/* a row of rows draws element */
static int drawn_element(const struct rec *rows, const char *element)
{
	for (const struct rec *x = rows->first; x; x = x->next)
		if (!strcmp(rec_get_str(x, "element", ""), element))
			return 1;
	return 0;
}

/* the box about the corner's points and P, a third of its size around */
static void box(const struct corner *cn, const struct susp_layout *L, double span, double lo[3], double hi[3])
{
	for (int j = 0; j < 3; j++) {
		lo[j] = INFINITY;
		hi[j] = -INFINITY;
	}
	for (int i = 0; i < L->npts; i++)
		for (int j = 0; j < 3; j++) {
			lo[j] = fmin(lo[j], cn->pt[i][j] - span / 3);
			hi[j] = fmax(hi[j], cn->pt[i][j] + span / 3);
		}
}

int geo_clip_line(const vec3 p, const vec3 d, const double lo[3], const double hi[3], vec3 a, vec3 b)
{
	double t0 = -INFINITY, t1 = INFINITY;
	for (int j = 0; j < 3; j++) {
		double ta, tb;
		if (fabs(d[j]) < 1e-12) {
			if (p[j] < lo[j] || p[j] > hi[j])
				return 0;
			continue;
		}
		ta = (lo[j] - p[j]) / d[j];
		tb = (hi[j] - p[j]) / d[j];
		t0 = fmax(t0, fmin(ta, tb));
		t1 = fmin(t1, fmax(ta, tb));
	}
	if (!(t0 < t1))
		return 0;
	along(p, d, t0, a);
	along(p, d, t1, b);
	return 1;
}

enum ks_status chart_screw(struct session *s, const struct cmd_args *a, struct rec **rec, struct plot_spec *sp,
		struct ks_err *err)
{
	const struct vehicle *v = &s->model.veh;
	int c = args_index(a, A_CORNER, 0), kind, nseries = 0, joint[SUSP_MAXPTS] = { 0 };
	const struct corner *cn = &v->corner[c];
	const struct susp_layout *L = susp_layout(cn->kind);
	const double *P = cn->pt[SUSP_CONTACT];
	struct vehicle_config cfg;
	struct vehicle_kin k;
	const struct corner_kin *ck;
	vec3 dir, pt, foot, e0, e1;
	double pitch = NAN, dist = NAN, span = 0;
	struct rec *r, *rows, *ws;
	char title[200], lab[96];
	enum ks_status st;

	if ((st = veh_config_rest(v, &cfg, err)) || (st = veh_kinematics(v, &cfg, &k, err)))
		return st;
	ck = &k.c[c];
	kind = scr_twist_axis(ck->S_H, dir, pt, &pitch);
	if (kind == 0)
		snprintf(lab, sizeof lab, ", pitch h = %.2f mm/rad", pitch);
	else
		snprintf(lab, sizeof lab, kind == 1 ? " (a pure translation)" : " (none: no motion)");
	snprintf(title, sizeof title, "%s %s: the constraint wrenches s1-s5 (the links' lines) and the screw axis "
		"S_H%s", v->name, ks_corner_names[c], lab);
	r = chart_record(ks_chart_names[CH_SCREW], title, "", "X (mm)");
	rec_label(rec_str(r, "corner", ks_corner_names[c]), "corner");
	rec_label(rec_str(r, "view", ks_plot_views[args_index(a, A_VIEW, PLOT_VIEW_3D)]), "view");
	rows = rec_label(rec_arr(r, "rows"), "data");
	ws = rec_label(rec_obj(r, "wrenches"), "wrenches drawn");

	/* the corner's size, for the lines of joints and the axis */
	for (int j = 0; j < L->npts; j++)
		for (int m = 0; m < L->npts; m++)
			span = fmax(span, v3_dist(cn->pt[j], cn->pt[m]));

	for (int w = 0; w < SUSP_NWRENCH; w++) {
		int sub;
		const struct susp_chain *ch = susp_wrench_chain(L, w, &sub);
		const double *s_k = ck->wrench[w];
		char name[64];
		susp_wrench_name(L, w, name, sizeof name);
		if (ch && ch->kind == CHAIN_SLIDER)
			snprintf(name, sizeof name, "%s-%s", L->pt[ch->a], L->pt[ch->b]);
		{
			char key[80];
			snprintf(key, sizeof key, "%s %s", wrench_element[w], name);
			rec_label(rec_str(ws, wrench_element[w], key), wrench_element[w]);
		}
		if (ch && (ch->kind == CHAIN_ROD || ch->kind == CHAIN_ARM)) { /* the link's line, past both joints */
			int ja = ch->a, jb = sub ? ch->c : ch->b;
			const double *A = cn->pt[ja], *B = cn->pt[jb];
			vec3 d;
			v3_sub(B, A, d);
			along(A, d, -0.25, e0);
			along(A, d, 1.25, e1);
			joint[ja] = joint[jb] = 1;
		} else if (v3_norm(s_k) > 1e-9) { /* a line through the joint (the top mount for the strut's) */
			int jp = ch ? (ch->kind == CHAIN_SLIDER ? ch->b : ch->a) : SUSP_CONTACT;
			vec3 d;
			v3_scale(s_k, 1 / v3_norm(s_k), d);
			along(cn->pt[jp], d, -150, e0);
			along(cn->pt[jp], d, 150, e1);
			joint[jp] = 1;
		} else {
			continue; /* a pure couple (a revolute's): no line to draw */
		}
		geo_segment(rows, wrench_element[w], c, "", e0, wrench_element[w], e1);
	}
	for (int j = 0; j < L->npts; j++)
		if (joint[j])
			geo_row(rows, "joints", c, L->pt[j], rows->n, cn->pt[j]);
	geo_row(rows, "P", c, "P", rows->n, P);

	if (kind == 0) {
		char hl[64];
		double lo[3], hi[3];
		int drawn;
		dist = scr_line_nearest(pt, dir, P, foot);
		box(cn, L, span, lo, hi);
		drawn = geo_clip_line(pt, dir, lo, hi, e0, e1);
		snprintf(hl, sizeof hl, "S_H h = %.2f mm/rad", pitch);
		if (drawn) { /* through the corner: its part there, and the way from P to it */
			geo_segment(rows, "S_H", c, "", e0, hl, e1);
			snprintf(hl, sizeof hl, "%.0f mm", dist);
			geo_segment(rows, "P to S_H", c, "", P, hl, foot);
		} else { /* far away: an arrow from P towards it, and its direction at the arrow's tip */
			vec3 tip;
			char far[64];
			for (int j = 0; j < 3; j++)
				tip[j] = P[j] + (foot[j] - P[j]) * 0.5 * span / dist;
			snprintf(far, sizeof far, "S_H %.0f mm away", dist);
			geo_segment(rows, "towards S_H", c, "", P, far, tip);
			along(tip, dir, -0.3 * span, e0);
			along(tip, dir, 0.3 * span, e1);
			geo_segment(rows, "S_H direction", c, hl, e0, "", e1);
		}
		rec_label(rec_num(r, "pitch", pitch, "mm/rad"), "pitch of S_H");
		rec_label(rec_vec(r, "direction", dir, 3, NULL), "S_H direction");
		rec_label(rec_vec(r, "nearest_P", foot, 3, "mm"), "S_H's point nearest P");
		rec_label(rec_num(r, "distance_P", dist, "mm"), "distance from P to S_H");
		rec_label(rec_bool(r, "axis_drawn", drawn), "S_H drawn (else an arrow towards it)");
	} else if (kind == 1) { /* a translation: its direction from P */
		along(P, dir, 0.5 * span, e1);
		geo_segment(rows, "S_H translation", c, "", P, "S_H (translation)", e1);
		rec_label(rec_str(r, "note", "S_H is a pure translation (infinite pitch): its direction is drawn from P"),
			"note");
	} else {
		rec_label(rec_str(r, "note", "the wheel does not move: no screw axis"), "note");
	}

	memset(sp, 0, sizeof *sp);
	snprintf(sp->name, sizeof sp->name, "%s", ks_chart_names[CH_SCREW]);
	snprintf(sp->title, sizeof sp->title, "%s", title);
	sp->three_d = 1;
	sp->view = (enum plot_view)args_index(a, A_VIEW, PLOT_VIEW_3D);
	for (const struct rec *m = ws->first; m; m = m->next) {
		int w = m->key[1] - '1';
		if (!drawn_element(rows, m->key))
			continue;
		sp->series[nseries].column = wrench_element[w];
		sp->series[nseries].title = rec_get_str(ws, m->key, "");
		sp->series[nseries++].with = wrench_style[w];
		sp->series[nseries].column = wrench_element[w];
		sp->series[nseries++].labels = 1;
	}
	{
		/* each drawn, then its labels */
		static const struct { const char *element, *title, *with; int arrows; } rest[] = {
			{ "joints", "joints", "points pt 7 ps 1 lc rgb '#333333'", 0 },
			{ "P", "contact point P", "points pt 5 ps 1.5 lc rgb '#2ca02c'", 0 },
			{ "S_H", "S_H, the screw axis", "lines lw 3.5 lc rgb '#9467bd'", 0 },
			{ "P to S_H", "P to S_H", "lines lw 1 dt 3 lc rgb '#999999'", 0 },
			{ "towards S_H", "towards S_H", "lw 1.5 dt 3 lc rgb '#9467bd'", 1 },
			{ "S_H direction", "S_H's direction", "lines lw 3.5 dt 2 lc rgb '#9467bd'", 0 },
			{ "S_H translation", "S_H, a translation", "lw 2 lc rgb '#9467bd'", 1 },
		};
		for (size_t i = 0; i < sizeof rest / sizeof rest[0]; i++) {
			if (!drawn_element(rows, rest[i].element))
				continue;
			sp->series[nseries].column = rest[i].element;
			sp->series[nseries].title = rest[i].title;
			sp->series[nseries].arrows = rest[i].arrows;
			sp->series[nseries++].with = rest[i].with;
			sp->series[nseries].column = rest[i].element;
			sp->series[nseries++].labels = 1;
		}
	}
	sp->nseries = nseries;
	*rec = r;
	return KS_OK;
}
