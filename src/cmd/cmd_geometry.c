/* cmd_geometry.c - the wheel geometry commands: `geometry` (the wheel geometry of
 * the position at rest, man/guide/geometry.md), `travel` (its curves against wheel travel,
 * exact closure at every step), `steer` (a rack move of the live model, or
 * steering curves on a copy), and the charts `plot travel` and `plot
 * steer`, whose rows are those of travel and steer curve (the columns a
 * chart takes by the words of ks_travel_quantities / ks_steer_quantities).
 * Every table keeps within 80 columns (the table renderer sees to it). */
#include "anti.h"
#include "chart_record.h"
#include "ride.h"
#include "sbuf.h"
#include "range.h"
#include "rocker.h"
#include "steering.h"
#include "travel.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* a column of the rows: its key (with the unit, as in CSV), unit, label */
struct column {
	const char *key, *unit, *label;
};

static const struct column travel_cols[TQ_N] = {
	[TQ_CAMBER] = { "camber_deg", "deg", "camber" },
	[TQ_TOE] = { "toe_deg", "deg", "toe (+ in)" },
	[TQ_CASTER] = { "caster_deg", "deg", "caster" },
	[TQ_KPI] = { "kpi_deg", "deg", "kingpin inclination" },
	[TQ_SCRUB] = { "scrub_mm", "mm", "scrub radius" },
	[TQ_TRAIL] = { "trail_mm", "mm", "mechanical trail" },
	[TQ_KINGPIN_OFFSET] = { "kingpin_offset_mm", "mm", "kingpin offset at W" },
	[TQ_CAMBER_GAIN] = { "camber_gain_deg_per_mm", "deg/mm", "camber gain" },
	[TQ_BUMP_STEER] = { "bump_steer_deg_per_mm", "deg/mm", "bump steer (+ in)" },
	[TQ_MOTION_RATIO] = { "motion_ratio", NULL, "motion ratio" },
	[TQ_K] = { "K_N_per_mm", "N/mm", "K  virtual spring" },
	[TQ_ROLL_CENTRE] = { "roll_centre_height_mm", "mm", "roll centre height" },
	[TQ_RC_LATERAL] = { "roll_centre_lateral_mm", "mm", "roll centre off centre (+ left)" },
	[TQ_TRACK_CHANGE] = { "track_change_mm", "mm", "track change" },
	[TQ_OTHER_TRAVEL] = { "other_travel_mm", "mm", "other wheel's travel" },
	[TQ_OTHER_CAMBER] = { "other_camber_deg", "deg", "other wheel's camber" },
	[TQ_OTHER_TOE] = { "other_toe_deg", "deg", "other wheel's toe" },
	[TQ_BODY_ROLL] = { "body_roll_deg", "deg", "body roll to the ground" },
	[TQ_RC_BODY] = { "roll_centre_body_mm", "mm", "roll centre above the design ground (body frame)" },
	[TQ_SV_SLOPE_P] = { "side_view_slope_P", NULL, "side-view slope at P (+ forward in bump)" },
	[TQ_SV_SLOPE_W] = { "side_view_slope_W", NULL, "side-view slope at W (+ forward in bump)" },
	[TQ_ROLL_CAMBER] = { "roll_camber_deg_per_deg", "deg/deg", "roll camber (+ top out)" },
	[TQ_ROLL_STEER] = { "roll_steer_deg_per_deg", "deg/deg", "roll steer (+ toe-in)" },
	[TQ_WHEELBASE_CHANGE] = { "wheelbase_change_mm_per_mm", "mm/mm", "wheelbase change (+ longer in bump)" },
	[TQ_ANTI_BRAKING] = { "anti_braking_pct", "%", "anti, braking: dive (front), lift (rear)" },
	[TQ_ANTI_TRACTION] = { "anti_traction_pct", "%", "anti, traction: lift (front), squat (rear)" },
	[TQ_ROCKER_RATE] = { "rocker_deg_per_mm", "deg/mm", "rocker rate" },
	[TQ_ROCKER_ANGLE] = { "rocker_angle_deg", "deg", "rocker angle" },
	[TQ_SPRING_LENGTH] = { "spring_length_mm", "mm", "spring length" },
};

static const struct column steer_cols[SQ_N] = {
	[SQ_ANGLE_LEFT] = { "angle_left_deg", "deg", "steer angle left" },
	[SQ_ANGLE_RIGHT] = { "angle_right_deg", "deg", "steer angle right" },
	[SQ_INNER] = { "inner_deg", "deg", "inner wheel's angle" },
	[SQ_OUTER] = { "outer_deg", "deg", "outer wheel's angle" },
	[SQ_ACKERMANN] = { "ackermann_pct", "%", "Ackermann" },
	[SQ_RATIO] = { "steer_ratio_deg_per_mm", "deg/mm", "steer ratio (mean)" },
	[SQ_RATIO_LEFT] = { "ratio_left_deg_per_mm", "deg/mm", "steer ratio left" },
	[SQ_RATIO_RIGHT] = { "ratio_right_deg_per_mm", "deg/mm", "steer ratio right" },
	[SQ_CAMBER_LEFT] = { "camber_left_deg", "deg", "camber left" },
	[SQ_CAMBER_RIGHT] = { "camber_right_deg", "deg", "camber right" },
	[SQ_CASTER_LEFT] = { "caster_left_deg", "deg", "caster left" },
	[SQ_CASTER_RIGHT] = { "caster_right_deg", "deg", "caster right" },
	[SQ_JACKING_LEFT] = { "jacking_left_mm", "mm", "wheel travel left" },
	[SQ_JACKING_RIGHT] = { "jacking_right_mm", "mm", "wheel travel right" },
	[SQ_ROLL_CENTRE] = { "roll_centre_height_mm", "mm", "roll centre height" },
};

