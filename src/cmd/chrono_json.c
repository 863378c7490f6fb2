/* chrono_json.c - reading Chrono's JSON files (see chrono_json.h).
 *
 * The JSON library is json-c (Debian: libjson-c-dev), not jansson
 * (libjansson-dev).  Both are packaged and well kept; jansson reports the
 * line and column of a parse error and can refuse duplicate keys, json-c
 * gives the offset where it stopped (we count the line and column).  What
 * decides: Chrono reads its files with RapidJSON's kParseCommentsFlag, so a
 * Chrono file may carry // and slash-star comments, which json-c's tokener
 * reads and jansson refuses. */
#include "chrono_json.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sbuf.h"
#include "suspension.h"

#define MAX_FILE (16L << 20) /* bytes: a suspension file is a few kB */

void cj_take(struct cj_doc *d, const json_object *obj, const char *key)
{
	if (d->ntaken < CJ_MAX_TAKEN) {
		d->tobj[d->ntaken] = obj;
		d->tkey[d->ntaken++] = key;
	}
}

static int cj_taken(const struct cj_doc *d, const json_object *obj, const char *key)
{
	for (int i = 0; i < d->ntaken; i++)
		if (d->tobj[i] == obj && !strcmp(d->tkey[i], key))
			return 1;
	return 0;
}

/* skip white space and comments from i; the index after them */
static long skip_blank(const char *s, long i, long n)
{
	for (;;) {
		while (i < n && isspace((unsigned char)s[i]))
			i++;
		if (i + 1 < n && s[i] == '/' && s[i + 1] == '/') {
			while (i < n && s[i] != '\n')
				i++;
		} else if (i + 1 < n && s[i] == '/' && s[i + 1] == '*') {
			const char *e = strstr(s + i + 2, "*/");
			if (!e)
				return i;
			i = (long)(e - s) + 2;
		} else {
			return i;
		}
	}
}

/* the line and column (from 1) of offset at in text */
static void line_col(const char *text, long at, int *line, int *col)
{
	*line = *col = 1;
	for (long i = 0; i < at; i++) {
		if (text[i] == '\n') {
			++*line;
			*col = 1;
		} else {
			++*col;
		}
	}
}

static enum ks_status not_json(const char *path, const char *text, long at, const char *why, struct ks_err *err)
{
	int line, col;
	line_col(text, at, &line, &col);
	return ks_fail(err, KS_EINPUT, "%s:%d:%d: not JSON (%s)", path, line, col, why);
}

/* ---- a key given twice ---------------------------------------------------- */

/* json-c keeps the last of a key given twice in an object, Chrono's
 * RapidJSON reads the first: such a file means two things, and is
 * refused, naming the key.  The text (json-c has read it, so it is sound)
 * is walked once more for its objects' keys. */

#define DK_DEPTH 64 /* deeper than json-c's own limit (32) */

struct dk_level {
	int obj, want_key;  /* an object, and whether its next string is a key */
	long index;         /* an array's element */
	char *key;          /* an object's key being read */
	json_object *seen;  /* an object's keys so far, each with its offset */
};

/* the offset after the string that opens at i (with ' or ") */
static long string_end(const char *s, long i, long n)
{
	char q = s[i++];
	while (i < n && s[i] != q)
		i += s[i] == '\\' ? 2 : 1;
	return i < n ? i + 1 : n;
}

/* the string (quotes included) of len bytes at s as its text, malloc'd */
static char *string_text(const char *s, long len)
{
	char *raw = malloc((size_t)len + 1), *out = NULL;
	json_object *v;
	if (!raw)
		return NULL;
	memcpy(raw, s, (size_t)len);
	raw[len] = 0;
	if (!memchr(raw, '\\', (size_t)len)) { /* (no escape: the bytes between the quotes) */
		raw[len - 1] = 0;
		memmove(raw, raw + 1, (size_t)len - 1);
		return raw;
	}
	if ((v = json_tokener_parse(raw)) && json_object_is_type(v, json_type_string))
		out = strdup(json_object_get_string(v));
	json_object_put(v);
	free(raw);
	return out;
}

