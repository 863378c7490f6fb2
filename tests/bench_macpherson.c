/* bench_macpherson.c - the MacPherson corner against the paper's vehicle:
 * analyze (whole vehicle, per call) of both, cornering and the strut
 * optimisation of the MacPherson front (the target: analyze as fast
 * as on the paper's vehicle).  Prints figures; asserts nothing about time. */
#include "bench_vehicle.h"
#include "lua_vehicle.h"
#include "optimize.h"

#include <math.h>
#include <stdlib.h>

int main(void)
{
	static struct vehicle paper, mac;
	static struct cornering c;
	static struct opt_k_result r;
	struct ks_err err;
	double mean[2], best[2], t;
	char name[96];
	int n;

	if (vfile_load("vehicles/zhou2020.lua", &paper, &err) || vfile_load("vehicles/macpherson.lua", &mac, &err)) {
		fprintf(stderr, "%s\n", err.msg);
		return 1;
	}
	bench_analyze(&paper, &mean[0], &best[0]);
	bench_analyze(&mac, &mean[1], &best[1]);
	bench_report("analyze 3.0, the paper's vehicle (per call)", mean[0], "us", "5 us");
	bench_report("analyze 3.0, MacPherson front (per call)", mean[1], "us", "as the paper's");
	bench_report("  fastest batches: paper's", best[0], "us", "-");
	bench_report("  fastest batches: MacPherson", best[1], "us", "-");
	n = 300;
	t = bench_now();
	for (int i = 0; i < n; i++)
		corn_solve(&mac, 3.0, LOAD_PAPER, &c, &err);
	t = (bench_now() - t) / n;
	snprintf(name, sizeof name, "corner 3.0 MacPherson, %d iterations", c.iterations);
	bench_report(name, t * 1e3, "ms", "1 ms");
	n = 20;
	t = bench_now();
	for (int i = 0; i < n; i++)
		if (opt_strut_K(&mac, KS_FRONT, NULL, &r, &err)) {
			fprintf(stderr, "%s\n", err.msg);
			return 1;
		}
	t = (bench_now() - t) / n;
	snprintf(name, sizeof name, "opt strut front MacPherson: K %.3f -> %.3f", r.a.K_before, r.a.K_after);
	bench_report(name, t * 1e3, "ms", "20 ms");
	return 0;
}
