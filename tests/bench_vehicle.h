/* bench_vehicle.h - the timing of analyze and corner on a whole vehicle, shared by the
 * benchmarks that set a suspension type against the paper's vehicle. */
#ifndef KS_BENCH_VEHICLE_H
#define KS_BENCH_VEHICLE_H

#include "bench.h"
#include "cornering.h"
#include "vehicle.h"

#include <math.h>

/* mean and fastest of ten batches of analyze 3.0 (the kinematics and the
 * kinestatic solve at the design), in us per call */
static inline void bench_analyze(const struct vehicle *v, double *mean, double *best)
{
	struct vehicle_config cfg;
	struct vehicle_kin k;
	struct kinestatic ks;
	struct ks_err err;
	screw6 w;
	const int n = 2000;
	veh_config_design(&cfg);
	veh_cornering_wrench(v, 3.0, w);
	*mean = 0;
	*best = INFINITY;
	for (int batch = 0; batch < 10; batch++) {
		double t = bench_now();
		for (int i = 0; i < n; i++) {
			veh_kinematics(v, &cfg, &k, &err);
			veh_kinestatic(&k, w, &ks, &err);
		}
		t = (bench_now() - t) / n * 1e6;
		*mean += t / 10;
		*best = fmin(*best, t);
	}
}

/* corner 3.0 (the paper's load model) in ms per call, its iterations in *it */
static inline double bench_corner(const struct vehicle *v, int *it)
{
	static struct cornering c;
	struct ks_err err;
	const int n = 300;
	double t = bench_now();
	for (int i = 0; i < n; i++)
		corn_solve(v, 3.0, LOAD_PAPER, &c, &err);
	*it = c.iterations;
	return (bench_now() - t) / n * 1e3;
}

#endif
