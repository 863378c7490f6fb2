/* save_patch.c - `save` over a vehicle file a person wrote keeps
 * it as it was written (its comments, its layout, its order) and rewrites
 * only the numbers that changed; when that cannot be done, the save is
 * refused unless forced (see save_patch.h). */
#include "save_patch.h"
#include "lua_scan.h"
#include "compliance.h"
#include "lua_vehicle.h"
#include "sbuf.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* ---- the file's fields: where each number is ---------------------------------- */

#define MAXFIELDS 512
#define MAXDEPTH 16

struct span {
	size_t at, len;
};

/* key = number, key = true|false, key = "string", or key = { number,
 * number, number } */
#define F_STRING (-1)
struct field {
	char path[96];      /* the tables around it: "vehicle.front" */
	char key[40];
	int n;              /* numbers: 1 or 3; 0 for a boolean, F_STRING for a string */
	struct span v[3];
};

/* one entry of a table as written: `key = value` (key "" for anything
 * else), from its first token to past its last, and the ',' or ';' after
 * it; a value that is a table written in place (key = {..}, key = name
 * {..}) has its braces */
#define MAXITEMS (1 << 20)
#define NO_SEP ((size_t)-1)
struct item {
	char path[96];      /* the table it is in: "vehicle.front" */
	char key[40];
	size_t at, end, sep;
	int ntok;
	int tok3;           /* its third token's kind (after key =) */
	int table;          /* its value is a table constructor and nothing else */
	size_t open, close; /* that table's '{' and '}' */
};

struct scan {
	struct lua_text text;
	struct field f[MAXFIELDS];
	int nf;
	struct item *it;    /* (grown as the text needs: every number of a {x, y, z} is one) */
	int ni, cap;
	int spaced;         /* the file writes {x, y, z} as { x, y, z } */
	int ok;             /* 0: something the scan does not follow */
};

struct frame {
	char key[40];
	int nums;           /* its numbers, as long as it holds nothing else */
	int other;
	int tables;         /* the tables in it without a key (a rocker's rod = { {..}, {..} }) */
	struct span v[3];
	int item;           /* its entry being read (s->it), or -1 */
	int paren;          /* ( and [ open in it */
	int self;           /* the entry of the table around it whose value it is, or -1 */
};

static void path_of(const struct frame *st, int depth, char *buf, size_t n)
{
	size_t k = 0;
	buf[0] = 0;
	for (int d = 0; d < depth && k < n; d++)
		k += (size_t)snprintf(buf + k, n - k, "%s%s", d ? "." : "", st[d].key);
}

static void add_field(struct scan *s, const struct frame *st, int depth, const char *key, int n,
		const struct span *v)
{
	struct field *f;
	if (s->nf >= MAXFIELDS) {
		s->ok = 0;
		return;
	}
	f = &s->f[s->nf++];
	path_of(st, depth, f->path, sizeof f->path);
	snprintf(f->key, sizeof f->key, "%s", key);
	f->n = n;
	memcpy(f->v, v, sizeof f->v);
}

/* a token at depth (of the table st[depth - 1]) into that table's entries */
static void touch(struct scan *s, struct frame *st, int depth, int kind, size_t at, size_t end)
{
	struct frame *f;
	struct item *it;
	if (depth <= 0)
		return;
	f = &st[depth - 1];
	if ((kind == ',' || kind == ';') && !f->paren) {
		if (f->item >= 0)
			s->it[f->item].sep = at;
		f->item = -1;
		return;
	}
	if (f->item < 0) {
		if (s->ni >= s->cap) {
			struct item *more = s->cap < MAXITEMS ? realloc(s->it, 2 * (size_t)(s->cap + 256) * sizeof *more) : NULL;
			if (!more) {
				s->ok = 0;
				return;
			}
			s->it = more;
			s->cap = 2 * (s->cap + 256);
		}
		it = &s->it[s->ni];
		memset(it, 0, sizeof *it);
		path_of(st, depth, it->path, sizeof it->path);
		it->at = at;
		it->sep = NO_SEP;
		f->item = s->ni++;
	}
	it = &s->it[f->item];
	it->table = 0; /* (anything after its table's '}' makes the value more than a table) */
	it->end = end;
	it->ntok++;
	if (it->ntok == 2 && kind == '=' && s->it[f->item].key[0] == 0 && at > it->at) {
		size_t n = at - it->at;
		const char *t = s->text.t + it->at;
		while (n && isspace((unsigned char)t[n - 1]))
			n--;
		if (n < sizeof it->key && (isalpha((unsigned char)t[0]) || t[0] == '_'))
			snprintf(it->key, sizeof it->key, "%.*s", (int)n, t);
	}
	if (it->ntok == 3)
		it->tok3 = kind;
	if (kind == '(' || kind == '[')
		f->paren++;
	else if ((kind == ')' || kind == ']') && f->paren)
		f->paren--;
}

/* Walk the text: every table opened by `key = {` or `key = name {` or
 * `name {` is a frame named key (or name); a `key = number`, `key =
 * true|false`, `key = "string"` or a table of exactly three numbers is a
 * field. */
