/* rows_write.c - rows as CSV or JSON lines (see rows_write.h). */
#include "rows_write.h"

#include <math.h>

void rows_json_string(struct sbuf *b, const char *s)
{
	sb_putc(b, '"');
	for (; *s; s++) {
		unsigned char c = (unsigned char)*s;
		int n = utf8_char_len(s);
		if (n == 0) {
			sb_puts(b, "\\ufffd");
			continue;
		}
		if (n > 1) {
			unsigned long code = utf8_code(s, n);
			if (code < 0xa0)
				sb_printf(b, "\\u%04lx", code);
			else
				for (int i = 0; i < n; i++)
					sb_putc(b, s[i]);
			s += n - 1;
			continue;
		}
		if (c == '"' || c == '\\')
			sb_printf(b, "\\%c", c);
		else if (c == '\n')
			sb_puts(b, "\\n");
		else if (c == '\t')
			sb_puts(b, "\\t");
		else if (c == '\r')
			sb_puts(b, "\\r");
		else if (c < 0x20 || c == 0x7f)
			sb_printf(b, "\\u%04x", c);
		else
			sb_putc(b, (char)c);
	}
	sb_putc(b, '"');
}

/* a number in the caller's format (printf's, with one double) */
static void number(struct sbuf *b, double v, const char *conv)
{
	char t[32];
	if (!conv) {
		sb_puts(b, num_shortest(t, v));
		return;
	}
	sb_printf(b, conv, v);
}

void rows_json_number(struct sbuf *b, double v, const char *conv)
{
	if (isfinite(v))
		number(b, v, conv);
	else
		sb_puts(b, "null");
}

/* the start of a cell: its separator, and in JSON its key */
static void cell(struct rows_out *o, const char *key)
{
	if (o->format == ROWS_JSONL) {
		sb_putc(o->b, o->cells ? ',' : '{');
		rows_json_string(o->b, key ? key : "");
		sb_putc(o->b, ':');
	} else if (o->cells) {
		sb_putc(o->b, ',');
	}
	o->cells++;
}

void rows_key(struct rows_out *o, const char *key)
{
	if (o->cells)
		sb_putc(o->b, ',');
	sb_puts(o->b, key ? key : "");
	o->cells++;
}

void rows_num(struct rows_out *o, const char *key, double v, const char *conv)
{
	cell(o, key);
	if (o->format == ROWS_JSONL)
		rows_json_number(o->b, v, conv);
	else if (isfinite(v))
		number(o->b, v, conv);
}

void rows_int(struct rows_out *o, const char *key, long long v)
{
	cell(o, key);
	sb_printf(o->b, "%lld", v);
}

void rows_str(struct rows_out *o, const char *key, const char *s)
{
	cell(o, key);
	if (o->format == ROWS_JSONL) {
		rows_json_string(o->b, s);
		return;
	}
	sb_putc(o->b, '"');
	for (; *s; s++) {
		if (*s == '"')
			sb_putc(o->b, '"');
		sb_putc(o->b, *s);
	}
	sb_putc(o->b, '"');
}

void rows_none(struct rows_out *o, const char *key)
{
	cell(o, key);
	if (o->format == ROWS_JSONL)
		sb_puts(o->b, "null");
}

void rows_end(struct rows_out *o)
{
	if (o->format == ROWS_JSONL)
		sb_puts(o->b, o->cells ? "}" : "{}");
	sb_putc(o->b, '\n');
	o->cells = 0;
}
