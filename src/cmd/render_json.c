/* render_json.c - result record -> one line of JSON (its strings and
 * numbers as rows_write.h writes them). */
#include "render.h"
#include "rows_write.h"

static void json_value(struct sbuf *b, const struct rec *r)
{
	switch (r->type) {
	case REC_NULL:
		sb_puts(b, "null");
		break;
	case REC_NUM:
		/* as exactly as save writes it; -0 is 0, a non-finite number null */
		rows_json_number(b, r->num == 0 ? 0.0 : r->num, NULL);
		break;
	case REC_INT:
		sb_printf(b, "%lld", r->ival);
		break;
	case REC_BOOL:
		sb_puts(b, r->ival ? "true" : "false");
		break;
	case REC_STR:
		rows_json_string(b, r->str);
		break;
	case REC_ARR:
	case REC_OBJ:
		sb_putc(b, r->type == REC_ARR ? '[' : '{');
		for (const struct rec *c = r->first; c; c = c->next) {
			if (c != r->first)
				sb_putc(b, ',');
			if (r->type == REC_OBJ) {
				rows_json_string(b, c->key ? c->key : "");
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