/* the key path of key in the object at level top: "\"Axles\"[1].\"Name\"" */
static void dk_path(const struct dk_level *lv, int top, const char *key, char *buf, size_t n)
{
	size_t len = 0;
	buf[0] = 0;
	for (int k = 0; k <= top && len < n; k++) {
		if (k == top || lv[k].obj)
			len += (size_t)snprintf(buf + len, n - len, "%s\"%s\"", len ? "." : "", k == top ? key :
				lv[k].key ? lv[k].key : "");
		else
			len += (size_t)snprintf(buf + len, n - len, "[%ld]", lv[k].index);
	}
}

static enum ks_status dup_keys(const char *path, const char *text, long n, struct ks_err *err)
{
	struct dk_level lv[DK_DEPTH];
	enum ks_status st = KS_OK;
	int top = -1;
	for (long i = skip_blank(text, 0, n); i < n && !st; i = skip_blank(text, i, n)) {
		char c = text[i];
		if ((c == '{' || c == '[') && top + 1 < DK_DEPTH) {
			lv[++top] = (struct dk_level){ c == '{', c == '{', 0, NULL, NULL };
			i++;
		} else if ((c == '}' || c == ']') && top >= 0) {
			free(lv[top].key);
			json_object_put(lv[top--].seen);
			i++;
		} else if (c == ',' && top >= 0) {
			if (lv[top].obj)
				lv[top].want_key = 1;
			else
				lv[top].index++;
			i++;
		} else if (c == '"' || c == '\'') {
			long end = string_end(text, i, n);
			struct dk_level *o = top >= 0 ? &lv[top] : NULL;
			char *key, kp[200];
			json_object *first;
			if (o && o->obj && o->want_key) {
				o->want_key = 0;
				if (!(key = string_text(text + i, end - i)) || (!o->seen && !(o->seen = json_object_new_object()))) {
					free(key);
					st = ks_fail(err, KS_ENOMEM, "%s: out of memory", path);
					break;
				}
				if (json_object_object_get_ex(o->seen, key, &first)) {
					int line, col, line0, col0;
					line_col(text, i, &line, &col);
					line_col(text, (long)json_object_get_int64(first), &line0, &col0);
					dk_path(lv, top, key, kp, sizeof kp);
					st = ks_fail(err, KS_EINPUT, "%s:%d:%d: %s: the key is given twice in its object (first at line "
						"%d): Chrono reads the first, other JSON readers the last; give it once", path, line, col,
						kp, line0);
					free(key);
					break;
				}
				json_object_object_add(o->seen, key, json_object_new_int64(i));
				free(o->key);
				o->key = key;
			}
			i = end;
		} else {
			i++;
		}
	}
	for (; top >= 0; top--) {
		free(lv[top].key);
		json_object_put(lv[top].seen);
	}
	return st;
}

enum ks_status cj_load(const char *path, struct cj_doc *d, struct ks_err *err)
{
	struct json_tokener *tok;
	enum json_tokener_error je;
	enum ks_status st = KS_OK;
	char *text, why[128];
	size_t len;
	long n, end;

	memset(d, 0, sizeof *d);
	d->path = path;
	if (!(text = sb_read_path(path, MAX_FILE, &len, why, sizeof why)))
		return ks_fail(err, KS_EIO, "%s: cannot open the Chrono file: %s", path, why);
	n = (long)len;
	if (!(tok = json_tokener_new())) {
		free(text);
		return ks_fail(err, KS_ENOMEM, "%s: out of memory", path);
	}
	d->root = json_tokener_parse_ex(tok, text, (int)n);
	je = json_tokener_get_error(tok);
	end = (long)json_tokener_get_parse_end(tok);
	if (je == json_tokener_continue || (!d->root && je == json_tokener_success))
		st = not_json(path, text, n, "the text ends inside a value", err);
	else if (je != json_tokener_success)
		st = not_json(path, text, end, json_tokener_error_desc(je), err);
	else if ((end = skip_blank(text, end, n)) < n)
		st = not_json(path, text, end, "more text after the end of the top-level value", err);
	else if (!json_object_is_type(d->root, json_type_object))
		st = ks_fail(err, KS_EINPUT, "%s: not a Chrono file (its top level is not a JSON object)", path);
	else
		st = dup_keys(path, text, n, err);
	json_tokener_free(tok);
	free(text);
	if (st) {
		json_object_put(d->root);
		d->root = NULL;
	}
	return st;
}

