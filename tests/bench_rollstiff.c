/* bench_rollstiff.c - cornering with bars and tyres against without, and
 * the lateral force compliance of four corners. */
#include "bench.h"
#include "compliance.h"
#include "cornering.h"
#include "lua_vehicle.h"

#include <stdlib.h>

static double corner_time(const struct vehicle *v, int n, int *iterations)
{
	static struct cornering c;
	struct ks_err err;
	double best = 1e9;
	for (int batch = 0; batch < 5; batch++) {
		double t0 = bench_now(), t;
		for (int i = 0; i < n; i++)
			corn_solve(v, 3.0, LOAD_PAPER, &c, &err);
		t = (bench_now() - t0) / n;
		if (t < best)
			best = t;
	}
	*iterations = c.iterations;
	return best;
}

int main(void)
{
	static struct vehicle plain, roll;
	struct cmpl_corner c[KS_NCORNERS];
	struct ks_err err;
	double t0, t, tp, tr;
	int n, ip, ir;
	char name[96];

	if (vfile_load("vehicles/zhou2020.lua", &plain, &err) || vfile_load("vehicles/elastic_zhou2020.lua", &roll, &err)) {
		fprintf(stderr, "%s\n", err.msg);
		return 1;
	}
	tp = corner_time(&plain, 100, &ip);
	tr = corner_time(&roll, 100, &ir);
	snprintf(name, sizeof name, "corner 3.0, no bar, rigid tyres (%d iterations)", ip);
	bench_report(name, tp * 1e3, "ms", "-");
	snprintf(name, sizeof name, "corner 3.0, front bar, tyres (%d iterations)", ir);
	bench_report(name, tr * 1e3, "ms", "-");
	bench_report("  with bars and tyres / without", tr / tp, "x", "<= 2x");
	n = 20000;
	cmpl_vehicle(&roll, c, &err);
	t0 = bench_now();
	for (int i = 0; i < n; i++)
		cmpl_vehicle(&roll, c, &err);
	t = (bench_now() - t0) / n;
	bench_report("compliance of four corners", t * 1e6, "us", "<= 20 us");
	return 0;
}
