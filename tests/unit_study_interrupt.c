/* unit_study_interrupt.c - mc and doe stopped by Ctrl-C at a chosen step
 * (the session's interrupt flag, set from its progress hook after the K-th
 * report: on one thread the run stops at the next chunk, whatever the
 * machine's speed): the record says the samples (variants) asked and those
 * done, solved + failed = done, and its statistics and rows are those of a
 * run asked for the done ones only.  An interrupted mc said `samples
 * 300000` beside `solved 39424`. */
#include "check.h"
#include "commands.h"
#include "record.h"
#include "session.h"

#include <stdlib.h>
#include <string.h>

static struct session s;
static volatile sig_atomic_t stop;
static int reports, stop_after;

/* the progress hook: Ctrl-C after the stop_after-th report of a step */
static void progress(struct session *ss, double fraction, const char *what)
{
	(void)ss;
	(void)fraction;
	if (what && ++reports == stop_after)
		stop = 1;
}

static struct rec *run(const char *line, int after)
{
	struct rec *r = NULL;
	struct ks_err err;
	stop = 0;
	reports = 0;
	stop_after = after;
	if (cmd_exec(&s, line, &r, &err)) {
		printf("     %s: %s\n", line, err.msg);
		rec_free(r);
		return NULL;
	}
	return r;
}

static long long int_of(const struct rec *r, const char *key)
{
	const struct rec *m = rec_get(r, key);
	return m && m->type == REC_INT ? m->ival : -1;
}

static const char *label_of(const struct rec *r, const char *key)
{
	const struct rec *m = rec_get(r, key);
	return m && m->label ? m->label : "";
}

int main(void)
{
	struct rec *r, *ref;
	session_init(&s);
	s.interrupted = &stop;
	s.progress = progress;
	if (!(r = run("load vehicles/zhou2020.lua", 0)))
		return 1;
	rec_free(r);

	TEST("mc 6400 on one thread, Ctrl-C after the 2nd of its 64 chunks: 6400 asked, 300 done, the statistics of mc 300") {
		r = run("mc 6400 threads=1 seed=3 quantities=roll,K_FL", 2);
		ref = run("mc 300 threads=1 seed=3 quantities=roll,K_FL", 0);
		CHECK(r && ref);
		if (r && ref) {
			CHECK(int_of(r, "samples") == 6400);
			CHECK(int_of(r, "done") == 300);
			CHECK(int_of(r, "solved") + int_of(r, "failed") == int_of(r, "done"));
			CHECK(int_of(r, "solved") == 300);
			CHECK(!strcmp(rec_get_str(r, "interrupted", ""),
				"after 300 of 6400 samples (Ctrl-C): the statistics are of the finished ones"));
			CHECK(!strcmp(label_of(r, "samples"), "samples asked"));
			CHECK(!strcmp(label_of(r, "done"), "samples done"));
			CHECK(int_of(ref, "samples") == 300 && int_of(ref, "done") == 300 && !rec_get(ref, "interrupted"));
			CHECK(rec_get_num(r, "statistics.roll.mean", 0) == rec_get_num(ref, "statistics.roll.mean", 1));
			CHECK(rec_get_num(r, "statistics.K_FL.sd", 0) == rec_get_num(ref, "statistics.K_FL.sd", 1));
			CHECK(rec_get_num(r, "statistics.K_FL.p99", 0) == rec_get_num(ref, "statistics.K_FL.p99", 1));
		}
		rec_free(r);
		rec_free(ref);
	}
	TEST("doe of 160 variants on one thread, Ctrl-C after the 3rd chunk of 2: 8 done, the rows z = 600 .. 607") {
		r = run("doe front.N3.z 600 759 1 threads=1 quantities=K_FL", 3);
		ref = run("doe front.N3.z 600 607 1 threads=1 quantities=K_FL", 0);
		CHECK(r && ref);
		if (r && ref) {
			const struct rec *rows = rec_get(r, "rows"), *want = rec_get(ref, "rows");
			CHECK(int_of(r, "variants") == 160);
			CHECK(int_of(r, "done") == 8);
			CHECK(int_of(r, "solved") + int_of(r, "failed") == 8);
			CHECK(!strcmp(label_of(r, "variants"), "variants asked"));
			CHECK(!strcmp(rec_get_str(r, "interrupted", ""),
				"after 8 of 160 variants (Ctrl-C): the rows are the finished ones"));
			CHECK(rows && want && rows->n == 8 && want->n == 8);
			for (const struct rec *a = rows ? rows->first : NULL, *b = want ? want->first : NULL; a && b;
			     a = a->next, b = b->next) {
				CHECK(rec_get_num(a, "front_N3_z_mm", 0) == rec_get_num(b, "front_N3_z_mm", 1));
				CHECK(rec_get_num(a, "K_FL_N_per_mm", 0) == rec_get_num(b, "K_FL_N_per_mm", 1));
			}
			CHECK_NEAR(rec_get_num(rows->last, "front_N3_z_mm", 0), 607, 0);
		}
		rec_free(r);
		rec_free(ref);
	}
	session_free(&s);
	return check_report();
}
