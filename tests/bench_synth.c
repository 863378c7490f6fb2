/* bench_synth.c - hardpoint synthesis (opt points=... targets=...): one
 * coordinate to one target at the design position (N7 z for zero bump
 * steer), and three coordinates to two curve targets over 9 steps of wheel
 * travel, inside one process (make bench pins it to one core; the
 * whole processes on every core are in tests/bench.d/synth.sh).  Prints
 * figures; asserts nothing about time. */
#include "bench.h"
#include "lua_vehicle.h"
#include "synth.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* a coordinate of the front axle (both corners, mirrored) */
static struct study_coord front(const struct vehicle *v, const char *pt, int axis)
{
	struct study_coord c;
	memset(&c, 0, sizeof c);
	c.corner[0] = KS_FL;
	c.corner[1] = KS_FR;
	c.ncorners = 2;
	c.pt = susp_point_index(v->corner[KS_FL].kind, pt);
	c.axis = axis;
	return c;
}

static void var(struct synth_problem *p, struct study_coord c)
{
	struct synth_var *x = &p->var[p->nvar++];
	memset(x, 0, sizeof *x);
	x->c[x->nc++] = c;
	x->lo = -SYNTH_DEFAULT_BOX;
	x->hi = SYNTH_DEFAULT_BOX;
}

static void target(struct synth_problem *p, const char *q, double value)
{
	struct synth_target *t = &p->target[p->ntarget++];
	memset(t, 0, sizeof *t);
	t->q = qty_find(q);
	t->value = value;
	t->weight = 1;
}

/* the mean time of n solves of p (s), or -1 */
static double timed(const struct synth_problem *p, int n, struct synth_result *r)
{
	struct ks_err err;
	double t0 = bench_now();
	for (int i = 0; i < n; i++)
		if (synth_solve(p, NULL, r, &err)) {
			fprintf(stderr, "%s\n", err.msg);
			return -1;
		}
	return (bench_now() - t0) / n;
}

int main(void)
{
	static struct vehicle v;
	static struct synth_problem p;
	static struct synth_result r;
	struct ks_err err;
	double t;
	char name[128];

	if (vfile_load("vehicles/zhou2020.lua", &v, &err)) {
		fprintf(stderr, "%s\n", err.msg);
		return 1;
	}
	/* one coordinate, one target */
	memset(&p, 0, sizeof p);
	p.v = &v;
	p.qc.ay = 3;
	var(&p, front(&v, "N7", 2));
	target(&p, "bump_steer_FL", 0);
	if ((t = timed(&p, 20, &r)) < 0)
		return 1;
	snprintf(name, sizeof name, "opt N7.z bump steer 0: %d solves, dz %.4f%s", r.evaluations, r.d[0],
		fabs(r.d[0] - 3.6721) <= 1e-4 ? "" : " (NOT +3.6721)");
	bench_report(name, t * 1e3, "ms", "50 ms");
	/* three coordinates, two curve targets over 9 steps of travel */
	memset(&p, 0, sizeof p);
	p.v = &v;
	p.qc.ay = 3;
	var(&p, front(&v, "N7", 1));
	var(&p, front(&v, "N7", 2));
	var(&p, front(&v, "N6", 2));
	target(&p, "bump_steer_FL", 0);
	target(&p, "camber_gain_FL", -0.02);
	p.over = SYNTH_TRAVEL;
	p.nsteps = 9;
	for (int k = 0; k < 9; k++)
		p.at[k] = -40 + 10 * k;
	if ((t = timed(&p, 2, &r)) < 0)
		return 1;
	snprintf(name, sizeof name, "opt 3 coords, 2 curves x 9: %d solves, %d runs", r.evaluations, r.starts);
	bench_report(name, t * 1e3, "ms", "2000 ms on 2 cores");
	return 0;
}
