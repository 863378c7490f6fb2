/* cmd_forces.c - `forces`: the forces in the links, springs and joints of a
 * corner under a tyre force (body held, at rest), or of every corner in the
 * equilibrium of the last load case (link_forces.h). */
#include "commands.h"
#include "link_forces.h"
#include "rocker.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define SIGNS "the forces on the wheel carrier, N, vehicle axes (ISO 8855: X forward, Y left, Z up); a link's " \
	"force + in tension (it pulls the carrier towards the body), the spring's + in compression (it pushes " \
	"the carrier away from its top joint N3); a joint's force is what it puts on the carrier"

static struct rec *vec_mag(struct rec *parent, const char *key, const char *label, const double *f)
{
	struct rec *o = rec_label(rec_obj(parent, key), label);
	rec_label(rec_vec(o, "force_N", f, 3, "N"), "force on the carrier");
	rec_label(rec_num(o, "magnitude_N", v3_norm(f), "N"), "magnitude");
	return o;
}

/* The forces of one corner into parent: links, spring, joints, strut, arm,
 * bar, rack, residual. */
static void rec_lf(struct rec *parent, const struct vehicle *v, int i, const struct lf_corner *f)
{
	const struct corner *c = &v->corner[i];
	const struct susp_layout *L = susp_layout(c->kind);
	struct rec *ls, *sp, *js;
	char name[64], what[256];

	ls = rec_table(rec_label(rec_obj(parent, "links"), "links (tension +)"), REC_T_ROWS);
	for (int k = 0; k < f->nlinks; k++) {
		if (!f->two_force[k])
			continue;
		snprintf(name, sizeof name, "%s-%s", L->pt[f->link[k][0]], L->pt[f->link[k][1]]);
		rec_label(rec_num(rec_obj(ls, name), "force_N", f->force[k], "N"), "force");
	}
	if (f->arm_loaded) {
		const struct susp_chain *ch = &L->chain[f->arm_chain];
		const char *arm = f->arm_chain == L->lower_arm ? "lower arm" : "upper arm";
		snprintf(what, sizeof what, "the %s %s-%s-%s carries the %s, so its legs are no two-force "
			"members and have no axial force: its ball joint %s's load is what the arm passes on%s", arm,
			L->pt[ch->a], L->pt[ch->b], L->pt[ch->c],
			!f->pivots ? "anti-roll bar's drop link" : f->rocker ? "rocker's rod" : "strut spring", L->pt[ch->a],
			f->pivots ? ", and arm_pivots the body's reactions at its pivots" :
			"; its pivot reactions are left out (the drop link's own force is not solved here)");
		rec_label(rec_str(parent, "lower_arm", what), arm);
	}
	sp = rec_label(rec_obj(parent, "spring"), "spring (compression +)");
	if (c->rocker.on)
		snprintf(what, sizeof what, "through the rocker, its rod on the %s", rocker_members[c->rocker.rod_on]);
	else if (c->spring_on == SPRING_ON_LINK)
		snprintf(what, sizeof what, "%s-%s, N1 on the link %s-%s", L->pt[L->strut[0]], L->pt[L->strut[1]],
			L->pt[L->chain[c->ulink.chain].a], L->pt[L->chain[c->ulink.chain].b]);
	else
		snprintf(what, sizeof what, "%s-%s, N1 on the %s", L->pt[L->strut[0]], L->pt[L->strut[1]],
			c->spring_on == SPRING_ON_LOWER_ARM ? "lower arm" : "carrier");
	rec_label(rec_str(sp, "line", what), "line");
	rec_label(rec_num(sp, "force_N", f->spring, "N"), "force");
	if (c->spring_off)
		rec_label(rec_str(sp, "note", "the spring is off: it carries no load in the model"), "note");
	if (f->rocker) {
		struct rec *rk = rec_label(rec_obj(parent, "rocker"), "rocker's rod (compression +)");
		rec_label(rec_num(rk, "rod_force_N", f->rod_force, "N"), "rod's force (rocker's balance)");
		rec_label(rec_vec(rk, "rod_end_mm", f->rod_point, 3, "mm"), "its end on the member");
		snprintf(what, sizeof what, "its force on the %s there", rocker_members[c->rocker.rod_on]);
		rec_label(rec_vec(rk, "member_force_N", f->rod_member_force, 3, "N"), what);
	}
	js = rec_label(rec_obj(parent, "joints"), "joints (on the carrier)");
	for (int j = 0; j < f->njoints; j++) {
		const struct susp_chain *ch = &L->chain[f->joint_chain[j]];
		struct rec *o;
		if (ch->kind == CHAIN_REVOLUTE)
			snprintf(what, sizeof what, "%s (revolute %s-%s)", L->pt[f->joint[j]], L->pt[ch->a], L->pt[ch->b]);
		else if (ch->kind == CHAIN_SPHERICAL)
			snprintf(what, sizeof what, "%s (ball joint at the body)", L->pt[f->joint[j]]);
		else
			snprintf(what, sizeof what, "%s", L->pt[f->joint[j]]);
		o = vec_mag(js, L->pt[f->joint[j]], what, f->joint_force[j]);
		if (ch->kind == CHAIN_REVOLUTE) {
			rec_label(rec_vec(o, "moment_Nmm", f->joint_moment[j], 3, "N mm"), "couple on the carrier");
			rec_label(rec_num(o, "moment_magnitude_Nmm", v3_norm(f->joint_moment[j]), "N mm"), "couple's magnitude");
		}
	}
	if (f->strut) {
		struct rec *st = rec_label(rec_obj(parent, "strut"), "strut (at the top mount)");
		snprintf(what, sizeof what, "side load at %s", L->pt[f->mount]);
		rec_label(rec_vec(st, "side_load_N", f->side_load, 3, "N"), what);
		rec_label(rec_num(st, "side_load_magnitude_N", v3_norm(f->side_load), "N"), "side load's magnitude");
		snprintf(what, sizeof what, "whole load at %s (+ spring)", L->pt[f->mount]);
		rec_label(rec_vec(st, "mount_N", f->mount_force, 3, "N"), what);
		rec_label(rec_num(st, "mount_magnitude_N", v3_norm(f->mount_force), "N"), "whole load's magnitude");
	}
	if (f->pivots) {
		struct rec *pv = rec_label(rec_obj(parent, "arm_pivots"), f->arm_chain == L->lower_arm ?
			"lower arm's pivots (the body's force on the arm)" : "upper arm's pivots (the body's force on the arm)");
		for (int k = 0; k < 2; k++)
			rec_label(rec_vec(rec_obj(pv, L->pt[f->pivot[k]]), "radial_N", f->pivot_radial[k], 3, "N"),
				"normal to the axis");
		snprintf(what, sizeof what, "along %s->%s, both", L->pt[f->pivot[0]], L->pt[f->pivot[1]]);
		rec_label(rec_num(pv, "axial_N", f->pivot_axial, "N"), what);
	}
	if (f->ujoint) {
		const struct susp_chain *ch = &L->chain[f->ujoint_chain];
		struct rec *uj;
		snprintf(what, sizeof what, "link %s-%s's universal joint at %s (the body's load on the link)",
			L->pt[ch->a], L->pt[ch->b], L->pt[f->ujoint_point]);
		uj = rec_label(rec_obj(parent, "ujoint"), what);
		rec_label(rec_vec(uj, "force_N", f->ujoint_force, 3, "N"), "force");
		rec_label(rec_num(uj, "force_magnitude_N", v3_norm(f->ujoint_force), "N"), "force's magnitude");
		rec_label(rec_vec(uj, "couple_Nmm", f->ujoint_couple, 3, "N mm"), "couple (normal to both axes)");
		rec_label(rec_num(uj, "couple_magnitude_Nmm", v3_norm(f->ujoint_couple), "N mm"), "couple's magnitude");
	}
	if (f->bar)
		rec_label(rec_num(rec_label(rec_obj(parent, "antiroll_bar"), "anti-roll bar"), "moment_Nmm", f->bar_moment,
			"N mm"), "its moment on this arm (+Y)");
	if (f->rack) { /* the steering rack of the front; a rear axle's rod is its toe link, its body joint fixed */
		int front = ks_axle_of(i) == KS_FRONT;
		struct rec *rk = rec_label(rec_obj(parent, front ? "rack" : "toe_link"), front ? "rack" : "toe link");
		snprintf(what, sizeof what, "%s's force on %s, +Y", front ? "tie rod" : "toe link", L->pt[f->tie_rod[1]]);
		rec_label(rec_num(rk, "force_N", f->rack_force, "N"), what);
	}
	rec_label(rec_num(parent, "residual_N", f->residual_force, "N"), "residual: force");
	rec_label(rec_num(parent, "residual_Nmm", f->residual_moment, "N mm"), "residual: moment about O");
}