static void scan_text(struct scan *s)
{
	struct frame st[MAXDEPTH];
	int depth = 0, kind;
	size_t i = 0, at, end;
	char key[40] = "", name[40] = "";
	int prev = 0;        /* the token before */
	int after_eq = 0;    /* right after `key =` (key set) */
	s->ok = 1;
	s->nf = 0;
	s->ni = 0;
	s->spaced = -1;
	while ((kind = lua_token(&s->text, &i, &at, &end))) {
		size_t len = end - at;
		if (kind == '-' && (prev == '=' || prev == '{' || prev == ',')) { /* a negative number */
			size_t j = i, a2, e2;
			if (lua_token(&s->text, &j, &a2, &e2) == 'n') {
				kind = 'n';
				i = j;
				end = e2;
				len = end - at;
			}
		}
		if (kind != '}')
			touch(s, st, depth, kind, at, end);
		if (kind == 'i' && len < sizeof name) {
			char w[40];
			snprintf(w, sizeof w, "%.*s", (int)len, s->text.t + at);
			if (after_eq && (!strcmp(w, "true") || !strcmp(w, "false"))) {
				struct span v[3] = { { at, len } };
				if (depth > 0)
					add_field(s, st, depth, key, 0, v);
				after_eq = 0;
			} else if (!after_eq) {
				snprintf(name, sizeof name, "%s", w); /* a key, or a constructor's name */
			} else {
				snprintf(name, sizeof name, "%s", w); /* key = constructor {: the frame is key's */
			}
			prev = 'i';
			continue;
		}
		if (kind == '=' && prev == 'i' && !after_eq) {
			snprintf(key, sizeof key, "%s", name);
			after_eq = 1;
			prev = '=';
			continue;
		}
		if (kind == 'n') {
			struct span v[3] = { { at, len } };
			if (after_eq && depth > 0 && prev == '=')
				add_field(s, st, depth, key, 1, v);
			else if (depth > 0 && !after_eq) {
				struct frame *f = &st[depth - 1];
				if (f->nums < 3)
					f->v[f->nums] = v[0];
				f->nums++;
			}
			after_eq = 0;
			prev = 'n';
			continue;
		}
		if (kind == '{') {
			struct frame *f;
			if (depth >= MAXDEPTH) {
				s->ok = 0;
				return;
			}
			if (depth > 0)
				st[depth - 1].other = 1;
			f = &st[depth++];
			memset(f, 0, sizeof *f);
			f->item = f->self = -1;
			if (depth > 1 && st[depth - 2].item >= 0) {
				struct item *it = &s->it[st[depth - 2].item];
				/* key = {  or  key = name {: the entry's value */
				if (it->key[0] && ((it->ntok == 3) || (it->ntok == 4 && it->tok3 == 'i'))) {
					f->self = st[depth - 2].item;
					it->open = at;
				}
			}
			snprintf(f->key, sizeof f->key, "%s", after_eq ? key : prev == 'i' ? name : "");
			/* a table without a key in a table is its position: "rod.1", "rod.2" */
			if (!f->key[0] && depth > 1)
				snprintf(f->key, sizeof f->key, "%d", ++st[depth - 2].tables);
			after_eq = 0;
			prev = '{';
			continue;
		}
		if (kind == '}') {
			struct frame *f;
			if (depth == 0) {
				s->ok = 0;
				return;
			}
			f = &st[--depth];
			touch(s, st, depth, kind, at, end);
			if (f->self >= 0 && depth > 0 && st[depth - 1].item == f->self) {
				s->it[f->self].table = 1;
				s->it[f->self].close = at;
			}
			if (f->nums == 3 && !f->other && s->spaced < 0 && f->v[0].at > 0)
				s->spaced = isspace((unsigned char)s->text.t[f->v[0].at - 1]);
			if (f->nums == 3 && !f->other && depth > 0 && f->key[0])
				add_field(s, st, depth, f->key, 3, f->v);
			if (depth > 0 && (f->nums || f->other))
				st[depth - 1].other = 1;
			after_eq = 0;
			prev = '}';
			continue;
		}
		if (kind == 's' && after_eq && prev == '=' && depth > 0) {
			struct span v[3] = { { at, len } };
			add_field(s, st, depth, key, F_STRING, v);
		}
		if (depth > 0 && kind != ',' && kind != ';')
			st[depth - 1].other = 1;
		after_eq = 0;
		prev = kind;
	}
	if (depth)
		s->ok = 0;
}

static const struct field *find(const struct scan *s, const char *path, const char *key, int n)
{
	const struct field *hit = NULL;
	for (int i = 0; i < s->nf; i++)
		if (s->f[i].n == n && !strcmp(s->f[i].path, path) && !strcmp(s->f[i].key, key))
			hit = &s->f[i]; /* (the last, as Lua keeps it) */
	return hit;
}

/* ---- the rewrite -------------------------------------------------------------- */

/* the bytes at `at` replaced by text (a number, a word), or by big (an
 * entry written in or taken out: a table, a rate); seq: the order of two
 * edits at one place */
struct edit {
	struct span at;
	char text[32];
	char *big;
	int seq;
	int tail;           /* an entry written after its table's last, which has no ',': 1 + that item */
};

struct patch {
	struct edit e[MAXFIELDS * 3];
	int n;
	int parts;         /* the entries written in, rewritten whole or taken out */
	char *gone;        /* of each entry of the scan, 1 when it is taken out */
	char why[300];     /* the change that cannot be written in place */
};

/* the value the file gives at a span */
static double number_at(const struct scan *s, struct span sp)
{
	char b[64];
	snprintf(b, sizeof b, "%.*s", (int)(sp.len < 63 ? sp.len : 63), s->text.t + sp.at);
	return strtod(b, NULL);
}

/* a field to hold x (n numbers): each number that differs from the file's
 * rewritten, the others left as they are written (205 stays 205) */
static int want(struct patch *p, const struct scan *s, const char *path, const char *key, const double *x, int n)
{
	const struct field *f = find(s, path, key, n);
	if (!f)
		return -1;
	for (int k = 0; k < n; k++) {
		if (number_at(s, f->v[k]) == x[k])
			continue;
		if (p->n >= (int)(sizeof p->e / sizeof p->e[0]))
			return -1;
		memset(&p->e[p->n], 0, sizeof p->e[0]);
		p->e[p->n].at = f->v[k];
		p->e[p->n].seq = p->n;
		num_shortest(p->e[p->n++].text, x[k]);
	}
	return 0;
}

/* an edit of the value at sp to text (a word, a boolean) */
static int put(struct patch *p, struct span sp, const char *text)
{
	if (p->n >= (int)(sizeof p->e / sizeof p->e[0]))
		return -1;
	memset(&p->e[p->n], 0, sizeof p->e[0]);
	p->e[p->n].at = sp;
	p->e[p->n].seq = p->n;
	snprintf(p->e[p->n++].text, sizeof p->e[0].text, "%s", text);
	return 0;
}

/* an edit of the bytes [at, at + len) to text, which the patch keeps */
static int put_big(struct patch *p, size_t at, size_t len, char *text)
{
	if (p->n >= (int)(sizeof p->e / sizeof p->e[0])) {
		free(text);
		snprintf(p->why, sizeof p->why, "too many changes");
		return -1;
	}
	memset(&p->e[p->n], 0, sizeof p->e[0]);
	p->e[p->n].at.at = at;
	p->e[p->n].at.len = len;
	p->e[p->n].seq = p->n;
	p->e[p->n++].big = text;
	return 0;
}

/* the edits from the n-th on taken back */
static void drop_edits(struct patch *p, int n)
{
	while (p->n > n)
		free(p->e[--p->n].big);
}


/* a field written key = true|false to hold on */
static int want_flag(struct patch *p, const struct scan *s, const char *path, const char *key, int on)
{
	const struct field *f = find(s, path, key, 0);
	return f ? put(p, f->v[0], on ? "true" : "false") : -1;
}

/* a field written key = "word" to hold word */
static int want_word(struct patch *p, const struct scan *s, const char *path, const char *key, const char *word)
{
	const struct field *f = find(s, path, key, F_STRING);
	char q[32];
	snprintf(q, sizeof q, "\"%s\"", word);
	return f ? put(p, f->v[0], q) : -1;
}

/* ---- entries written in and taken out ------------------------------------------ */