void cj_free(struct cj_doc *d)
{
	json_object_put(d->root);
	d->root = NULL;
}

/* ---- typed members, each named in messages by its key path ---------------- */

const char *cj_type(json_object *v)
{
	switch (json_object_get_type(v)) {
	case json_type_null: return "null";
	case json_type_boolean: return "true or false";
	case json_type_double:
	case json_type_int: return "a number";
	case json_type_object: return "an object";
	case json_type_array: return "an array";
	case json_type_string: return "a string";
	}
	return "?";
}

/* "\"Spring\".\"Location Chassis\"": ctx is the path of obj ("" at the top) */
void cj_keypath(const char *ctx, const char *key, char *buf, size_t n)
{
	if (ctx && *ctx)
		snprintf(buf, n, "%s.\"%s\"", ctx, key);
	else
		snprintf(buf, n, "\"%s\"", key);
}

/* obj[key]: 1 and *v if present (JSON null is present, *v NULL), else 0 */
int cj_member(struct cj_doc *d, json_object *obj, const char *key, json_object **v)
{
	if (!json_object_object_get_ex(obj, key, v))
		return 0;
	cj_take(d, obj, key);
	return 1;
}

enum ks_status cj_object(struct cj_doc *d, json_object *obj, const char *ctx, const char *key,
		json_object **out, struct ks_err *err)
{
	char kp[160];
	json_object *v;
	cj_keypath(ctx, key, kp, sizeof kp);
	if (!cj_member(d, obj, key, &v))
		return ks_fail(err, KS_EINPUT, "%s: %s: missing (an object)", d->path, kp);
	if (!json_object_is_type(v, json_type_object))
		return ks_fail(err, KS_EINPUT, "%s: %s: expected an object, got %s", d->path, kp, cj_type(v));
	*out = v;
	return KS_OK;
}

/* a finite number; *present 0 when absent and not required */
enum ks_status cj_number(struct cj_doc *d, json_object *obj, const char *ctx, const char *key,
		const char *what, int required, double *out, int *present, struct ks_err *err)
{
	char kp[160];
	json_object *v;
	cj_keypath(ctx, key, kp, sizeof kp);
	if (present)
		*present = 0;
	if (!cj_member(d, obj, key, &v)) {
		if (required)
			return ks_fail(err, KS_EINPUT, "%s: %s: missing (%s)", d->path, kp, what);
		return KS_OK;
	}
	if (!json_object_is_type(v, json_type_double) && !json_object_is_type(v, json_type_int))
		return ks_fail(err, KS_EINPUT, "%s: %s: expected a number (%s), got %s", d->path, kp, what, cj_type(v));
	*out = json_object_get_double(v);
	if (!isfinite(*out))
		return ks_fail(err, KS_EINPUT, "%s: %s: not a finite number (%s)", d->path, kp, what);
	if (present)
		*present = 1;
	return KS_OK;
}

enum ks_status cj_string(struct cj_doc *d, json_object *obj, const char *ctx, const char *key,
		const char *what, const char **out, struct ks_err *err)
{
	char kp[160];
	json_object *v;
	cj_keypath(ctx, key, kp, sizeof kp);
	if (!cj_member(d, obj, key, &v))
		return ks_fail(err, KS_EINPUT, "%s: %s: missing (%s)", d->path, kp, what);
	if (!json_object_is_type(v, json_type_string))
		return ks_fail(err, KS_EINPUT, "%s: %s: expected a string (%s), got %s", d->path, kp, what, cj_type(v));
	*out = json_object_get_string(v);
	return KS_OK;
}

