/* tui_layout.c - the dashboard's layout engine (see tui_layout.h). */
#include "tui_layout.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define OUT_MIN 3       /* the output panel's rows at least (at 24 rows; more on taller screens) */

const char *const tui_panel_names[P_NKINDS] = { "hardpoints", "corners", "screws", "cornering", "wheel",
	"roll-loads", "notes" };

int tui_panel_room(int lines)
{
	int out = OUT_MIN + (lines > 24 ? (lines - 24) / 4 : 0), ph = lines - 5 - out;
	return ph >= 4 ? ph : 0;
}

void tui_layout_clear(struct tui_layout *l)
{
	l->n = 0;
	l->pages = 1;
	l->ph = 0;
}

void tui_layout_add(struct tui_layout *l, int kind, int h, int w, int from, int count)
{
	struct panel *p;
	if (l->n >= TUI_MAXPANELS || h <= 0)
		return;
	p = &l->p[l->n++];
	memset(p, 0, sizeof *p);
	p->kind = kind;
	p->h = h;
	p->w = w;
	p->from = from;
	p->count = count;
}

void tui_layout_add_list(struct tui_layout *l, int kind, int n, int w, int room)
{
	int per = room - 2;
	for (int from = 0; per > 0 && from < n; from += per)
		tui_layout_add(l, kind, 2 + (n - from < per ? n - from : per), w, from, per);
}

/* Put the panels down columns at most lim rows tall, the columns side by
 * side while the width lasts, then on the next page; the pages it takes. */
static int pack(struct tui_layout *l, int lim, int cols)
{
	int page = 0, x = 0, y = 0, cw = 0;
	for (int i = 0; i < l->n; i++) {
		struct panel *p = &l->p[i];
		if (y > 0 && y + p->h > lim) { /* the next column */
			x += cw + 1;
			y = 0;
			cw = 0;
		}
		if (x > 0 && x + p->w > cols - 1) { /* the next page */
			page++;
			x = y = cw = 0;
		}
		p->page = page;
		p->x = x;
		p->y = y;
		y += p->h;
		if (p->w > cw)
			cw = p->w;
	}
	return page + 1;
}

void tui_layout_place(struct tui_layout *l, int room, int cols, int *page)
{
	/* the lowest column height that puts every panel on one page, else
	 * pages of columns as tall as the room */
	{
		int tallest = 0, lim;
		for (int i = 0; i < l->n; i++) {
			if (l->p[i].h > room)
				l->p[i].h = room;
			if (l->p[i].h > tallest)
				tallest = l->p[i].h;
		}
		for (lim = tallest; lim < room && pack(l, lim, cols) > 1; lim++)
			;
		l->pages = pack(l, lim, cols);
	}
	if (*page >= l->pages)
		*page = 0;
	/* the shown page: its columns widened to fill the width, its height the
	 * tallest column's */
	{
		int xs[TUI_MAXPANELS], ws[TUI_MAXPANELS], nc = 0, used, extra;
		for (int i = 0; i < l->n; i++) {
			struct panel *p = &l->p[i];
			if (p->page != *page)
				continue;
			if (!nc || xs[nc - 1] != p->x) {
				xs[nc] = p->x;
				ws[nc++] = 0;
			}
			if (p->w > ws[nc - 1])
				ws[nc - 1] = p->w;
			if (p->y + p->h > l->ph)
				l->ph = p->y + p->h;
		}
		used = nc ? xs[nc - 1] + ws[nc - 1] : 0;
		extra = cols - 1 - used;
		for (int c = 0; c < nc; c++) {
			int add = extra > 0 ? extra / nc + (c == nc - 1 ? extra % nc : 0) : 0, shift = extra > 0 ? c * (extra / nc) : 0;
			for (int i = 0; i < l->n; i++)
				if (l->p[i].page == *page && l->p[i].x == xs[c]) {
					l->p[i].w = ws[c] + add;
					l->p[i].x = xs[c] + shift + 1;
					l->p[i].y += 1;
				}
		}
	}
}

int tui_layout_log_rows(const struct tui_layout *l, int lines)
{
	int n = lines - 4 - (l->ph > 0 ? l->ph + 1 : 1);
	return n > 0 ? n : 0;
}

void tui_layout_write(const struct tui_layout *l, int page, int lines, int cols, int log_y, int log_h,
		int msg_rows)
{
	const char *path = getenv("KINESTAT_LAYOUT");
	FILE *f;
	if (!path || !*path || !(f = fopen(path, "w")))
		return;
	fprintf(f, "screen 0 0 %d %d\npage %d %d\n", lines, cols, page + 1, l->pages);
	fprintf(f, "title 0 0 1 %d\n", cols);
	for (int i = 0; i < l->n; i++)
		if (l->p[i].page == page)
			fprintf(f, "panel:%s%s %d %d %d %d\n", tui_panel_names[l->p[i].kind], l->p[i].from ? "+" : "",
				l->p[i].y, l->p[i].x, l->p[i].h, l->p[i].w);
	if (log_h > 0)
		fprintf(f, "output %d 0 %d %d\n", log_y - 1, log_h + 1, cols);
	fprintf(f, "message %d 0 %d %d\nstatus %d 0 1 %d\ncommand %d 0 1 %d\n", lines - 2 - msg_rows, msg_rows, cols,
		lines - 2, cols, lines - 1, cols);
	fclose(f);
}