static int line_no(const struct scan *s, size_t at)
{
	int line = 1;
	for (size_t k = 0; k < at && k < s->text.len; k++)
		line += s->text.t[k] == '\n';
	return line;
}

static size_t line_start(const struct scan *s, size_t at)
{
	while (at > 0 && s->text.t[at - 1] != '\n')
		at--;
	return at;
}

/* past the blanks from at (not past the line's end) */
static size_t skip_blank(const struct scan *s, size_t at)
{
	while (at < s->text.len && (s->text.t[at] == ' ' || s->text.t[at] == '\t'))
		at++;
	return at;
}

/* only blanks between the line's start and at */
static int starts_line(const struct scan *s, size_t at)
{
	return skip_blank(s, line_start(s, at)) == at;
}

/* from at on, nothing but blanks and a short comment to the line's end:
 * past that line's '\n' (or the text's end), else 0 */
static size_t line_rest(const struct scan *s, size_t at)
{
	const char *t = s->text.t;
	at = skip_blank(s, at);
	if (at + 1 < s->text.len && t[at] == '-' && t[at + 1] == '-') {
		size_t k = at + 2;
		if (t[k] == '[' && (t[k + 1] == '[' || t[k + 1] == '='))
			return 0; /* a long comment may run on */
		while (at < s->text.len && t[at] != '\n')
			at++;
	}
	if (at < s->text.len && t[at] != '\n' && t[at] != '\r')
		return 0;
	if (at < s->text.len && t[at] == '\r')
		at++;
	return at < s->text.len ? at + 1 : at;
}

/* the line starting at ls is a short comment and nothing else, indented by
 * the n bytes ind */
static int comment_line(const struct scan *s, size_t ls, const char *ind, size_t n)
{
	size_t b = skip_blank(s, ls);
	return b - ls == n && !memcmp(s->text.t + ls, ind, n) && b + 1 < s->text.len && s->text.t[b] == '-' &&
	       s->text.t[b + 1] == '-' && line_rest(s, b);
}

/* the last entry key of the table at path ("vehicle.front"), and how many */
static const struct item *find_item(const struct scan *s, const char *path, const char *key, int *count)
{
	const struct item *hit = NULL;
	int n = 0;
	for (int i = 0; i < s->ni; i++)
		if (!strcmp(s->it[i].path, path) && !strcmp(s->it[i].key, key))
			hit = &s->it[i], n++;
	if (count)
		*count = n;
	return hit;
}

/* the entry whose value is the table at path ("vehicle.front": the entry
 * front of the table vehicle) */
static const struct item *table_item(const struct scan *s, const char *path)
{
	char parent[96];
	const char *dot = strrchr(path, '.');
	if (!dot || (size_t)(dot - path) >= sizeof parent)
		return NULL;
	snprintf(parent, sizeof parent, "%.*s", (int)(dot - path), path);
	return find_item(s, parent, dot + 1, NULL);
}

/* how a new entry is written: on lines of its own, indented ind (its
 * inner lines ind + unit), or inline */
struct style {
	int lines;
	char ind[64], unit[32];
	int spaced;
};

static void put_vec(struct sbuf *b, const struct style *y, const double *x)
{
	char n[32];
	sb_puts(b, y->spaced ? "{ " : "{");
	for (int k = 0; k < 3; k++)
		sb_printf(b, "%s%s", k ? ", " : "", num_shortest(n, x[k]));
	sb_puts(b, y->spaced ? " }" : "}");
}

/* an axle's bar end as lua/vehicle.lua reads it */
static void bar_text(struct sbuf *b, const struct style *y, const struct susp_bar *bar)
{
	char n[32];
	const char *nl = y->lines ? "\n" : " ";
	sb_printf(b, "antiroll_bar = {%s", nl);
	if (y->lines)
		sb_printf(b, "%s%s", y->ind, y->unit);
	sb_puts(b, "pivot = ");
	put_vec(b, y, bar->pivot);
	sb_puts(b, ", arm = ");
	put_vec(b, y, bar->arm);
	sb_puts(b, ", link = ");
	put_vec(b, y, bar->link);
	sb_puts(b, ",");
	if (y->lines)
		sb_printf(b, "\n%s%s", y->ind, y->unit);
	else
		sb_puts(b, " ");
	if (bar->diameter > 0) {
		sb_printf(b, "diameter = %s, ", num_shortest(n, bar->diameter));
		sb_printf(b, "active_length = %s", num_shortest(n, bar->active_length));
	} else
		sb_printf(b, "rate = %s", num_shortest(n, bar->rate));
	if (bar->link_rocker)
		sb_puts(b, ", link_on = \"rocker\"");
	else if (bar->link_on != SPRING_ON_CARRIER)
		sb_printf(b, ", link_on = \"%s\"", susp_spring_mounts[bar->link_on]);
	if (y->lines)
		sb_printf(b, ",\n%s}", y->ind);
	else
		sb_puts(b, " }");
}

/* a corner's bushings: bushing = N (one rate), or bushings = { JOINT = N, ... } */
static void bushing_text(struct sbuf *b, const struct corner *c)
{
	char n[32];
	const struct susp_layout *L = susp_layout(c->kind);
	if (!c->bushing_each) {
		sb_printf(b, "bushing = %s", num_shortest(n, c->bushing[0]));
		return;
	}
	sb_puts(b, "bushings = {");
	for (int k = 0, first = 1; k < SUSP_NWRENCH; k++) {
		const char *key = cmpl_bushing_key(L, k);
		int seen = 0;
		for (int j = 0; j < k; j++)
			seen |= !strcmp(key, cmpl_bushing_key(L, j));
		if (seen)
			continue;
		sb_printf(b, "%s %s = %s", first ? "" : ",", key, num_shortest(n, c->bushing[k]));
		first = 0;
	}
	sb_puts(b, " }");
}

enum entry_kind { ENTRY_BAR, ENTRY_TYRE, ENTRY_BUSHINGS };

static char *entry_text(const struct style *y, enum entry_kind k, const struct corner *c)
{
	struct sbuf b = { 0 };
	char n[32];
	if (k == ENTRY_BAR)
		bar_text(&b, y, &c->bar);
	else if (k == ENTRY_TYRE)
		sb_printf(&b, "tyre_rate = %s", num_shortest(n, c->tyre_rate));
	else
		bushing_text(&b, c);
	return sb_take(&b);
}

/* the indentation of the line of at (its n bytes into buf) */
static size_t indent_of(const struct scan *s, size_t at, char *buf, size_t n)
{
	size_t ls = line_start(s, at), k = skip_blank(s, ls) - ls;
	if (k >= n)
		k = n - 1;
	memcpy(buf, s->text.t + ls, k);
	buf[k] = 0;
	return k;
}

