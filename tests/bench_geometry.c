/* bench_geometry.c - wheel geometry (issue 10): the whole vehicle's
 * geometry, a travel sweep and a steer sweep with exact closure, time per
 * call on one core. */
#include "bench.h"
#include "lua_vehicle.h"
#include "steering.h"
#include "travel.h"

int main(void)
{
	static struct vehicle v;
	struct geo_vehicle g;
	struct geo_sweep tr;
	struct geo_sweep sr;
	struct ks_err err;
	double travel[161], rack[121], t0, t, best = 1e9, total = 0;
	int n;

	if (vfile_load("vehicles/zhou2020.lua", &v, &err)) {
		fprintf(stderr, "%s\n", err.msg);
		return 1;
	}
	for (int i = 0; i < 161; i++)
		travel[i] = -80 + i;
	for (int i = 0; i < 121; i++)
		rack[i] = -60 + i;
	n = 2000;
	for (int batch = 0; batch < 10; batch++) {
		t0 = bench_now();
		for (int i = 0; i < n; i++)
			geo_vehicle_rest(&v, &g, &err);
		t = (bench_now() - t0) / n;
		total += t;
		if (t < best)
			best = t;
	}
	bench_report("geometry (whole vehicle, rest, per call)", total / 10 * 1e6, "us", "50 us");
	bench_report("  fastest batch of 2000", best * 1e6, "us", "50 us");
	n = 50;
	t0 = bench_now();
	for (int i = 0; i < n; i++)
		travel_sweep(&v, KS_FL, TRAVEL_BUMP, 161, travel, NULL, NULL, &tr, &err);
	t = (bench_now() - t0) / n;
	bench_report("travel FL -80 80 1 (161 rows, exact closure)", t * 1e3, "ms", "5 ms");
	t0 = bench_now();
	for (int i = 0; i < n; i++)
		travel_sweep(&v, KS_FL, TRAVEL_ROLL, 161, travel, NULL, NULL, &tr, &err);
	t = (bench_now() - t0) / n;
	bench_report("travel FL -80 80 1 mode=roll", t * 1e3, "ms", "5 ms");
	t0 = bench_now();
	for (int i = 0; i < n; i++)
		steer_sweep(&v, KS_FRONT, 121, rack, NULL, NULL, &sr, &err);
	t = (bench_now() - t0) / n;
	bench_report("steer front -60 60 1 (121 rows, exact closure)", t * 1e3, "ms", "-");
	return 0;
}
