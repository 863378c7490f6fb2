/* unit_lua_scan.c - the line of a field in a vehicle file's text (the line
 * a load error names): a field of the table whose constructor opens on the
 * given line, a field of a table inside it ("strut_box.N1": `key = {` and
 * `key = name {`), never a key of another table, a name in a comment or a
 * string, or the left side of `==`; 0 when there is none, or no table opens
 * on the line. */
#include "check.h"
#include "lua_scan.h"

#include <string.h>

static int at(const char *text, int line, const char *path)
{
	struct lua_text t = { text, strlen(text) };
	return lua_field_line(&t, line, path);
}

int main(void)
{
	static const char car[] =
		"-- N6 = {1, 2, 3} in a comment\n"                        /* 1 */
		"return vehicle {\n"                                      /* 2 */
		"  name = \"spring = { N6 = 1 }\",\n"                     /* 3 */
		"  front = double_wishbone {\n"                           /* 4 */
		"    contact = {1360, 770, 0}, spring = 30,\n"            /* 5 */
		"    --[[ N8 = {0, 0, 0}\n"                               /* 6 */
		"         N6 = {0, 0, 0} ]]\n"                            /* 7 */
		"    N6 = {1220, 702.5},\n"                               /* 8 */
		"    bushings = { N91 = -1 },\n"                          /* 9 */
		"    strut_box = {\n"                                     /* 10 */
		"      N1 = {{1190, 1490}, {500, 800}, {205, 355}},\n"    /* 11 */
		"      N3 = {{1, 2}, {3, 4}, {5, 6}},\n"                  /* 12 */
		"    },\n"                                                /* 13 */
		"    bar = anti { rate = (1 == 1) and 2 or 3 },\n"        /* 14 */
		"    N8 = {1359.5, 736.7, 202},\n"                        /* 15 */
		"  },\n"                                                  /* 16 */
		"  rear = multilink {\n"                                  /* 17 */
		"    N6 = {-1360, 680, 690.9}, spring = 30,\n"            /* 18 */
		"  },\n"                                                  /* 19 */
		"  mass = 1000,\n"                                        /* 20 */
		"}\n";                                                    /* 21 */

	TEST("a field of the corner's table: its own line, not the constructor's, a comment's or a string's") {
		CHECK(at(car, 4, "N6") == 8);
		CHECK(at(car, 4, "N8") == 15);
		CHECK(at(car, 4, "spring") == 5);
		CHECK(at(car, 4, "contact") == 5);
	}
	TEST("a field of a table inside it: strut_box.N3, bushings.N91, bar.rate (key = name {)") {
		CHECK(at(car, 4, "strut_box.N3") == 12);
		CHECK(at(car, 4, "strut_box.N1") == 11);
		CHECK(at(car, 4, "bushings.N91") == 9);
		CHECK(at(car, 4, "bar.rate") == 14);
		CHECK(at(car, 4, "strut_box") == 10);
		CHECK(at(car, 4, "strut_box.N2") == 10); /* the deepest part found */
	}
	TEST("only the table that opens on the line: the rear's N6, the vehicle's mass, not the front's") {
		CHECK(at(car, 17, "N6") == 18);
		CHECK(at(car, 17, "spring") == 18);
		CHECK(at(car, 2, "mass") == 20);
		CHECK(at(car, 2, "N6") == 0);      /* a key of the corners' tables, not the vehicle's */
		CHECK(at(car, 2, "front.N8") == 15);
	}
	TEST("no such field, no table opening on the line, a line past the end, an unclosed table: 0 unless found") {
		CHECK(at(car, 4, "N99") == 0);
		CHECK(at(car, 4, "missing") == 0);
		CHECK(at(car, 40, "N6") == 0);
		CHECK(at(car, 1, "N6") == 0); /* the comment's line: the next table opens on line 2 */
		CHECK(at(car, 3, "N6") == 0); /* a string's braces are no table */
		CHECK(at("x = { N6 = {1, 2", 1, "N6") == 1);
		CHECK(at("x = {\n N6 = {1, 2", 1, "N6") == 2);
		CHECK(at("", 1, "N6") == 0);
		/* a corner made of a variable's table: the call's line opens none */
		CHECK(at("local b = {\n N6 = {1, 2},\n}\nlocal f = double_wishbone(b)\nlocal r = multilink {\n N6 = {3},\n}", 4,
			"N6") == 0);
		/* a key whose value is no table ends the path there, not in the next table */
		CHECK(at("v {\n a = 5,\n b = { c = 1 },\n}", 1, "a.c") == 2);
	}
	TEST("a token never ends past the text: an unfinished string ending in a backslash") {
		static const char t[] = "x = 'abc\\";
		struct lua_text lt = { t, strlen(t) };
		size_t i = 0, a = 0, e = 0;
		int k, n = 0;
		while ((k = lua_token(&lt, &i, &a, &e)) && n++ < 10)
			CHECK(a <= e && e <= lt.len);
		CHECK(k == 0 && n == 3);
	}
	return check_report();
}