/* what a chart draws without QUANTITY words: the K&C sheets */
static const int travel_default[] = { TQ_CAMBER, TQ_TOE, TQ_ROLL_CENTRE };
static const int steer_default[] = { SQ_ANGLE_LEFT, SQ_ANGLE_RIGHT, SQ_ACKERMANN };

static double travel_value(int q, const struct travel_row *r, int side)
{
	const struct geo_corner *c = &r->c[side], *o = &r->c[!side];
	vec3 rc;
	switch ((enum travel_quantity)q) {
	case TQ_CAMBER: return c->camber * DEG;
	case TQ_TOE: return c->toe * DEG;
	case TQ_CASTER: return c->caster * DEG;
	case TQ_KPI: return c->kpi * DEG;
	case TQ_SCRUB: return c->scrub;
	case TQ_TRAIL: return c->trail;
	case TQ_KINGPIN_OFFSET: return c->kingpin_offset;
	case TQ_CAMBER_GAIN: return c->camber_gain * DEG;
	case TQ_BUMP_STEER: return c->bump_steer * DEG;
	case TQ_MOTION_RATIO: return c->motion_ratio;
	case TQ_K: return c->K;
	case TQ_ROLL_CENTRE: return r->axle.rc_height;
	case TQ_RC_LATERAL: return r->axle.rc_lateral;
	case TQ_TRACK_CHANGE: return r->axle.track_change;
	case TQ_OTHER_TRAVEL: return r->side_travel[!side];
	case TQ_OTHER_CAMBER: return o->camber * DEG;
	case TQ_OTHER_TOE: return o->toe * DEG;
	case TQ_BODY_ROLL: return r->roll * DEG;
	case TQ_RC_BODY: /* the row's roll centre (ground frame) in the body's frame */
		pose_invert_apply(&r->body, r->axle.rc, rc);
		return rc[2];
	case TQ_SV_SLOPE_P: return c->sv_slope_P;
	case TQ_SV_SLOPE_W: return c->sv_slope_W;
	case TQ_ROLL_CAMBER: return r->axle.roll_camber[side];
	case TQ_ROLL_STEER: return r->axle.roll_steer[side];
	case TQ_WHEELBASE_CHANGE: return r->axle.wheelbase_rate[side];
	/* (NAN: the table shows -, the JSON null, the CSV an empty field) */
	case TQ_ANTI_BRAKING: return r->anti_ok ? r->anti.braking_pct : NAN;
	case TQ_ANTI_TRACTION: return r->anti_ok && r->anti.drive_share > 0 ? r->anti.traction_pct : NAN;
	case TQ_ROCKER_RATE: return c->rocker ? c->rocker_rate * DEG : NAN;
	case TQ_ROCKER_ANGLE: return c->rocker ? c->rocker_angle * DEG : NAN;
	case TQ_SPRING_LENGTH: return c->spring_length;
	case TQ_N: break;
	}
	return 0;
}

/* a steer figure; NAN for the Ackermann straight ahead, where it is not
 * defined (the table shows -, the JSON null, the CSV an empty field) */
static double steer_value(int q, const struct steer_row *r)
{
	switch ((enum steer_quantity)q) {
	case SQ_ANGLE_LEFT: return r->angle[0] * DEG;
	case SQ_ANGLE_RIGHT: return r->angle[1] * DEG;
	case SQ_INNER: return r->inner * DEG;
	case SQ_OUTER: return r->outer * DEG;
	case SQ_ACKERMANN: return r->ackermann_defined ? r->ackermann : NAN;
	case SQ_RATIO: return r->ratio_mean * DEG;
	case SQ_RATIO_LEFT: return r->ratio[0] * DEG;
	case SQ_RATIO_RIGHT: return r->ratio[1] * DEG;
	case SQ_CAMBER_LEFT: return r->c[0].camber * DEG;
	case SQ_CAMBER_RIGHT: return r->c[1].camber * DEG;
	case SQ_CASTER_LEFT: return r->c[0].caster * DEG;
	case SQ_CASTER_RIGHT: return r->c[1].caster * DEG;
	case SQ_JACKING_LEFT: return r->c[0].wheel_travel;
	case SQ_JACKING_RIGHT: return r->c[1].wheel_travel;
	case SQ_ROLL_CENTRE: return r->axle.rc_height;
	case SQ_N: break;
	}
	return 0;
}

static struct rec *column_num(struct rec *o, const struct column *c, double v)
{
	return chart_num(o, c->key, v, c->unit, c->label);
}

/* ---- geometry -------------------------------------------------------------------- */

#define SIGNS "ISO 8855 axes (X forward, Y left, Z up), mm and deg; camber + top of the wheel outboard, " \
	"toe + toe-in, caster + top of the kingpin rearward, KPI + top inboard, scrub + the kingpin meets the " \
	"ground inboard of the contact point P, trail + ahead of P, kingpin offset + inboard of the wheel " \
	"centre W; rates per mm of wheel travel (+ bump), the body held"
