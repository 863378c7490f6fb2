/* rows_write.h - the one writer of rows: CSV (a header of keys, then a line
 * of cells per row) and JSON lines (an object per row), cell by cell into
 * an sbuf; and the JSON strings and numbers of every JSON kinestat writes.
 *
 * A number is written with the printf conversion its caller gives (conv): the rows of
 * mc and doe with "%.17g" (every bit back: mc summary reads them again) and
 * mc's deviations with "%.6f"; export's CSV of a chart with "%.10g" (the
 * figures a chart shows); a record's JSON with the shortest decimal that
 * reads back as the number (conv NULL: num_shortest, as save writes).  A
 * number that is not finite is an empty cell in CSV, null in JSON. */
#ifndef KS_ROWS_WRITE_H
#define KS_ROWS_WRITE_H

#include "sbuf.h"

enum rows_format { ROWS_CSV, ROWS_JSONL };

/* a line being written into b */
struct rows_out {
	struct sbuf *b;
	enum rows_format format;
	int cells;          /* cells of the line so far */
};

/* a cell of a CSV header: the key */
void rows_key(struct rows_out *o, const char *key);
/* a row's cells: a number (conv the printf conversion of one double,
 * "%.17g"; NULL: the shortest), a whole number, a string (CSV: in quotes,
 * a quote doubled), nothing (CSV: empty, JSON: null); key names the cell
 * in JSON */
void rows_num(struct rows_out *o, const char *key, double v, const char *conv);
void rows_int(struct rows_out *o, const char *key, long long v);
void rows_str(struct rows_out *o, const char *key, const char *s);
void rows_none(struct rows_out *o, const char *key);
/* the end of the line (a header's or a row's) */
void rows_end(struct rows_out *o);

/* a JSON string, always valid UTF-8: a byte that is not UTF-8 becomes
 * U+FFFD; control characters (C0, DEL, C1) are \u escapes */
void rows_json_string(struct sbuf *b, const char *s);
/* a JSON number (conv as rows_num's), null when v is not finite */
void rows_json_number(struct sbuf *b, double v, const char *conv);

#endif
