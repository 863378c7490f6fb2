/* bench_rocker.c - a vehicle whose springs act through rockers against the
 * paper's vehicle: analyze 3.0 (whole vehicle, per call; the target: within
 * 2 us of the paper's) and corner 3.0 (the target: within 20 % of the
 * paper's), on the paper's vehicle with the pushrod rocker in front, with
 * the rockers' guide's worked example on it too (a bar whose drop links
 * stand on the rockers and a heave spring across them) and on the Formula
 * Student car.  Prints figures; asserts nothing about time. */
#include "bench_vehicle.h"
#include "cornering.h"
#include "lua_vehicle.h"

#include <math.h>
#include <stdlib.h>

/* mean of analyze 3.0 in us per call */
static double analyze(const struct vehicle *v)
{
	double mean, best;
	bench_analyze(v, &mean, &best);
	return mean;
}

int main(void)
{
	static struct vehicle paper, rock, all, fs;
	const struct susp_rocker r = { 1, ROCKER_ON_LOWER_ARM, { { 1350, 700, 215 }, { 1350, 440, 640 } },
		{ { 1300, 380, 600 }, { 1400, 380, 600 } }, { { 1350, 400, 680 }, { 1350, 150, 700 } } };
	struct ks_err err;
	char name[96];
	int it;
	double t;
	if (vfile_load("vehicles/zhou2020.lua", &paper, &err) || vfile_load("vehicles/fs_pushrod.lua", &fs, &err)) {
		fprintf(stderr, "%s\n", err.msg);
		return 1;
	}
	rock = paper;
	rock.corner[KS_FL].rocker = r;
	susp_mirror(&rock.corner[KS_FL], &rock.corner[KS_FR]);
	if (veh_validate(&rock, &err)) {
		fprintf(stderr, "%s\n", err.msg);
		return 1;
	}
	all = rock;
	for (int s = 0; s < 2; s++) {
		struct corner *c = &all.corner[KS_FL + s];
		struct susp_bar b = { 1, { 1250, 430, 500 }, { 1350, 430, 500 }, { 1350, 430, 600 }, SPRING_ON_CARRIER, 1,
			10, 0, 0 };
		struct susp_heave h = { 1, 50, { 1350, 380, 650 }, { 1350, -380, 650 } };
		if (s)
			susp_mirror(&all.corner[KS_FL], c);
		else
			c->bar = b;
		c->heave = h;
	}
	if (veh_validate(&all, &err)) {
		fprintf(stderr, "%s\n", err.msg);
		return 1;
	}
	t = analyze(&paper);
	bench_report("analyze 3.0, the paper's vehicle (per call)", t, "us", "5 us");
	bench_report("analyze 3.0, paper's with front rockers (per call)", analyze(&rock), "us", "paper's + 2 us");
	bench_report("analyze 3.0, front rockers, bar, heave spring (per call)", analyze(&all), "us", "paper's + 2 us");
	bench_report("analyze 3.0, Formula Student rockers (per call)", analyze(&fs), "us", "paper's + 2 us");
	t = bench_corner(&paper, &it);
	snprintf(name, sizeof name, "corner 3.0 the paper's vehicle, %d iterations", it);
	bench_report(name, t, "ms", "1 ms");
	t = bench_corner(&rock, &it);
	snprintf(name, sizeof name, "corner 3.0 paper's with front rockers, %d iterations", it);
	bench_report(name, t, "ms", "paper's + 20 %");
	t = bench_corner(&all, &it);
	snprintf(name, sizeof name, "corner 3.0 rockers, bar, heave spring, %d iterations", it);
	bench_report(name, t, "ms", "paper's + 20 %");
	t = bench_corner(&fs, &it);
	snprintf(name, sizeof name, "corner 3.0 Formula Student rockers, %d iterations", it);
	bench_report(name, t, "ms", "paper's + 20 %");
	return 0;
}