#define SIGNS_KC "side-view slope tan(theta) = v_x / v_z of the carrier's point at P or W as the wheel rises (+ it " \
	"moves forward); anti-dive (front) and anti-lift (rear) under braking, anti-lift (front) and anti-squat " \
	"(rear) under traction: the % of the pitch's load transfer the linkage holds off (100 keeps the body level " \
	"there, + resists the pitch), L the design wheelbase, h the CG's height; a wheel's roll camber (+ top " \
	"outboard) and roll steer (+ toe-in) relative to the ground per deg of body roll towards it (its side down, " \
	"opposite wheel travel), an axle's roll steer + its wheels steer to the left per deg of roll + left side " \
	"up (into the turn that rolls it); wheelbase change + longer as the wheel rises; with gravity the " \
	"springs' static forces F0 (compression +) add F0 d(ratio)/dz to the wheel rate K; ride rate the wheel " \
	"rate in series with the tyre"

/* "FL, FR" of the corners whose text is the same as corner i's, once (at
 * the first of them); 0 when an earlier one has it */
static int same_corners(char text[KS_NCORNERS][400], const int *cs, int n, int i, char *buf, size_t size)
{
	size_t len = 0;
	for (int j = 0; j < i; j++)
		if (!strcmp(text[cs[j]], text[cs[i]]))
			return 0;
	buf[0] = 0;
	for (int j = i; j < n; j++)
		if (!strcmp(text[cs[j]], text[cs[i]]))
			len += (size_t)snprintf(buf + len, len < size ? size - len : 0, "%s%s", len ? ", " : "",
				ks_corner_names[cs[j]]);
	return 1;
}

/* notes.defaults and notes.virtual_kingpin of the corners cs[0..n-1] */
static void geometry_notes(struct rec *r, const struct vehicle *v, const struct geo_vehicle *g, const int *cs, int n)
{
	char dflt[KS_NCORNERS][400], kp[KS_NCORNERS][400], which[40];
	struct sbuf d = { 0 }, k = { 0 };
	struct rec *notes;
	for (int j = 0; j < n; j++) {
		int i = cs[j];
		const struct corner *c = &v->corner[i];
		const struct susp_layout *L = susp_layout(c->kind);
		const struct geo_corner *gc = &g->c[i];
		dflt[i][0] = kp[i][0] = 0;
		if (!gc->W_given || !gc->S_given) {
			char w[160] = "";
			if (!gc->W_given)
				snprintf(w, sizeof w, "no wheel_center: the wheel centre W is the contact point raised by the "
					"tyre radius (%g mm, %s)", gc->tyre_radius, c->tyre_radius > 0 ? "the corner's tyre_radius" :
					v->tyre_radius > 0 ? "the vehicle's tyre_radius" : "the default: no tyre_radius given");
			snprintf(dflt[i], sizeof dflt[i], "%s%s%s", w, *w && !gc->S_given ? "; " : "",
				!gc->S_given ? "no spindle: the spin axis is along Y" : "");
		}
		if (gc->kingpin == GEO_KINGPIN_INSTANT) {
			const struct susp_chain *ch = &L->chain[L->tie_rod];
			snprintf(kp[i], sizeof kp[i], "a %s without ball joints: the kingpin is the carrier's instant axis "
				"when the body joint %s of the toe link %s-%s moves along Y with the wheel centre's height "
				"held (Adams/Car's instant-axis steer axis); the carrier also slides along it (kingpin "
				"pitch)", L->title, L->pt[ch->b], L->pt[ch->a], L->pt[ch->b]);
		} else if (gc->kingpin == GEO_KINGPIN_NONE) {
			snprintf(kp[i], sizeof kp[i], "a %s has no tie rod and no kingpin, so caster, KPI, scrub "
				"radius, trail and the kingpin offset are null", L->title);
		}
	}
	for (int j = 0; j < n; j++) {
		if (dflt[cs[j]][0] && same_corners(dflt, cs, n, j, which, sizeof which))
			sb_printf(&d, "%s%s: %s", d.len ? "; " : "", which, dflt[cs[j]]);
		if (kp[cs[j]][0] && same_corners(kp, cs, n, j, which, sizeof which))
			sb_printf(&k, "%s%s: %s", k.len ? "; " : "", which, kp[cs[j]]);
	}
	{
		char *dt = sb_take(&d), *kt = sb_take(&k);
		if (*dt || *kt) {
			notes = rec_label(rec_obj(r, "notes"), "notes");
			if (*dt)
				rec_label(rec_str(notes, "defaults", dt), "wheel defaults");
			if (*kt)
				rec_label(rec_str(notes, "virtual_kingpin", kt), "virtual kingpin");
		}
		free(dt);
		free(kt);
	}
}

static struct rec *maybe_num(struct rec *o, const char *key, int have, double v, const char *unit)
{
	return have ? rec_num(o, key, v, unit) : rec_null(o, key);
}

/* the K&C sheet's figures of a corner beyond its wheel geometry: its
 * side-view slopes, roll camber and steer, wheelbase change, ride (rd:
 * NULL when the ride figures are not available) */
