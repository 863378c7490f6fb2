/* bench_forces.c - forces CORNER: the link, spring and joint forces of one
 * corner under a tyre force (lf_rest: the corner at rest, one 6x6 solve),
 * time per corner on one core, the mean of 40 batches and the fastest
 * batch; the front (a double wishbone) and the rear (a multi-link) of the
 * paper's vehicle.  Prints figures; asserts nothing about time. */
#include "bench.h"
#include "link_forces.h"
#include "lua_vehicle.h"

#include <math.h>

int main(void)
{
	static struct vehicle v;
	struct ks_err err;
	struct lf_corner r;
	vec3 F = { -1000, -1000, 1000 }, P;
	const int n = 20000;
	double sink = 0;

	if (vfile_load("vehicles/zhou2020.lua", &v, &err)) {
		fprintf(stderr, "%s\n", err.msg);
		return 1;
	}
	for (int i = KS_FL; i <= KS_RL; i += KS_RL - KS_FL) {
		double mean = 0, best = INFINITY;
		char name[96];
		for (int batch = 0; batch < 40; batch++) {
			double t = bench_now();
			for (int k = 0; k < n; k++) {
				if (lf_rest(&v, i, F, &r, P, &err)) {
					fprintf(stderr, "%s\n", err.msg);
					return 1;
				}
				sink += r.spring;
			}
			t = (bench_now() - t) / n * 1e6;
			mean += t / 40;
			best = fmin(best, t);
		}
		snprintf(name, sizeof name, "forces %s fx fy fz (per corner)", ks_corner_names[i]);
		bench_report(name, mean, "us", "5 us");
		bench_report("  fastest batch", best, "us", "5 us");
	}
	return sink == 0; /* (the solves are used) */
}
