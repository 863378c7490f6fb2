/* bench_geometry.c - wheel geometry: the whole vehicle's
 * geometry, a travel sweep and a steer sweep with exact closure, time per
 * call on one core; then the commands geometry and travel, their records
 * included. */
#include "bench.h"
#include "commands.h"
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
	if (tr.nrows != 161 || sr.nrows != 121) {
		fprintf(stderr, "the sweeps stopped short: %d and %d rows\n", tr.nrows, sr.nrows);
		return 1;
	}
	{
		/* the commands: the same work and the record (the table is not drawn) */
		static struct session s;
		static const struct { const char *line, *what, *unit, *target; int n; double scale; } cmds[] = {
			{ "geometry", "command: geometry (record included)", "us", "50 us", 2000, 1e6 },
			{ "travel FL -80 80 1", "command: travel FL -80 80 1", "ms", "5 ms", 50, 1e3 },
		};
		struct rec *r = NULL;
		session_init(&s);
		if (cmd_exec(&s, "load vehicles/zhou2020.lua", &r, &err)) {
			fprintf(stderr, "%s\n", err.msg);
			return 1;
		}
		rec_free(r);
		for (size_t k = 0; k < sizeof cmds / sizeof cmds[0]; k++) {
			t0 = bench_now();
			for (int i = 0; i < cmds[k].n; i++) {
				if (cmd_exec(&s, cmds[k].line, &r, &err)) {
					fprintf(stderr, "%s: %s\n", cmds[k].line, err.msg);
					return 1;
				}
				rec_free(r);
			}
			t = (bench_now() - t0) / cmds[k].n;
			bench_report(cmds[k].what, t * cmds[k].scale, cmds[k].unit, cmds[k].target);
		}
		session_free(&s);
	}
	return 0;
}
