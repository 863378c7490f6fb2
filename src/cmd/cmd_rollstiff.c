/* cmd_rollstiff.c - what a ride-and-handling engineer reads off a result
 * (the models of roll_report.h): the roll-stiffness sections of
 * `analyze` and `corner`, and `compliance [AXLE_OR_CORNER]`, the
 * compliance of the bushings under a side force, a longitudinal force at P
 * and at W and an aligning moment (compliance.h). */
#include "commands.h"
#include "antiroll.h"
#include "compliance.h"
#include "roll_report.h"

#include <stdio.h>
#include <string.h>

/* "front 20 N m/deg, rear none" */
static void bars_words(const struct vehicle *v, char *buf, size_t n)
{
	size_t used = 0;
	for (int a = 0; a < KS_NAXLES && used < n; a++) {
		double kt = veh_bar_kt(v, a);
		const struct corner *c = &v->corner[ks_corner_at(a, 0)];
		if (kt > 0)
			used += (size_t)snprintf(buf + used, n - used, "%s%s %.4g N m/deg", a ? ", " : "", ks_axle_names[a],
				arb_rate(&c->bar));
		else
			used += (size_t)snprintf(buf + used, n - used, "%s%s none", a ? ", " : "", ks_axle_names[a]);
	}
}

/* "rigid (no tyre_rate)", "150 N/mm", "front 150 N/mm, rear rigid", or each corner's */
static void tyres_words(const struct vehicle *v, char *buf, size_t n)
{
	const double *r[KS_NCORNERS];
	int same = 1, axles_same = 1;
	size_t used = 0;
	for (int i = 0; i < KS_NCORNERS; i++)
		r[i] = &v->corner[i].tyre_rate;
	for (int i = 1; i < KS_NCORNERS; i++)
		same &= *r[i] == *r[0];
	for (int a = 0; a < KS_NAXLES; a++)
		axles_same &= *r[ks_corner_at(a, 0)] == *r[ks_corner_at(a, 1)];
	if (same && !(*r[0] > 0)) {
		snprintf(buf, n, "rigid (no %s given)", ks_part_names[KS_PART_TYRE_RATE]);
	} else if (same) {
		snprintf(buf, n, "%.4g N/mm on all four", *r[0]);
	} else if (axles_same) {
		for (int a = 0; a < KS_NAXLES && used < n; a++) {
			double t = *r[ks_corner_at(a, 0)];
			used += (size_t)(t > 0 ? snprintf(buf + used, n - used, "%s%s %.4g N/mm", a ? ", " : "",
				ks_axle_names[a], t) : snprintf(buf + used, n - used, "%s%s rigid", a ? ", " : "", ks_axle_names[a]));
		}
	} else {
		for (int i = 0; i < KS_NCORNERS && used < n; i++)
			used += (size_t)(*r[i] > 0 ? snprintf(buf + used, n - used, "%s%s %.4g", i ? ", " : "",
				ks_corner_names[i], *r[i]) : snprintf(buf + used, n - used, "%s%s rigid", i ? ", " : "",
				ks_corner_names[i]));
		if (used < n)
			snprintf(buf + used, n - used, " N/mm");
	}
}

