/* bench_core.c - analyze and corner: time per call on one core. */
#include "bench.h"
#include "cornering.h"
#include "lua_vehicle.h"

#include <stdlib.h>

int main(void)
{
	static struct vehicle v;
	static struct cornering c;
	struct vehicle_config cfg;
	struct vehicle_kin k;
	struct kinestatic ks;
	struct ks_err err;
	screw6 w;
	double t0, t;
	int n;

	if (vfile_load("vehicles/zhou2020.lua", &v, &err)) {
		fprintf(stderr, "%s\n", err.msg);
		return 1;
	}
	veh_config_design(&cfg);
	veh_cornering_wrench(&v, 3.0, w);
	{
		double best = 1e9, total = 0;
		n = 2000;
		for (int batch = 0; batch < 10; batch++) {
			t0 = bench_now();
			for (int i = 0; i < n; i++) {
				veh_kinematics(&v, &cfg, &k, &err);
				veh_kinestatic(&k, w, &ks, &err);
			}
			t = (bench_now() - t0) / n;
			total += t;
			if (t < best)
				best = t;
		}
		bench_report("analyze 3.0 (whole vehicle, per call)", total / 10 * 1e6, "us", "20 us");
		bench_report("  fastest batch of 2000", best * 1e6, "us", "20 us");
	}
	for (int ay = 1; ay <= 7; ay += 2) {
		char name[64];
		n = 300;
		t0 = bench_now();
		for (int i = 0; i < n; i++)
			corn_solve(&v, ay, LOAD_PAPER, &c, &err);
		t = (bench_now() - t0) / n;
		snprintf(name, sizeof name, "corner %d.0 converged, %d iterations", ay, c.iterations);
		bench_report(name, t * 1e3, "ms", "1 ms");
	}
	n = 20;
	t0 = bench_now();
	for (int i = 0; i < n; i++)
		corn_check(&v, 3, LOAD_PAPER, &c, &err);
	t = (bench_now() - t0) / n;
	bench_report("corner 3.0 check (exact Newton, for comparison)", t * 1e3, "ms", "-");
	return 0;
}