/* the table (its entry tab) written on lines of its own, each entry
 * indented ind: the step of one level from the table's own line to ind */
static void style_unit(const struct scan *s, const struct item *tab, struct style *y)
{
	char outer[64];
	size_t n = indent_of(s, tab->at, outer, sizeof outer), m = strlen(y->ind);
	if (m > n && !strncmp(y->ind, outer, n) && m - n < sizeof y->unit)
		snprintf(y->unit, sizeof y->unit, "%s", y->ind + n);
	else
		snprintf(y->unit, sizeof y->unit, "  ");
}

/* text (lines, the last ending ",\n") written in at `at`, after the entry
 * last of its table: an entry of the table's last without a ',' is marked,
 * so that fix_tails leaves the table's last entry without one as the file
 * wrote it */
static int put_tail(struct patch *p, const struct scan *s, const struct item *last, size_t at, char *text)
{
	if (put_big(p, at, 0, text))
		return -1;
	if (last->sep == NO_SEP)
		p->e[p->n - 1].tail = (int)(last - s->it) + 1;
	return 0;
}

/* the last entry of the table of entry l (l among them) that is not taken out */
static const struct item *last_kept(const struct patch *p, const struct scan *s, int l)
{
	const struct item *keep = NULL;
	for (int i = 0; i <= l; i++) /* the entries of that table, in the file's order */
		if (!p->gone[i] && !strcmp(s->it[i].path, s->it[l].path))
			keep = &s->it[i];
	return keep;
}

/* A table whose last entry the file writes without ',' keeps its last
 * entry without one: entries written in after it, the last of them loses
 * its ',' and the one before it gains one; its last taken out, the ','
 * of the entry that is last now goes.  So that an entry written in and
 * taken out again gives back the table to the byte, with no ',' to add
 * and leave behind. */
static int fix_tails(struct patch *p, const struct scan *s)
{
	int n = p->n;
	for (int i = 0; i < n; i++) {
		struct edit *fin = &p->e[i];
		int l = fin->tail - 1, later = 0;
		size_t k;
		if (!fin->tail)
			continue;
		for (int j = 0; j < n; j++)
			later |= p->e[j].tail == fin->tail && p->e[j].seq > fin->seq;
		if (later)
			continue; /* (not the last written in after it) */
		k = strlen(fin->big);
		if (k >= 2 && fin->big[k - 2] == ',')
			memmove(fin->big + k - 2, fin->big + k - 1, 2);
		if (last_kept(p, s, l) == &s->it[l] && put_big(p, s->it[l].end, 0, strdup(",")))
			return -1;
	}
	for (int l = 0; l < s->ni; l++) {
		const struct item *keep;
		int after = 0;
		if (!p->gone[l] || s->it[l].sep != NO_SEP)
			continue;
		for (int i = 0; i < n; i++)
			after |= p->e[i].tail == l + 1;
		if (!after && (keep = last_kept(p, s, l)) && keep->sep != NO_SEP && put_big(p, keep->sep, 1, strdup("")))
			return -1;
	}
	return 0;
}

/* the entry (kind k, of the model's corner c) written into the table at path
 * (a corner's: "vehicle.front"): in place of one the table gives with that
 * key, else before its strut_box (and the comment lines above that) or after
 * its last entry, in the table's own indentation; on the table's line when
 * it is written on one.  what: the part, for the reason when it cannot go. */
static int put_entry(struct patch *p, const struct scan *s, const char *path, const char *key, enum entry_kind k,
		const struct corner *c, const char *what)
{
	const struct item *tab = table_item(s, path), *old, *last = NULL, *box;
	struct style y = { 0 };
	char *text;
	struct sbuf b = { 0 };
	int n;
	const char *axle = strrchr(path, '.') + 1;
	y.spaced = s->spaced > 0;
	if (!tab) {
		snprintf(p->why, sizeof p->why, "%s has no place in the file: it writes no %s = TYPE { ... } in its "
			"vehicle table (the table is built some other way)", what, axle);
		return -1;
	}
	if (!tab->table) {
		snprintf(p->why, sizeof p->why, "%s has no place in the file: line %d gives %s as an expression (a local "
			"variable's table, or one a function or a loop builds), not as a table written in place", what,
			line_no(s, tab->at), axle);
		return -1;
	}
	for (int i = 0; i < s->ni; i++)
		if (!strcmp(s->it[i].path, path))
			last = &s->it[i];
	if ((old = find_item(s, path, key, &n))) {
		/* rewritten whole where the file gives it */
		if (n > 1) {
			snprintf(p->why, sizeof p->why, "%s: the file gives %s %d times in %s (line %d)", what, key, n,
				axle, line_no(s, old->at));
			return -1;
		}
		y.lines = starts_line(s, old->at) && line_no(s, tab->open) != line_no(s, tab->close);
		indent_of(s, old->at, y.ind, sizeof y.ind);
		style_unit(s, tab, &y);
		p->parts++;
		return put_big(p, old->at, old->end - old->at, entry_text(&y, k, c));
	}
	if (!last) {
		snprintf(p->why, sizeof p->why, "%s has no place in the file: %s's table (line %d) is empty", what, axle,
			line_no(s, tab->at));
		return -1;
	}
	p->parts++;
	if (line_no(s, last->end) == line_no(s, tab->close)) {
		/* a table written on one line: the entry after its last */
		sb_puts(&b, last->sep != NO_SEP ? " " : ", ");
		text = entry_text(&y, k, c);
		sb_puts(&b, text);
		free(text);
		if (last->sep != NO_SEP)
			sb_puts(&b, ",");
		return put_big(p, last->sep != NO_SEP ? last->sep + 1 : last->end, 0, sb_take(&b));
	}
	y.lines = 1;
	box = find_item(s, path, "strut_box", NULL);
	if (box && starts_line(s, box->at)) {
		/* before the strut_box and its comment lines */
		size_t at = line_start(s, box->at);
		size_t m = indent_of(s, box->at, y.ind, sizeof y.ind);
		while (at > 0 && comment_line(s, line_start(s, at - 1), y.ind, m))
			at = line_start(s, at - 1);
		style_unit(s, tab, &y);
		text = entry_text(&y, k, c);
		sb_printf(&b, "%s%s,\n", y.ind, text);
		free(text);
		return put_big(p, at, 0, sb_take(&b));
	}
	{
		/* after the last entry's line (a ',' after it if it has none) */
		size_t after = last->sep != NO_SEP ? last->sep + 1 : last->end, at = line_rest(s, after);
		size_t first = skip_blank(s, line_start(s, last->end));
		if (!at || first <= tab->open) {
			p->parts--;
			snprintf(p->why, sizeof p->why, "%s has no place in the file: line %d of %s's table goes on after "
				"its last entry", what, line_no(s, last->end), axle);
			return -1;
		}
		indent_of(s, last->end, y.ind, sizeof y.ind);
		style_unit(s, tab, &y);
		text = entry_text(&y, k, c);
		if (at == s->text.len && (!at || s->text.t[at - 1] != '\n'))
			sb_puts(&b, "\n");
		sb_printf(&b, "%s%s,\n", y.ind, text);
		free(text);
		return put_tail(p, s, last, at, sb_take(&b));
	}
}