static void rec_roll_report(struct rec *r, const struct vehicle *v, const struct roll_report *rr, int split)
{
	char words[160];
	struct rec *ax, *wh, *wl;
	if (split) {
		bars_words(v, words, sizeof words);
		rec_label(rec_str(r, "antiroll_bars", words), "anti-roll bars");
		tyres_words(v, words, sizeof words);
		rec_label(rec_str(r, "tyres", words), "tyres");
	}
	ax = rec_label(rec_obj(r, "axles"), split ? "axles' roll stiffness" : "per axle");
	for (int a = 0; a < KS_NAXLES; a++) {
		const struct axle_roll *x = &rr->stiffness.axle[a];
		struct rec *o = rec_obj(ax, ks_axle_names[a]);
		if (split) {
			rec_label(rec_num(o, "springs_Nm_per_deg", x->springs_Nm_per_deg, "N m/deg"), "springs (struts)");
			rec_label(rec_num(o, "bar_Nm_per_deg", x->bar_Nm_per_deg, "N m/deg"), "anti-roll bar");
			if (rr->heave[0] || rr->heave[1]) /* (a row only on a vehicle with a heave spring) */
				rec_label(rr->heave[a] ? rec_num(o, "heave_spring_Nm_per_deg", rr->heave_Nm_per_deg[a], "N m/deg")
					: rec_null_words(o, "heave_spring_Nm_per_deg", "none", "N m/deg"), "heave spring");
			if (x->tyres_rigid)
				rec_label(rec_null_words(o, "tyres_Nm_per_deg", "rigid", "N m/deg"), "tyres (in series)");
			else
				rec_label(rec_num(o, "tyres_Nm_per_deg", x->tyres_Nm_per_deg, "N m/deg"), "tyres (in series)");
			rec_label(rec_num(o, "roll_stiffness_Nm_per_deg", x->total_Nm_per_deg, "N m/deg"), "roll stiffness");
			rec_label(rec_num(o, "share_pct", 100 * x->total_Nm_per_deg / rr->stiffness.total_Nm_per_deg, "%"),
				"share of the total");
		}
		if (rr->bar[a]) {
			rec_label(rec_num(o, "bar_twist_deg", rr->bar_twist_deg[a], "deg"), "bar twist");
			rec_label(rec_num(o, "bar_torque_Nm", rr->bar_torque_Nm[a], "N m"), "bar torque");
		} else {
			rec_label(rec_null_words(o, "bar_twist_deg", "no bar", "deg"), "bar twist");
			rec_label(rec_null_words(o, "bar_torque_Nm", "no bar", "N m"), "bar torque");
		}
		rec_label(rec_num(o, "load_transfer_N", rr->loads.transfer_N[a], "N"), "lateral load transfer");
	}
	if (split) {
		rec_label(rec_num(r, "roll_stiffness_Nm_per_deg", rr->stiffness.total_Nm_per_deg, "N m/deg"),
			"both axles' together");
		rec_label(rec_num(r, "front_share_pct", rr->stiffness.front_share_pct, "%"), "front share");
	}
	rec_label(rec_num(r, "roll_gradient_deg_per_g", rr->roll_gradient_deg_per_g, "deg/g"), "gradient, roll per g");
	wh = rec_label(rec_obj(r, "wheels"), "wheels");
	for (int i = 0; i < KS_NCORNERS; i++) {
		struct rec *o = rec_obj(wh, ks_corner_names[i]);
		rec_label(rec_num(o, "static_N", rr->loads.static_N[i], "N"), "static load");
		rec_label(rec_num(o, "change_N", rr->loads.change_N[i], "N"), "change in cornering");
		if (rr->tyre_rigid[i])
			rec_label(rec_null_words(o, "tyre_dz_mm", "rigid", "mm"), "tyre compression");
		else
			rec_label(rec_num(o, "tyre_dz_mm", rr->tyre_dz_mm[i], "mm"), "tyre compression");
		rec_label(rec_bool(o, "lift_off", rr->loads.lift_off[i]), "lifts off");
	}
	wl = rec_label(rec_obj(r, "wheel_loads"), "wheel loads (static + change)");
	for (int i = 0; i < KS_NCORNERS; i++)
		rec_num(wl, ks_corner_names[i], rr->loads.load_N[i], "N");
	if (wload_warning(&rr->loads, words, sizeof words))
		rec_label(rec_str(r, "lift_off_warning", words), "warning");
}

/* the sections, or why there are none (a note: the result stands without them) */
void rec_roll_sections(struct rec *r, const struct vehicle *v, const struct roll_report *rr, enum ks_status st,
		const struct ks_err *why, int split)
{
	char note[sizeof why->msg + 32];
	if (st == KS_OK) {
		rec_roll_report(r, v, rr, split);
		return;
	}
	snprintf(note, sizeof note, "not available: %s", why->msg);
	rec_label(rec_str(r, "roll_stiffness_note", note), "axles' roll stiffness");
}

/* ---- compliance ---------------------------------------------------------------- */

/* one load's figures of a corner: toe, camber, (a force's) the contact
 * point's motion along it, the motion's vector; per is "kN" or "kNm" */