/* metres to mm, rounded to 1e-6 mm so that decimal metres give clean mm */
double cj_mm(double m)
{
	return nearbyint(m * 1e9) / 1e6;
}

/* [x, y, z] in m, as mm */
enum ks_status cj_vec3_of(struct cj_doc *d, json_object *v, const char *kp, const char *what, vec3 out,
		struct ks_err *err)
{
	if (!json_object_is_type(v, json_type_array))
		return ks_fail(err, KS_EINPUT, "%s: %s: expected [x, y, z] in m (%s), got %s", d->path, kp, what, cj_type(v));
	if (json_object_array_length(v) != 3)
		return ks_fail(err, KS_EINPUT, "%s: %s: expected [x, y, z] in m (%s), got an array of %zu", d->path, kp,
			what, json_object_array_length(v));
	for (int i = 0; i < 3; i++) {
		json_object *e = json_object_array_get_idx(v, (size_t)i);
		if (!json_object_is_type(e, json_type_double) && !json_object_is_type(e, json_type_int))
			return ks_fail(err, KS_EINPUT, "%s: %s: coordinate %c is %s, not a number (%s)", d->path, kp,
				"xyz"[i], cj_type(e), what);
		out[i] = cj_mm(json_object_get_double(e));
		if (!isfinite(out[i]) || fabs(out[i]) > SUSP_MAX_COORD)
			return ks_fail(err, KS_EINPUT, "%s: %s: coordinate %c is not a finite number within %g m (%s)", d->path,
				kp, "xyz"[i], SUSP_MAX_COORD / 1000, what);
	}
	return KS_OK;
}

enum ks_status cj_vec3(struct cj_doc *d, json_object *obj, const char *ctx, const char *key,
		const char *what, vec3 out, struct ks_err *err)
{
	char kp[160];
	json_object *v;
	cj_keypath(ctx, key, kp, sizeof kp);
	if (!cj_member(d, obj, key, &v))
		return ks_fail(err, KS_EINPUT, "%s: %s: missing (%s, [x, y, z] in m)", d->path, kp, what);
	return cj_vec3_of(d, v, kp, what, out, err);
}

/* ---- what was not taken ---------------------------------------------------- */

enum { NT_MASS, NT_COM, NT_INERTIA, NT_DAMPER, NT_BUSHING, NT_SPRING, NT_UJOINT, NT_SIZE, NT_WHEEL,
       NT_STEER, NT_DRIVE, NT_ARB, NT_OTHER, NT_N };
static const char *const nt_title[NT_N][2] = { /* what, and why it does not matter (or "") */
	{ "masses", "" }, { "centres of mass", "" }, { "inertias", "" }, { "dampers", "" }, { "bushings", "" },
	{ "spring preload, free length or stops", "the design position is the static equilibrium" },
	{ "universal-joint axes", "the same constraint line as an SS link" }, { "sizes for drawing", "" },
	{ "wheels and brakes", "the tyre radius is the user's" }, { "steering", "" },
	{ "driveline and powertrain", "" }, { "anti-roll bars", "" }, { "other keys", "" },
};

struct nt_list {
	char item[NT_N][400];
};

static void nt_add(struct nt_list *l, int cat, const char *item)
{
	char *s = l->item[cat];
	size_t n = strlen(item), len = strlen(s);
	/* once each: look for it between separators */
	for (const char *p = s; (p = strstr(p, item)); p += n)
		if ((p == s || (p - s >= 2 && p[-2] == ',' && p[-1] == ' ')) && (p[n] == 0 || p[n] == ','))
			return;
	if (len + n + 3 < sizeof l->item[cat])
		snprintf(s + len, sizeof l->item[cat] - len, "%s%s", len ? ", " : "", item);
}

