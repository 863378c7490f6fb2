/* ride.c - ride rates and frequencies, heave and pitch rates, the
 * preload's share of the wheel rate (see ride.h). */
#include "ride.h"

#include "anti.h"
#include "cornering.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum ks_status ride_vehicle(const struct vehicle *v, const struct geo_vehicle *g, struct ride *out,
		struct ks_err *err)
{
	struct ride r;
	double share[KS_NAXLES];
	memset(&r, 0, sizeof r);
	anti_axle_x(v, r.axle_x);
	if (!(r.axle_x[KS_FRONT] - r.axle_x[KS_REAR] > 0))
		return ks_fail(err, KS_EINPUT, "the front contact points (x %g mm) are not ahead of the rear ones (x %g mm): "
			"no wheelbase to share the mass", r.axle_x[KS_FRONT], r.axle_x[KS_REAR]);
	share[KS_FRONT] = (v->cg[0] - r.axle_x[KS_REAR]) / (r.axle_x[KS_FRONT] - r.axle_x[KS_REAR]);
	share[KS_REAR] = 1 - share[KS_FRONT];
	if (!(share[KS_FRONT] > 0) || !(share[KS_REAR] > 0))
		return ks_fail(err, KS_EINPUT, "cg: its x %g mm is not between the axles (x %g and %g mm): an axle would "
			"carry no sprung mass", v->cg[0], r.axle_x[KS_REAR], r.axle_x[KS_FRONT]);
	if ((r.gravity = v->drive.gravity)) {
		struct vehicle_config cfg;
		struct vehicle_kin *k = malloc(sizeof *k);
		double F0[KS_NCORNERS], N0[KS_NCORNERS], rate[KS_NCORNERS];
		enum ks_status st = k ? KS_OK : ks_fail(err, KS_ENOMEM, "out of memory");
		if (!st && !(st = veh_config_rest(v, &cfg, err)) && !(st = veh_kinematics(v, &cfg, k, err)) &&
		    !(st = corn_preload(v, k, F0, N0, err)))
			st = ride_preload_rates(v, &cfg, F0, rate, err);
		free(k);
		if (st)
			return st;
		for (int i = 0; i < KS_NCORNERS; i++) {
			r.c[i].static_force = F0[i];
			r.c[i].preload_rate = rate[i];
		}
	}
	for (int i = 0; i < KS_NCORNERS; i++) {
		struct ride_corner *c = &r.c[i];
		double dx = g->c[i].P[0] - v->cg[0];
		c->spring_rate = g->c[i].K;
		c->wheel_rate = c->spring_rate + c->preload_rate;
		c->tyre_rate = v->corner[i].tyre_rate;
		c->ride_rate = c->tyre_rate > 0 ? c->wheel_rate * c->tyre_rate / (c->wheel_rate + c->tyre_rate) : c->wheel_rate;
		c->sprung_mass = 0.5 * v->mass * share[ks_axle_of(i)];
		c->static_load = c->sprung_mass * KS_G;
		c->frequency = sqrt(1000 * c->ride_rate / c->sprung_mass) / (2 * M_PI);
		r.heave_rate += c->ride_rate;
		r.pitch_rate += c->ride_rate * dx * dx;
	}
	r.pitch_rate *= M_PI / 180 / 1000; /* N mm/rad -> N m/deg */
	for (int i = 0; i < KS_NCORNERS; i++)
		if (!isfinite(r.c[i].ride_rate) || !isfinite(r.c[i].frequency))
			return ks_fail(err, KS_ESINGULAR, "%s: the ride rate is not finite", ks_corner_label(i));
	*out = r;
	return KS_OK;
}

enum ks_status ride_ratio_rate(const struct corner *c, const struct pose *body, const struct pose *carrier,
		double *out, struct ks_err *err)
{
	double ratio[2];
	struct corner_state st;
	enum ks_status s;
	susp_place(c, body, carrier, &st);
	{
		vec3 W, a, P;
		double z0;
		susp_wheel(c, &st, W, a, P);
		z0 = P[2];
		for (int k = 0; k < 2; k++) {
			struct pose cp = *carrier;
			struct corner_kin kin;
			if ((s = susp_close_held(c, body, HOLD_WHEEL_CIRCLE, z0 + (k ? -RIDE_STEP : RIDE_STEP), &cp, err)))
				return s;
			susp_place(c, body, &cp, &st);
			if ((s = susp_kinematics_at(c, &st, CONTACT_WHEEL, &kin, err)))
				return s;
			ratio[k] = kin.ratio;
		}
	}
	*out = (ratio[0] - ratio[1]) / (2 * RIDE_STEP);
	if (!isfinite(*out))
		return ks_fail(err, KS_ESINGULAR, "the motion ratio's rate is not finite");
	return KS_OK;
}

enum ks_status ride_preload_rates(const struct vehicle *v, const struct vehicle_config *cfg,
		const double F0[KS_NCORNERS], double out[KS_NCORNERS], struct ks_err *err)
{
	double r[KS_NCORNERS];
	for (int i = 0; i < KS_NCORNERS; i++) {
		double rate;
		enum ks_status s = ride_ratio_rate(&v->corner[i], &cfg->body, &cfg->carrier[i], &rate, err);
		if (s) {
			ks_err_prefix(err, "%s", ks_corner_label(i));
			return s;
		}
		r[i] = F0[i] * rate;
	}
	memcpy(out, r, sizeof r);
	return KS_OK;
}
