/* unit_table.c - the table renderer on records made here: a NaN is
 * "unknown" wherever a number goes (a scalar, a vector, the corners'
 * columns, a table of rows, a chart's abscissa), never nan or -nan; an angle
 * in degrees has fixed decimals however small (never 2.6374e-04 deg), a
 * length that small keeps its digits; alike objects whose texts are too
 * long to stand side by side are shown one after the other, within 80
 * columns, each label on the line of its value. */
#include "check.h"
#include "render.h"

#include <stdlib.h>
#include <string.h>

/* the table of r (freed), and whether it holds text */
static int shows(struct rec *r, const char *text)
{
	char *t = rec_to_table(r);
	int hit = strstr(t, text) != NULL;
	if (!hit)
		printf("     no '%s' in:\n%s", text, t);
	free(t);
	return hit;
}

/* r's table has no "nan" (any case) */
static int no_nan(const struct rec *r)
{
	char *t = rec_to_table(r);
	int bad = 0;
	for (const char *p = t; *p; p++)
		if (!strncasecmp(p, "nan", 3))
			bad = 1;
	if (bad)
		printf("     a nan in:\n%s", t);
	free(t);
	return !bad;
}

static int widest(const struct rec *r)
{
	char *t = rec_to_table(r);
	int w = 0, col = 0;
	for (const char *p = t; *p; p++) {
		col = *p == '\n' ? 0 : col + 1;
		if (col > w)
			w = col;
	}
	free(t);
	return w;
}

int main(void)
{
	TEST("a NaN is unknown: scalar, vector, columns, rows, a chart's abscissa") {
		struct rec *r = rec_obj(NULL, NULL), *c, *rows;
		double v[3] = { 1.5, NAN, -2 };
		rec_label(rec_num(r, "roll", NAN, "deg"), "roll");
		rec_vec(r, "cg", v, 3, "mm");
		c = rec_obj(r, "corners");
		for (int i = 0; i < 2; i++) {
			struct rec *o = rec_obj(c, i ? "FR" : "FL");
			rec_num(o, "K", i ? 22.1871 : NAN, "N/mm");
		}
		rows = rec_arr(r, "data");
		for (int i = 0; i < 3; i++) {
			struct rec *e = rec_obj(rows, NULL);
			rec_num(e, "x", i == 1 ? NAN : i, "mm");
			rec_num(e, "y", i == 2 ? NAN : 0.5 * i, "mm");
		}
		CHECK(no_nan(r));
		CHECK(shows(r, "roll                                  unknown  deg\n"));
		CHECK(shows(r, "cg                                     1.5000      unknown      -2.0000  mm\n"));
		CHECK(shows(r, "  K                                   unknown      22.1871  N/mm\n"));
		CHECK(shows(r, "   unknown  0.5000\n    2.0000 unknown\n"));
		rec_free(r);
		/* a chart's rows: the abscissa (x) told apart by its digits */
		r = rec_obj(NULL, NULL);
		rec_str(r, "x", "ay");
		rows = rec_arr(r, "rows");
		for (int i = 0; i < 3; i++) {
			struct rec *e = rec_obj(rows, NULL);
			rec_num(e, "ay", i == 1 ? NAN : 3 + i * 1e-12, "m/s^2");
			rec_num(e, "roll", 3.05, "deg");
		}
		CHECK(no_nan(r));
		CHECK(shows(r, "                3 3.0500\n          unknown 3.0500\n   3.000000000002 3.0500\n"));
		rec_free(r);
	}

	TEST("an angle in degrees has fixed decimals however small; a small length its digits") {
		struct rec *r = rec_obj(NULL, NULL), *t;
		double small[3] = { 2.1e-4, -2.6374e-4, 1e-5 };
		rec_label(rec_num(r, "pitch_deg", -2.6374e-04, "deg"), "pitch");
		rec_label(rec_num(r, "roll_deg", 2.13e-5, "deg"), "roll");
		rec_label(rec_num(r, "heave", 2.6374e-04, "mm"), "heave");
		rec_vec(r, "angles", small, 3, "deg");
		t = rec_arr(r, "data");
		for (int i = 0; i < 2; i++) {
			struct rec *e = rec_obj(t, NULL);
			rec_num(e, "travel_mm", i, "mm");
			rec_num(e, "toe_deg", i ? -4e-5 : 3e-4, "deg");
		}
		CHECK(shows(r, "pitch                                 -0.0003  deg\n"));
		CHECK(shows(r, "roll                                   0.0000  deg\n"));   /* never -0.0000 */
		CHECK(shows(r, "heave                              2.6374e-04  mm\n"));
		CHECK(shows(r, "angles                                 0.0002      -0.0003       0.0000  deg\n"));
		CHECK(shows(r, "    1.0000  0.0000\n"));
		CHECK(shows(r, "    0.0000  0.0003\n"));
		rec_free(r);
	}

	TEST("alike objects with long texts: one after the other, within 80 columns") {
		struct rec *r = rec_obj(NULL, NULL), *ax = rec_label(rec_obj(r, "axles"), "axles");
		char *t;
		for (int i = 0; i < 2; i++) {
			struct rec *o = rec_obj(ax, i ? "rear" : "front");
			rec_label(rec_str(o, "file", i ? "tests/data/chrono/MultiLink.json" : "tests/data/chrono/Double.json"),
				"file");
			rec_label(rec_num(o, "rate", 30, "N/mm"), "spring rate");
			rec_label(rec_str(o, "note", "not taken: masses (Spindle, Upright, Upper Control Arm, Lower Control "
				"Arm); centres of mass (Upright, Upper Control Arm, Lower Control Arm); inertias"), "what was not taken");
		}
		CHECK(widest(r) <= 80);
		CHECK(shows(r, "axles\n  front\n    file                         tests/data/chrono/Double.json\n"
			"    spring rate                       30.0000  N/mm\n"
			"    what was not taken           not taken: masses (Spindle, Upright, Upper\n"
			"                                 Control Arm, Lower Control Arm); centres of\n"));
		CHECK(shows(r, "  rear\n    file                         tests/data/chrono/MultiLink.json\n"));
		rec_free(r);
		/* short texts still stand side by side (show vehicle's springs) */
		r = rec_obj(NULL, NULL);
		ax = rec_label(rec_obj(r, "springs"), "strut springs");
		for (int i = 0; i < 4; i++) {
			static const char *const names[] = { "FL", "FR", "RL", "RR" };
			struct rec *o = rec_obj(ax, names[i]);
			rec_str(o, "type", i < 2 ? "double_wishbone" : "multilink");
			rec_num(o, "rate", 30, "N/mm");
		}
		t = rec_to_table(r);
		CHECK(strstr(t, "  type         double_wishbone double_wishbone       multilink       multilink\n") != NULL);
		free(t);
		CHECK(widest(r) <= 80);
		rec_free(r);
	}
	return check_report();
}
