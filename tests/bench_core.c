/* bench_core.c - analyze and corner: time per call on one core, the mean
 * of 40 short batches and the fastest batch (the machine is shared: the
 * fastest is the one least disturbed). */
#include "bench.h"
#include "cornering.h"
#include "lua_vehicle.h"

#include <stdlib.h>

static struct vehicle v;
static struct cornering corn;

struct run {
	double mean, best;
};

static void analyze_once(const screw6 w)
{
	struct vehicle_config cfg;
	struct vehicle_kin k;
	struct kinestatic ks;
	struct ks_err err;
	veh_config_design(&cfg);
	veh_kinematics(&v, &cfg, &k, &err);
	veh_kinestatic(&k, w, &ks, &err);
}

/* 40 batches of n calls of analyze (lc NULL) or of the load case lc */
static struct run timed(const struct load_case *lc, int n, const screw6 w)
{
	struct run r = { 0, 1e9 };
	struct ks_err err;
	for (int batch = 0; batch < 40; batch++) {
		double t0 = bench_now(), t;
		for (int i = 0; i < n; i++) {
			if (!lc)
				analyze_once(w);
			else
				corn_solve_lc(&v, lc, CORN_MAXITER, &corn, &err);
		}
		t = (bench_now() - t0) / n;
		r.mean += t / 40;
		if (t < r.best)
			r.best = t;
	}
	return r;
}

int main(void)
{
	struct ks_err err;
	struct run r;
	screw6 w;
	double t0, t;
	int n;

	if (vfile_load("vehicles/zhou2020.lua", &v, &err)) {
		fprintf(stderr, "%s\n", err.msg);
		return 1;
	}
	veh_cornering_wrench(&v, 3.0, w);
	r = timed(NULL, 1000, w);
	bench_report("analyze 3.0 (whole vehicle, per call)", r.mean * 1e6, "us", "5 us");
	bench_report("  fastest batch of 1000", r.best * 1e6, "us", "5 us");
	for (int ay = 1; ay <= 7; ay += 2) {
		char name[64];
		struct load_case lc;
		corn_load_case(&v, ay, 0, LOAD_PAPER, &lc);
		r = timed(&lc, 20, w);
		snprintf(name, sizeof name, "corner %d.0 converged, %d iterations", ay, corn.iterations);
		bench_report(name, r.mean * 1e6, "us", ay == 3 ? "50 us" : "1000 us");
		if (ay == 3)
			bench_report("  fastest batch of 20", r.best * 1e6, "us", "50 us");
	}
	{
		/* the other load cases (model linkage, bias 0.6) */
		static const struct { const char *name; double ay, ax; int inboard, gravity; enum load_model m; const char *target; } cases[] = {
			{ "brake 5 (outboard)", 0, -5, 0, 0, LOAD_LINKAGE, "50 us" },
			{ "brake 5 brakes=inboard", 0, -5, 1, 0, LOAD_LINKAGE, "50 us" },
			{ "accel 3 (rear drive)", 0, 3, 0, 0, LOAD_LINKAGE, "50 us" },
			{ "corner 3 ax=-4", 3, -4, 0, 0, LOAD_LINKAGE, "50 us" },
			{ "corner 3 gravity=on", 3, 0, 0, 1, LOAD_PAPER, "60 us" },
			{ "corner 3 gravity=on model=linkage", 3, 0, 0, 1, LOAD_LINKAGE, "60 us" },
		};
		for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
			char name[96];
			struct load_case lc;
			corn_load_case(&v, cases[k].ay, cases[k].ax, cases[k].m, &lc);
			lc.brakes[0] = lc.brakes[1] = cases[k].inboard ? KS_BRAKES_INBOARD : KS_BRAKES_OUTBOARD;
			lc.gravity = cases[k].gravity;
			r = timed(&lc, 20, w);
			snprintf(name, sizeof name, "%s, %d iterations", cases[k].name, corn.iterations);
			bench_report(name, r.mean * 1e6, "us", cases[k].target);
			bench_report("  fastest batch of 20", r.best * 1e6, "us", cases[k].target);
		}
	}
	n = 20;
	t0 = bench_now();
	for (int i = 0; i < n; i++)
		corn_check(&v, 3, LOAD_PAPER, &corn, &err);
	t = (bench_now() - t0) / n;
	bench_report("corner 3.0 check (exact Newton, for comparison)", t * 1e3, "ms", "-");
	return 0;
}