/* forces CORNER fx= fy= fz=: one corner at rest, the body held */
static enum ks_status one_corner(struct session *s, const struct cmd_args *a, int i, struct rec **out,
		struct ks_err *err)
{
	const struct vehicle *v = &s->model.veh;
	vec3 F = { args_num(a, A_FX, 0), args_num(a, A_FY, 0), args_num(a, A_FZ, 0) }, P;
	struct lf_corner f;
	enum ks_status st;
	struct rec *r;
	char what[160];

	if (!args_has(a, A_FX) && !args_has(a, A_FY) && !args_has(a, A_FZ))
		return ks_fail(err, KS_EINPUT, "%s %s: no tyre force given (fx=, fy=, fz=: N at the contact point)",
			a->cmd->name, ks_corner_names[i]);
	if ((st = lf_rest(v, i, F, &f, P, err))) {
		ks_err_prefix(err, "%s: %s", a->cmd->name, ks_corner_label(i));
		return st;
	}
	r = rec_obj(NULL, NULL);
	rec_label(rec_str(r, "corner", ks_corner_names[i]), "corner");
	snprintf(what, sizeof what, "%s, the body held", v->corner[i].rack != 0 ? "steered, at rest" : "design position");
	rec_label(rec_str(r, "position", what), "position");
	rec_label(rec_vec(r, "tyre_force_N", F, 3, "N"), "tyre force at P");
	rec_label(rec_vec(r, "contact_point_mm", P, 3, "mm"), "contact point P");
	rec_label(rec_str(r, "signs", SIGNS), "signs");
	rec_lf(r, v, i, &f);
	*out = r;
	return KS_OK;
}

