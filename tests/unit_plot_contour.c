/* unit_plot_contour.c - the gnuplot script of a contour chart (plot gg)
 * on grids of fields written here: its levels are round numbers inside
 * each field's range (about 10 of them, 6 in a text chart), its grid goes
 * to gnuplot one scan of y at a time, and each level's value is written
 * where that level crosses a line of the grid: the field computed here at
 * the label's place is the level, and no value lies on top of another (one
 * that would is moved to the next line). */
#include "check.h"
#include "plot.h"

#include <stdlib.h>
#include <string.h>

/* the two fields over x = AY and y = AX: one changes mostly across (as
 * the roll), the other mostly up (as the pitch) */
static double across(double x, double y) { return 1.3 * x + 0.05 * y; }
static double up(double x, double y) { return 0.2 * y + 0.01 * x * x - 0.09; }

/* rows of x from -5 to 5 in each y from y0 to y1, by 1 */
static struct rec *grid(int y0, int y1)
{
	struct rec *rows = rec_arr(NULL, "rows");
	for (int y = y0; y <= y1; y++)
		for (int x = -5; x <= 5; x++) {
			struct rec *r = rec_obj(rows, NULL);
			rec_num(r, "ax", y, "m/s^2");
			rec_num(r, "ay", x, "m/s^2");
			rec_num(r, "roll_deg", across(x, y), "deg");
			rec_num(r, "pitch_deg", up(x, y), "deg");
		}
	return rows;
}

static void spec_of(struct plot_spec *sp, int text_rows)
{
	memset(sp, 0, sizeof *sp);
	snprintf(sp->name, sizeof sp->name, "gg");
	snprintf(sp->title, sizeof sp->title, "a contour chart");
	sp->contour = 1;
	sp->x = "ay";
	sp->y = "ax";
	sp->npanels = 1;
	sp->nseries = 2;
	sp->text_rows = text_rows;
	sp->series[0] = (struct plot_series){ .column = "roll_deg", .title = "roll" };
	sp->series[1] = (struct plot_series){ .column = "pitch_deg", .title = "pitch" };
}

/* the script's lines "set cntrparam levels discrete ..." (the k-th) as text */
static const char *levels(const char *script, int k, char *buf, size_t n)
{
	const char *p = script;
	for (int i = 0; i <= k; i++, p++)
		if (!(p = strstr(p, "set cntrparam levels discrete ")))
			return "";
	p += strlen("set cntrparam levels discrete ") - 1;
	snprintf(buf, n, "%.*s", (int)strcspn(p, "\n"), p);
	return buf;
}

struct label {
	double v, x, y;
	int lt;
};

/* the values written on the chart */
static int labels(const char *script, struct label *l, int max)
{
	int n = 0;
	for (const char *p = script; (p = strstr(p, "set label '")) && n < max; p++)
		if (sscanf(p, "set label '%lf' at %lf,%lf center front tc lt %d", &l[n].v, &l[n].x, &l[n].y, &l[n].lt) == 4)
			n++;
	return n;
}

/* the script's datablock: its rows and its blank lines (between scans) */
static void datablock(const char *script, int *rows, int *blanks)
{
	const char *p = strstr(script, "$data << EOD\n"), *end = p ? strstr(p, "\nEOD\n") : NULL;
	*rows = *blanks = 0;
	if (!p || !end)
		return;
	for (p += strlen("$data << EOD\n"); p <= end; p = strchr(p, '\n') + 1) {
		if (*p == '\n')
			++*blanks;
		else
			++*rows;
	}
}

static void check_labels(const struct label *l, int n, int text)
{
	int of[2] = { 0, 0 };
	for (int i = 0; i < n; i++) {
		CHECK(l[i].lt == 1 || l[i].lt == 2);
		if (l[i].lt == 1) { /* on the line a quarter up: y = -2 of -5 .. 5 (index 3 of 10) */
			CHECK_NEAR(across(l[i].x, l[i].y), l[i].v, 1e-9);
			CHECK_NEAR(l[i].y, -2, 0);
		} else { /* on a column three quarters across (x = 3, index 8 of 10), or one inside the frame */
			CHECK_NEAR(up(l[i].x, l[i].y), l[i].v, 1e-9);
			CHECK(l[i].x == floor(l[i].x) && fabs(l[i].x) <= 4);
		}
		of[l[i].lt - 1]++;
		for (int j = 0; j < i; j++) /* clear of each other: 3 % (6 %) of the width or 4 % (10 %) of the height */
			CHECK(fabs(l[i].x - l[j].x) >= (text ? 0.6 : 0.3) - 1e-12 ||
				fabs(l[i].y - l[j].y) >= (text ? 1.0 : 0.4) - 1e-12);
	}
	CHECK(of[0] > 0 && of[1] > 0);
}

