/* lua_scan.c - the tokens of a Lua text (see lua_scan.h). */
#include "lua_scan.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>

static int ident_start(int c) { return isalpha(c) || c == '_'; }
static int ident_char(int c) { return isalnum(c) || c == '_'; }

/* a long bracket at p ("[[", "[==["): its level, else -1 */
static int long_bracket(const char *p)
{
	int lvl = 0;
	if (*p != '[')
		return -1;
	p++;
	while (*p == '=')
		lvl++, p++;
	return *p == '[' ? lvl : -1;
}

/* past the long bracket of level lvl that opens at p */
static size_t skip_long(const struct lua_text *s, size_t i, int lvl)
{
	i += (size_t)lvl + 2;
	while (i < s->len) {
		if (s->t[i] == ']') {
			size_t j = i + 1;
			int l = 0;
			while (j < s->len && s->t[j] == '=')
				l++, j++;
			if (l == lvl && j < s->len && s->t[j] == ']')
				return j + 1;
		}
		i++;
	}
	return s->len;
}

int lua_token(const struct lua_text *s, size_t *i, size_t *at, size_t *end)
{
	const char *t = s->t;
	for (;;) {
		while (*i < s->len && isspace((unsigned char)t[*i]))
			(*i)++;
		if (*i + 1 < s->len && t[*i] == '-' && t[*i + 1] == '-') {
			int lvl = long_bracket(t + *i + 2);
			if (lvl >= 0)
				*i = skip_long(s, *i + 2, lvl);
			else
				while (*i < s->len && t[*i] != '\n')
					(*i)++;
			continue;
		}
		break;
	}
	*at = *i;
	if (*i >= s->len)
		return 0;
	if (isdigit((unsigned char)t[*i]) || (t[*i] == '.' && isdigit((unsigned char)t[*i + 1]))) {
		char *e;
		strtod(t + *i, &e);
		if (e == t + *i)
			e++;
		while (ident_char((unsigned char)*e)) /* 0x1p4 and the like: the scan does not rewrite them */
			e++;
		*i = (size_t)(e - t);
		*end = *i;
		return 'n';
	}
	if (ident_start((unsigned char)t[*i])) {
		while (*i < s->len && ident_char((unsigned char)t[*i]))
			(*i)++;
		*end = *i;
		return 'i';
	}
	if (t[*i] == '"' || t[*i] == '\'') {
		char q = t[(*i)++];
		while (*i < s->len && t[*i] != q) {
			if (t[*i] == '\\')
				(*i)++;
			(*i)++;
		}
		(*i)++;
		if (*i > s->len) /* an unfinished string, a '\' last */
			*i = s->len;
		*end = *i;
		return 's';
	}
	if (long_bracket(t + *i) >= 0) {
		*i = skip_long(s, *i, long_bracket(t + *i));
		*end = *i;
		return 's';
	}
	*end = ++(*i);
	return (unsigned char)t[*at];
}


static int line_of(const struct lua_text *s, size_t at)
{
	int line = 1;
	for (size_t k = 0; k < at && k < s->len; k++)
		line += s->t[k] == '\n';
	return line;
}

int lua_field_line(const struct lua_text *s, int line, const char *path)
{
	size_t i = 0, at, end;
	int kind, depth = 0, want = 1, prev = 0, found = 0;
	size_t name_at = 0, name_len = 0;
	const char *comp = path;
	for (int l = 1; l < line && i < s->len; i++) /* the start of the line */
		l += s->t[i] == '\n';
	while ((kind = lua_token(s, &i, &at, &end)) && kind != '{')
		;
	if (!kind || line_of(s, at) != line)
		return 0; /* no table opens on the line (a corner made of a variable's table) */
	depth = 1;
	while ((kind = lua_token(s, &i, &at, &end))) {
		if (kind == '{') {
			depth++;
		} else if (kind == '}') {
			if (--depth < want)
				return found; /* the table (or the one the path entered) ended */
		} else if (kind == '=' && prev == 'i' && depth == want) {
			size_t j = i, a2, e2;
			size_t clen = strcspn(comp, ".");
			if (lua_token(s, &j, &a2, &e2) == '=') { /* == */
				prev = '=';
				i = j;
				continue;
			}
			if (name_len == clen && !memcmp(s->t + name_at, comp, clen)) {
				int k;
				found = line_of(s, name_at);
				if (!comp[clen])
					return found;
				/* into the value's table: `key = {`, `key = name {` or `key = name({` */
				j = i;
				k = lua_token(s, &j, &a2, &e2);
				if (k == 'i')
					k = lua_token(s, &j, &a2, &e2);
				if (k == '(')
					k = lua_token(s, &j, &a2, &e2);
				if (k != '{')
					return found; /* its value is no table: the key is as far as the path goes */
				comp += clen + 1;
				want++;
			}
		}
		if (kind == 'i') {
			name_at = at;
			name_len = end - at;
		}
		prev = kind;
	}
	return found;
}
