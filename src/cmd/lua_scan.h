/* lua_scan.h - the tokens of a Lua text, as far as a vehicle file's tables
 * need them (save's rewriting in place, the line of a field at fault): a
 * number, a name, a string, or one byte; blanks and comments (long ones
 * too) skipped.  No Lua state: the text is only read. */
#ifndef KS_LUA_SCAN_H
#define KS_LUA_SCAN_H

#include <stddef.h>

/* A text of len bytes; t[len] must be readable and NUL. */
struct lua_text {
	const char *t;
	size_t len;
};

/* The next token from *i (which moves past it): its bytes [*at, *end),
 * its kind 'n' number, 'i' name, 's' string, else the byte itself; 0 at
 * the end of the text. */
int lua_token(const struct lua_text *s, size_t *i, size_t *at, size_t *end);

/* The line (from 1) of the field named by path ("N6", "strut_box.N1":
 * keys of nested tables, `key = value`) in the table whose constructor
 * opens on line `line` (its first '{' from the line's start; of a path
 * only partly there, the deepest key found); 0 when no table opens on the
 * line or it holds no such field. */
int lua_field_line(const struct lua_text *s, int line, const char *path);

#endif
