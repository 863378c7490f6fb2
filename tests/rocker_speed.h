/* rocker_speed.h - the vehicles with rockers and revolute arms that
 * tests/bench_rocker and tests/unit_rocker_speed set against the paper's,
 * and their instructions per call of analyze 3.0 and corner 3.0, which
 * callgrind counts the same on any machine and under any load: the program
 * runs itself under callgrind (PROGRAM --calls analyze|corner VEHICLE N),
 * counting only the N calls.  For one program each (it defines functions). */
#ifndef KS_ROCKER_SPEED_H
#define KS_ROCKER_SPEED_H

#include "cornering.h"
#include "lua_vehicle.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* the paper's vehicle, the paper's with the rockers' guide's front pushrod
 * rocker alone (no bar, no heave spring), the guide's worked example (its
 * bar on the rockers and a heave spring), the Formula Student car (four
 * rockers) and the semi-trailing-arm rear */
enum { RS_PAPER, RS_ROCKER, RS_GUIDE, RS_FS, RS_SEMI, RS_NVEH };
static const char *const rs_file[RS_NVEH] = { "vehicles/zhou2020.lua", NULL, "tests/data/zhou2020_rockers.lua",
	"vehicles/fs_pushrod.lua", "vehicles/semi_trailing.lua" };

static int rs_load(struct vehicle veh[RS_NVEH], struct ks_err *err)
{
	const struct susp_rocker r = { 1, ROCKER_ON_LOWER_ARM, { { 1350, 700, 215 }, { 1350, 440, 640 } },
		{ { 1300, 380, 600 }, { 1400, 380, 600 } }, { { 1350, 400, 680 }, { 1350, 150, 700 } } };
	for (int i = 0; i < RS_NVEH; i++)
		if (rs_file[i] && vfile_load(rs_file[i], &veh[i], err))
			return -1;
	veh[RS_ROCKER] = veh[RS_PAPER];
	veh[RS_ROCKER].corner[KS_FL].rocker = r;
	susp_mirror(&veh[RS_ROCKER].corner[KS_FL], &veh[RS_ROCKER].corner[KS_FR]);
	return veh_validate(&veh[RS_ROCKER], err) ? -1 : 0;
}

/* the calls callgrind counts (--toggle-collect names them); exit 3 on a failure */
void rs_analyze(const struct vehicle *v, int n);
void rs_corner(const struct vehicle *v, int n);

__attribute__((noinline)) void rs_analyze(const struct vehicle *v, int n)
{
	struct vehicle_config cfg;
	struct vehicle_kin k;
	struct kinestatic ks;
	struct ks_err err;
	screw6 w;
	veh_config_design(&cfg);
	veh_cornering_wrench(v, 3.0, w);
	for (int i = 0; i < n; i++)
		if (veh_kinematics(v, &cfg, &k, &err) || veh_kinestatic(&k, w, &ks, &err))
			exit(3);
}

__attribute__((noinline)) void rs_corner(const struct vehicle *v, int n)
{
	static struct cornering c;
	struct ks_err err;
	for (int i = 0; i < n; i++)
		if (corn_solve(v, 3.0, LOAD_PAPER, &c, &err) || !c.converged)
			exit(3);
}

/* PROGRAM --calls WHAT VEHICLE N: the calls alone (1: done, the program
 * returns *rc); 0: not that form */
static int rs_calls(int argc, char **argv, const struct vehicle veh[RS_NVEH], int *rc)
{
	int i, n;
	if (argc != 5 || strcmp(argv[1], "--calls"))
		return 0;
	i = atoi(argv[3]);
	n = atoi(argv[4]);
	*rc = 0;
	if (i < 0 || i >= RS_NVEH || n < 1)
		*rc = 2;
	else if (!strcmp(argv[2], "analyze"))
		rs_analyze(&veh[i], n);
	else
		rs_corner(&veh[i], n);
	return 1;
}

/* 1 if valgrind is on the PATH */
static int rs_have_valgrind(void)
{
	return system("valgrind --version >/dev/null 2>&1") == 0;
}

/* instructions per call of `what` (analyze, corner) on vehicle i, counted
 * by callgrind running the program `self`; -1 on failure */
static double rs_instructions(const char *self, const char *what, int i, int n)
{
	char out[] = "/tmp/rocker_speed_cg.XXXXXX", cmd[1024], line[256];
	double total = -1;
	FILE *f;
	int fd = mkstemp(out);
	if (fd < 0)
		return -1;
	close(fd);
	snprintf(cmd, sizeof cmd, "valgrind --tool=callgrind --callgrind-out-file=%s --toggle-collect=rs_%s "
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

#endif