static void kc_corner(struct rec *o, int i, const struct geo_corner *g, const struct geo_axle *ax,
		const struct ride *rd)
{
	int side = ks_is_right(i);
	rec_label(rec_num(o, "side_view_slope_P", g->sv_slope_P, NULL), "side-view slope at P (+ forward in bump)");
	rec_label(rec_num(o, "side_view_slope_W", g->sv_slope_W, NULL), "side-view slope at W (+ forward in bump)");
	rec_label(rec_num(o, "wheelbase_change_mm_per_mm", ax->wheelbase_rate[side], "mm/mm"),
		"wheelbase change (+ longer in bump)");
	rec_label(rec_num(o, "roll_camber_deg_per_deg", ax->roll_camber[side], "deg/deg"), "roll camber (+ top out)");
	rec_label(rec_num(o, "roll_steer_deg_per_deg", ax->roll_steer[side], "deg/deg"), "roll steer (+ toe-in)");
	if (!rd)
		return;
	if (rd->gravity) { /* (without the weight there is no preload: no keys) */
		rec_label(rec_num(o, "static_spring_N", rd->c[i].static_force, "N"), "spring's static force F0");
		rec_label(rec_num(o, "preload_rate_N_per_mm", rd->c[i].preload_rate, "N/mm"), "preload's share F0 dratio/dz");
	}
	rec_label(rec_num(o, "wheel_rate_N_per_mm", rd->c[i].wheel_rate, "N/mm"), "wheel rate (K + preload's)");
	rec_label(rec_num(o, "ride_rate_N_per_mm", rd->c[i].ride_rate, "N/mm"), "ride rate (with the tyre)");
	rec_label(rec_num(o, "sprung_mass_kg", rd->c[i].sprung_mass, "kg"), "sprung mass (static load / g)");
	rec_label(rec_num(o, "ride_frequency_Hz", rd->c[i].frequency, "Hz"), "ride frequency");
}

/* corner i's wheel geometry, its object of parent (returned) */
static struct rec *geometry_corner(struct rec *parent, const struct vehicle *v, int i, const struct geo_corner *g)
{
	const struct corner *c = &v->corner[i];
	const struct susp_layout *L = susp_layout(c->kind);
	int kp = g->kingpin != GEO_KINGPIN_NONE;
	struct rec *o = rec_obj(parent, ks_corner_names[i]);
	char axis[40];
	const struct { int q; double v; } alignment[] = {
		{ TQ_CAMBER, g->camber * DEG }, { TQ_TOE, g->toe * DEG }, { TQ_CASTER, g->caster * DEG },
		{ TQ_KPI, g->kpi * DEG }, { TQ_SCRUB, g->scrub }, { TQ_TRAIL, g->trail },
		{ TQ_KINGPIN_OFFSET, g->kingpin_offset }, { TQ_CAMBER_GAIN, g->camber_gain * DEG },
		{ TQ_BUMP_STEER, g->bump_steer * DEG }, { TQ_MOTION_RATIO, g->motion_ratio }, { TQ_K, g->K },
	};
	for (size_t k = 0; k < sizeof alignment / sizeof alignment[0]; k++) {
		const struct column *col = &travel_cols[alignment[k].q];
		int kingpin_figure = alignment[k].q >= TQ_CASTER && alignment[k].q <= TQ_KINGPIN_OFFSET;
		rec_label(maybe_num(o, col->key, kp || !kingpin_figure, alignment[k].v, col->unit), col->label);
	}
	rec_label(rec_str(o, "spring_on", c->rocker.on ? "rocker" : susp_spring_mounts[c->spring_on]),
		c->rocker.on ? "spring acts through" : "strut's lower joint on");
	if (c->rocker.on) {
		rec_label(rec_str(o, "rocker_rod_on", rocker_members[c->rocker.rod_on]), "rocker's rod on");
		rec_label(rec_num(o, "rocker_deg_per_mm", g->rocker_rate * DEG, "deg/mm"), travel_cols[TQ_ROCKER_RATE].label);
		rec_label(rec_num(o, "rocker_angle_deg", g->rocker_angle * DEG, "deg"), travel_cols[TQ_ROCKER_ANGLE].label);
		rec_label(rec_num(o, "spring_length_mm", g->spring_length, "mm"), "spring length");
	}
	rec_label(rec_num(o, "wheel_travel_mm", g->wheel_travel, "mm"), "wheel travel at rest");
	rec_label(rec_num(o, "track_rate", g->track_rate, "mm/mm"), "track rate (+ P outboard)");
	rec_label(rec_vec(o, "wheel_center", g->W, 3, "mm"), "wheel centre W");
	rec_label(rec_vec(o, "spin_axis", g->a, 3, NULL), "spin axis a (outboard)");
	rec_label(rec_vec(o, "contact_point", g->P, 3, "mm"), "contact point P");
	rec_label(rec_num(o, "tyre_radius_mm", g->tyre_radius, "mm"), "tyre radius");
	rec_label(rec_bool(o, "wheel_center_given", g->W_given), "wheel_center given");
	rec_label(rec_bool(o, "spindle_given", g->S_given), "spindle given");
	if (g->kingpin == GEO_KINGPIN_JOINTS)
		snprintf(axis, sizeof axis, "%s-%s", L->pt[L->kingpin[0]], L->pt[L->kingpin[1]]);
	else if (g->kingpin == GEO_KINGPIN_NONE)
		snprintf(axis, sizeof axis, "not steered");
	else
		snprintf(axis, sizeof axis, "%s", geo_kingpin_names[g->kingpin]);
	rec_label(rec_str(o, "kingpin", axis), "kingpin axis");
	if (kp) {
		rec_label(rec_vec(o, "kingpin_direction", g->k, 3, NULL), "kingpin direction (up)");
		rec_label(rec_vec(o, "kingpin_ground", g->G, 3, "mm"), "kingpin at the ground G");
		rec_label(rec_num(o, "kingpin_pitch_mm_per_rad", g->k_pitch, "mm/rad"), "kingpin pitch");
	} else {
		rec_null(o, "kingpin_direction");
		rec_null(o, "kingpin_ground");
		rec_null(o, "kingpin_pitch_mm_per_rad");
	}
	if (g->fv_finite)
		rec_label(rec_vec(o, "front_view_ic", g->fv_ic, 3, "mm"), "front-view instant centre");
	else
		rec_label(rec_null(o, "front_view_ic"), "front-view IC (at infinity)");
	rec_label(maybe_num(o, "fvsa_mm", g->fv_finite, g->fvsa, "mm"), "front-view swing arm");
	if (g->sv_finite)
		rec_label(rec_vec(o, "side_view_ic", g->sv_ic, 3, "mm"), "side-view instant centre");
	else
		rec_label(rec_null(o, "side_view_ic"), "side-view IC (at infinity)");
	rec_label(maybe_num(o, "svsa_mm", g->sv_finite, g->svsa, "mm"), "side-view swing arm");
	return o;
}

