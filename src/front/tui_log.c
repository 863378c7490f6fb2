/* tui_log.c - the dashboard's output panel, its scrollback (see tui_log.h). */
#include "tui_log.h"
#include "term.h"
#include "tui_text.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define LOG_MAX 4000

/* the lines as printed, each with the screen rows it takes wrapped at
 * wrap_w columns; top is a screen row, not a line */
static struct {
	struct logline { char *text; int rows, error; } line[LOG_MAX]; /* error: a message said as an error */
	int n, entry, top;          /* the lines, the newest entry's first, the view's first screen row */
	int wrap_w, nrows;          /* the width rows were counted at, all lines' rows */
	char partial[4096];         /* a last line without its newline */
} scrollback;

/* count every line's rows again if the width changed (a resize) */
static void rewrap(void)
{
	if (scrollback.wrap_w == COLS)
		return;
	scrollback.wrap_w = COLS;
	scrollback.nrows = 0;
	for (int i = 0; i < scrollback.n; i++) {
		scrollback.line[i].rows = tui_count_rows(scrollback.line[i].text, COLS);
		scrollback.nrows += scrollback.line[i].rows;
	}
}

/* the first screen row of log line i */
static int row_of(int i)
{
	int r = 0;
	rewrap();
	for (int k = 0; k < i && k < scrollback.n; k++)
		r += scrollback.line[k].rows;
	return r;
}

void tui_log_line(const char *l, size_t n, int error)
{
	char *c, *o;
	rewrap();
	if (scrollback.n == LOG_MAX) {
		int drop = LOG_MAX / 4;
		for (int k = 0; k < drop; k++) {
			scrollback.nrows -= scrollback.line[k].rows;
			free(scrollback.line[k].text);
		}
		memmove(scrollback.line, scrollback.line + drop, (size_t)(LOG_MAX - drop) * sizeof *scrollback.line);
		scrollback.n -= drop;
		scrollback.entry = scrollback.entry > drop ? scrollback.entry - drop : 0;
	}
	c = malloc(n + 1);
	if (!c)
		return;
	o = c + tui_visible(c, l, n);
	while (o > c && o[-1] == ' ')
		o--;
	*o = 0;
	scrollback.line[scrollback.n].text = c;
	scrollback.line[scrollback.n].error = error;
	scrollback.line[scrollback.n].rows = tui_count_rows(c, scrollback.wrap_w);
	scrollback.nrows += scrollback.line[scrollback.n++].rows;
}

void tui_log_text(const char *text, size_t n)
{
	const char *p = text, *end = text + n;
	while (p < end) {
		const char *nl = memchr(p, '\n', (size_t)(end - p));
		size_t add = (size_t)((nl ? nl : end) - p), have, room;
		if (nl && !scrollback.partial[0]) {
			tui_log_line(p, add, 0);
			p = nl + 1;
			continue;
		}
		have = strlen(scrollback.partial);
		room = sizeof scrollback.partial - 1 - have;
		if (add > room)
			add = room;
		memcpy(scrollback.partial + have, p, add);
		scrollback.partial[have + add] = 0;
		p += add;
		if (p == nl || have + add == sizeof scrollback.partial - 1) {
			tui_log_line(scrollback.partial, have + add, 0);
			scrollback.partial[0] = 0;
			if (p == nl)
				p++;
		}
	}
}

void tui_log_end_partial(void)
{
	if (scrollback.partial[0]) {
		tui_log_line(scrollback.partial, strlen(scrollback.partial), 0);
		scrollback.partial[0] = 0;
	}
}

void tui_log_entry(void)
{
	scrollback.entry = scrollback.n;
}

void tui_log_clamp(int rows)
{
	int max;
	rewrap();
	max = scrollback.nrows - rows;
	if (max < 0)
		max = 0;
	if (scrollback.top > max)
		scrollback.top = max;
	if (scrollback.top < 0)
		scrollback.top = 0;
}

void tui_log_place(int rows)
{
	int start = row_of(scrollback.entry);
	if (scrollback.nrows - start > rows)
		scrollback.top = start;
	else
		scrollback.top = scrollback.nrows - rows;
	tui_log_clamp(rows);
}

void tui_log_scroll(int delta, int rows)
{
	scrollback.top += delta;
	tui_log_clamp(rows);
}

int tui_log_at_end(int rows)
{
	tui_log_clamp(rows);
	return scrollback.top + rows >= scrollback.nrows;
}

void tui_log_to_end(int rows)
{
	scrollback.top = scrollback.nrows - rows;
	tui_log_clamp(rows);
}

void tui_log_draw(int y, int rows, int rule_attr, int error_attr)
{
	char rule[160];
	int i = 0, skip, r = 0;
	tui_log_clamp(rows);
	snprintf(rule, sizeof rule, "-- output%s ", scrollback.top + rows < scrollback.nrows ? " (more below: PgDn)" :
		scrollback.top > 0 ? " (PgUp scrolls back)" : "");
	attron(rule_attr);
	mvhline(y - 1, 0, '-', COLS);
	mvaddnstr(y - 1, 0, rule, COLS);
	attroff(rule_attr);
	/* the line that holds screen row scrollback.top, and how far into it that is */
	for (skip = scrollback.top; i < scrollback.n && skip >= scrollback.line[i].rows; i++)
		skip -= scrollback.line[i].rows;
	for (; r < rows && i < scrollback.n; i++) {
		const char *s = scrollback.line[i].text, *p;
		int prompt = !strncmp(s, "kinestat> ", 10) || !strncmp(s, ">> ", 3), row = 0, n, x;
		int attr = scrollback.line[i].error ? error_attr : prompt ? (int)A_BOLD : 0;
		while (r < rows && (x = tui_wrap_row(&s, &row, COLS, &p, &n)) >= 0) {
			if (skip > 0) {
				skip--;
				continue;
			}
			if (attr)
				attron(attr);
			mvaddnstr(y + r++, x, p, n);
			if (attr)
				attroff(attr);
		}
	}
}

void tui_log_free(void)
{
	for (int i = 0; i < scrollback.n; i++)
		free(scrollback.line[i].text);
	scrollback.n = scrollback.nrows = scrollback.wrap_w = scrollback.top = scrollback.entry = 0;
}