/* the entry key of the table at path taken out: on lines of its own, those
 * lines (its comment after it, and the comment lines just above it at its
 * indentation, which are its own); else the entry and the ',' that sets
 * it apart on its line */
static int drop_entry(struct patch *p, const struct scan *s, const char *path, const char *key, const char *what)
{
	int n;
	const struct item *it = find_item(s, path, key, &n);
	size_t after, rest;
	if (!it) {
		snprintf(p->why, sizeof p->why, "%s, and the file does not write %s = ... in %s's table", what, key,
			strrchr(path, '.') + 1);
		return -1;
	}
	if (n > 1) {
		snprintf(p->why, sizeof p->why, "%s, and the file gives %s %d times (line %d)", what, key, n,
			line_no(s, it->at));
		return -1;
	}
	after = it->sep != NO_SEP ? it->sep + 1 : it->end;
	p->parts++;
	p->gone[it - s->it] = 1;
	if (starts_line(s, it->at) && (rest = line_rest(s, after))) {
		char ind[64];
		size_t m = indent_of(s, it->at, ind, sizeof ind), at = line_start(s, it->at);
		while (at > 0 && comment_line(s, line_start(s, at - 1), ind, m))
			at = line_start(s, at - 1);
		return put_big(p, at, rest - at, strdup(""));
	}
	{
		/* on a line with others: the ',' before it and it (the one before
		 * it on its line), else it, its ',' and the blanks after them */
		size_t at = it->at;
		while (at > 0 && (s->text.t[at - 1] == ' ' || s->text.t[at - 1] == '\t'))
			at--;
		if (!starts_line(s, it->at) && at > 0 && (s->text.t[at - 1] == ',' || s->text.t[at - 1] == ';'))
			return put_big(p, at - 1, it->end - (at - 1), strdup(""));
		return put_big(p, it->at, skip_blank(s, after) - it->at, strdup(""));
	}
}

static int same_bar(const struct susp_bar *a, const struct susp_bar *b)
{
	return a->on == b->on && !memcmp(a->pivot, b->pivot, sizeof a->pivot) &&
	       !memcmp(a->arm, b->arm, sizeof a->arm) && !memcmp(a->link, b->link, sizeof a->link) &&
	       a->link_on == b->link_on && a->link_rocker == b->link_rocker && a->rate == b->rate &&
	       a->diameter == b->diameter && a->active_length == b->active_length;
}

static int patch_sub(struct patch *p, const struct scan *s, const char *path, const char *sub, const char *key,
		const double *was, const double *now, int n, const char *label);

/* the corner's bar end: written in (added), taken out (taken away), its
 * numbers rewritten, or the whole table written anew where the file writes
 * it in place but not its numbers (a rate for a diameter, another link_on) */
static int patch_bar(struct patch *p, const struct scan *s, const char *path, const struct corner *was,
		const struct corner *now, const char *label)
{
	char what[96];
	int n0 = p->n;
	const struct item *it;
	if (same_bar(&was->bar, &now->bar))
		return 0;
	snprintf(what, sizeof what, "%s's anti-roll bar %s", label, now->bar.on ? "added" : "taken away");
	if (!now->bar.on)
		return drop_entry(p, s, path, "antiroll_bar", what);
	if (!was->bar.on)
		return put_entry(p, s, path, "antiroll_bar", ENTRY_BAR, now, what);
	if (was->bar.link_on == now->bar.link_on && was->bar.link_rocker == now->bar.link_rocker &&
	    was->bar.diameter == now->bar.diameter && was->bar.active_length == now->bar.active_length &&
	    !patch_sub(p, s, path, "antiroll_bar", "pivot", was->bar.pivot, now->bar.pivot, 3, label) &&
	    !patch_sub(p, s, path, "antiroll_bar", "arm", was->bar.arm, now->bar.arm, 3, label) &&
	    !patch_sub(p, s, path, "antiroll_bar", "link", was->bar.link, now->bar.link, 3, label) &&
	    !patch_sub(p, s, path, "antiroll_bar", "rate", &was->bar.rate, &now->bar.rate, 1, label))
		return 0;
	drop_edits(p, n0);
	if (!(it = find_item(s, path, "antiroll_bar", NULL)) || !it->table) {
		if (!p->why[0])
			snprintf(p->why, sizeof p->why, "%s's anti-roll bar is not written as antiroll_bar = { ... } in "
				"the file", label);
		return -1;
	}
	p->why[0] = 0;
	snprintf(what, sizeof what, "%s's anti-roll bar", label);
	return put_entry(p, s, path, "antiroll_bar", ENTRY_BAR, now, what);
}

/* the corner's tyre rate: written in, taken out or rewritten */
static int patch_tyre(struct patch *p, const struct scan *s, const char *path, const struct corner *was,
		const struct corner *now, const char *label)
{
	char what[96];
	if (was->tyre_rate == now->tyre_rate)
		return 0;
	snprintf(what, sizeof what, "%s's tyre rate %s", label, now->tyre_rate > 0 ? "added" : "taken away");
	if (now->tyre_rate <= 0)
		return drop_entry(p, s, path, "tyre_rate", what);
	if (was->tyre_rate <= 0)
		return put_entry(p, s, path, "tyre_rate", ENTRY_TYRE, now, what);
	if (want(p, s, path, "tyre_rate", &now->tyre_rate, 1)) {
		snprintf(p->why, sizeof p->why, "%s's tyre rate is not written as tyre_rate = N", label);
		return -1;
	}
	return 0;
}

/* the corner's bushings: bushing = N or bushings = { JOINT = N, ... }
 * written in, taken out, their numbers rewritten, or the one written in
 * place of the other */