/* forces: every corner in the last load case's equilibrium */
static enum ks_status load_case(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const struct vehicle *v = &s->model.veh;
	const struct cornering *c = s->cornering;
	struct lf_case f[KS_NCORNERS];
	struct rec *r, *cs;
	char what[512], corner[64], brake[64], accel[64];
	double most = 0;
	int side = 0;

	if (!c)
		return ks_fail(err, KS_EINPUT, "%s: no load case solved yet (run %s, %s or %s first)", a->cmd->name,
			gram_say(a, KC_CORNER, 0, corner, sizeof corner), gram_say(a, KC_BRAKE, 0, brake, sizeof brake),
			gram_say(a, KC_ACCEL, 0, accel, sizeof accel));
	for (int i = 0; i < KS_NCORNERS; i++) {
		enum ks_status st = lf_load_case(v, c, i, &f[i], err);
		if (st) {
			ks_err_prefix(err, "%s: %s", a->cmd->name, ks_corner_label(i));
			return st;
		}
		most = fmax(most, fabs(f[i].f.spring - f[i].case_spring));
	}
	r = rec_obj(NULL, NULL);
	rec_label(rec_num(r, "ay", c->ay, "m/s^2"), "lateral acceleration AY");
	rec_label(rec_num(r, "ax", c->ax, "m/s^2"), "longitudinal acceleration AX");
	rec_label(rec_str(r, "model", corn_model_names[c->model]), "load model");
	rec_label(rec_bool(r, "gravity", c->lc.gravity), "gravity");
	rec_label(rec_str(r, "position", "the load case's equilibrium"), "position");
	rec_label(rec_str(r, "signs", SIGNS), "signs");
	if (!c->converged)
		rec_label(rec_str(r, "unconverged", "the load case stopped before it converged: these are the forces in "
			"the state it reached"), "warning");
	for (int i = 0; i < KS_NCORNERS; i++)
		side |= f[i].F[1] != 0;
	if (c->model == LOAD_PAPER && side) {
		int n = snprintf(what, sizeof what, "model=%s put the tyres' side forces on the body; here the whole tyre "
			"force acts on the carrier (what the parts carry), so the springs' forces differ from the load "
			"case's by", corn_model_names[LOAD_PAPER]);
		for (int i = 0; i < KS_NCORNERS && n > 0 && (size_t)n < sizeof what; i++)
			n += snprintf(what + n, sizeof what - (size_t)n, "%s %s %+.2f", i ? "," : "", ks_corner_names[i],
				f[i].f.spring - f[i].case_spring);
		if (n > 0 && (size_t)n < sizeof what)
			snprintf(what + n, sizeof what - (size_t)n, " N");
		rec_label(rec_str(r, "note", what), "note");
	}
	rec_label(rec_num(r, "spring_difference_N", most, "N"), "largest |spring - load case's|");
	/* each corner a section of its own (their links differ) */
	cs = rec_table(rec_label(rec_obj(r, "corners"), "corners"), REC_T_SECTION);
	for (int i = 0; i < KS_NCORNERS; i++) {
		struct rec *o = rec_label(rec_obj(cs, ks_corner_names[i]), ks_corner_names[i]);
		rec_label(rec_vec(o, "tyre_force_N", f[i].F, 3, "N"), "tyre force");
		rec_label(rec_vec(o, "contact_point_mm", f[i].P, 3, "mm"), "at the contact point P");
		if (f[i].at_w)
			rec_label(rec_vec(o, "wheel_centre_mm", f[i].W, 3, "mm"), "longitudinal at W (shaft)");
		rec_lf(o, v, i, &f[i].f);
		rec_label(rec_num((struct rec *)rec_get(o, "spring"), "load_case_N", f[i].case_spring, "N"),
			"the load case's own");
	}
	*out = r;
	return KS_OK;
}

enum ks_status cmd_forces(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const struct garg *g = args_get(a, A_CORNER);
	if (g)
		return one_corner(s, a, g->index, out, err);
	if (args_has(a, A_FX) || args_has(a, A_FY) || args_has(a, A_FZ))
		return ks_fail(err, KS_EINPUT, "%s: a tyre force needs its corner (%s FL fz=1000; without a corner, "
			"the forces of the last load case)", a->cmd->name, a->cmd->name);
	return load_case(s, a, out, err);
}
