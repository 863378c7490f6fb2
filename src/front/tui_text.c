/* tui_text.c - display columns and wrapping of the dashboard's text (see
 * tui_text.h). */
#include "tui_text.h"

#include <stdlib.h>
#include <string.h>
#include <wchar.h>

/* the next character of s: its display columns (UTF-8 in a UTF-8 locale),
 * its bytes in *len */
int tui_char_cols(const char *s, int *len)
{
	mbstate_t st;
	wchar_t wc;
	size_t k;
	int cw;
	memset(&st, 0, sizeof st);
	k = mbrtowc(&wc, s, MB_CUR_MAX, &st);
	if (k == (size_t)-1 || k == (size_t)-2 || k == 0) {
		*len = 1;
		return 1;
	}
	cw = wcwidth(wc);
	*len = (int)k;
	return cw < 0 ? 1 : cw;
}

/* display columns of the first n bytes of s */
int tui_columns(const char *s, int n)
{
	int w = 0, k;
	while (n > 0 && *s) {
		w += tui_char_cols(s, &k);
		s += k;
		n -= k;
	}
	return w;
}

/* bytes of the next character of s */
static int char_len(const char *s)
{
	int k;
	tui_char_cols(s, &k);
	return k;
}

/* One screen row of s in at most w columns: the bytes to show (without
 * trailing spaces), and in *next where the following row starts (spaces
 * skipped).  A row ends after the last word that fits; a word is cut only
 * if it alone is wider than the row. */
static int wrap_span(const char *s, int w, int *next)
{
	int n = 0, col = 0, brk = 0, text = 0, k, cw;
	while (s[n]) {
		cw = tui_char_cols(s + n, &k);
		if (col + cw > w)
			break;
		if (s[n] != ' ')
			text = 1;
		else if (text)          /* a space after some text: a place to break */
			brk = n;
		col += cw;
		n += k;
	}
	if (s[n] && s[n] != ' ' && brk > 0)
		n = brk;
	if (n == 0 && s[0])         /* not even one character fits */
		n = char_len(s);
	*next = n;
	while (s[*next] == ' ')
		(*next)++;
	while (n > 0 && s[n - 1] == ' ')
		n--;
	return n;
}

/* Row by row through the line *s at w columns (*row 0 before the first
 * call): each call sets *p and *n to the next row's bytes and returns the
 * column it starts at (continuation rows are indented), or -1 after the
 * last row.  An empty line has one (empty) row. */
int tui_wrap_row(const char **s, int *row, int w, const char **p, int *n)
{
	int indent = *row && w > TUI_WRAP_INDENT ? TUI_WRAP_INDENT : 0, next;
	if (*row && !**s)
		return -1;
	*p = *s;
	*n = wrap_span(*s, w - indent, &next);
	*s += next;
	(*row)++;
	return indent;
}

/* the screen rows of s wrapped at w columns */
int tui_count_rows(const char *s, int w)
{
	const char *p;
	int row = 0, n;
	while (tui_wrap_row(&s, &row, w, &p, &n) >= 0)
		;
	return row;
}

/* n bytes of l as the screen may show them, into out (n + 1 bytes): tabs
 * to spaces, control characters and whatever is not a printable character
 * here to '?'; returns the bytes written */
size_t tui_visible(char *out, const char *l, size_t n)
{
	char *o = out;
	size_t i = 0;
	while (i < n) {
		unsigned char b = (unsigned char)l[i];
		mbstate_t st;
		wchar_t wc;
		size_t k;
		if (b < 128) {
			*o++ = b == '\t' ? ' ' : b < 32 || b == 127 ? '?' : (char)b;
			i++;
			continue;
		}
		memset(&st, 0, sizeof st);
		k = mbrtowc(&wc, l + i, n - i, &st);
		if (k == (size_t)-1 || k == (size_t)-2 || k == 0 || wcwidth(wc) < 0) {
			*o++ = '?';
			i++;
			continue;
		}
		memmove(o, l + i, k);
		o += k;
		i += k;
	}
	*o = 0;
	return (size_t)(o - out);
}
