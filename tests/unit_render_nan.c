/* unit_render_nan.c - a number that is not finite is never written as the C
 * library writes it ("-nan", "inf"): the table shows a NaN as "unknown" (a
 * value that could not be computed, as compare and mc summary say) and an
 * infinity as "-" (as for any number it cannot show), also in a chart's key
 * column printed to as many digits as keep its rows apart (where it came out
 * as "-nan"), and the JSON null. */
#include "check.h"
#include "record.h"
#include "render.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* a chart's record: rows keyed by ay, two of them 1e-13 apart (so the key
 * column takes 14 digits), one key NaN (0/0: the sign bit set) */
static struct rec *chart(double bad)
{
	struct rec *r = rec_obj(NULL, NULL), *rows;
	static const double ay[] = { 3, 3.0000000000001, 0, 3.5 };
	rec_str(r, "x", "ay");
	rows = rec_arr(r, "rows");
	for (int i = 0; i < 4; i++) {
		struct rec *row = rec_obj(rows, NULL);
		rec_num(row, "ay", i == 2 ? bad : ay[i], "m/s^2");
		rec_num(row, "roll_deg", i == 3 ? bad : 3.05 + i, "deg");
	}
	return r;
}

int main(void)
{
	volatile double zero = 0;
	const double bad[] = { zero / zero, -(zero / zero), 1 / zero, -1 / zero };
	for (int k = 0; k < 4; k++) {
		struct rec *r = chart(bad[k]);
		char *t = rec_to_table(r), *j = rec_to_json(r);
		char name[96];
		int nan = k < 2;
		snprintf(name, sizeof name, "a chart's key column and a value %s: '%s' in the table, null in the JSON",
			k == 0 ? "0/0" : k == 1 ? "-(0/0)" : k == 2 ? "1/0" : "-1/0", nan ? "unknown" : "-");
		TEST(name) {
			CHECK(t && j);
			CHECK(t && !strstr(t, "nan") && !strstr(t, "inf"));
			CHECK(t && strstr(t, "3.0000000000001") && strstr(t, nan ? " unknown   5.0500\n" : " -   5.0500\n") &&
				strstr(t, nan ? "3.5  unknown\n" : "3.5        -\n"));
			CHECK(j && !strstr(j, "nan") && !strstr(j, "inf") && strstr(j, "{\"ay\":null,\"roll_deg\":5.05}") &&
				strstr(j, "{\"ay\":3.5,\"roll_deg\":null}"));
			if (check_current_failed)
				printf("%s", t);
		}
		free(t);
		free(j);
		rec_free(r);
	}
	return check_report();
}