static void compliance_load(struct rec *parent, int corner, const struct cmpl_case *c, const char *per)
{
	struct rec *o = rec_obj(parent, ks_corner_names[corner]);
	char k[48];
	int force = !strcmp(per, "kN");
	const char *deg = force ? "deg/kN" : "deg/kN m", *mm = force ? "mm/kN" : "mm/kN m";
	snprintf(k, sizeof k, "toe_deg_per_%s", per);
	rec_label(rec_num(o, k, c->toe_deg, deg), "toe (+ in)");
	snprintf(k, sizeof k, "camber_deg_per_%s", per);
	rec_label(rec_num(o, k, c->camber_deg, deg), "camber (+ out)");
	if (force)
		rec_label(rec_num(o, "longitudinal_mm_per_kN", -c->P_motion[0], mm), "longitudinal (+ rear)");
	snprintf(k, sizeof k, "contact_motion_mm_per_%s", per);
	rec_label(rec_vec(o, k, c->P_motion, 3, mm), "contact point moves");
}

enum ks_status cmd_compliance(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	static const struct { enum cmpl_load load; const char *key, *label, *per; } more[] = {
		{ CMPL_LONG_P, "longitudinal_at_P", "braking force at P, per kN", "kN" },
		{ CMPL_LONG_W, "longitudinal_at_W", "braking force at W, per kN", "kN" },
		{ CMPL_ALIGNING, "aligning", "aligning moment, per kN m", "kNm" },
	};
	const struct vehicle *v = &s->model.veh;
	const struct garg *t = args_get(a, A_TARGET);
	int cs[KS_NCORNERS], n = KS_NCORNERS;
	struct cmpl_corner c[KS_NCORNERS];
	struct rec *r, *co;
	char force[112];

	if (t)
		n = ks_target_corners(t->index, cs);
	else
		for (int i = 0; i < KS_NCORNERS; i++)
			cs[i] = i;
	for (int k = 0; k < n; k++) {
		enum ks_status st = cmpl_corner(&v->corner[cs[k]], &c[k], err);
		if (st) {
			ks_err_prefix(err, "%s: %s", a->cmd->name, ks_corner_label(cs[k]));
			return st;
		}
	}
	r = rec_obj(NULL, NULL);
	snprintf(force, sizeof force, "%g N at the contact point, inwards; body held", CMPL_FORCE);
	rec_label(rec_str(r, "side_force", force), "side force");
	co = rec_label(rec_obj(r, "corners"), "per kN");
	for (int k = 0; k < n; k++) {
		struct rec *o = rec_obj(co, ks_corner_names[cs[k]]);
		rec_label(rec_num(o, "toe_deg_per_kN", c[k].toe_deg_per_kN, "deg/kN"), "toe (+ in)");
		rec_label(rec_num(o, "camber_deg_per_kN", c[k].camber_deg_per_kN, "deg/kN"), "camber (+ out)");
		rec_label(rec_num(o, "lateral_mm_per_kN", c[k].lateral_mm_per_kN, "mm/kN"), "lateral (+ in)");
	}
	snprintf(force, sizeof force, "%g N rearward (braking) at the contact point P, and at the wheel centre W",
		CMPL_FORCE);
	rec_label(rec_str(r, "longitudinal_force", force), "longitudinal force");
	snprintf(force, sizeof force, "%g N m about the vertical, turning the wheel's front outboard", CMPL_MOMENT / 1000);
	rec_label(rec_str(r, "aligning_moment", force), "aligning moment");
	rec_label(rec_str(r, "signs", "toe + in, camber + top outboard, lateral + towards the centreline, "
		"longitudinal + rearward (with the force), the contact point's motion in vehicle axes (X forward, Y left, "
		"Z up)"), "signs");
	for (size_t m = 0; m < sizeof more / sizeof more[0]; m++) {
		co = rec_label(rec_obj(r, more[m].key), more[m].label);
		for (int k = 0; k < n; k++)
			compliance_load(co, cs[k], &c[k].load[more[m].load], more[m].per);
	}
	*out = r;
	return KS_OK;
}
