/* cmd_loadcase.c - the steady load cases to equilibrium: `corner AY`
 * (with ax= for a combined case), `brake DECEL` and `accel AX`, and their
 * record. */
#include "commands.h"
#include "rocker.h"
#include "roll_report.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void state_fields(struct rec *o, const struct corn_state *st, int with_dl)
{
	rec_label(rec_num(o, "roll_deg", st->roll * DEG, "deg"), "roll");
	rec_label(rec_num(o, "pitch_deg", st->pitch * DEG, "deg"), "pitch");
	rec_label(rec_num(o, "heave_mm", st->heave, "mm"), "heave");
	rec_label(rec_vec(o, "cg", st->cg, 3, "mm"), "CG");
	if (with_dl) {
		rec_vec(o, "dl", st->dl, 4, "mm");
		rec_vec(o, "force", st->force, 4, "N");
	}
}

struct rec *rec_load_case(struct rec *r, const struct load_case *lc)
{
	struct rec *o = rec_label(rec_obj(r, "load"), "load case");
	struct rec *b;
	rec_label(rec_num(o, "brake_bias", lc->bias, NULL), "brake bias (front share)");
	rec_label(rec_num(o, "drive_front", lc->drive_front, NULL), "traction's front share");
	b = rec_label(rec_obj(o, "brakes"), "brakes");
	for (int a = 0; a < KS_NAXLES; a++)
		rec_label(rec_str(b, ks_axle_names[a], ks_brakes_names[lc->brakes[a]]), ks_axle_names[a]);
	rec_label(rec_bool(o, "gravity", lc->gravity), "gravity (weight, preload)");
	return o;
}

/* What the load case assumed (rec_load_case) and its tyre forces. */
static void rec_load_setup(struct rec *r, const struct cornering *c)
{
	const struct load_case *lc = &c->lc;
	struct rec *o = rec_load_case(r, lc);
	if (lc->ax == 0 && !lc->gravity)
		rec_table(o, REC_T_HIDE); /* nothing a lateral case's table needs */
	if (lc->ax != 0) {
		struct rec *t = rec_label(rec_obj(o, "tyres"), "longitudinal tyre forces");
		for (int i = 0; i < KS_NCORNERS; i++) {
			struct rec *w = rec_obj(t, ks_corner_names[i]);
			rec_label(rec_num(w, "fx_N", c->tyre.fx[i], "N"), "force (+ forward)");
			rec_label(rec_str(w, "at", c->tyre.at_w[i] ? "W" : "P"), "at P or W");
		}
	}
}

/* Each axle's heave spring in a configuration cfg: its length change from
 * the design (exact, from both rockers' angles) and its force kh (l0 - l),
 * compression +, with the two rockers' angles it comes from. */
struct heave_fig {
	double kh;           /* N/mm; 0: the axle has none */
	int ok;              /* 0: a rocker cannot close there (why) */
	double dlen, force;  /* mm, N */
	int has_angle[2];
	double angle[2];     /* rad, left, right */
	struct ks_err why;
};

static void heave_figures(const struct vehicle *v, const struct vehicle_config *cfg, struct heave_fig h[KS_NAXLES])
{
	for (int a = 0; a < KS_NAXLES; a++) {
		const struct susp_heave *hv = &v->corner[ks_corner_at(a, 0)].heave;
		double len;
		memset(&h[a], 0, sizeof h[a]);
		if ((h[a].kh = veh_heave_rate(v, a)) <= 0 || veh_heave_length(v, a, cfg, NULL, &len, NULL, &h[a].why))
			continue;
		h[a].ok = 1;
		h[a].dlen = len - v3_dist(hv->left, hv->right);
		h[a].force = -h[a].kh * h[a].dlen;
		for (int s = 0; s < 2; s++) {
			int i = ks_corner_at(a, s);
			struct corner_state st;
			struct rocker_pos rp;
			susp_place(&v->corner[i], &cfg->body, &cfg->carrier[i], &st);
			if ((h[a].has_angle[s] = !susp_rocker(&v->corner[i], &st, NULL, &rp, NULL, NULL)))
				h[a].angle[s] = rp.angle;
		}
	}
}

static const char *const heave_angle_key[2] = { "rocker_angle_left_deg", "rocker_angle_right_deg" };
static const char *const heave_angle_label[2] = { "left rocker's angle", "right rocker's angle" };

/* the heave springs' section (only when an axle has one) */
static void rec_heave_springs(struct rec *r, const struct heave_fig h[KS_NAXLES])
{
	struct rec *hs = NULL;
	for (int a = 0; a < KS_NAXLES; a++) {
		struct rec *o;
		if (h[a].kh <= 0)
			continue;
		if (!hs)
			hs = rec_label(rec_obj(r, "heave_springs"), "heave springs");
		o = rec_label(rec_obj(hs, ks_axle_names[a]), ks_axle_names[a]);
		rec_label(rec_num(o, "rate_N_per_mm", h[a].kh, "N/mm"), "rate");
		if (!h[a].ok) {
			rec_label(rec_str(o, "error", h[a].why.msg), "error");
			continue;
		}
		rec_label(rec_num(o, "length_change_mm", h[a].dlen, "mm"), "length change");
		rec_label(rec_num(o, "force_N", h[a].force, "N"), "force (compression > 0)");
		for (int s = 0; s < 2; s++)
			if (h[a].has_angle[s])
				rec_label(rec_num(o, heave_angle_key[s], h[a].angle[s] * DEG, "deg"), heave_angle_label[s]);
	}
}

