/* plausible.c - the warnings of a vehicle that looks wrong (plausible.h). */
#include "plausible.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static void say(struct plausibility *p, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void say(struct plausibility *p, const char *fmt, ...)
{
	va_list ap;
	if (p->n >= PLAUS_MAX)
		return;
	va_start(ap, fmt);
	vsnprintf(p->msg[p->n++], sizeof p->msg[0], fmt, ap);
	va_end(ap);
}

void veh_plausibility(const struct vehicle *v, const struct vehicle_kin *k, struct plausibility *out)
{
	double most = 0;
	out->n = 0;
	for (int i = 0; i < KS_NCORNERS; i++) {
		const struct corner *c = &v->corner[i];
		const struct susp_layout *L = susp_layout(c->kind);
		for (int j = 0; j < L->npts; j++)
			for (int a = 0; a < 3 && (!L->optional[j] || (c->given & (1u << j))); a++)
				most = fmax(most, fabs(c->pt[j][a])); /* (a point placed by default is in mm) */
	}
	if (most < PLAUS_METRES)
		say(out, "every hardpoint coordinate is below %g (the largest %g): they look like metres, but "
			"kinestat takes millimetres", PLAUS_METRES, most);
	if (v->cg[2] > 0 && v->cg[2] < PLAUS_METRES)
		say(out, "the CG height %g looks like metres, but kinestat takes millimetres", v->cg[2]);
	for (int i = 0; i < KS_NCORNERS; i++) {
		const struct corner *c = &v->corner[i];
		const struct susp_layout *L = susp_layout(c->kind);
		const double *W = c->pt[L->wheel_center];
		int far = -1;
		double dfar = PLAUS_REACH;
		/* (a right corner that mirrors its left says the same: once, on the left) */
		if (ks_is_right(i) && i > 0) {
			struct corner m;
			susp_mirror(&v->corner[i - 1], &m);
			if (m.kind == c->kind && !memcmp(m.pt, c->pt, sizeof m.pt))
				continue;
		}
		for (int j = 0; j < L->npts; j++)
			if (v3_dist(c->pt[j], W) > dfar) {
				dfar = v3_dist(c->pt[j], W);
				far = j;
			}
		if (far >= 0 && most >= PLAUS_METRES)
			say(out, "%s: %s lies %.0f mm from the wheel centre, far outside the wheel's envelope (more "
				"than %g mm): a typing error?", ks_corner_label(i), L->pt[far], dfar, PLAUS_REACH);
		if (!k)
			continue;
		{
			double sv[SUSP_NWRENCH];
			if (susp_wrench_sv(&k->c[i], sv) >= 0 && sv[SUSP_NWRENCH - 1] < PLAUS_SV_MIN)
				say(out, "%s: the linkage is nearly singular: the smallest singular value of its scaled "
					"constraint wrenches is %.3g (below %g): a small change of a point moves S_H a lot",
					ks_corner_label(i), sv[SUSP_NWRENCH - 1], PLAUS_SV_MIN);
		}
		if (k->c[i].ratio < 0)
			say(out, "%s: the motion ratio %.4f is negative: the strut lengthens as the wheel rises",
				ks_corner_label(i), k->c[i].ratio);
		else if (k->c[i].ratio > PLAUS_RATIO_MAX)
			say(out, "%s: the motion ratio %.4f is above %g: the strut moves more than the wheel",
				ks_corner_label(i), k->c[i].ratio, PLAUS_RATIO_MAX);
	}
}
