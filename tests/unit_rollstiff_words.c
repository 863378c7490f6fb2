/* unit_rollstiff_words.c - the words of the bars, tyres and bushings in the
 * grammar: set's elastic parts (one rate or three coordinates) with their
 * messages and completion, and the records' table layout within 80 columns. */
#include "check.h"
#include "commands.h"
#include "render.h"

#include <stdlib.h>
#include <string.h>

static struct session s;

/* the candidates for the word after words[0..n-1] hold want (or, with 0, do not) */
static int offers(int n, const char *const *words, const char *want)
{
	int files, hit = 0;
	char **v = cmd_complete(&s, n, (char **)words, &files);
	for (int i = 0; v && v[i]; i++)
		hit |= !strcmp(v[i], want);
	gram_free_list(v);
	return hit;
}

static int fails_with(const char *line, const char *msg)
{
	struct rec *r = NULL;
	struct ks_err err;
	int ok = cmd_exec(&s, line, &r, &err) != KS_OK && strstr(err.msg, msg);
	if (!ok)
		printf("     %s: %s\n", line, r ? "(ran)" : err.msg);
	rec_free(r);
	return ok;
}

static int runs(const char *line)
{
	struct rec *r = NULL;
	struct ks_err err;
	enum ks_status st = cmd_exec(&s, line, &r, &err);
	if (st)
		printf("     %s: %s\n", line, err.msg);
	rec_free(r);
	return st == KS_OK;
}

/* the widest line of a command's table */
static int widest(const char *line)
{
	struct rec *r = NULL;
	struct ks_err err;
	int w = 0, n = 0;
	char *t;
	if (cmd_exec(&s, line, &r, &err))
		return 1000;
	t = rec_to_table(r);
	for (const char *p = t; *p; p++)
		if (*p == '\n') {
			if (n > w)
				w = n;
			n = 0;
		} else {
			n++;
		}
	free(t);
	rec_free(r);
	return w;
}

int main(void)
{
	static const char *const set[] = { "set" }, *const sweep[] = { "sweep" };
	session_init(&s);
	TEST("set: the elastic vehicle loads") {
		CHECK(runs("load vehicles/elastic_zhou2020.lua"));
	}
	TEST("elastic vehicle: the stiffer rear bushing (8000 N/mm) is the toe link's, N8-N9, as its comment says") {
		const struct susp_layout *L = susp_layout(s.model.veh.corner[KS_RL].kind);
		CHECK(L->tie_rod == 2 && !strcmp(L->pt[L->chain[L->tie_rod].b], "N9"));
		for (int k = 0; k < SUSP_NWRENCH; k++)
			CHECK(s.model.veh.corner[KS_RL].bushing[k] == (k == L->tie_rod ? 8000 : 5000));
	}
	TEST("set completes the elastic parts: the rates, each link's bushing by its body joint, the bar where there is one") {
		CHECK(offers(1, set, "front.tyre_rate"));
		CHECK(offers(1, set, "FL.bushing"));
		CHECK(offers(1, set, "front.bushings.N51"));
		CHECK(offers(1, set, "front.bushings.N7"));
		CHECK(offers(1, set, "RL.bushings.N13"));
		CHECK(!offers(1, set, "RL.bushings.N12")); /* a link's carrier end is no key */
		CHECK(offers(1, set, "front.antiroll_bar.rate"));
		CHECK(offers(1, set, "FR.antiroll_bar.pivot"));
		CHECK(offers(1, set, "front.antiroll_bar.link"));
		CHECK(!offers(1, set, "rear.antiroll_bar.rate")); /* no rear bar */
		CHECK(offers(1, set, "front.N3") && offers(1, set, "front.upper_ball_joint"));
	}
	TEST("sweep POINT completes hardpoints only") {
		CHECK(offers(1, sweep, "front.N3"));
		CHECK(!offers(1, sweep, "front.tyre_rate"));
	}
	TEST("set: a rate takes one RATE in its unit, a bar's point X Y Z; messages as for hardpoints") {
		CHECK(fails_with("set front.tyre_rate", "set: RATE (N/mm) is missing; usage: set POINT RATE"));
		CHECK(fails_with("set front.tyre_rate 150 2 3", "set: one word too many ('2'); usage: set POINT RATE"));
		CHECK(fails_with("set front.antiroll_bar.rate stiff",
			"set: RATE (N m/deg) must be a finite number, not 'stiff'; usage: set POINT RATE"));
		CHECK(fails_with("set front.antiroll_bar.pivot 1200 560", "set: X, Y and Z go together (all or none); usage: "
			"set POINT [X Y Z] [dx=MM] [dy=MM] [dz=MM]"));
		CHECK(fails_with("set front.tyre_ratio 150 1 1", "set front.tyre_ratio: unknown hardpoint 'tyre_ratio' "
			"(a double wishbone has contact, N1, N3"));
		CHECK(fails_with("set front.tyre_ratio 150 1 1", "; the other parts are tyre_rate, bushing, bushings.JOINT, "
			"antiroll_bar.rate, heave_spring.rate, antiroll_bar.pivot, antiroll_bar.arm, antiroll_bar.link, rocker.rod1"));
		CHECK(fails_with("sweep front.tyre_rate z 1 2 1", "sweep front.tyre_rate: unknown hardpoint 'tyre_rate'"));
		CHECK(fails_with("set front.bushings 5000", "unknown hardpoint 'bushings'"));
	}
	TEST("set: each part changes the model as said, and undo takes it back") {
		const struct vehicle *v = &s.model.veh;
		CHECK(runs("set front.tyre_rate 180"));
		CHECK(v->corner[KS_FL].tyre_rate == 180 && v->corner[KS_FR].tyre_rate == 180 && v->corner[KS_RL].tyre_rate == 150);
		CHECK(runs("set RL.bushings.N7 9000"));
		CHECK(v->corner[KS_RL].bushing[1] == 9000 && v->corner[KS_RR].bushing[1] == 5000);
		CHECK(runs("set FR.antiroll_bar.rate 25")); /* one bar: both ends */
		CHECK(v->corner[KS_FL].bar.rate == 25 && v->corner[KS_FR].bar.rate == 25);
		CHECK(runs("set front.antiroll_bar.pivot 1200 570 230"));
		CHECK(v->corner[KS_FL].bar.pivot[1] == 570 && v->corner[KS_FR].bar.pivot[1] == -570);
		CHECK(!strcmp(s.model.undo[s.model.nundo - 1].what, "set front.antiroll_bar.pivot 1200 570 230"));
		CHECK(!strcmp(s.model.undo[s.model.nundo - 2].what, "set FR.antiroll_bar.rate 25"));
		for (int i = 0; i < 4; i++)
			CHECK(runs("undo"));
		CHECK(v->corner[KS_FL].tyre_rate == 150 && v->corner[KS_RL].bushing[1] == 5000 && v->corner[KS_FL].bar.rate == 20);
		CHECK(v->corner[KS_FR].bar.pivot[1] == -560);
	}
	TEST("tables of 80 columns at most: analyze's and corner's new sections, compliance") {
		CHECK(widest("compliance") <= 80);
		CHECK(widest("compliance FL") <= 80);
		CHECK(runs("load vehicles/zhou2020.lua"));
		CHECK(runs("set front.bushing 5000"));
		CHECK(widest("compliance front") <= 80);
	}
	session_free(&s);
	return check_report();
}