/* an axle's anti-features (an: NULL when not available) */
static void anti_axle_rec(struct rec *o, int axle, const struct anti *an)
{
	/* (one label for both axles' columns) */
	const char *braking = "anti, braking: dive (front), lift (rear)", *traction = "anti, traction: lift (front), squat (rear)";
	const struct anti_axle *x = an ? &an->axle[axle] : NULL;
	if (!x) {
		rec_label(rec_null(o, "anti_braking_pct"), braking);
		rec_label(rec_null(o, "anti_traction_pct"), traction);
		return;
	}
	rec_label(rec_num(o, "anti_braking_pct", x->braking_pct, "%"), braking);
	rec_label(rec_num(o, "brake_share", x->brake_share, NULL), "share of the braking");
	if (x->drive_share > 0) {
		rec_label(rec_num(o, "anti_traction_pct", x->traction_pct, "%"), traction);
		rec_label(rec_num(o, "drive_share", x->drive_share, NULL), "share of the traction (at W)");
	} else {
		rec_label(rec_null_words(o, "anti_traction_pct", "not driven", "%"), traction);
		rec_label(rec_num(o, "drive_share", 0, NULL), "share of the traction (at W)");
	}
}

static void geometry_axle(struct rec *parent, const struct vehicle *v, int axle, const struct geo_axle *g,
		const struct anti *an)
{
	struct rec *o = rec_obj(parent, ks_axle_names[axle]);
	rec_label(rec_num(o, "roll_centre_height_mm", g->rc_height, "mm"), "roll centre height");
	rec_label(rec_vec(o, "roll_centre", g->rc, 3, "mm"), "roll centre");
	rec_label(rec_num(o, "roll_centre_lateral_mm", g->rc_lateral, "mm"), "roll centre off centre");
	rec_label(rec_num(o, "roll_centre_migration_mm_per_mm", g->rc_migration, "mm/mm"), "roll centre migration");
	rec_label(rec_num(o, "track_mm", g->track, "mm"), "track");
	rec_label(rec_num(o, "track_change_mm", g->track_change, "mm"), "track change");
	rec_label(rec_num(o, "rack_mm", v->corner[ks_corner_at(axle, 0)].rack, "mm"), "rack travel (+ left)");
	rec_label(rec_num(o, "roll_steer_deg_per_deg", g->roll_steer_axle, "deg/deg"), "roll steer (+ steer left)");
	anti_axle_rec(o, axle, an);
}

/* the vehicle's part of the K&C sheet: what the anti-features take (L, h,
 * the load setup) and the body's ride rates; a note for what is missing */
static void geometry_vehicle_kc(struct rec *r, const struct vehicle *v, const struct anti *an, const struct ride *rd,
		const char *anti_why, const char *ride_why)
{
	struct rec *o = rec_label(rec_obj(r, "load_setup"), "braking and traction (anti-features)");
	char drive[64];
	if (an) {
		rec_label(rec_num(o, "wheelbase_mm", an->wheelbase, "mm"), "wheelbase L (design)");
		rec_label(rec_num(o, "cg_height_mm", an->cg_height, "mm"), "CG height h");
	} else {
		rec_label(rec_str(o, "note", anti_why), "not available");
	}
	rec_label(rec_num(o, "brake_bias", veh_brake_bias(v), NULL), "brake bias p (front share)");
	snprintf(drive, sizeof drive, "%s", ks_drive_names[v->drive.drive]);
	rec_label(rec_str(o, "drive", drive), "driven axle");
	rec_label(rec_num(o, "drive_front", veh_drive_front(v), NULL), "front share of the traction");
	for (int a = 0; a < KS_NAXLES; a++) {
		char key[24], label[32];
		snprintf(key, sizeof key, "brakes_%s", ks_axle_names[a]);
		snprintf(label, sizeof label, "%s brakes", ks_axle_names[a]);
		rec_label(rec_str(o, key, ks_brakes_names[v->drive.brakes[a]]), label);
	}
	o = rec_label(rec_obj(r, "ride"), "the body on its four ride rates");
	if (!rd) {
		rec_label(rec_str(o, "note", ride_why), "not available");
		return;
	}
	rec_label(rec_num(o, "heave_rate_N_per_mm", rd->heave_rate, "N/mm"), "heave rate");
	rec_label(rec_num(o, "pitch_rate_Nm_per_deg", rd->pitch_rate, "N m/deg"), "pitch rate about the CG");
}

