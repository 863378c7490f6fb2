/* lua_sandbox.c - the sandbox of vehicle and design files (see
 * lua_sandbox.h): a Lua state without os, io, require, load, loadfile,
 * dofile and debug, its table and string functions charged for every step,
 * under an instruction, a time and a memory limit. */
#include "lua_sandbox.h"
#include "clock.h"
#include "sbuf.h"
#include "session.h"

#include <stdio.h>
#include <lauxlib.h>
#include <lua.h>
#include <lualib.h>

#include <signal.h>
#include <stdlib.h>
#include <string.h>

#define INSN_LIMIT 20000000L    /* VM instructions a vehicle file may run */
#define TIME_LIMIT_MS 3000      /* and milliseconds (wall clock) it may take */

static long time_limit_ms = TIME_LIMIT_MS; /* sandbox_set_time_limit */

void sandbox_set_time_limit(long ms)
{
	time_limit_ms = ms;
}
#define INSN_STEP 100           /* the hook runs every INSN_STEP instructions */
#define SCRIPT_MAX (256u << 20) /* bytes of a study's text (vfile_loadfile) */

/* what the state's file is, for its messages: "vehicle file", "design file" */
static const char *file_kind(lua_State *L)
{
	struct sandbox_budget *b;
	lua_getallocf(L, (void **)&b);
	return b && b->what ? b->what : "vehicle file";
}

/* Ctrl-C while a vehicle file loads (vfile_interrupt, from a signal
 * handler): the hook of the loader's state stops the file */
static volatile sig_atomic_t loading, load_stop;

void vfile_interrupt(void)
{
	if (loading)
		load_stop = 1;
}

static void *limited_alloc(void *ud, void *ptr, size_t osize, size_t nsize)
{
	struct sandbox_budget *b = ud;
	void *p;
	if (!ptr)
		osize = 0;
	if (nsize == 0) {
		free(ptr);
		b->used -= osize;
		return NULL;
	}
	if (nsize > osize && b->used + (nsize - osize) > SANDBOX_MEM_LIMIT) {
		b->denied = 1;
		return NULL;
	}
	p = realloc(ptr, nsize);
	if (p)
		b->used += nsize - osize;
	return p;
}

/* Count n more steps against the limits, and raise if one is exceeded: the
 * hook does it for the VM's instructions, the library functions of the
 * sandbox for their own loops and for the bytes they handle, so that nothing
 * a file does escapes the limits in C. */
static void charge(lua_State *L, long n)
{
	struct sandbox_budget *b;
	lua_getallocf(L, (void **)&b);
	b->insns += n;
	if (b->insns > INSN_LIMIT) {
		b->tripped = 1;
		luaL_error(L, "the %s runs too long (more than %d million instructions): a %s is data, not a program",
			file_kind(L), (int)(INSN_LIMIT / 1000000), file_kind(L));
	}
	if (load_stop) {
		b->tripped = 1;
		luaL_error(L, "interrupted (Ctrl-C) while the %s ran", file_kind(L));
	}
	if (b->insns - b->clock_at >= INSN_STEP) {
		b->clock_at = b->insns;
		session_test_poll(++b->polls);
		if (time_limit_ms > 0 && ks_now_ms() > b->deadline) {
			char secs[32]; /* lua_pushfstring has no %g */
			snprintf(secs, sizeof secs, "%g", (double)time_limit_ms / 1000);
			b->tripped = 1;
			luaL_error(L, "the %s runs too long (more than %s s): a %s is data, not a program", file_kind(L),
				secs, file_kind(L));
		}
	}
}

static void count_hook(lua_State *L, lua_Debug *ar)
{
	(void)ar;
	charge(L, INSN_STEP);
}

/* pcall for vehicle files: it cannot catch a limit (else `while true do
 * pcall(loop) end` would run for ever) */
static int l_pcall(lua_State *L)
{
	struct sandbox_budget *b;
	int st;
	lua_getallocf(L, (void **)&b);
	luaL_checkany(L, 1);
	st = lua_pcall(L, lua_gettop(L) - 1, LUA_MULTRET, 0);
	if (st != LUA_OK && (b->tripped || b->denied || st == LUA_ERRMEM))
		return lua_error(L);
	lua_pushboolean(L, st == LUA_OK);
	lua_insert(L, 1);
	return lua_gettop(L);
}

/* setmetatable for vehicle files: no finalizers (Lua runs __gc without
 * hooks, so a looping finalizer would escape the limits).  The metatable
 * set is a raw copy of the one given, checked by raw access: no metamethod
 * of the file's runs between the check and the setting. */
