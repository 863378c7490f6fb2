/* render_json.c - result record -> one line of JSON. */
#include "render.h"
#include "sbuf.h"

#include <math.h>


/* a JSON string, always valid UTF-8: a byte that is not UTF-8 becomes
 * U+FFFD; control characters (C0, DEL, C1) are \u escapes */
static void json_string(struct sbuf *b, const char *s)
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

static void json_value(struct sbuf *b, const struct rec *r)
{
	switch (r->type) {
	case REC_NULL:
		sb_puts(b, "null");
		break;
	case REC_NUM: {
		char t[32];
		/* as exactly as save writes it; -0 is 0, a non-finite number null */
		sb_puts(b, isfinite(r->num) ? num_shortest(t, r->num == 0 ? 0.0 : r->num) : "null");
		break;
	}
	case REC_INT:
		sb_printf(b, "%lld", r->ival);
		break;
	case REC_BOOL:
		sb_puts(b, r->ival ? "true" : "false");
		break;
	case REC_STR:
		json_string(b, r->str);
		break;
	case REC_ARR:
	case REC_OBJ:
		sb_putc(b, r->type == REC_ARR ? '[' : '{');
		for (const struct rec *c = r->first; c; c = c->next) {
			if (c != r->first)
				sb_putc(b, ',');
			if (r->type == REC_OBJ) {
				json_string(b, c->key ? c->key : "");
				sb_putc(b, ':');
			}
			json_value(b, c);
		}
		sb_putc(b, r->type == REC_ARR ? ']' : '}');
		break;
	}
}

char *rec_to_json(const struct rec *r)
{
	struct sbuf b = { 0 };
	if (r)
		json_value(&b, r);
	else
		sb_puts(&b, "null");
	return sb_take(&b);
}
