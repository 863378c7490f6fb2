/* record.c - building and querying result records. */
#include "record.h"

#include <stdlib.h>
#include <string.h>

static void *xcalloc(size_t n, size_t s)
{
	void *p = calloc(n, s);
	if (!p)
		abort();
	return p;
}

static char *xstrdup(const char *s)
{
	char *p = strdup(s ? s : "");
	if (!p)
		abort();
	return p;
}

struct rec *rec_new(enum rec_type type)
{
	struct rec *r = xcalloc(1, sizeof *r);
	r->type = type;
	return r;
}

void rec_free(struct rec *r)
{
	while (r) {
		struct rec *next = r->next;
		rec_free(r->first);
		free(r->key);
		free(r->label);
		free(r->str);
		free(r);
		r = next;
	}
}

static struct rec *add(struct rec *parent, const char *key, enum rec_type type)
{
	struct rec *r = rec_new(type);
	if (key)
		r->key = xstrdup(key);
	if (parent) {
		if (parent->last)
			parent->last->next = r;
		else
			parent->first = r;
		parent->last = r;
		parent->n++;
	}
	return r;
}

struct rec *rec_obj(struct rec *p, const char *key) { return add(p, key, REC_OBJ); }
struct rec *rec_arr(struct rec *p, const char *key) { return add(p, key, REC_ARR); }
struct rec *rec_null(struct rec *p, const char *key) { return add(p, key, REC_NULL); }

struct rec *rec_null_words(struct rec *p, const char *key, const char *words, const char *unit)
{
	struct rec *r = add(p, key, REC_NULL);
	r->str = xstrdup(words);
	r->unit = unit;
	return r;
}

struct rec *rec_num(struct rec *p, const char *key, double v, const char *unit)
{
	struct rec *r = add(p, key, REC_NUM);
	r->num = v;
	r->unit = unit;
	return r;
}

struct rec *rec_int(struct rec *p, const char *key, long long v)
{
	struct rec *r = add(p, key, REC_INT);
	r->ival = v;
	r->num = (double)v;
	return r;
}

struct rec *rec_bool(struct rec *p, const char *key, int v)
{
	struct rec *r = add(p, key, REC_BOOL);
	r->ival = !!v;
	return r;
}

struct rec *rec_str(struct rec *p, const char *key, const char *s)
{
	struct rec *r = add(p, key, REC_STR);
	r->str = xstrdup(s);
	return r;
}

struct rec *rec_vec(struct rec *p, const char *key, const double *v, int n, const char *unit)
{
	struct rec *a = add(p, key, REC_ARR);
	a->unit = unit;
	for (int i = 0; i < n; i++)
		rec_num(a, NULL, v[i], unit);
	return a;
}

struct rec *rec_label(struct rec *node, const char *label)
{
	free(node->label);
	node->label = label ? xstrdup(label) : NULL;
	return node;
}

struct rec *rec_table(struct rec *node, int how)
{
	node->table = how;
	return node;
}

const struct rec *rec_get(const struct rec *r, const char *path)
{
	char buf[256], *save = NULL, *tok;
	if (!r || !path)
		return NULL;
	if (strlen(path) >= sizeof buf)
		return NULL;
	strcpy(buf, path);
	for (tok = strtok_r(buf, ".", &save); tok && r; tok = strtok_r(NULL, ".", &save)) {
		const struct rec *c = r->first;
		if (r->type == REC_ARR) {
			char *end;
			long idx = strtol(tok, &end, 10);
			if (*end)
				return NULL;
			while (c && idx-- > 0)
				c = c->next;
		} else if (r->type == REC_OBJ) {
			while (c && strcmp(c->key, tok))
				c = c->next;
		} else {
			return NULL;
		}
		r = c;
	}
	return r;
}

double rec_get_num(const struct rec *r, const char *path, double dflt)
{
	const struct rec *n = rec_get(r, path);
	return n && (n->type == REC_NUM || n->type == REC_INT) ? n->num : dflt;
}

struct rec *rec_clone(const struct rec *r, struct rec *parent)
{
	struct rec *c;
	switch (r->type) {
	case REC_OBJ: c = rec_obj(parent, r->key); break;
	case REC_ARR: c = rec_arr(parent, r->key); break;
	case REC_NUM: c = rec_num(parent, r->key, r->num, r->unit); break;
	case REC_INT: c = rec_int(parent, r->key, r->ival); break;
	case REC_BOOL: c = rec_bool(parent, r->key, (int)r->ival); break;
	case REC_STR: c = rec_str(parent, r->key, r->str); break;
	default: c = r->str ? rec_null_words(parent, r->key, r->str, r->unit) : rec_null(parent, r->key); break;
	}
	rec_label(c, r->label);
	c->unit = r->unit;
	c->verbatim = r->verbatim;
	c->table = r->table;
	for (const struct rec *k = r->first; k; k = k->next)
		rec_clone(k, c);
	return c;
}

void rec_move_members(struct rec *dst, struct rec *src)
{
	if (src->first) {
		if (dst->last)
			dst->last->next = src->first;
		else
			dst->first = src->first;
		dst->last = src->last;
		dst->n += src->n;
	}
	src->first = src->last = NULL;
	rec_free(src);
}

const char *rec_get_str(const struct rec *r, const char *key, const char *dflt)
{
	const struct rec *s = rec_get(r, key);
	return s && s->type == REC_STR ? s->str : dflt;
}