static int l_setmetatable(lua_State *L)
{
	if (lua_type(L, 2) == LUA_TTABLE) {
		long n = 0;
		lua_newtable(L);
		lua_pushnil(L);
		while (lua_next(L, 2)) {
			lua_pushvalue(L, -2);
			lua_insert(L, -2);
			lua_rawset(L, -4);
			n++;
		}
		charge(L, n);
		lua_pushliteral(L, "__gc");
		if (lua_rawget(L, -2) != LUA_TNIL)
			return luaL_error(L, "'__gc' is not available in a %s (%ss are data)", file_kind(L), file_kind(L));
		lua_pop(L, 1);
		lua_replace(L, 2);
	}
	lua_settop(L, 2);
	lua_pushvalue(L, lua_upvalueindex(1));
	lua_insert(L, 1);
	lua_call(L, 2, 1);
	return 1;
}

/* ---- the table and string functions of the sandbox --------------------------
 * As Lua's own (ltablib.c), but every step of their loops is charged, so a
 * table whose __len says math.maxinteger cannot keep them in C for ever. */

static lua_Integer tab_len(lua_State *L)
{
	luaL_checktype(L, 1, LUA_TTABLE);
	return luaL_len(L, 1);
}

static int t_insert(lua_State *L)
{
	lua_Integer e = tab_len(L), pos;
	e = (lua_Integer)((lua_Unsigned)e + 1u); /* the first empty slot */
	switch (lua_gettop(L)) {
	case 2:
		pos = e;
		break;
	case 3:
		pos = luaL_checkinteger(L, 2);
		luaL_argcheck(L, (lua_Unsigned)pos - 1u < (lua_Unsigned)e, 2, "position out of bounds");
		for (lua_Integer i = e; i > pos; i--) {
			charge(L, 1);
			lua_geti(L, 1, i - 1);
			lua_seti(L, 1, i);
		}
		break;
	default:
		return luaL_error(L, "wrong number of arguments to 'insert'");
	}
	lua_seti(L, 1, pos);
	return 0;
}

static int t_remove(lua_State *L)
{
	lua_Integer size = tab_len(L), pos = luaL_optinteger(L, 2, size);
	if (pos != size)
		luaL_argcheck(L, (lua_Unsigned)pos - 1u <= (lua_Unsigned)size, 2, "position out of bounds");
	lua_geti(L, 1, pos);
	for (; pos < size; pos++) {
		charge(L, 1);
		lua_geti(L, 1, pos + 1);
		lua_seti(L, 1, pos);
	}
	lua_pushnil(L);
	lua_seti(L, 1, pos);
	return 1;
}

static void concat_field(lua_State *L, luaL_Buffer *b, lua_Integer i)
{
	charge(L, 1);
	lua_geti(L, 1, i);
	if (!lua_isstring(L, -1))
		luaL_error(L, "invalid value (at index %I) in table for 'concat'", (LUAI_UACINT)i);
	charge(L, (long)(lua_rawlen(L, -1) / 64));
	luaL_addvalue(b);
}

static int t_concat(lua_State *L)
{
	luaL_Buffer b;
	size_t lsep;
	lua_Integer last = tab_len(L), i;
	const char *sep = luaL_optlstring(L, 2, "", &lsep);
	i = luaL_optinteger(L, 3, 1);
	last = luaL_optinteger(L, 4, last);
	luaL_buffinit(L, &b);
	for (; i < last; i++) {
		concat_field(L, &b, i);
		charge(L, (long)(lsep / 64));
		luaL_addlstring(&b, sep, lsep);
	}
	if (i == last)
		concat_field(L, &b, i);
	luaL_pushresult(&b);
	return 1;
}

static int t_unpack(lua_State *L)
{
	lua_Unsigned n;
	lua_Integer i = luaL_optinteger(L, 2, 1);
	lua_Integer e = luaL_opt(L, luaL_checkinteger, 3, luaL_len(L, 1));
	if (i > e)
		return 0;
	n = (lua_Unsigned)e - (lua_Unsigned)i;
	if (n >= (unsigned int)INT_MAX || !lua_checkstack(L, (int)(++n)))
		return luaL_error(L, "too many results to unpack");
	for (; i < e; i++) {
		charge(L, 1);
		lua_geti(L, 1, i);
	}
	lua_geti(L, 1, e);
	return (int)n;
}

static int t_pack(lua_State *L)
{
	int n = lua_gettop(L);
	charge(L, n);
	lua_createtable(L, n, 1);
	lua_insert(L, 1);
	for (int i = n; i >= 1; i--)
		lua_seti(L, 1, i);
	lua_pushinteger(L, n);
	lua_setfield(L, 1, "n");
	return 1;
}