/* "design position", or "steered: front rack +10 mm" */
static void position_text(const struct vehicle *v, char *buf, size_t n)
{
	size_t len = 0;
	for (int a = 0; a < KS_NAXLES; a++) {
		double rack = v->corner[ks_corner_at(a, 0)].rack;
		if (rack != 0)
			len += (size_t)snprintf(buf + len, len < n ? n - len : 0, "%s %s rack %+g mm", len ? "," : "steered:",
				ks_axle_names[a], rack);
	}
	if (!len)
		snprintf(buf, n, "design position");
}

enum ks_status cmd_geometry(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const struct garg *t = args_get(a, A_TARGET);
	enum ks_status st = rec_geometry(&s->model.veh, t ? t->index : -1, out, err);
	if (st)
		ks_err_prefix(err, "%s", a->cmd->name);
	return st;
}

enum ks_status rec_geometry(const struct vehicle *v, int target, struct rec **out, struct ks_err *err)
{
	int cs[KS_NCORNERS], n = KS_NCORNERS;
	struct geo_vehicle g;
	struct anti an;
	struct ride rd;
	struct ks_err anti_why, ride_why;
	int have_anti, have_ride;
	struct rec *r, *cr, *ar;
	char pos[160];
	enum ks_status st;

	if ((st = geo_vehicle_rest(v, &g, err)))
		return st;
	have_anti = anti_vehicle(v, &g, &an, &anti_why) == KS_OK;
	have_ride = ride_vehicle(v, &g, &rd, &ride_why) == KS_OK;
	if (target >= 0)
		n = ks_target_corners(target, cs);
	else
		for (int i = 0; i < KS_NCORNERS; i++)
			cs[i] = i;
	position_text(v, pos, sizeof pos);
	r = rec_obj(NULL, NULL);
	rec_label(rec_str(r, "vehicle", v->name), "vehicle");
	rec_label(rec_str(r, "position", pos), "position");
	rec_label(rec_str(r, "signs", SIGNS), "signs");
	cr = rec_label(rec_obj(r, "corners"), "corners");
	for (int j = 0; j < n; j++) {
		struct rec *o = geometry_corner(cr, v, cs[j], &g.c[cs[j]]);
		kc_corner(o, cs[j], &g.c[cs[j]], &g.axle[ks_axle_of(cs[j])], have_ride ? &rd : NULL);
	}
	ar = rec_label(rec_obj(r, "axles"), "axles");
	for (int axle = 0; axle < KS_NAXLES; axle++)
		if (n == KS_NCORNERS || ks_axle_of(cs[0]) == axle)
			geometry_axle(ar, v, axle, &g.axle[axle], have_anti ? &an : NULL);
	rec_label(rec_str(r, "signs_kc", SIGNS_KC), "signs (K&C sheet)");
	if (n == KS_NCORNERS) {
		struct rec *ax = rec_label(rec_obj(r, "roll_axis"), "roll axis (through the roll centres)");
		rec_label(rec_vec(ax, "point", g.roll_axis_point, 3, "mm"), "point (front roll centre)");
		rec_label(rec_vec(ax, "direction", g.roll_axis_dir, 3, NULL), "direction (rear to front)");
		rec_label(rec_num(ax, "inclination_deg", g.roll_axis_incl * DEG, "deg"), "inclination (+ front up)");
		rec_label(rec_num(ax, "height_at_cg_mm", g.roll_axis_height_cg, "mm"), "height at the CG's x");
		geometry_vehicle_kc(r, v, have_anti ? &an : NULL, have_ride ? &rd : NULL, anti_why.msg, ride_why.msg);
	}
	geometry_notes(r, v, &g, cs, n);
	*out = r;
	return KS_OK;
}

/* ---- rows of travel and steer curves ----------------------------------------------- */

struct rows_ctx {
	struct session *s;
	struct rec *rows;
	const int *q;    /* the columns */
	int nq;
	int side;        /* travel: the lead corner's side */
	int n;           /* values in all */
	const char *what;
};

static int progress(struct rows_ctx *c, double x)
{
	char what[64];
	snprintf(what, sizeof what, "%s at %g mm", c->what, x);
	return session_poll(c->s, NULL, (double)c->rows->n / c->n, what);
}

static int travel_emit(void *ctx, const struct travel_row *row)
{
	struct rows_ctx *c = ctx;
	struct rec *o = rec_obj(c->rows, NULL);
	chart_num(o, "travel_mm", row->travel, "mm", "wheel travel");
	for (int k = 0; k < c->nq; k++) {
		const struct column *col = &travel_cols[c->q[k]];
		/* a corner that is not steered has no kingpin: its figures are null */
		if (row->c[c->side].kingpin == GEO_KINGPIN_NONE && c->q[k] >= TQ_CASTER && c->q[k] <= TQ_KINGPIN_OFFSET)
			rec_label(rec_null(o, col->key), col->label);
		else
			column_num(o, col, travel_value(c->q[k], row, c->side));
	}
	return progress(c, row->travel);
}

