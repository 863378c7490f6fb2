/* record.h - the result record: what a command hands back, rendered by
 * whichever front end asked (table, JSON, Lua table, dashboard, chart).
 *
 * A record is a small tree of numbers, strings, booleans, arrays and
 * objects with ordered keys.  Numbers may carry a unit and objects/values a
 * label, used by the table renderer only. */
#ifndef KS_RECORD_H
#define KS_RECORD_H

#include <stddef.h>

enum rec_type { REC_NULL, REC_NUM, REC_INT, REC_BOOL, REC_STR, REC_ARR, REC_OBJ };

struct rec {
	enum rec_type type;
	char *key;          /* in an object */
	char *label;        /* for tables (its own copy: rec_label) */
	const char *unit;   /* for tables (static string) */
	double num;
	long long ival;
	char *str;
	struct rec *first, *last, *next;
	int n;
	int verbatim;       /* a string the table shows as it is (a terminal chart);
	                     * any other shows control characters escaped */
	int table;          /* how the table shows it (REC_T_*), 0 as its shape says */
};

/* hints for the table renderer only (the JSON and Lua show all): what a
 * person reads at the terminal stays short, what a program reads is whole */
enum {
	REC_T_ROWS = 1,     /* an object of alike objects: one member a row, its members the columns */
	REC_T_HIDE = 2,     /* left out of the table (corner's iteration history) */
	REC_T_SECTION = 3,  /* a section whatever its members: its texts under labels as wide as they
	                     * need (explain, the glossary); an array: each element such a section */
};
/* Set the table hint of a node and return it. */
struct rec *rec_table(struct rec *node, int how);

struct rec *rec_new(enum rec_type type);
void rec_free(struct rec *r);

/* Add to an object (key) or an array (key NULL); each returns the new node. */
struct rec *rec_obj(struct rec *parent, const char *key);
struct rec *rec_arr(struct rec *parent, const char *key);
struct rec *rec_num(struct rec *parent, const char *key, double v, const char *unit);
struct rec *rec_int(struct rec *parent, const char *key, long long v);
struct rec *rec_bool(struct rec *parent, const char *key, int v);
struct rec *rec_str(struct rec *parent, const char *key, const char *s);
struct rec *rec_null(struct rec *parent, const char *key);
/* A null (JSON null, Lua nil) that a table shows as words ("rigid", "no
 * bar") in its unit's place: a quantity that does not apply. */
struct rec *rec_null_words(struct rec *parent, const char *key, const char *words, const char *unit);
struct rec *rec_vec(struct rec *parent, const char *key, const double *v, int n, const char *unit);
/* Set the label of a node (a copy of label: it may be a caller's buffer)
 * and return it. */
struct rec *rec_label(struct rec *node, const char *label);

/* Look up by dotted path ("springs.FL.force_N", "history.3.roll_deg"). */
const struct rec *rec_get(const struct rec *r, const char *path);
double rec_get_num(const struct rec *r, const char *path, double dflt);
const char *rec_get_str(const struct rec *r, const char *path, const char *dflt);

/* A deep copy of r, added to parent (NULL: a new tree). */
struct rec *rec_clone(const struct rec *r, struct rec *parent);
/* Move every member of src to the end of dst, and free src. */
void rec_move_members(struct rec *dst, struct rec *src);

#endif