/* a < b for table.sort: the order function (argument 2) or Lua's < */
static int sort_less(lua_State *L, int a, int b)
{
	int r;
	a = lua_absindex(L, a);
	b = lua_absindex(L, b);
	charge(L, 1);
	if (lua_isnoneornil(L, 2))
		return lua_compare(L, a, b, LUA_OPLT);
	lua_pushvalue(L, 2);
	lua_pushvalue(L, a);
	lua_pushvalue(L, b);
	lua_call(L, 2, 1);
	r = lua_toboolean(L, -1);
	lua_pop(L, 1);
	return r;
}

/* heapsort: t[root] sinks below its larger children, within t[1..n] */
static void sift(lua_State *L, lua_Integer root, lua_Integer n)
{
	while (2 * root <= n) {
		lua_Integer child = 2 * root;
		charge(L, 1);
		lua_geti(L, 1, child);
		if (child + 1 <= n) {
			lua_geti(L, 1, child + 1);
			if (sort_less(L, -2, -1)) {
				child++;
				lua_remove(L, -2);
			} else {
				lua_pop(L, 1);
			}
		}
		lua_geti(L, 1, root);
		if (!sort_less(L, -1, -2)) {
			lua_pop(L, 2);
			return;
		}
		lua_seti(L, 1, child); /* t[child] = t[root] */
		lua_seti(L, 1, root);  /* t[root] = the larger child */
		root = child;
	}
}

static int t_sort(lua_State *L)
{
	lua_Integer n = tab_len(L);
	luaL_argcheck(L, n < INT_MAX, 1, "array too big");
	if (!lua_isnoneornil(L, 2))
		luaL_checktype(L, 2, LUA_TFUNCTION);
	lua_settop(L, 2);
	for (lua_Integer i = n / 2; i >= 1; i--)
		sift(L, i, n);
	for (lua_Integer end = n; end > 1; end--) {
		lua_geti(L, 1, 1);
		lua_geti(L, 1, end);
		lua_seti(L, 1, 1);
		lua_seti(L, 1, end);
		sift(L, 1, end - 1);
	}
	return 0;
}

/* a string function of Lua's, charged for the bytes it reads and makes */
static int l_costly(lua_State *L)
{
	int n = lua_gettop(L), nres;
	size_t bytes = 0;
	for (int i = 1; i <= n; i++)
		if (lua_type(L, i) == LUA_TSTRING)
			bytes += lua_rawlen(L, i);
	charge(L, 1 + (long)(bytes / 64));
	lua_pushvalue(L, lua_upvalueindex(1));
	lua_insert(L, 1);
	lua_call(L, n, LUA_MULTRET);
	nres = lua_gettop(L);
	bytes = 0;
	for (int i = 1; i <= nres; i++)
		if (lua_type(L, i) == LUA_TSTRING)
			bytes += lua_rawlen(L, i);
	charge(L, (long)(bytes / 64));
	return nres;
}

static int l_forbidden(lua_State *L)
{
	const char *k = lua_tostring(L, 2);
	return luaL_error(L, "'%s' is not available in a %s (%ss are data: no os, io, require, load, loadfile, "
			     "dofile or debug)", k ? k : "?", file_kind(L), file_kind(L));
}

/* copy the named fields of table at idx (or globals if lib NULL) into the table on top */
static void copy_fields(lua_State *L, const char *lib, const char *const *names)
{
	if (lib) {
		lua_getglobal(L, lib);
		lua_newtable(L);
	} else {
		lua_pushglobaltable(L);
		lua_pushvalue(L, -2);
	}
	for (; *names; names++) {
		lua_getfield(L, -2, *names);
		lua_setfield(L, -2, *names);
	}
	if (lib) {
		lua_setfield(L, -3, lib);
		lua_pop(L, 1);
	} else {
		lua_pop(L, 2);
	}
}

