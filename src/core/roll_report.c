/* roll_report.c - the roll stiffness split, wheel loads, bars and tyres of
 * one result. */
#include "roll_report.h"

#include <math.h>
#include <string.h>

#define DEG (180.0 / M_PI)

/* the heave springs' share of the roll stiffness, from the design kinematics k */
static void heave_roll(const struct vehicle_kin *k, struct roll_report *r)
{
	for (int a = 0; a < KS_NAXLES; a++) {
		int l = ks_corner_at(a, 0), rt = l + 1;
		double h = k->heave_gain[l] * k->c[l].r_H[3] + k->heave_gain[rt] * k->c[rt].r_H[3];
		r->heave[a] = k->heave_k[a] > 0;
		r->heave_Nm_per_deg[a] = r->heave[a] ? k->heave_k[a] * h * h * 1e-3 / DEG : 0.0;
	}
}

/* what both sources share: the bars and tyres present, the gradient */
static enum ks_status finish(const struct vehicle *v, struct roll_report *r, struct ks_err *err)
{
	for (int a = 0; a < KS_NAXLES; a++)
		r->bar[a] = veh_bar_kt(v, a) > 0;
	for (int i = 0; i < KS_NCORNERS; i++)
		r->tyre_rigid[i] = !(v->corner[i].tyre_rate > 0);
	r->roll_gradient_deg_per_g = fabs(r->ay) > 1e-9 ? r->roll_deg / (r->ay / ROLL_G) : r->stiffness.gradient_deg_per_g;
	if (!isfinite(r->roll_gradient_deg_per_g) || !isfinite(r->roll_deg))
		return ks_fail(err, KS_ESINGULAR, "roll gradient: not a finite number");
	for (int a = 0; a < KS_NAXLES; a++)
		if (!isfinite(r->bar_twist_deg[a]) || !isfinite(r->bar_torque_Nm[a]))
			return ks_fail(err, KS_ESINGULAR, "%s anti-roll bar: its twist is not a finite number", ks_axle_names[a]);
	for (int i = 0; i < KS_NCORNERS; i++)
		if (!isfinite(r->tyre_dz_mm[i]))
			return ks_fail(err, KS_ESINGULAR, "%s tyre: its deflection is not a finite number", ks_corner_names[i]);
	return KS_OK;
}

enum ks_status rrep_linear(const struct vehicle *v, const struct vehicle_kin *k, const struct kinestatic *ks,
		double ay, struct roll_report *out, struct ks_err *err)
{
	struct roll_report r;
	enum ks_status st;
	memset(&r, 0, sizeof r);
	r.ay = ay;
	if ((st = roll_stiffness_kin(v, k, &r.stiffness, err)) || (st = wload_fill(v, ks->force, &r.loads, err)))
		return st;
	heave_roll(k, &r);
	r.roll_deg = ks->Dr[3] * DEG;
	for (int a = 0; a < KS_NAXLES; a++) {
		r.bar_twist_deg[a] = ks->bar_twist[a] * DEG;
		r.bar_torque_Nm[a] = ks->bar_torque[a] * 1e-3;
	}
	memcpy(r.tyre_dz_mm, ks->tyre_dz, sizeof r.tyre_dz_mm);
	if ((st = finish(v, &r, err)))
		return st;
	*out = r;
	return KS_OK;
}

enum ks_status rrep_cornering(const struct vehicle *v, const struct cornering *c, struct roll_report *out,
		struct ks_err *err)
{
	struct roll_report r;
	struct vehicle_kin k;
	enum ks_status st;
	memset(&r, 0, sizeof r);
	r.ay = c->ay;
	if ((st = veh_kinematics_design(v, &k, err)) || (st = roll_stiffness_kin(v, &k, &r.stiffness, err)) ||
	    (st = wload_fill(v, c->fz, &r.loads, err)))
		return st;
	heave_roll(&k, &r);
	r.roll_deg = c->final.roll * DEG;
	for (int a = 0; a < KS_NAXLES; a++) {
		r.bar_twist_deg[a] = c->final.bar_twist[a] * DEG;
		r.bar_torque_Nm[a] = c->final.bar_torque[a] * 1e-3;
	}
	memcpy(r.tyre_dz_mm, c->final.tyre_dz, sizeof r.tyre_dz_mm);
	if ((st = finish(v, &r, err)))
		return st;
	*out = r;
	return KS_OK;
}