static int patch_bushings(struct patch *p, const struct scan *s, const char *path, const struct corner *was,
		const struct corner *now, const char *label)
{
	const struct susp_layout *L = susp_layout(now->kind);
	int had = cmpl_has_bushings(was), has = cmpl_has_bushings(now);
	const char *key = now->bushing_each ? "bushings" : "bushing", *oldkey = was->bushing_each ? "bushings" : "bushing";
	char what[96], at[160];
	if (!memcmp(was->bushing, now->bushing, sizeof now->bushing) && (!has || was->bushing_each == now->bushing_each))
		return 0;
	snprintf(what, sizeof what, "%s's bushings %s", label, has ? "added" : "taken away");
	if (!has)
		return drop_entry(p, s, path, oldkey, what);
	if (!had)
		return put_entry(p, s, path, key, ENTRY_BUSHINGS, now, what);
	if (was->bushing_each != now->bushing_each) {
		/* the other form, in place of the file's entry */
		const struct item *it = find_item(s, path, oldkey, NULL);
		snprintf(what, sizeof what, "%s's bushings", label);
		if (!it || find_item(s, path, key, NULL)) {
			snprintf(p->why, sizeof p->why, "%s are now given %s, and the file does not write %s = ... alone",
				what, now->bushing_each ? "link by link" : "as one rate", oldkey);
			return -1;
		}
		p->parts++;
		{
			struct style y = { 0 };
			return put_big(p, it->at, it->end - it->at, entry_text(&y, ENTRY_BUSHINGS, now));
		}
	}
	if (!now->bushing_each) {
		if (want(p, s, path, "bushing", &now->bushing[0], 1)) {
			snprintf(p->why, sizeof p->why, "%s's bushing rate is not written as bushing = N", label);
			return -1;
		}
		return 0;
	}
	snprintf(at, sizeof at, "%s.bushings", path);
	for (int k = 0; k < SUSP_NWRENCH; k++)
		if (was->bushing[k] != now->bushing[k] && want(p, s, at, cmpl_bushing_key(L, k), &now->bushing[k], 1)) {
			snprintf(p->why, sizeof p->why, "%s's bushing %s is not written as bushings = { %s = N } in the file",
				label, cmpl_bushing_key(L, k), cmpl_bushing_key(L, k));
			return -1;
		}
	return 0;
}

/* n numbers (1 or 3) of the table `sub` of a corner block (key "1", "2":
 * the pair's first and second), from was to now */
static int patch_sub(struct patch *p, const struct scan *s, const char *path, const char *sub, const char *key,
		const double *was, const double *now, int n, const char *label)
{
	char at[160];
	if (!memcmp(was, now, (size_t)n * sizeof(double)))
		return 0;
	snprintf(at, sizeof at, "%s.%s", path, sub);
	if (!want(p, s, at, key, now, n))
		return 0;
	if (isdigit((unsigned char)key[0]))
		snprintf(p->why, sizeof p->why, "%s's %s is not written as %s = { {x, y, z}, {x, y, z} } in the file", label,
			sub, sub);
	else
		snprintf(p->why, sizeof p->why, "%s's %s.%s is not written as %s = %s in the file", label, sub, key, key,
			n == 3 ? "{x, y, z}" : "N");
	return -1;
}

/* a corner's parts beyond its hardpoints: the bar end (written in or
 * taken out as a whole), the rocker, the heave spring, the universal
 * joint's axes (the file must give each of these that changed: a rocker
 * added or taken away is more than a number to rewrite) */
static int patch_parts(struct patch *p, const struct scan *s, const char *path, const struct corner *was,
		const struct corner *now, const char *label)
{
	static const char *const pos[2] = { "1", "2" };
	if (was->rocker.on && now->rocker.on)
		for (int k = 0; k < 2; k++)
			if (patch_sub(p, s, path, "rocker.rod", pos[k], was->rocker.rod[k], now->rocker.rod[k], 3, label) ||
			    patch_sub(p, s, path, "rocker.axis", pos[k], was->rocker.axis[k], now->rocker.axis[k], 3, label) ||
			    patch_sub(p, s, path, "rocker.spring", pos[k], was->rocker.spring[k], now->rocker.spring[k], 3,
				    label))
				return -1;
	if (was->heave.on && now->heave.on &&
	    (patch_sub(p, s, path, "heave_spring", "rate", &was->heave.rate, &now->heave.rate, 1, label) ||
	     patch_sub(p, s, path, "heave_spring", "left", was->heave.left, now->heave.left, 3, label) ||
	     patch_sub(p, s, path, "heave_spring", "right", was->heave.right, now->heave.right, 3, label)))
		return -1;
	if (was->spring_on == SPRING_ON_LINK && now->spring_on == SPRING_ON_LINK &&
	    (patch_sub(p, s, path, "ujoint", "chassis", was->ulink.chassis, now->ulink.chassis, 3, label) ||
	     patch_sub(p, s, path, "ujoint", "link", was->ulink.link, now->ulink.link, 3, label)))
		return -1;
	return 0;
}

/* the numbers of one corner block (path "vehicle.front", "vehicle.FR") from
 * the file's corner was to the model's now */
static int patch_corner(struct patch *p, const struct scan *s, const char *path, const struct corner *was,
		const struct corner *now, const char *label)
{
	const struct susp_layout *L = susp_layout(now->kind);
	if (was->kind != now->kind) {
		snprintf(p->why, sizeof p->why, "%s changed its type", label);
		return -1;
	}
	for (int j = 0; j < L->npts; j++) {
		if (!memcmp(was->pt[j], now->pt[j], sizeof(vec3)))
			continue;
		if (want(p, s, path, L->pt[j], now->pt[j], 3) && want(p, s, path, L->alias[j], now->pt[j], 3)) {
			snprintf(p->why, sizeof p->why, "%s.%s is not written as %s = {x, y, z} in the file", label,
				L->pt[j], L->pt[j]);
			return -1;
		}
	}
	if (was->ks != now->ks && want(p, s, path, "spring", &now->ks, 1)) {
		snprintf(p->why, sizeof p->why, "%s's spring rate is not written as spring = N", label);
		return -1;
	}
	if (was->spring_off != now->spring_off && want_flag(p, s, path, "spring_off", now->spring_off)) {
		snprintf(p->why, sizeof p->why, "%s's spring %s, and the file says nothing of spring_off", label,
			now->spring_off ? "is off" : "is on");
		return -1;
	}
	if (patch_bar(p, s, path, was, now, label) || patch_tyre(p, s, path, was, now, label) ||
	    patch_bushings(p, s, path, was, now, label))
		return -1;
	return patch_parts(p, s, path, was, now, label);
}

/* a front share (brake_bias, drive_front) from the file's was to the
 * model's now: rewritten where the file writes it; one the file gives and
 * the model leaves to its default cannot be taken out */
static int patch_share(struct patch *p, const struct scan *s, const char *key, int had, double was, int has,
		double now, const char *what)
{
	if (had == has && was == now)
		return 0;
	if (!has)
		snprintf(p->why, sizeof p->why, "the file gives %s and the model leaves it to its default", key);
	else if (!want(p, s, "vehicle", key, &now, 1))
		return 0;
	else
		snprintf(p->why, sizeof p->why, "the %s is not written as %s = N", what, key);
	return -1;
}

