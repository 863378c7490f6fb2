/* tui_log.h - the dashboard's output panel: the scrollback of what
 * commands and scripts printed, a line at a time, each with the screen
 * rows it takes wrapped at the screen's width, grouped in entries (a
 * command line and its output) so that the view can show the newest from
 * its start.  The view is counted in screen rows, not in lines; the
 * oldest quarter goes when the log is full. */
#ifndef KS_TUI_LOG_H
#define KS_TUI_LOG_H

#include <stddef.h>

/* A line of the log (n bytes of l, as tui_visible shows them, without
 * trailing spaces); error: a message said as an error (its colour). */
void tui_log_line(const char *l, size_t n, int error);
/* Text as printed: whole lines to the log, the rest kept until its newline
 * (or until tui_log_end_partial); a line longer than 4 KB goes in pieces. */
void tui_log_text(const char *text, size_t n);
/* The text kept without its newline, as a line of its own. */
void tui_log_end_partial(void);
/* What is logged next starts a new entry. */
void tui_log_entry(void);
/* The view of rows screen rows: the newest entry from its first row, or
 * the log's end if it fits. */
void tui_log_place(int rows);
/* The view kept within the log, for rows screen rows. */
void tui_log_clamp(int rows);
/* The view moved by delta screen rows (< 0 back). */
void tui_log_scroll(int delta, int rows);
/* 1 if a view of rows screen rows shows the log's end; */
int  tui_log_at_end(int rows);
/* and the view moved to show it. */
void tui_log_to_end(int rows);
/* Draw the panel: its rule on row y - 1 (rule_attr), then rows screen rows
 * of the log from the view on, the errors in error_attr. */
void tui_log_draw(int y, int rows, int rule_attr, int error_attr);
/* Forget every line. */
void tui_log_free(void);

#endif
