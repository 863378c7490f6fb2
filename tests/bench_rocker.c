/* bench_rocker.c - vehicles whose springs act through rockers, or whose
 * carriers turn on revolute arms, against the paper's vehicle: analyze 3.0
 * (whole vehicle, per call; the target: within 2 us of the paper's) and
 * corner 3.0 (the target: within 20 % of the paper's).  The vehicles: the
 * paper's, the paper's with the pushrod rocker in front, the rockers'
 * guide's worked example (tests/data/zhou2020_rockers.lua: a bar whose drop
 * links stand on the rockers and a heave spring across them), the Formula
 * Student car (four rockers) and the semi-trailing-arm rear.
 *
 * Each figure is given twice: the time per call (the mean of batches, and
 * the fastest batch, which a shared machine disturbs least) and, where
 * valgrind is on the PATH, the instructions per call, which callgrind counts
 * the same on any machine and under any load (tests/rocker_speed.h;
 * tests/unit_rocker_speed holds them to their targets).  Prints figures;
 * asserts nothing about time. */
#include "bench_vehicle.h"
#include "rocker_speed.h"

#include <math.h>

static const char *const label[RS_NVEH] = { "paper's", "+ front rocker", "+ rockers, bar, heave", "FS, 4 rockers",
	"semi-trailing" };
static struct vehicle veh[RS_NVEH];

int main(int argc, char **argv)
{
	struct ks_err err;
	double a_us[RS_NVEH], a_best[RS_NVEH], c_us[RS_NVEH], a_ins[RS_NVEH], c_ins[RS_NVEH];
	int it[RS_NVEH], counted, rc;
	char name[128], target[64];
	if (rs_load(veh, &err)) {
		fprintf(stderr, "%s\n", err.msg);
		return 1;
	}
	if (rs_calls(argc, argv, veh, &rc))
		return rc;
	counted = rs_have_valgrind();
	for (int i = 0; i < RS_NVEH; i++) {
		bench_analyze(&veh[i], &a_us[i], &a_best[i]);
		c_us[i] = bench_corner(&veh[i], &it[i]) * 1e3;
		a_ins[i] = counted ? rs_instructions(argv[0], "analyze", i, 200) : -1;
		c_ins[i] = counted ? rs_instructions(argv[0], "corner", i, 10) : -1;
	}
	for (int i = 0; i < RS_NVEH; i++) {
		snprintf(name, sizeof name, "analyze 3.0, %s (mean; fastest %.2f us)", label[i], a_best[i]);
		snprintf(target, sizeof target, i ? "paper's + 2 us = %.2f" : "5 us", a_us[RS_PAPER] + 2);
		bench_report(name, a_us[i], "us", target);
	}
	for (int i = 0; i < RS_NVEH; i++) {
		snprintf(name, sizeof name, "corner 3.0, %s (%d iterations)", label[i], it[i]);
		snprintf(target, sizeof target, i ? "paper's + 20 %% = %.0f" : "1000 us", c_us[RS_PAPER] * 1.2);
		bench_report(name, c_us[i], "us", target);
	}
	if (!counted) {
		printf("(instructions per call: valgrind not found)\n");
		return 0;
	}
	for (int i = 0; i < RS_NVEH; i++) {
		/* the instructions more than the paper's, in us at the paper's
		 * own rate here (its fastest batch) */
		double extra = (a_ins[i] - a_ins[RS_PAPER]) * a_best[RS_PAPER] / a_ins[RS_PAPER];
		snprintf(name, sizeof name, "analyze 3.0, %s, instructions per call", label[i]);
		snprintf(target, sizeof target, i ? "paper's + 2 us; %+.0f = %+.2f us" : "-", a_ins[i] - a_ins[RS_PAPER], extra);
		bench_report(name, round(a_ins[i]), "", target);
	}
	for (int i = 0; i < RS_NVEH; i++) {
		snprintf(name, sizeof name, "corner 3.0, %s, instructions per call", label[i]);
		snprintf(target, sizeof target, i ? "paper's + 20 %% = %.0f, %+.1f %%" : "-", 1.2 * c_ins[RS_PAPER],
			100 * (c_ins[i] / c_ins[RS_PAPER] - 1));
		bench_report(name, round(c_ins[i]), "", target);
	}
	return 0;
}