static int nt_category(const char *key)
{
	static const char *const spring[] = { "Free Length", "Preload", "Minimum Length", "Maximum Length", NULL };
	if (!strcmp(key, "Mass"))
		return NT_MASS;
	if (!strcmp(key, "COM"))
		return NT_COM;
	if (strstr(key, "Inertia"))
		return NT_INERTIA;
	if (!strcmp(key, "Shock") || !strncmp(key, "Damping", 7) || !strcmp(key, "Damper Curve Data"))
		return NT_DAMPER;
	if (strstr(key, "Bushing"))
		return NT_BUSHING;
	for (int i = 0; spring[i]; i++)
		if (!strcmp(key, spring[i]))
			return NT_SPRING;
	if (!strncmp(key, "Universal Joint Axis", 20))
		return NT_UJOINT;
	if (!strcmp(key, "Radius") || !strcmp(key, "Width") || !strcmp(key, "Visualization"))
		return NT_SIZE;
	if (strstr(key, "Wheel Input File") || strstr(key, "Brake Input File"))
		return NT_WHEEL;
	if (strstr(key, "Steering"))
		return NT_STEER;
	if (strstr(key, "Driveline") || strstr(key, "Powertrain"))
		return NT_DRIVE;
	if (strstr(key, "Antirollbar") || strstr(key, "Anti-roll"))
		return NT_ARB;
	return -1;
}

/* every key of obj (named name) not read, into l */
static void nt_walk(const struct cj_doc *d, json_object *obj, const char *name, struct nt_list *l)
{
	struct json_object_iterator it = json_object_iter_begin(obj), end = json_object_iter_end(obj);
	for (; !json_object_iter_equal(&it, &end); json_object_iter_next(&it)) {
		const char *key = json_object_iter_peek_name(&it);
		json_object *v = json_object_iter_peek_value(&it);
		int cat = nt_category(key);
		char item[160];
		if (cat >= 0 && !cj_taken(d, obj, key)) {
			/* named by its object (a whole damper by its own key), a
			 * top-level entry by its key; not looked into */
			snprintf(item, sizeof item, "%s", *name ? name : key);
			if (!strcmp(key, "Shock"))
				snprintf(item, sizeof item, "%s%s%s", name, *name ? "." : "", key);
			nt_add(l, cat, item);
		} else if (json_object_is_type(v, json_type_object)) {
			snprintf(item, sizeof item, "%s%s%s", name, *name ? "." : "", key);
			nt_walk(d, v, *name ? item : key, l);
		} else if (json_object_is_type(v, json_type_array) && json_object_array_length(v) > 0 &&
			   json_object_is_type(json_object_array_get_idx(v, 0), json_type_object)) {
			for (size_t i = 0; i < json_object_array_length(v); i++) {
				json_object *e = json_object_array_get_idx(v, i);
				snprintf(item, sizeof item, "%s%s%s[%zu]", name, *name ? "." : "", key, i);
				if (json_object_is_type(e, json_type_object))
					nt_walk(d, e, item, l);
			}
		} else if (!cj_taken(d, obj, key)) {
			snprintf(item, sizeof item, "%s%s%s", name, *name ? "." : "", key);
			nt_add(l, NT_OTHER, item);
		}
	}
}

/* "not taken: masses (Spindle, Upright); dampers (Shock)" */
void cj_not_taken(const struct cj_doc *d, const char *prefix, char *out, size_t n)
{
	struct nt_list *l = calloc(1, sizeof *l);
	size_t len;
	int any = 0;
	snprintf(out, n, "%snot taken:", prefix);
	if (!l)
		return;
	nt_walk(d, d->root, "", l);
	for (int c = 0; c < NT_N; c++) {
		if (!*l->item[c])
			continue;
		len = strlen(out);
		snprintf(out + len, n - len, "%s %s (%s%s%s)", any ? ";" : "", nt_title[c][0], l->item[c],
			*nt_title[c][1] ? ": " : "", nt_title[c][1]);
		any = 1;
	}
	if (!any) {
		len = strlen(out);
		snprintf(out + len, n - len, " nothing");
	}
	free(l);
}

