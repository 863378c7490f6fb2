/* bench_chrono.c - import of Chrono::Vehicle files (a template
 * in at most 5 ms, so that converting a file is never a wait): each template of tests/data/chrono into the paper's
 * vehicle, and the vehicle file with both axles.  Prints figures; asserts
 * nothing about time. */
#include "bench.h"
#include "chrono.h"
#include "lua_vehicle.h"

#include <stdlib.h>

int main(void)
{
	static const struct { const char *file; int axle; } runs[] = {
		{ "tests/data/chrono/MacPhersonStrut.json", KS_FRONT },
		{ "tests/data/chrono/DoubleWishbone.json", KS_FRONT },
		{ "tests/data/chrono/MultiLink.json", KS_REAR },
		{ "tests/data/chrono/vehicle/Vehicle_MacPherson.json", -1 },
	};
	static struct vehicle paper, out;
	static struct chrono_import info;
	struct ks_err err;

	if (vfile_load("vehicles/zhou2020.lua", &paper, &err)) {
		fprintf(stderr, "%s\n", err.msg);
		return 1;
	}
	for (size_t r = 0; r < sizeof runs / sizeof runs[0]; r++) {
		struct chrono_options o = { runs[r].axle, 300, NULL, NULL };
		const int n = 200;
		char name[96];
		double t = bench_now();
		for (int i = 0; i < n; i++)
			if (chrono_import(runs[r].file, &paper, &o, &out, &info, &err)) {
				fprintf(stderr, "%s\n", err.msg);
				return 1;
			}
		t = (bench_now() - t) / n;
		snprintf(name, sizeof name, "import chrono %s", strrchr(runs[r].file, '/') + 1);
		bench_report(name, t * 1e3, "ms", runs[r].axle < 0 ? "10 ms (three files)" : "5 ms");
	}
	return 0;
}
