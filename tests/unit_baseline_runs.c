/* unit_baseline_runs.c - the dashboard's records of the baseline's design
 * (dash_records.c, its changes since the baseline): the baseline's own
 * figures, the live model and its cornering untouched, made once and kept
 * until the baseline or the AY changes. */
#include "check.h"
#include "commands.h"
#include "dash_records.h"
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

/* a mark on each kept record of the baseline: still there after an update
 * that kept them, gone from records made again */
static void mark(struct dash_records *d)
{
	rec_bool(d->bgeo, "kept_mark", 1);
	rec_bool(d->bana, "kept_mark", 1);
	rec_bool(d->bcorn, "kept_mark", 1);
}

static int marked(const struct rec *r)
{
	return r && rec_get(r, "kept_mark") != NULL;
}

int main(void)
{
	struct dash_records d;
	struct rec *r = NULL;

	memset(&d, 0, sizeof d);
	session_init(&s);
	if (!(r = run("load vehicles/zhou2020.lua")))
		return 1;
	rec_free(r);

	TEST("no baseline yet: the live model's records, none of a baseline") {
		dash_records_update(&s, &d);
		CHECK(d.hp && d.veh && d.corners && d.geo && d.ana && !d.err[0]);
		CHECK(!d.cmp && !d.bgeo && !d.bana && !d.bcorn);
		CHECK_NEAR(rec_get_num(d.ana, "corners.FL.K", 0), 22.1871, 5e-5);
	}
	rec_free(run("baseline"));
	rec_free(run("set front.N3 dz=+28"));
	rec_free(run("corner 3.0"));

	TEST("analyze 3 of the baseline: the paper's K FL 22.187 N/mm; the live model's 22.721 (N3 28 mm up)") {
		struct vehicle before = s.model.veh;
		struct cornering *corn = s.cornering;
		double roll = corn ? corn->final.roll : 0;
		dash_records_update(&s, &d);
		CHECK(d.cmp && d.bgeo && d.bana && d.bcorn);
		CHECK_NEAR(rec_get_num(d.bana, "ay", 0), 3.0, 1e-15);
		CHECK_NEAR(rec_get_num(d.bana, "corners.FL.K", 0), 22.1871, 5e-5);
		CHECK_NEAR(rec_get_num(d.ana, "corners.FL.K", 0), 22.7209, 5e-5);
		CHECK(!memcmp(&before, &s.model.veh, sizeof before));
		CHECK(s.cornering == corn && corn && corn->final.roll == roll);
	}
	TEST("corner 3 of the baseline: the paper's roll 3.0526 deg; the live cornering stays the live model's") {
		double roll = s.cornering ? s.cornering->final.roll : 0;
		CHECK_NEAR(rec_get_num(d.bcorn, "roll_deg", 0), 3.0526, 5e-5);
		CHECK(s.cornering && s.cornering->final.roll == roll);
		CHECK(fabs(roll * 180 / M_PI - 3.0526) > 1e-3);
		CHECK(fabs(rec_get_num(d.corn, "roll_deg", 0) - 3.0526) > 1e-3);
	}
	TEST("the baseline's records are made once: kept while the baseline and the AY stay") {
		mark(&d);
		rec_free(run("select FL"));
		rec_free(run("analyze 1"));
		dash_records_update(&s, &d);
		CHECK(marked(d.bgeo) && marked(d.bana) && marked(d.bcorn));
		CHECK_NEAR(rec_get_num(d.bana, "corners.FL.K", 0), 22.1871, 5e-5);
		CHECK(!marked(d.ana) && !marked(d.geo));
	}
	TEST("another AY: the baseline's records made again at it (corner 2: analyze and corner at 2)") {
		rec_free(run("corner 2"));
		dash_records_update(&s, &d);
		CHECK(!marked(d.bgeo) && !marked(d.bana) && !marked(d.bcorn));
		CHECK_NEAR(rec_get_num(d.bana, "ay", 0), 2.0, 1e-15);
		CHECK_NEAR(rec_get_num(d.bcorn, "ay", 0), 2.0, 1e-15);
		CHECK_NEAR(rec_get_num(d.bana, "corners.FL.K", 0), 22.1871, 5e-5);
	}
	TEST("a new baseline: its records made again, the moved design's K FL on it") {
		mark(&d);
		rec_free(run("baseline"));
		dash_records_update(&s, &d);
		CHECK(!marked(d.bgeo) && !marked(d.bana) && !marked(d.bcorn));
		CHECK_NEAR(rec_get_num(d.bana, "corners.FL.K", 0), 22.7209, 5e-5);
	}
	TEST("baseline clear: no records of a baseline") {
		rec_free(run("baseline clear"));
		dash_records_update(&s, &d);
		CHECK(!d.cmp && !d.bgeo && !d.bana && !d.bcorn);
		CHECK(d.hp && d.ana);
	}
	dash_records_free(&d);
	session_free(&s);
	return check_report();
}