/* paper - check of the heave springs' figures (where both have them) */
static void rec_heave_difference(struct rec *d, const struct heave_fig c[KS_NAXLES], const struct heave_fig x[KS_NAXLES])
{
	struct rec *hs = NULL;
	for (int a = 0; a < KS_NAXLES; a++) {
		struct rec *o;
		if (c[a].kh <= 0 || !c[a].ok || !x[a].ok)
			continue;
		if (!hs)
			hs = rec_label(rec_obj(d, "heave_springs"), "heave springs");
		o = rec_label(rec_obj(hs, ks_axle_names[a]), ks_axle_names[a]);
		rec_label(rec_num(o, "length_change_mm", c[a].dlen - x[a].dlen, "mm"), "length change");
		rec_label(rec_num(o, "force_N", c[a].force - x[a].force, "N"), "force (compression > 0)");
		for (int s = 0; s < 2; s++)
			if (c[a].has_angle[s] && x[a].has_angle[s])
				rec_label(rec_num(o, heave_angle_key[s], (c[a].angle[s] - x[a].angle[s]) * DEG, "deg"),
					heave_angle_label[s]);
	}
}

struct rec *rec_cornering(const struct vehicle *v, const struct cornering *c)
{
	struct rec *r = rec_obj(NULL, NULL), *sp, *h, *ax;
	rec_label(rec_num(r, "ay", c->ay, "m/s^2"), "lateral acceleration AY");
	/* (in a table only when there is one: corner AY alone reads as it did) */
	ax = rec_label(rec_num(r, "ax", c->ax, "m/s^2"), "longitudinal acceleration AX");
	if (c->ax == 0)
		rec_table(ax, REC_T_HIDE);
	rec_label(rec_str(r, "model", corn_model_names[c->model]), "load model");
	state_fields(r, &c->final, 0);
	rec_label(rec_int(r, "iterations", c->iterations), "iterations");
	rec_label(rec_bool(r, "converged", c->converged), "converged");
	if (!c->converged) {
		char w[200];
		snprintf(w, sizeof w, "not converged after %d iteration%s: the largest virtual-spring change is %.3g mm; "
			"the state shown is where the iteration stopped", c->iterations, c->iterations == 1 ? "" : "s",
			c->residual);
		rec_label(rec_str(r, "warning", w), "warning");
	}
	rec_load_setup(r, c);
	sp = rec_label(rec_obj(r, "springs"), "struts");
	for (int i = 0; i < KS_NCORNERS; i++) {
		struct rec *o = rec_obj(sp, ks_corner_names[i]);
		rec_label(rec_num(o, "length_change_mm", c->final.strut_dl[i], "mm"), "length change");
		rec_label(rec_num(o, "force_N", c->final.force[i], "N"), "force (compression > 0)");
		if (c->lc.gravity)
			rec_label(rec_num(o, "static_N", c->F0[i], "N"), "static force F0");
		rec_label(rec_bool(o, "on", !v->corner[i].spring_off), "spring on");
	}
	{
		struct heave_fig hf[KS_NAXLES];
		heave_figures(v, &c->cfg, hf);
		rec_heave_springs(r, hf);
	}
	{ /* beyond the paper: the anti-roll bars, tyre rates and wheel loads
	   * (roll_report.h), so the result shows the roll stiffness a real car has */
		struct roll_report rr;
		struct ks_err why;
		rec_roll_sections(r, v, &rr, rrep_cornering(v, c, &rr, &why), &why, 1);
	}
	/* the iterations in the JSON and Lua; in a table only when asked for
	 * (corner AY history, show iterations), so the table stays short and
	 * the convergence can still be read when it is wanted */
	h = rec_table(rec_label(rec_arr(r, "history"), "iterations"), REC_T_HIDE);
	for (int i = 0; i < c->nhist; i++)
		state_fields(rec_obj(h, NULL), &c->hist[i], 1);
	return r;
}

/* "corner: at AY = 3 m/s^2: ...", "brake: at AX = -5 m/s^2: ..." */
static enum ks_status at_acc(const char *cmd, const struct load_case *lc, enum ks_status st, struct ks_err *err)
{
	if (lc->ax == 0)
		ks_err_prefix(err, "%s: at AY = %g m/s^2", cmd, lc->ay);
	else if (lc->ay == 0)
		ks_err_prefix(err, "%s: at AX = %g m/s^2", cmd, lc->ax);
	else
		ks_err_prefix(err, "%s: at AY = %g, AX = %g m/s^2", cmd, lc->ay, lc->ax);
	return st;
}

