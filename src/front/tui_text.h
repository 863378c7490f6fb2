/* tui_text.h - the dashboard's text as the screen shows it: the display
 * columns of UTF-8 text (in a UTF-8 locale), lines wrapped at a width
 * (continuation rows indented by TUI_WRAP_INDENT), and anything a command
 * or a name may hold made printable.  No curses: the widths are given. */
#ifndef KS_TUI_TEXT_H
#define KS_TUI_TEXT_H

#include <stddef.h>

#define TUI_WRAP_INDENT 2 /* a wrapped line's continuation rows start this far in */

/* The next character of s: its display columns, its bytes in *len. */
int tui_char_cols(const char *s, int *len);
/* The display columns of the first n bytes of s. */
int tui_columns(const char *s, int n);
/* Row by row through the line *s at w columns (*row 0 before the first
 * call): each call sets *p and *n to the next row's bytes and returns the
 * column it starts at (continuation rows are indented), or -1 after the
 * last row.  An empty line has one (empty) row.  A row ends after the last
 * word that fits; a word is cut only if it alone is wider than the row. */
int tui_wrap_row(const char **s, int *row, int w, const char **p, int *n);
/* The screen rows of s wrapped at w columns. */
int tui_count_rows(const char *s, int w);
/* n bytes of l as the screen may show them, into out (n + 1 bytes): tabs
 * to spaces, control characters and whatever is not a printable character
 * here to '?'; returns the bytes written (out may be l: it never grows). */
size_t tui_visible(char *out, const char *l, size_t n);

#endif
