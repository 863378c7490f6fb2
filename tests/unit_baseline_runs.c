/* unit_baseline_runs.c - a command run on the baseline's design
 * (cmd_exec_baseline, the dashboard's changes since the baseline): the
 * baseline's own figures, the live model and its cornering untouched, each
 * line solved once until the baseline changes, and the refusals. */
#include "check.h"
#include "commands.h"
#include "record.h"
#include "session.h"

#include <stdlib.h>
#include <string.h>

static struct session s;

static struct rec *run(const char *line)
{
	struct rec *r = NULL;
	struct ks_err err;
	if (cmd_exec(&s, line, &r, &err)) {
		printf("     %s: %s\n", line, err.msg);
		rec_free(r);
		return NULL;
	}
	return r;
}

int main(void)
{
	struct ks_err err;
	struct rec *r = NULL, *live = NULL;

	session_init(&s);
	if (!(r = run("load vehicles/zhou2020.lua")))
		return 1;
	rec_free(r);

	TEST("no baseline yet: refused, saying how to pin one") {
		CHECK(cmd_exec_baseline(&s, "analyze 3", &r, &err) == KS_EINPUT && r == NULL);
		CHECK(strstr(err.msg, "no baseline yet") != NULL);
	}
	rec_free(run("baseline"));
	rec_free(run("set front.N3 dz=+28"));
	rec_free(run("corner 3.0"));

	TEST("analyze 3 on the baseline: the paper's K FL 22.187 N/mm; the live model's 22.721 (N3 28 mm up)") {
		struct vehicle before = s.model.veh;
		struct cornering *corn = s.cornering;
		double roll = corn ? corn->final.roll : 0;
		CHECK(cmd_exec_baseline(&s, "analyze 3", &r, &err) == KS_OK);
		CHECK_NEAR(rec_get_num(r, "corners.FL.K", 0), 22.1871, 5e-5);
		live = run("analyze 3");
		CHECK_NEAR(rec_get_num(live, "corners.FL.K", 0), 22.7209, 5e-5);
		CHECK(!memcmp(&before, &s.model.veh, sizeof before));
		CHECK(s.cornering == corn && corn && corn->final.roll == roll);
		rec_free(r);
		rec_free(live);
	}
	TEST("corner 3 on the baseline: the paper's roll 3.0526 deg; the live cornering stays the live model's") {
		double roll = s.cornering ? s.cornering->final.roll : 0;
		CHECK(cmd_exec_baseline(&s, "corner 3 model=paper", &r, &err) == KS_OK);
		CHECK_NEAR(rec_get_num(r, "roll_deg", 0), 3.0526, 5e-5);
		CHECK(s.cornering && s.cornering->final.roll == roll);
		CHECK(fabs(roll * 180 / M_PI - 3.0526) > 1e-3);
		rec_free(r);
	}
	TEST("a line is solved once: the second answer is the kept record's copy; four lines are kept at most") {
		int n = s.nbaseline_runs;
		CHECK(n == 2);
		CHECK(cmd_exec_baseline(&s, "analyze 3", &r, &err) == KS_OK);
		CHECK(s.nbaseline_runs == n);
		CHECK_NEAR(rec_get_num(r, "corners.FL.K", 0), 22.1871, 5e-5);
		rec_free(r);
		for (int i = 1; i <= 4; i++) {
			char line[32];
			snprintf(line, sizeof line, "analyze %d", i);
			CHECK(cmd_exec_baseline(&s, line, &r, &err) == KS_OK);
			rec_free(r);
		}
		CHECK(s.nbaseline_runs == SESSION_BASELINE_RUNS);
		/* the oldest kept went first: corner 3 is solved again, and right */
		CHECK(cmd_exec_baseline(&s, "corner 3 model=paper", &r, &err) == KS_OK);
		CHECK_NEAR(rec_get_num(r, "roll_deg", 0), 3.0526, 5e-5);
		rec_free(r);
	}
	TEST("a new baseline forgets the kept records: the moved design's K FL 22.721 on it") {
		rec_free(run("baseline"));
		CHECK(s.nbaseline_runs == 0);
		CHECK(cmd_exec_baseline(&s, "analyze 3", &r, &err) == KS_OK);
		CHECK_NEAR(rec_get_num(r, "corners.FL.K", 0), 22.7209, 5e-5);
		rec_free(r);
	}
	TEST("a command that changes the model is refused, the model as it was; an unknown one named") {
		struct vehicle before = s.model.veh;
		CHECK(cmd_exec_baseline(&s, "set front.N3 dz=1", &r, &err) == KS_EINPUT && r == NULL);
		CHECK(strstr(err.msg, "set changes the model") != NULL);
		CHECK(!memcmp(&before, &s.model.veh, sizeof before));
		CHECK(cmd_exec_baseline(&s, "wobble", &r, &err) == KS_EINPUT && strstr(err.msg, "wobble"));
		CHECK(cmd_exec_baseline(&s, "analyze banana", &r, &err) == KS_EINPUT && r == NULL);
		CHECK(!memcmp(&before, &s.model.veh, sizeof before));
	}
	TEST("baseline clear: nothing kept, and refused again") {
		rec_free(run("baseline clear"));
		CHECK(s.nbaseline_runs == 0);
		CHECK(cmd_exec_baseline(&s, "analyze 3", &r, &err) == KS_EINPUT);
	}
	session_free(&s);
	return check_report();
}
