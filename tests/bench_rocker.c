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
 * the same on any machine and under any load: the program runs itself
 * under callgrind (bench_rocker --calls analyze|corner VEHICLE N), counting
 * only the N calls.  Prints figures; asserts nothing about time. */
#include "bench_vehicle.h"
#include "cornering.h"
#include "lua_vehicle.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

enum { PAPER, ROCKER, GUIDE, FS, SEMI, NVEH };
static const char *const label[NVEH] = { "paper's", "+ front rocker", "+ rockers, bar, heave", "FS, 4 rockers",
	"semi-trailing" };
static struct vehicle veh[NVEH];

static int load(struct ks_err *err)
{
	const struct susp_rocker r = { 1, ROCKER_ON_LOWER_ARM, { { 1350, 700, 215 }, { 1350, 440, 640 } },
		{ { 1300, 380, 600 }, { 1400, 380, 600 } }, { { 1350, 400, 680 }, { 1350, 150, 700 } } };
	if (vfile_load("vehicles/zhou2020.lua", &veh[PAPER], err) ||
	    vfile_load("tests/data/zhou2020_rockers.lua", &veh[GUIDE], err) ||
	    vfile_load("vehicles/fs_pushrod.lua", &veh[FS], err) || vfile_load("vehicles/semi_trailing.lua", &veh[SEMI], err))
		return -1;
	/* the paper's with the rocker alone (no bar, no heave spring) */
	veh[ROCKER] = veh[PAPER];
	veh[ROCKER].corner[KS_FL].rocker = r;
	susp_mirror(&veh[ROCKER].corner[KS_FL], &veh[ROCKER].corner[KS_FR]);
	return veh_validate(&veh[ROCKER], err) ? -1 : 0;
}

/* the calls callgrind counts (--toggle-collect names them) */
void bench_rocker_analyze(const struct vehicle *v, int n);
void bench_rocker_corner(const struct vehicle *v, int n);

__attribute__((noinline)) void bench_rocker_analyze(const struct vehicle *v, int n)
{
	struct vehicle_config cfg;
	struct vehicle_kin k;
	struct kinestatic ks;
	struct ks_err err;
	screw6 w;
	veh_config_design(&cfg);
	veh_cornering_wrench(v, 3.0, w);
	for (int i = 0; i < n; i++) {
		veh_kinematics(v, &cfg, &k, &err);
		veh_kinestatic(&k, w, &ks, &err);
	}
}

__attribute__((noinline)) void bench_rocker_corner(const struct vehicle *v, int n)
{
	static struct cornering c;
	struct ks_err err;
	for (int i = 0; i < n; i++)
		corn_solve(v, 3.0, LOAD_PAPER, &c, &err);
}

/* instructions per call of `what` (analyze, corner) on vehicle i, counted
 * by callgrind running this program; -1 without valgrind */
static double instructions(const char *self, const char *what, int i, int n)
{
	char out[] = "/tmp/bench_rocker_cg.XXXXXX", cmd[1024], line[256];
	double total = -1;
	FILE *f;
	int fd = mkstemp(out);
	if (fd < 0)
		return -1;
	close(fd);
	snprintf(cmd, sizeof cmd, "valgrind --tool=callgrind --callgrind-out-file=%s --toggle-collect=bench_rocker_%s "
		"'%s' --calls %s %d %d >/dev/null 2>&1", out, what, self, what, i, n);
	if (system(cmd) == 0 && (f = fopen(out, "r"))) {
		while (fgets(line, sizeof line, f))
			if (!strncmp(line, "summary:", 8))
				total = atof(line + 8);
		fclose(f);
	}
	unlink(out);
	return total < 0 ? -1 : total / n;
}

int main(int argc, char **argv)
{
	struct ks_err err;
	double a_us[NVEH], a_best[NVEH], c_us[NVEH], a_ins[NVEH], c_ins[NVEH];
	int it[NVEH], counted;
	char name[128], target[64];
	if (load(&err)) {
		fprintf(stderr, "%s\n", err.msg);
		return 1;
	}
	if (argc == 5 && !strcmp(argv[1], "--calls")) {
		int i = atoi(argv[3]), n = atoi(argv[4]);
		if (i < 0 || i >= NVEH || n < 1)
			return 2;
		if (!strcmp(argv[2], "analyze"))
			bench_rocker_analyze(&veh[i], n);
		else
			bench_rocker_corner(&veh[i], n);
		return 0;
	}
	counted = system("valgrind --version >/dev/null 2>&1") == 0;
	for (int i = 0; i < NVEH; i++) {
		bench_analyze(&veh[i], &a_us[i], &a_best[i]);
		c_us[i] = bench_corner(&veh[i], &it[i]) * 1e3;
		a_ins[i] = counted ? instructions(argv[0], "analyze", i, 200) : -1;
		c_ins[i] = counted ? instructions(argv[0], "corner", i, 10) : -1;
	}
	for (int i = 0; i < NVEH; i++) {
		snprintf(name, sizeof name, "analyze 3.0, %s (mean; fastest %.2f us)", label[i], a_best[i]);
		snprintf(target, sizeof target, i ? "paper's + 2 us = %.2f" : "5 us", a_us[PAPER] + 2);
		bench_report(name, a_us[i], "us", target);
	}
	for (int i = 0; i < NVEH; i++) {
		snprintf(name, sizeof name, "corner 3.0, %s (%d iterations)", label[i], it[i]);
		snprintf(target, sizeof target, i ? "paper's + 20 %% = %.0f" : "1000 us", c_us[PAPER] * 1.2);
		bench_report(name, c_us[i], "us", target);
	}
	if (!counted) {
		printf("(instructions per call: valgrind not found)\n");
		return 0;
	}
	for (int i = 0; i < NVEH; i++) {
		/* the instructions more than the paper's, in us at the paper's
		 * own rate here (its fastest batch) */
		double extra = (a_ins[i] - a_ins[PAPER]) * a_best[PAPER] / a_ins[PAPER];
		snprintf(name, sizeof name, "analyze 3.0, %s, instructions per call", label[i]);
		snprintf(target, sizeof target, i ? "paper's + 2 us; %+.0f = %+.2f us" : "-", a_ins[i] - a_ins[PAPER], extra);
		bench_report(name, round(a_ins[i]), "", target);
	}
	for (int i = 0; i < NVEH; i++) {
		snprintf(name, sizeof name, "corner 3.0, %s, instructions per call", label[i]);
		snprintf(target, sizeof target, i ? "paper's + 20 %% = %.0f, %+.1f %%" : "-", 1.2 * c_ins[PAPER],
			100 * (c_ins[i] / c_ins[PAPER] - 1));
		bench_report(name, round(c_ins[i]), "", target);
	}
	return 0;
}