enum ks_status need_cornering(const struct session *s, const struct cmd_args *a, const char *what,
		struct ks_err *err)
{
	char corner[64];
	if (s->cornering)
		return KS_OK;
	return ks_fail(err, KS_EINPUT, "%s %s: no cornering result yet (run %s first)", a->cmd->name, what,
		gram_say(a, KC_CORNER, 0, corner, sizeof corner));
}

void args_load_case(const struct session *s, const struct cmd_args *a, double ay, double ax,
		struct load_case *lc)
{
	const struct vehicle *v = &s->model.veh;
	const struct garg *g;
	corn_load_case(v, ay, ax, (enum load_model)args_index(a, A_MODEL, LOAD_PAPER), lc);
	if (args_has(a, A_BIAS))
		lc->bias = args_num(a, A_BIAS, lc->bias);
	if ((g = args_get(a, A_DRIVE)))
		lc->drive_front = g->index == KS_DRIVE_REAR ? 0.0 : g->index == KS_DRIVE_FRONT ? 1.0
				: g->index == KS_DRIVE_ALL ? VEH_DRIVE_FRONT_ALL : g->num;
	if ((g = args_get(a, A_BRAKES)))
		lc->brakes[KS_FRONT] = lc->brakes[KS_REAR] = (enum ks_brakes)g->index;
	if ((g = args_get(a, A_GRAVITY)))
		lc->gravity = g->index == SWITCH_ON;
}

/* Solve lc by the paper's iteration (and check= by Newton), record it and
 * keep it as the session's last load case. */
static enum ks_status solve(struct session *s, const struct cmd_args *a, const struct load_case *lc,
		struct rec **out, struct ks_err *err)
{
	const struct vehicle *v = &s->model.veh;
	int check = args_has(a, A_CHECK), maxiter = (int)args_num(a, A_MAXITER, CORN_MAXITER);
	enum ks_status st;
	struct cornering *c, *x = NULL;

	c = malloc(sizeof *c);
	if (!c)
		return ks_fail(err, KS_ENOMEM, "out of memory");
	if ((st = corn_solve_lc(v, lc, maxiter, c, err))) {
		free(c);
		return at_acc(a->cmd->name, lc, st, err);
	}
	if (check) {
		x = malloc(sizeof *x);
		if (!x || (st = corn_check_lc(v, lc, x, err))) {
			free(c);
			free(x);
			return x ? at_acc(a->cmd->name, lc, st, err) : ks_fail(err, KS_ENOMEM, "out of memory");
		}
	}
	*out = rec_cornering(v, c);
	if (args_has(a, A_HISTORY))
		rec_table((struct rec *)rec_get(*out, "history"), 0);
	if (check) {
		struct rec *ck = rec_label(rec_obj(*out, "check"), "exact check (Newton on the virtual work)");
		struct rec *d;
		struct heave_fig hc[KS_NAXLES], hx[KS_NAXLES];
		state_fields(ck, &x->final, 0);
		rec_label(rec_int(ck, "iterations", x->iterations), "Newton steps");
		/* the heave springs at the check's own equilibrium */
		heave_figures(v, &c->cfg, hc);
		heave_figures(v, &x->cfg, hx);
		rec_heave_springs(ck, hx);
		{
			struct roll_report rr;
			struct ks_err why;
			rec_roll_sections(ck, v, &rr, rrep_cornering(v, x, &rr, &why), &why, 0);
		}
		d = rec_label(rec_obj(*out, "difference"), "difference (paper - check)");
		rec_label(rec_num(d, "roll_deg", (c->final.roll - x->final.roll) * DEG, "deg"), "roll");
		rec_label(rec_num(d, "pitch_deg", (c->final.pitch - x->final.pitch) * DEG, "deg"), "pitch");
		rec_label(rec_num(d, "heave_mm", c->final.heave - x->final.heave, "mm"), "heave");
		{
			vec3 dc;
			v3_sub(c->final.cg, x->final.cg, dc);
			rec_label(rec_vec(d, "cg", dc, 3, "mm"), "CG");
		}
		rec_heave_difference(d, hc, hx);
		free(x);
	}
	free(s->cornering);
	s->cornering = c;
	return KS_OK;
}

enum ks_status cmd_corner(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	struct load_case lc;
	args_load_case(s, a, args_num(a, A_AY, 0), args_num(a, A_AX, 0), &lc);
	return solve(s, a, &lc, out, err);
}

/* brake DECEL: corner 0 ax=-DECEL; accel AX: corner 0 ax=AX (sign -1, +1;
 * the grammar holds both in 0 .. 100 m/s^2) */
static enum ks_status longitudinal(struct session *s, const struct cmd_args *a, int sign, struct rec **out,
		struct ks_err *err)
{
	struct load_case lc;
	double acc = args_num(a, A_AX, 0);
	args_load_case(s, a, 0.0, sign * acc, &lc);
	return solve(s, a, &lc, out, err);
}

enum ks_status cmd_brake(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	return longitudinal(s, a, -1, out, err);
}

enum ks_status cmd_accel(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	return longitudinal(s, a, +1, out, err);
}