/* the load setup (a field the file does not write cannot be added in place) */
static int patch_driveline(struct patch *p, const struct scan *s, const struct driveline *was,
		const struct driveline *now)
{
	if (patch_share(p, s, "brake_bias", was->has_bias, was->brake_bias, now->has_bias, now->brake_bias,
		    "front share of the braking") ||
	    patch_share(p, s, "drive_front", was->has_drive_front, was->drive_front, now->has_drive_front,
		    now->drive_front, "front share of the traction"))
		return -1;
	if (was->drive != now->drive && want_word(p, s, "vehicle", "drive", ks_drive_names[now->drive])) {
		snprintf(p->why, sizeof p->why, "the drive is now %s, and the file does not write drive = \"...\"",
			ks_drive_names[now->drive]);
		return -1;
	}
	for (int a = 0; a < KS_NAXLES; a++)
		if (was->brakes[a] != now->brakes[a] &&
		    want_word(p, s, "vehicle.brakes", ks_axle_names[a], ks_brakes_names[now->brakes[a]])) {
			snprintf(p->why, sizeof p->why, "the %s brakes are now %s, and the file does not write brakes = { "
				"%s = \"...\" }", ks_axle_names[a], ks_brakes_names[now->brakes[a]], ks_axle_names[a]);
			return -1;
		}
	if (was->gravity != now->gravity && want_flag(p, s, "vehicle", "gravity", now->gravity)) {
		snprintf(p->why, sizeof p->why, "gravity is now %s, and the file does not write gravity = true|false",
			now->gravity ? "on" : "off");
		return -1;
	}
	return 0;
}

/* a right corner of its own as vfile_write writes it, in the file's style:
 * its first line indented y->ind, each level in by y->unit, its numbers
 * { x, y, z } where the file spaces them; NULL when out of memory */
static char *corner_text(const struct style *y, const char *key, const struct corner *c)
{
	char *raw = NULL;
	size_t rawlen = 0;
	struct sbuf b = { 0 };
	FILE *f = open_memstream(&raw, &rawlen);
	if (!f)
		return NULL;
	if (vfile_write_corner(f, key, c) | fclose(f)) {
		free(raw);
		return NULL;
	}
	for (const char *l = raw; *l;) {
		size_t n = strcspn(l, "\n"), sp = strspn(l, " ");
		sb_puts(&b, y->ind);
		for (size_t k = 2; k < sp; k += 2)
			sb_puts(&b, y->unit);
		for (size_t k = sp; k < n; k++) {
			int num_after = k + 1 < n && (isdigit((unsigned char)l[k + 1]) || l[k + 1] == '-');
			int num_before = k > 0 && (isdigit((unsigned char)l[k - 1]) || l[k - 1] == '.');
			if (y->spaced && l[k] == '{' && num_after)
				sb_puts(&b, "{ ");
			else if (y->spaced && l[k] == '}' && num_before)
				sb_puts(&b, " }");
			else
				sb_putc(&b, l[k]);
		}
		sb_putc(&b, '\n');
		l += n + (l[n] == '\n');
	}
	free(raw);
	return sb_take(&b);
}

/* the right corner r (label) of the axle whose left corner the file gives
 * by the entry `axle = ...` of its vehicle table: a table of its own
 * (`FR = TYPE { ... }`, as the file's format gives a corner that is not
 * the mirror of the left) written in after that entry, at its indentation */
static int put_corner(struct patch *p, const struct scan *s, const char *axle, const struct corner *r,
		const char *label, const char *left)
{
	const struct item *ax = find_item(s, "vehicle", axle, NULL), *in = NULL;
	struct style y = { 0 };
	char path[64], *text;
	size_t at;
	if (!ax || !starts_line(s, ax->at) ||
	    !(at = line_rest(s, ax->sep != NO_SEP ? ax->sep + 1 : ax->end))) {
		if (!ax)
			snprintf(p->why, sizeof p->why, "%s is no longer the mirror of %s, and the file writes no %s = "
				"TYPE { ... } in its vehicle table to write %s = TYPE { ... } after", label, left, axle, label);
		else
			snprintf(p->why, sizeof p->why, "%s is no longer the mirror of %s, and %s = TYPE { ... } (a right "
				"corner of its own) has no place in the file: line %d %s its %s entry", label, left, label,
				line_no(s, starts_line(s, ax->at) ? ax->end : ax->at),
				starts_line(s, ax->at) ? "goes on after" : "has more before", axle);
		return -1;
	}
	y.spaced = s->spaced > 0;
	indent_of(s, ax->at, y.ind, sizeof y.ind);
	snprintf(path, sizeof path, "vehicle.%s", axle);
	for (int i = 0; i < s->ni && !in; i++) /* the axle's table's first entry on a line of its own */
		if (!strcmp(s->it[i].path, path) && starts_line(s, s->it[i].at))
			in = &s->it[i];
	if (in) {
		indent_of(s, in->at, y.ind, sizeof y.ind);
		style_unit(s, ax, &y);
		indent_of(s, ax->at, y.ind, sizeof y.ind);
	} else {
		snprintf(y.unit, sizeof y.unit, "%s", strchr(y.ind, '\t') ? "\t" : "  ");
	}
	if (!(text = corner_text(&y, label, r))) {
		snprintf(p->why, sizeof p->why, "out of memory");
		return -1;
	}
	p->parts++;
	return put_tail(p, s, ax, at, text);
}

static int patch_vehicle(struct patch *p, const struct scan *s, const struct vehicle *was, const struct vehicle *now)
{
	if (was->mass != now->mass && want(p, s, "vehicle", "mass", &now->mass, 1)) {
		snprintf(p->why, sizeof p->why, "the mass is not written as mass = N");
		return -1;
	}
	if (memcmp(was->cg, now->cg, sizeof now->cg) && want(p, s, "vehicle", "cg", now->cg, 3)) {
		snprintf(p->why, sizeof p->why, "the CG is not written as cg = {x, y, z}");
		return -1;
	}
	for (int a = 0; a < KS_NAXLES; a++) {
		int l = ks_corner_at(a, 0), r = ks_corner_at(a, 1), was_mirror, is_mirror;
		const char *rname = ks_corner_names[r];
		char path[64], rpath[64];
		struct corner mirror;
		snprintf(path, sizeof path, "vehicle.%s", ks_axle_names[a]);
		snprintf(rpath, sizeof rpath, "vehicle.%s", rname);
		if (patch_corner(p, s, path, &was->corner[l], &now->corner[l], ks_corner_names[l]))
			return -1;
		susp_mirror(&was->corner[l], &mirror);
		was_mirror = susp_corner_equal(&mirror, &was->corner[r]);
		susp_mirror(&now->corner[l], &mirror);
		is_mirror = susp_corner_equal(&mirror, &now->corner[r]);
		/* the right corner: its own block, or the mirror of the left; a
		 * block of its own written in when it no longer mirrors the left,
		 * taken out when it mirrors it once more */
		if (find(s, rpath, susp_layout(now->corner[r].kind)->pt[0], 3) ||
		    find(s, rpath, susp_layout(now->corner[r].kind)->alias[0], 3)) {
			char what[96];
			snprintf(what, sizeof what, "%s is the mirror of %s once more", rname, ks_corner_names[l]);
			if (!was_mirror && is_mirror ? drop_entry(p, s, "vehicle", rname, what) :
			    patch_corner(p, s, rpath, &was->corner[r], &now->corner[r], rname))
				return -1;
		} else if (!is_mirror && put_corner(p, s, ks_axle_names[a], &now->corner[r], rname, ks_corner_names[l])) {
			return -1;
		}
	}
	return patch_driveline(p, s, &was->drive, &now->drive);
}