static void push_sandbox(lua_State *L, int vocab)
{
	static const char *const base[] = { "assert", "error", "ipairs", "next", "pairs", "pcall", "select",
		"tonumber", "tostring", "type", "rawequal", "rawlen", "rawget", "setmetatable", "getmetatable", NULL };
	static const char *const mathf[] = { "abs", "acos", "asin", "atan", "ceil", "cos", "deg", "exp", "floor",
		"fmod", "huge", "log", "max", "min", "modf", "pi", "rad", "sin", "sqrt", "tan", "tointeger",
		"type", "ult", "maxinteger", "mininteger", NULL };
	/* no pattern matching: a pattern can backtrack for ever inside C,
	 * where the instruction limit does not reach */
	static const char *const stringf[] = { "byte", "char", "format", "len", "lower", "reverse", "sub",
		"upper", NULL };
	/* no table.move: it loops in C over any range it is given; the table
	 * functions are the sandbox's own, charged for every step */
	static const luaL_Reg tablef[] = { { "concat", t_concat }, { "insert", t_insert }, { "pack", t_pack },
		{ "remove", t_remove }, { "sort", t_sort }, { "unpack", t_unpack }, { NULL, NULL } };
	lua_newtable(L);
	copy_fields(L, NULL, base);
	copy_fields(L, "math", mathf);
	copy_fields(L, "string", stringf);
	lua_newtable(L);
	luaL_setfuncs(L, tablef, 0);
	lua_setfield(L, -2, "table");
	/* every string function is charged for the bytes it handles */
	lua_getfield(L, -1, "string");
	for (int i = 0; stringf[i]; i++) {
		lua_getfield(L, -1, stringf[i]);
		lua_pushcclosure(L, l_costly, 1);
		lua_setfield(L, -2, stringf[i]);
	}
	lua_pop(L, 1);
	lua_pushcfunction(L, l_pcall);
	lua_setfield(L, -2, "pcall");
	lua_getfield(L, -1, "setmetatable");
	lua_pushcclosure(L, l_setmetatable, 1);
	lua_setfield(L, -2, "setmetatable");
	/* s:method() on strings reaches the sandbox's string table only; a
	 * missing library function is named in the error */
	lua_getfield(L, -1, "string");
	lua_pushliteral(L, "");
	lua_getmetatable(L, -1);
	lua_pushvalue(L, -3);
	lua_setfield(L, -2, "__index");
	lua_pop(L, 2);
	for (int i = 0; i < 3; i++) {
		lua_getfield(L, -2, i == 0 ? "string" : i == 1 ? "math" : "table");
		lua_newtable(L);
		lua_pushcfunction(L, l_forbidden);
		lua_setfield(L, -2, "__index");
		lua_setmetatable(L, -2);
		lua_pop(L, 1);
	}
	lua_pop(L, 1);
	lua_getfield(L, -1, "table");
	lua_getfield(L, -1, "unpack");
	lua_setfield(L, -3, "unpack");
	lua_pop(L, 1);
	lua_pushnil(L);
	while (lua_next(L, vocab)) { /* the constructors */
		lua_pushvalue(L, -2);
		lua_insert(L, -2);
		lua_settable(L, -4);
	}
	lua_newtable(L);
	lua_pushcfunction(L, l_forbidden);
	lua_setfield(L, -2, "__index");
	lua_setmetatable(L, -2);
}

/* the message of an error of the file: a string as it was raised;
 * anything else (error(), error(nil), error({})) says what it was, with the
 * line that raised it */
static int file_msgh(lua_State *L)
{
	lua_Debug ar;
	if (lua_type(L, 1) == LUA_TSTRING)
		return 1;
	for (int level = 1; lua_getstack(L, level, &ar); level++)
		if (lua_getinfo(L, "Sl", &ar) && ar.currentline > 0) {
			lua_pushfstring(L, "%s:%d: an error without a message (the error object is a %s value)",
				ar.short_src, ar.currentline, luaL_typename(L, 1));
			return 1;
		}
	lua_pushfstring(L, "an error without a message (the error object is a %s value)", luaL_typename(L, 1));
	return 1;
}

/* luaL_loadfilex on text: a UTF-8 byte order mark skipped, a first line
 * that starts with '#' a comment (its line end kept, so that the lines
 * count as in the file, unless a binary chunk follows), the chunk named
 * @name; mode as load's ("t": text only) */
static int load_text(lua_State *L, const char *name, const char *text, size_t len, const char *mode)
{
	if (len >= 3 && !memcmp(text, "\xEF\xBB\xBF", 3)) {
		text += 3;
		len -= 3;
	}
	if (len && *text == '#') {
		while (len && *text != '\n') {
			text++;
			len--;
		}
		if (len > 1 && text[1] == LUA_SIGNATURE[0]) {
			text++;
			len--;
		}
	}
	lua_pushfstring(L, "@%s", name);
	{
		int rc = luaL_loadbufferx(L, text, len, lua_tostring(L, -1), mode);
		lua_remove(L, -2);
		return rc;
	}
}

/* the text of the file a user named, or NULL with err set ("PATH: cannot
 * open the WHAT: why"); never waits on a FIFO (sb_open_read) */
