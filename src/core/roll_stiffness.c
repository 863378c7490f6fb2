/* roll_stiffness.c - roll stiffness per axle, its split and the roll gradient. */
#include "roll_stiffness.h"

#include <math.h>
#include <string.h>

/* N mm per radian to N m per degree */
#define NM_PER_DEG(x) ((x) * 1e-3 * M_PI / 180.0)

enum ks_status roll_stiffness_kin(const struct vehicle *v, const struct vehicle_kin *k, struct roll_stiffness *out,
		struct ks_err *err)
{
	struct roll_stiffness r;
	struct kinestatic ks;
	enum ks_status st;
	screw6 w;

	memset(&r, 0, sizeof r);
	for (int a = 0; a < KS_NAXLES; a++) {
		struct axle_roll *x = &r.axle[a];
		int l = ks_corner_at(a, 0), rt = l + 1;
		double y[2] = { k->c[l].r_H[3], k->c[rt].r_H[3] }, g[2] = { k->bar_gain[l], k->bar_gain[rt] };
		double s = 0, t = 0, tot = 0, b = g[0] * y[0] - g[1] * y[1];
		x->tyres_rigid = 1;
		for (int i = 0; i < 2; i++) {
			s += k->c[l + i].K * y[i] * y[i];
			if (k->Kt[l + i] > 0) {
				t += k->Kt[l + i] * y[i] * y[i];
				x->tyres_rigid = 0;
			}
			for (int j = 0; j < 2; j++)
				tot += y[i] * k->Ktot[l + i][l + j] * y[j];
		}
		x->springs_Nm_per_deg = NM_PER_DEG(s);
		x->bar_Nm_per_deg = NM_PER_DEG(k->bar_kt[a] * b * b);
		x->tyres_Nm_per_deg = NM_PER_DEG(t);
		x->total_Nm_per_deg = NM_PER_DEG(tot);
		r.total_Nm_per_deg += x->total_Nm_per_deg;
	}
	if (!(r.total_Nm_per_deg > 0))
		return ks_fail(err, KS_ESINGULAR, "roll stiffness: the springs left on hold no roll (0 N m/deg)");
	r.front_share_pct = 100.0 * r.axle[KS_FRONT].total_Nm_per_deg / r.total_Nm_per_deg;
	veh_cornering_wrench(v, ROLL_G, w);
	if ((st = veh_kinestatic(k, w, &ks, err)))
		return st;
	r.gradient_deg_per_g = ks.Dr[3] * 180.0 / M_PI;
	if (!isfinite(r.gradient_deg_per_g) || !isfinite(r.total_Nm_per_deg))
		return ks_fail(err, KS_ESINGULAR, "roll stiffness: not a finite number");
	*out = r;
	return KS_OK;
}

enum ks_status roll_stiffness(const struct vehicle *v, struct roll_stiffness *out, struct ks_err *err)
{
	struct vehicle_kin k;
	enum ks_status st = veh_kinematics_design(v, &k, err);
	return st ? st : roll_stiffness_kin(v, &k, out, err);
}
