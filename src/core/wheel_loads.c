/* wheel_loads.c - static wheel loads, their change and the load transfer. */
#include "wheel_loads.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

enum ks_status wload_static(const struct vehicle *v, double out[KS_NCORNERS], struct ks_err *err)
{
	double x[KS_NAXLES], W[KS_NAXLES], mg = v->mass * WLOAD_G;
	for (int a = 0; a < KS_NAXLES; a++)
		x[a] = 0.5 * (v->corner[ks_corner_at(a, 0)].pt[SUSP_CONTACT][0] + v->corner[ks_corner_at(a, 1)].pt[SUSP_CONTACT][0]);
	if (!(fabs(x[KS_FRONT] - x[KS_REAR]) > 1e-6))
		return ks_fail(err, KS_EINPUT, "wheel loads: the front and rear contact points have the same x");
	W[KS_FRONT] = mg * (v->cg[0] - x[KS_REAR]) / (x[KS_FRONT] - x[KS_REAR]);
	W[KS_REAR] = mg - W[KS_FRONT];
	for (int a = 0; a < KS_NAXLES; a++) {
		double yl = v->corner[ks_corner_at(a, 0)].pt[SUSP_CONTACT][1], yr = v->corner[ks_corner_at(a, 1)].pt[SUSP_CONTACT][1];
		if (!(fabs(yl - yr) > 1e-6))
			return ks_fail(err, KS_EINPUT, "wheel loads: the %s contact points have the same y", ks_axle_names[a]);
		out[ks_corner_at(a, 0)] = W[a] * (v->cg[1] - yr) / (yl - yr);
		out[ks_corner_at(a, 1)] = W[a] - out[ks_corner_at(a, 0)];
	}
	return KS_OK;
}

enum ks_status wload_fill(const struct vehicle *v, const double change[KS_NCORNERS], struct wheel_loads *out,
		struct ks_err *err)
{
	struct wheel_loads w;
	enum ks_status st;
	memset(&w, 0, sizeof w);
	if ((st = wload_static(v, w.static_N, err)))
		return st;
	for (int i = 0; i < KS_NCORNERS; i++) {
		if (!isfinite(change[i]))
			return ks_fail(err, KS_EINPUT, "wheel loads: the change of the %s load is not a finite number",
				ks_corner_names[i]);
		w.change_N[i] = change[i];
		w.load_N[i] = w.static_N[i] + change[i];
		w.lift_off[i] = !(w.load_N[i] > 0);
		w.lifted += w.lift_off[i];
	}
	for (int a = 0; a < KS_NAXLES; a++)
		w.transfer_N[a] = 0.5 * (w.change_N[ks_corner_at(a, 1)] - w.change_N[ks_corner_at(a, 0)]);
	*out = w;
	return KS_OK;
}

int wload_warning(const struct wheel_loads *w, char *buf, size_t n)
{
	size_t used = 0;
	if (n)
		buf[0] = 0;
	for (int i = 0; i < KS_NCORNERS && n; i++) {
		if (!w->lift_off[i])
			continue;
		used += (size_t)snprintf(buf + used, used < n ? n - used : 0, fabs(w->load_N[i]) < 1e9 ?
			"%swheel %s lifts off (load %.0f N)" : "%swheel %s lifts off (load %.4g N)", /* (never 200 digits) */
			used ? ", " : "", ks_corner_names[i], w->load_N[i]);
		if (used >= n)
			used = n - 1;
	}
	if (w->lifted && used < n)
		snprintf(buf + used, n - used, ": beyond lift-off the result is not physical");
	return w->lifted;
}