static int by_place(const void *a, const void *b)
{
	const struct edit *x = a, *y = b;
	if (x->at.at != y->at.at)
		return x->at.at < y->at.at ? -1 : 1;
	return x->seq < y->seq ? -1 : x->seq > y->seq;
}

/* ---- two vehicles alike -------------------------------------------------------- */

static int same_driveline(const struct driveline *a, const struct driveline *b)
{
	if (a->has_bias != b->has_bias || a->brake_bias != b->brake_bias || a->drive != b->drive ||
	    a->has_drive_front != b->has_drive_front || a->drive_front != b->drive_front || a->gravity != b->gravity)
		return 0;
	for (int x = 0; x < KS_NAXLES; x++)
		if (a->brakes[x] != b->brakes[x])
			return 0;
	return 1;
}

static int same_vehicle(const struct vehicle *a, const struct vehicle *b)
{
	if (strcmp(a->name ? a->name : "", b->name ? b->name : "") || a->mass != b->mass ||
	    memcmp(a->cg, b->cg, sizeof a->cg) || a->tyre_radius != b->tyre_radius ||
	    !same_driveline(&a->drive, &b->drive))
		return 0;
	for (int i = 0; i < KS_NCORNERS; i++)
		if (!susp_corner_equal(&a->corner[i], &b->corner[i]))
			return 0;
	for (int x = 0; x < KS_NAXLES; x++)
		if (a->box[x].set != b->box[x].set || (a->box[x].set && (memcmp(a->box[x].lo, b->box[x].lo,
			sizeof a->box[x].lo) || memcmp(a->box[x].hi, b->box[x].hi, sizeof a->box[x].hi))))
			return 0;
	return 1;
}

/* ---- the entry ------------------------------------------------------------------- */

enum ks_status save_plan(const char *file, const struct vehicle *now, int force, const char *forcing, char **text,
		int *rewritten, int *parts, struct ks_err *err)
{
	size_t len;
	char *old;
	struct scan *s;
	struct patch *p;
	struct vehicle was, back;
	struct ks_err e;
	struct stat sb;
	char why[200];
	*text = NULL;
	*rewritten = *parts = 0;
	/* (only a regular file we may replace is read: a FIFO would block, and
	 * file_replace refuses, with its own reason, what is not one, a
	 * read-only file and another user's) */
	if (force || stat(file, &sb) || !S_ISREG(sb.st_mode) || !(sb.st_mode & 0222) || access(file, W_OK) ||
	    (geteuid() != 0 && sb.st_uid != geteuid()))
		return KS_OK;                        /* a new file, or forced: written anew */
	if (!(old = sb_read_path(file, 0, &len, why, sizeof why))) /* (one it cannot judge is not replaced unasked) */
		return ks_fail(err, KS_EIO, "%s cannot be read (%s) to tell whether kinestat wrote it: %s replaces it, "
			"or save to another file", file, why, forcing);
	if (len == 0 || !strncmp(old, VFILE_MARKER, sizeof VFILE_MARKER - 1)) {
		free(old);
		return KS_OK;                        /* empty, or one save wrote */
	}
	if (vfile_load_text(file, old, len, &was, &e)) {
		free(old);
		return ks_fail(err, KS_EINPUT, "%s was not written by kinestat and is no vehicle file (%s): %s "
			"replaces it, or save to another file", file, e.msg, forcing);
	}
	s = calloc(1, sizeof *s);
	p = calloc(1, sizeof *p);
	if (!s || !p) {
		free(s);
		free(p);
		free(old);
		return ks_fail(err, KS_ENOMEM, "out of memory");
	}
	s->text.t = old;
	s->text.len = len;
	scan_text(s);
	if (s->ok && !(p->gone = calloc((size_t)s->ni + 1, 1)))
		s->ok = 0;
	if (!s->ok)
		snprintf(p->why, sizeof p->why, "its tables could not be followed");
	if (s->ok && !patch_vehicle(p, s, &was, now) && !fix_tails(p, s)) {
		struct sbuf b = { 0 };
		size_t at = 0;
		qsort(p->e, (size_t)p->n, sizeof p->e[0], by_place);
		for (int i = 0; i < p->n; i++) {
			size_t from = p->e[i].at.at, to = from + p->e[i].at.len;
			if (from > at) /* (the edits are sorted; two lines taken out may meet) */
				sb_putn(&b, old + at, from - at);
			sb_puts(&b, p->e[i].big ? p->e[i].big : p->e[i].text);
			if (to > at)
				at = to;
			*rewritten += !p->e[i].big;
		}
		sb_putn(&b, old + at, len - at);
		if (!b.s)
			sb_puts(&b, "");
		*text = sb_take(&b);
		*parts = p->parts;
		/* what is written must load to the model exactly */
		if (vfile_load_text(file, *text, strlen(*text), &back, &e) || !same_vehicle(&back, now)) {
			snprintf(p->why, sizeof p->why, "the file with its numbers rewritten%s would not load to the model "
				"exactly", p->parts ? " and its parts written in or taken out" : "");
			free(*text);
			*text = NULL;
		}
	}
	free(old);
	free(s->it);
	free(s);
	free(p->gone);
	drop_edits(p, 0);
	if (!*text) {
		*rewritten = *parts = 0;
		ks_fail(err, KS_EINPUT, "%s is a vehicle file written by hand (its comments and layout would be lost) "
			"and the changes cannot be written into it in place: %s; %s rewrites it without its "
			"comments, or save to another file", file, p->why, forcing);
		free(p);
		return KS_EINPUT;
	}
	free(p);
	return KS_OK;
}