int main(void)
{
	TEST("a chart to a file: about 10 round levels inside each range, each one's value on it") {
		struct rec *rows = grid(-5, 5);
		struct plot_spec sp;
		struct label l[64];
		char buf[256], *s;
		int n, nrows, blanks;
		spec_of(&sp, 0);
		s = plot_script(&sp, rows);
		/* across: -6.75 .. 6.75, by 1 (none within a twentieth of the ends);
		 * up: -1.09 .. 1.16, by 0.2 */
		CHECK(!strcmp(levels(s, 0, buf, sizeof buf), "-6,-5,-4,-3,-2,-1,0,1,2,3,4,5,6"));
		CHECK(!strcmp(levels(s, 1, buf, sizeof buf), "-0.8,-0.6,-0.4,-0.2,0,0.2,0.4,0.6,0.8,1"));
		datablock(s, &nrows, &blanks);
		CHECK(nrows == 121 && blanks == 10);
		n = labels(s, l, 64);
		CHECK(n == 23);
		check_labels(l, n, 0);
		/* up's -0.4 crosses x = 3 at y = -2, where across's 4 is written
		 * (x = 4.1 / 1.3 = 3.15): it goes to the next column, x = 2 (y = -1.75),
		 * clear of across's 2 and 3 (x = 1.62, 2.38) */
		for (int i = 0; i < n; i++)
			if (l[i].lt == 2 && l[i].v == -0.4)
				CHECK(l[i].x == 2 && l[i].y == -1.75);
			else if (l[i].lt == 2)
				CHECK(l[i].x == 3);
		CHECK(strstr(s, "set view map\nset contour base\nunset surface\n") != NULL);
		CHECK(strstr(s, "splot $data using 2:1:3 with lines notitle") && strstr(s, "splot $data using 2:1:4"));
		free(s);
		rec_free(rows);
	}
	TEST("a chart in the terminal: about 6 levels, values a row apart") {
		struct rec *rows = grid(-5, 5);
		struct plot_spec sp;
		struct label l[64];
		char buf[256], *s;
		int n;
		spec_of(&sp, 24);
		s = plot_script(&sp, rows);
		CHECK(!strcmp(levels(s, 0, buf, sizeof buf), "-6,-4,-2,0,2,4,6"));
		CHECK(!strcmp(levels(s, 1, buf, sizeof buf), "-0.5,0,0.5,1"));
		n = labels(s, l, 64);
		CHECK(n == 11);
		check_labels(l, n, 1);
		free(s);
		rec_free(rows);
	}
	TEST("a flat field has no levels and no values, and keeps its key") {
		struct rec *rows = rec_arr(NULL, "rows");
		struct plot_spec sp;
		char *s;
		for (int y = 0; y < 3; y++)
			for (int x = 0; x < 3; x++) {
				struct rec *r = rec_obj(rows, NULL);
				rec_num(r, "ax", y, "m/s^2");
				rec_num(r, "ay", x, "m/s^2");
				rec_num(r, "roll_deg", x, "deg");
				rec_num(r, "pitch_deg", 0.25, "deg");
			}
		spec_of(&sp, 0);
		s = plot_script(&sp, rows);
		CHECK(strstr(s, "splot $data using 2:1:4") == NULL);
		CHECK(strstr(s, "tc lt 2") == NULL);
		CHECK(strstr(s, "NaN with lines lt 2 title 'pitch'") != NULL);
		CHECK(strstr(s, "$c0 using 1:2 with lines lt 1 title 'roll'") != NULL);
		free(s);
		rec_free(rows);
	}
	return check_report();
}
