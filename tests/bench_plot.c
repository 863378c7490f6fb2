/* bench_plot.c - the sweeps through the command layer itself:
 * `sweep ay 0 7 0.1` (71 converged cornering solves, target 100 ms) and
 * `sweep front.N3 z 600 750 1` (151 what-if steps, target 50 ms), building
 * the charts (export), and a whole plot with gnuplot.  Prints figures;
 * asserts nothing about time. */
#include "bench.h"
#include "commands.h"

#include <stdlib.h>
#include <sys/stat.h>

/* mean and fastest time of n runs of a command, ms; rows of the last run */
static int run(struct session *s, const char *line, int n, double *mean, double *fastest, int *rows)
{
	double t0 = bench_now();
	*fastest = 1e30;
	*rows = 0;
	for (int i = 0; i < n; i++) {
		struct ks_err err;
		struct rec *r = NULL;
		double t1 = bench_now();
		if (cmd_exec(s, line, &r, &err)) {
			fprintf(stderr, "%s: %s\n", line, err.msg);
			return -1;
		}
		t1 = bench_now() - t1;
		*fastest = t1 < *fastest ? t1 : *fastest;
		{
			const struct rec *rw = rec_get(r, "rows");
			*rows = !rw ? 0 : rw->type == REC_INT ? (int)rw->ival : rw->n;
		}
		rec_free(r);
	}
	*mean = (bench_now() - t0) / n * 1e3;
	*fastest *= 1e3;
	return 0;
}

int main(void)
{
	static struct session s;
	static const struct { const char *line, *target; int n; } cases[] = {
		{ "sweep ay 0 7 0.1", "100 ms", 20 },
		{ "sweep front.N3 z 600 750 1", "50 ms", 20 },
		{ "sweep front.N3 z 600 750 1 corner", "-", 5 },
		{ "export gradient 0 7 0.5 build/tests/out/bench_plot.csv", "-", 20 },
		{ "export geometry build/tests/out/bench_plot.csv", "-", 50 },
		{ "plot gradient 0 7 to build/tests/out/bench_plot.png", "-", 3 }, /* gnuplot included */
	};
	struct ks_err err;
	struct rec *r = NULL;

	mkdir("build/tests/out", 0777);
	session_init(&s);
	if (cmd_exec(&s, "load vehicles/zhou2020.lua", &r, &err)) {
		fprintf(stderr, "%s\n", err.msg);
		return 1;
	}
	rec_free(r);
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		char name[96];
		double mean, fastest;
		int rows = 0;
		if (run(&s, cases[i].line, cases[i].n, &mean, &fastest, &rows))
			continue; /* (no gnuplot: that figure is left out) */
		snprintf(name, sizeof name, "%s (%d rows)", cases[i].line, rows);
		bench_report(name, mean, "ms", cases[i].target);
		snprintf(name, sizeof name, "  fastest of %d", cases[i].n);
		bench_report(name, fastest, "ms", cases[i].target);
	}
	session_free(&s);
	return 0;
}
