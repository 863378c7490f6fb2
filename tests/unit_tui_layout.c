/* unit_tui_layout.c - the dashboard's layout engine (src/front/tui_layout.c)
 * on screens of given sizes, without a terminal: the room the panels have,
 * a list cut into parts of that room, every panel inside the screen and
 * none over another, one page where the width allows and the columns then
 * filling it, pages where it does not, and the output panel's rows (a
 * screen narrower than the hardpoints panel, 52 columns, clips it: not here). */
#include "check.h"
#include "tui_layout.h"

/* 1 if panels a and b of one page share a cell */
static int overlap(const struct panel *a, const struct panel *b)
{
	return a->page == b->page && a->x < b->x + b->w && b->x < a->x + a->w && a->y < b->y + b->h &&
		b->y < a->y + a->h;
}

/* the dashboard's panels for a vehicle of n hardpoints (tui.c's sizes) */
static void dashboard(struct tui_layout *l, int n, int room)
{
	tui_layout_clear(l);
	tui_layout_add_list(l, P_HARD, n, 52, room);
	tui_layout_add(l, P_CORNERS, 6, 38, 0, 0);
	tui_layout_add(l, P_SCREWS, 5, 38, 0, 0);
	tui_layout_add(l, P_RESULT, 10, 38, 0, 0);
	tui_layout_add(l, P_GEOM, 7, 38, 0, 0);
	tui_layout_add(l, P_LOADS, 9, 38, 0, 0);
}

/* every panel of the page shown inside the rows 1..room and the columns
 * 0..cols-1, and none over another */
static int placed_well(const struct tui_layout *l, int page, int room, int cols)
{
	for (int i = 0; i < l->n; i++) {
		const struct panel *p = &l->p[i];
		if (p->page < 0 || p->page >= l->pages)
			return 0;
		if (p->page != page)
			continue;
		if (p->y < 1 || p->y + p->h > 1 + room || p->x < 0 || p->x + p->w > cols || p->w < 1)
			return 0;
		for (int j = 0; j < i; j++)
			if (overlap(p, &l->p[j]))
				return 0;
	}
	return 1;
}

int main(void)
{
	static const int sizes[][2] = { { 80, 24 }, { 100, 30 }, { 120, 40 }, { 200, 60 }, { 60, 20 } };
	struct tui_layout l;
	int page;

	TEST("the panels' room: the screen less the title, rule, message, status and command rows and the output's") {
		/* the output panel keeps 3 rows at 24 lines, a quarter of the rows above 24 more */
		CHECK(tui_panel_room(24) == 24 - 5 - 3);
		CHECK(tui_panel_room(60) == 60 - 5 - (3 + 36 / 4));
		CHECK(tui_panel_room(12) == 4);
		CHECK(tui_panel_room(11) == 0); /* fewer than 4 rows: no panels */
	}
	TEST("a list of 15 rows in a room of 8: parts of 6 under their heads of 2 (6, 6, 3 rows)") {
		tui_layout_clear(&l);
		tui_layout_add_list(&l, P_HARD, 15, 52, 8);
		CHECK(l.n == 3);
		CHECK(l.p[0].from == 0 && l.p[1].from == 6 && l.p[2].from == 12);
		CHECK(l.p[0].h == 8 && l.p[1].h == 8 && l.p[2].h == 2 + 3);
	}
	TEST("at each size every panel is on a page, inside the screen, over no other; the output panel below") {
		for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
			int cols = sizes[k][0], lines = sizes[k][1], room = tui_panel_room(lines);
			dashboard(&l, 15, room);
			for (int shown = 0; shown < 4; shown++) {
				page = shown;
				dashboard(&l, 15, room);
				tui_layout_place(&l, room, cols, &page);
				CHECK(page == (shown < l.pages ? shown : 0));
				CHECK(placed_well(&l, page, room, cols));
				/* the output panel: the rows under the panels' page, its rule, and the four bars */
				CHECK(tui_layout_log_rows(&l, lines) == lines - 4 - (l.ph + 1));
				CHECK(l.ph >= 1 && l.ph <= room + 1);
			}
		}
	}
	TEST("200x60: one page, its columns filling the width (the last ends at column 200)") {
		int right = 0;
		page = 0;
		dashboard(&l, 15, tui_panel_room(60));
		tui_layout_place(&l, tui_panel_room(60), 200, &page);
		CHECK(l.pages == 1);
		for (int i = 0; i < l.n; i++)
			if (l.p[i].x + l.p[i].w > right)
				right = l.p[i].x + l.p[i].w;
		CHECK(right == 200);
	}
	TEST("80x24: more panels than one page holds: pages, each within the width, every panel on one") {
		int seen[TUI_MAXPANELS] = { 0 }, pages;
		page = 0;
		dashboard(&l, 15, tui_panel_room(24));
		tui_layout_place(&l, tui_panel_room(24), 80, &page);
		pages = l.pages;
		CHECK(pages > 1);
		for (page = 0; page < pages; page++) {
			dashboard(&l, 15, tui_panel_room(24));
			tui_layout_place(&l, tui_panel_room(24), 80, &page);
			CHECK(placed_well(&l, page, tui_panel_room(24), 80));
			for (int i = 0; i < l.n; i++)
				seen[i] += l.p[i].page == page;
		}
		for (int i = 0; i < l.n; i++)
			CHECK(seen[i] == 1);
	}
	return check_report();
}