static int steer_emit(void *ctx, const struct steer_row *row)
{
	struct rows_ctx *c = ctx;
	struct rec *o = rec_obj(c->rows, NULL);
	chart_num(o, "rack_mm", row->rack, "mm", "rack travel");
	for (int k = 0; k < c->nq; k++)
		column_num(o, &steer_cols[c->q[k]], steer_value(c->q[k], row));
	return progress(c, row->rack);
}

/* the values FROM, FROM + STEP, ... TO of the words (heap) */
static enum ks_status range_of(const struct cmd_args *a, double **x, int *n, struct ks_err *err)
{
	double from = args_num(a, A_FROM, 0), to = args_num(a, A_TO, 0), step = args_num(a, A_STEP, 0);
	enum ks_status st = range_steps(from, to, step, n, err);
	if (st)
		return st;
	if (!(*x = malloc((size_t)*n * sizeof **x)))
		return ks_fail(err, KS_ENOMEM, "out of memory");
	for (int i = 0; i < *n; i++)
		(*x)[i] = range_value(from, step, i);
	return KS_OK;
}

/* The end of a sweep of rows: the record with what ended them, fitted; or
 * the failure (the record dropped), named by the command and form ("export
 * travel: ..."; the core's message speaks of the model only). */
static enum ks_status rows_done(struct session *s, const struct cmd_args *a, enum ks_status st, double *x,
		struct rec *r, const struct geo_sweep *sw, struct rec **out, struct ks_err *err)
{
	session_progress(s, 1.0, NULL);
	free(x);
	if (st) {
		rec_free(r);
		return gram_named(a, st, err);
	}
	rec_label(rec_int(r, "nrows", sw->nrows), "rows");
	rec_label(rec_bool(r, "stopped", sw->stopped), "stopped before TO");
	if (sw->stopped) {
		rec_label(rec_num(r, "stopped_at_mm", sw->stop_at, "mm"), "stopped at");
		rec_label(rec_str(r, "note", sw->note), "note");
	}
	*out = r;
	return KS_OK;
}

/* The chart record of travel TARGET FROM TO STEP [mode=...] with the
 * columns q[0..nq-1]. */
static enum ks_status travel_rows(struct session *s, const struct cmd_args *a, const int *q, int nq,
		struct rec **out, struct ks_err *err)
{
	const struct garg *t = args_get(a, A_TARGET);
	int lead = ks_target_corner(t->index), axle = ks_axle_of(lead), n;
	enum travel_mode mode = (enum travel_mode)args_index(a, A_MODE, TRAVEL_BUMP);
	struct rows_ctx ctx = { s, NULL, q, nq, ks_is_right(lead), 0, a->cmd->name };
	struct geo_sweep sw;
	char title[160], xlabel[96];
	double *x;
	struct rec *r;
	enum ks_status st;

	if ((st = range_of(a, &x, &n, err)))
		return gram_named(a, st, err);
	ctx.n = n;
	snprintf(title, sizeof title, "%s: wheel travel of the %s axle, %s (%s leads)", s->model.veh.name,
		ks_axle_names[axle], travel_mode_names[mode], ks_corner_names[lead]);
	snprintf(xlabel, sizeof xlabel, "%s wheel travel (mm, + bump)", ks_corner_names[lead]);
	r = chart_record(ks_chart_names[CH_TRAVEL], title, "travel_mm", xlabel);
	rec_label(rec_str(r, "corner", ks_corner_names[lead]), "lead corner");
	rec_label(rec_str(r, "axle", ks_axle_names[axle]), "axle");
	rec_label(rec_str(r, "mode", travel_mode_names[mode]), "mode");
	ctx.rows = rec_label(rec_arr(r, "rows"), "data");
	st = travel_sweep(&s->model.veh, lead, mode, n, x, travel_emit, &ctx, &sw, err);
	return rows_done(s, a, st, x, r, &sw, out, err);
}

/* The chart record of steer curve FROM TO STEP [axle=...] with the
 * columns q[0..nq-1]. */
static enum ks_status steer_rows(struct session *s, const struct cmd_args *a, const int *q, int nq,
		struct rec **out, struct ks_err *err)
{
	int axle = args_index(a, A_AXLE, KS_FRONT), n;
	struct rows_ctx ctx = { s, NULL, q, nq, 0, 0, a->cmd->name };
	struct geo_sweep sw;
	char title[160];
	double *x;
	struct rec *r;
	enum ks_status st;

	if ((st = range_of(a, &x, &n, err)))
		return gram_named(a, st, err);
	ctx.n = n;
	snprintf(title, sizeof title, "%s: steering of the %s axle against rack travel", s->model.veh.name,
		ks_axle_names[axle]);
	r = chart_record(ks_chart_names[CH_STEER], title, "rack_mm", "rack travel (mm, + left)");
	rec_label(rec_str(r, "axle", ks_axle_names[axle]), "axle");
	ctx.rows = rec_label(rec_arr(r, "rows"), "data");
	st = steer_sweep(&s->model.veh, axle, n, x, steer_emit, &ctx, &sw, err);
	return rows_done(s, a, st, x, r, &sw, out, err);
}

