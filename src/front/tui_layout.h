/* tui_layout.h - the dashboard's layout engine: where the panels go on a
 * screen of a given size.  The panels are put down columns as short as they
 * can be for every one to fit on one page, the columns side by side; where
 * the width is too little for that, in pages of columns as tall as the
 * room (F2 turns them).  A list taller than the room (the hardpoints) is
 * cut into parts.  The columns of the page shown share its width.  No
 * curses and no records: tui.c says which panels there are and how big
 * each wants to be, and draws them where this puts them. */
#ifndef KS_TUI_LAYOUT_H
#define KS_TUI_LAYOUT_H

/* the panels' kinds, and their names in the layout file (tui_layout_write) */
enum { P_HARD, P_CORNERS, P_SCREWS, P_RESULT, P_GEOM, P_LOADS, P_NOTES, P_NKINDS };
extern const char *const tui_panel_names[P_NKINDS];

/* below TUI_MIN_COLS x TUI_MIN_LINES the dashboard says so, and shows only
 * the command line */
#define TUI_MIN_COLS 40
#define TUI_MIN_LINES 8

struct panel {
	int kind;
	int from, count;      /* a list's part: the rows it shows */
	int y, x, h, w, page; /* where it goes (the screen's row and column), its size, its page */
};

#define TUI_MAXPANELS 16
struct tui_layout {
	struct panel p[TUI_MAXPANELS];
	int n, pages, ph;     /* the panels, the pages they take, the rows of the shown page */
};

/* The rows the panels may take on a screen of lines rows (what the output
 * panel leaves them: at least 3 rows, more on screens taller than 24), 0
 * if too few. */
int  tui_panel_room(int lines);
/* No panels (one page of none). */
void tui_layout_clear(struct tui_layout *l);
/* A panel of kind, h rows and w columns (from, count: the part of a list
 * it shows); none if there is no more room in l or h is 0. */
void tui_layout_add(struct tui_layout *l, int kind, int h, int w, int from, int count);
/* A list of n rows under a head of 2, as panels of at most room rows. */
void tui_layout_add_list(struct tui_layout *l, int kind, int n, int w, int room);
/* Place l's panels in room rows (under the title row) and cols columns;
 * *page, the page shown, back to the first if there are fewer now.  The
 * shown page's columns are widened to fill the width. */
void tui_layout_place(struct tui_layout *l, int room, int cols, int *page);
/* The output panel's rows on a screen of lines rows with a one-row
 * message line, under the panels of the page shown. */
int  tui_layout_log_rows(const struct tui_layout *l, int lines);
/* KINESTAT_LAYOUT=FILE: the rectangles drawn, for the tests ("NAME ROW COL
 * HEIGHT WIDTH" a line, rows and columns from 0): the title, the panels of
 * the page shown, the output panel (log_y its first row under the rule,
 * log_h its rows), the message line (msg_rows), the status bar and the
 * command line. */
void tui_layout_write(const struct tui_layout *l, int page, int lines, int cols, int log_y, int log_h,
		int msg_rows);

#endif
