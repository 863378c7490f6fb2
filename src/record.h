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
	const char *label;  /* for tables (static string) */
	const char *unit;   /* for tables (static string) */
	double num;
	long long ival;
	char *str;
	struct rec *first, *last, *next;
	int n;
	int verbatim;       /* a string the table shows as it is (a terminal chart);
	                     * any other shows control characters escaped */
	int narrow;         /* an object of alike objects whose label column the table
	                     * makes only as wide as its labels (tables of 80 columns) */
	int fit;            /* the table keeps this node within 80 columns (rec_fit) */
};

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
/* Set the label of a node and return it. */
struct rec *rec_label(struct rec *node, const char *label);
/* Mark a node and everything under it to be shown within 80 columns by
 * the table (columns in groups, rows in blocks, long text wrapped); the
 * JSON and the Lua tables are the same.  Returns the node. */
struct rec *rec_fit(struct rec *node);

/* Look up by dotted path ("springs.FL.force_N", "history.3.roll_deg"). */
const struct rec *rec_get(const struct rec *r, const char *path);
double rec_get_num(const struct rec *r, const char *path, double dflt);
const char *rec_get_str(const struct rec *r, const char *path, const char *dflt);

/* A deep copy of r, added to parent (NULL: a new tree). */
struct rec *rec_clone(const struct rec *r, struct rec *parent);
/* Move every member of src to the end of dst, and free src. */
void rec_move_members(struct rec *dst, struct rec *src);

#endif