char *sandbox_file_text(const char *path, size_t max, const char *what, size_t *len, struct ks_err *err)
{
	char why[128];
	char *text = sb_read_path(path, max, len, why, sizeof why);
	if (!text)
		ks_fail(err, KS_EIO, "%s: cannot open the %s: %s", path, what, why);
	return text;
}

int vfile_loadfile(lua_State *L, const char *path, const char *mode)
{
	char why[128];
	size_t len;
	char *text = sb_read_path(path, SCRIPT_MAX, &len, why, sizeof why);
	int rc;
	if (!text) {
		lua_pushfstring(L, "cannot open %s: %s", path, why);
		return LUA_ERRFILE;
	}
	rc = load_text(L, path, text, len, mode);
	free(text);
	return rc;
}

/* A state under the budget b with the libraries the sandbox copies from
 * (utf8: the vocabulary's, not the file's), its stack empty; NULL if out of
 * memory. */
lua_State *sandbox_new(struct sandbox_budget *b, int utf8)
{
	lua_State *L = lua_newstate(limited_alloc, b);
	if (!L)
		return NULL;
	luaL_requiref(L, LUA_GNAME, luaopen_base, 1);
	luaL_requiref(L, LUA_MATHLIBNAME, luaopen_math, 1);
	luaL_requiref(L, LUA_STRLIBNAME, luaopen_string, 1);
	luaL_requiref(L, LUA_TABLIBNAME, luaopen_table, 1);
	if (utf8)
		luaL_requiref(L, LUA_UTF8LIBNAME, luaopen_utf8, 1);
	lua_settop(L, 0);
	return L;
}

/* The message m past its source "SRC:" (the path, or Lua's "..." and the
 * path's end when the path is longer than a chunk's name may be), or NULL
 * when m does not start with it. */
char *sandbox_past_source(char *m, const char *path)
{
	size_t plen = strlen(path);
	if (!strncmp(m, path, plen) && m[plen] == ':')
		return m + plen + 1;
	if (!strncmp(m, "...", 3))
		for (size_t q = 0; q < plen; q++)
			if (!strncmp(m + 3, path + q, plen - q) && m[3 + plen - q] == ':')
				return m + 3 + plen - q + 1;
	return NULL;
}

/* The text (len bytes) of the file at path run in the sandbox with the
 * table at index vocab as its constructors; its value on top.  0, or the
 * status with err set (the message names the file). */
enum ks_status sandbox_run(lua_State *L, struct sandbox_budget *b, const char *path, const char *text, size_t len,
		int vocab, const char *what, struct ks_err *err)
{
	int rc;
	b->what = what;
	if ((rc = load_text(L, path, text, len, "t"))) {
		const char *m = lua_tostring(L, -1);
		enum ks_status st;
		/* every message names the file: Lua's own for a compiled chunk
		 * and for memory do not */
		if (rc == LUA_ERRMEM || b->denied || !m)
			st = ks_fail(err, KS_EINPUT, "the %s uses too much memory (more than %u MiB)", what, SANDBOX_MEM_LIMIT >> 20);
		else if (strstr(m, "binary chunk"))
			st = ks_fail(err, KS_EINPUT, "a compiled Lua chunk (the output of luac), not the text of a %s", what);
		else
			st = ks_fail(err, KS_EINPUT, "%s", m);
		if (!sandbox_past_source(err->msg, path))
			ks_err_prefix(err, "%s", path);
		return st;
	}
	push_sandbox(L, vocab);
	lua_setupvalue(L, -2, 1);
	lua_pushcfunction(L, file_msgh);
	lua_insert(L, -2);
	b->deadline = ks_now_ms() + (double)time_limit_ms;
	load_stop = 0;
	loading = 1;
	lua_sethook(L, count_hook, LUA_MASKCOUNT, INSN_STEP);
	rc = lua_pcall(L, 0, 1, -2);
	if (rc) {
		const char *m = lua_tostring(L, -1);
		enum ks_status st;
		if (rc == LUA_ERRMEM || b->denied || !m)
			st = ks_fail(err, KS_EINPUT, "the %s uses too much memory (more than %u MiB)", what, SANDBOX_MEM_LIMIT >> 20);
		else
			st = ks_fail(err, KS_EINPUT, "%s", m);
		/* every message names the file */
		if (!sandbox_past_source(err->msg, path))
			ks_err_prefix(err, "%s", path);
		return st;
	}
	return KS_OK;
}

void sandbox_close(lua_State *L)
{
	loading = 0;
	lua_close(L);
}
