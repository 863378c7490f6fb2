/* anti.c - anti-dive, anti-lift and anti-squat (see anti.h). */
#include "anti.h"

#include <math.h>
#include <string.h>

void anti_axle_x(const struct vehicle *v, double x[KS_NAXLES])
{
	for (int a = 0; a < KS_NAXLES; a++)
		x[a] = 0.5 * (v->corner[ks_corner_at(a, 0)].pt[SUSP_CONTACT][0] + v->corner[ks_corner_at(a, 1)].pt[SUSP_CONTACT][0]);
}

enum ks_status anti_lever(const struct vehicle *v, double *wheelbase, double *cg_height, struct ks_err *err)
{
	double x[KS_NAXLES];
	anti_axle_x(v, x);
	if (!(v->cg[2] > 0))
		return ks_fail(err, KS_EINPUT, "cg: its height %g mm is not above the ground (z = 0): braking and traction "
			"pitch nothing, so there is no anti-dive, anti-lift or anti-squat", v->cg[2]);
	if (!(x[KS_FRONT] - x[KS_REAR] > 0))
		return ks_fail(err, KS_EINPUT, "the front contact points (x %g mm) are not ahead of the rear ones (x %g mm): "
			"no wheelbase", x[KS_FRONT], x[KS_REAR]);
	*wheelbase = x[KS_FRONT] - x[KS_REAR];
	*cg_height = v->cg[2];
	return KS_OK;
}

void anti_axle(const struct vehicle *v, int axle, const struct geo_corner c[2], double wheelbase, double cg_height,
		struct anti_axle *out)
{
	/* + resists the pitch: the front's tan(theta) > 0, the rear's < 0 */
	double sign = axle == KS_FRONT ? 1 : -1, p = veh_brake_bias(v), sf = veh_drive_front(v);
	double lever = 100 * wheelbase / cg_height;
	struct anti_axle a;
	memset(&a, 0, sizeof a);
	a.brakes_at_W = v->drive.brakes[axle] == KS_BRAKES_INBOARD;
	a.brake_share = axle == KS_FRONT ? p : 1 - p;
	a.drive_share = axle == KS_FRONT ? sf : 1 - sf;
	a.slope_drive = 0.5 * (c[0].sv_slope_W + c[1].sv_slope_W);
	a.slope_brake = a.brakes_at_W ? a.slope_drive : 0.5 * (c[0].sv_slope_P + c[1].sv_slope_P);
	a.braking_pct = sign * a.slope_brake * lever * a.brake_share;
	a.traction_pct = sign * a.slope_drive * lever * a.drive_share;
	if (a.traction_pct == 0)
		a.traction_pct = 0; /* (not -0 for an axle that is not driven) */
	*out = a;
}

enum ks_status anti_vehicle(const struct vehicle *v, const struct geo_vehicle *g, struct anti *out,
		struct ks_err *err)
{
	struct anti r;
	enum ks_status st;
	memset(&r, 0, sizeof r);
	if ((st = anti_lever(v, &r.wheelbase, &r.cg_height, err)))
		return st;
	r.brake_bias = veh_brake_bias(v);
	r.drive_front = veh_drive_front(v);
	for (int a = 0; a < KS_NAXLES; a++)
		anti_axle(v, a, &g->c[ks_corner_at(a, 0)], r.wheelbase, r.cg_height, &r.axle[a]);
	*out = r;
	return KS_OK;
}