enum ks_status cmd_travel(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	/* every column; the rocker's only for an axle with rockers */
	int q[TQ_N], n = 0, axle = ks_axle_of(ks_target_corner(args_get(a, A_TARGET)->index));
	int rockers = s->model.veh.corner[ks_corner_at(axle, 0)].rocker.on ||
		      s->model.veh.corner[ks_corner_at(axle, 1)].rocker.on;
	for (int k = 0; k < TQ_N; k++)
		if (rockers || (k != TQ_ROCKER_RATE && k != TQ_ROCKER_ANGLE && k != TQ_SPRING_LENGTH))
			q[n++] = k;
	return travel_rows(s, a, q, n, out, err);
}

/* the columns a chart's QUANTITY words name, else its default */
static int chart_columns(const struct cmd_args *a, const int *dflt, int ndflt, int *q, int max)
{
	int n = args_indices(a, A_QUANTITY, q, max);
	if (n)
		return n;
	memcpy(q, dflt, (size_t)ndflt * sizeof *q);
	return ndflt;
}

/* a chart's note when the rows stopped short */
static void stopped_note(const struct rec *chart, char *note, size_t n)
{
	if (rec_get(chart, "stopped") && rec_get(chart, "stopped")->ival)
		snprintf(note, n, "the rows stop at %g mm: beyond the linkage's reach", rec_get_num(chart, "stopped_at_mm", 0));
}

enum ks_status chart_travel(struct session *s, const struct cmd_args *a, struct rec **out, char *note, size_t n,
		struct ks_err *err)
{
	int q[TQ_N], nq = chart_columns(a, travel_default, 3, q, TQ_N);
	enum ks_status st = travel_rows(s, a, q, nq, out, err);
	if (!st)
		stopped_note(*out, note, n);
	return st;
}

enum ks_status chart_steer(struct session *s, const struct cmd_args *a, struct rec **out, char *note, size_t n,
		struct ks_err *err)
{
	int q[SQ_N], nq = chart_columns(a, steer_default, 3, q, SQ_N);
	enum ks_status st = steer_rows(s, a, q, nq, out, err);
	if (!st)
		stopped_note(*out, note, n);
	return st;
}

/* ---- steer RACK_MM ------------------------------------------------------------------ */

static enum ks_status steer_move(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const struct vehicle *v = &s->model.veh;
	int axle = args_index(a, A_AXLE, KS_FRONT);
	double delta = args_num(a, A_RACK, 0);
	struct vehicle *next = malloc(sizeof *next);
	struct steer_row row;
	char what[128];
	struct rec *r, *cr;
	enum ks_status st;

	if (!next)
		return ks_fail(err, KS_ENOMEM, "out of memory");
	snprintf(what, sizeof what, "%s %s %+g mm", a->cmd->name, ks_axle_names[axle], delta);
	if ((st = steer_set(v, axle, delta, next, err)) ||
	    (st = steer_at(next, axle, next->corner[ks_corner_at(axle, 0)].rack, &row, err)) ||
	    (delta != 0 && (st = session_commit(s, next, what, err)))) {
		free(next);
		ks_err_prefix(err, "%s", what);
		return st;
	}
	free(next);
	r = rec_obj(NULL, NULL);
	rec_label(rec_bool(r, "ok", 1), "ok");
	rec_label(rec_str(r, "changed", delta != 0 ? what : "nothing (a rack move of 0 mm)"), "changed");
	rec_label(rec_str(r, "axle", ks_axle_names[axle]), "axle");
	rec_label(rec_num(r, "move_mm", delta, "mm"), "rack moved by");
	rec_label(rec_num(r, "rack_mm", row.rack, "mm"), "rack travel now (+ left)");
	for (int k = 0; k < SQ_N; k++) {
		const struct column *c = &steer_cols[k];
		double x = steer_value(k, &row);
		if (k >= SQ_CAMBER_LEFT && k <= SQ_JACKING_RIGHT)
			continue; /* those are the corners' */
		rec_label(isfinite(x) ? rec_num(r, c->key, x, c->unit) : rec_null(r, c->key), c->label);
	}
	cr = rec_label(rec_obj(r, "corners"), "corners, steered");
	for (int side = 0; side < 2; side++) {
		const struct geo_corner *g = &row.c[side];
		struct rec *o = rec_obj(cr, ks_corner_names[ks_corner_at(axle, side)]);
		const struct { int q; double v; } fig[] = {
			{ TQ_TOE, g->toe * DEG }, { TQ_CAMBER, g->camber * DEG }, { TQ_CASTER, g->caster * DEG },
			{ TQ_KPI, g->kpi * DEG }, { TQ_SCRUB, g->scrub }, { TQ_TRAIL, g->trail },
		};
		for (size_t k = 0; k < sizeof fig / sizeof fig[0]; k++)
			column_num(o, &travel_cols[fig[k].q], fig[k].v);
		rec_label(rec_num(o, "wheel_travel_mm", g->wheel_travel, "mm"), "wheel travel (jacking)");
	}
	*out = r;
	return KS_OK;
}

enum ks_status cmd_steer(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	int q[SQ_N];
	if (a->form->id == STEER_MOVE)
		return steer_move(s, a, out, err);
	for (int k = 0; k < SQ_N; k++)
		q[k] = k;
	return steer_rows(s, a, q, SQ_N, out, err);
}
