/* lua_vehicle.c - vehicle files: a sandboxed Lua loader and the writer. */
#include "lua_vehicle.h"
#include "grammar.h"
#include "lua_scan.h"
#include "sbuf.h"
#include "session.h"
#include "antiroll.h"
#include "clock.h"
#include "compliance.h"

#include <lauxlib.h>
#include <lua.h>
#include <lualib.h>

#include <ctype.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>

/* lua/vehicle.lua, embedded at build time as bytecode (luac) */
extern const unsigned char ks_vocab_luac[];
extern const unsigned long ks_vocab_luac_size;

#define MEM_LIMIT (64u << 20)   /* bytes a vehicle file may allocate */
#define INSN_LIMIT 20000000L    /* VM instructions a vehicle file may run */
#define TIME_LIMIT_MS 3000      /* and milliseconds (wall clock) it may take */
#define INSN_STEP 100           /* the hook runs every INSN_STEP instructions */
#define FILE_MAX MEM_LIMIT      /* bytes of a vehicle or design file's text */
#define SCRIPT_MAX (256u << 20) /* bytes of a study's text (vfile_loadfile) */

struct budget {
	size_t used;
	long insns;      /* instructions, and the steps of library loops */
	long clock_at;   /* insns when the clock was last read */
	long polls;      /* the clock's readings (the test hook's polls, session.h) */
	double deadline; /* ks_now_ms */
	int denied;      /* an allocation was refused */
	int tripped;     /* a limit was hit: no pcall of the file may catch it */
	const char *what; /* "vehicle file" or "design file", for the messages (NULL: a vehicle file) */
};

/* what the state's file is, for its messages: "vehicle file", "design file" */
static const char *file_kind(lua_State *L)
{
	struct budget *b;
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
	struct budget *b = ud;
	void *p;
	if (!ptr)
		osize = 0;
	if (nsize == 0) {
		free(ptr);
		b->used -= osize;
		return NULL;
	}
	if (nsize > osize && b->used + (nsize - osize) > MEM_LIMIT) {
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
	struct budget *b;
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
		if (ks_now_ms() > b->deadline) {
			b->tripped = 1;
			luaL_error(L, "the %s runs too long (more than %d s): a %s is data, not a program", file_kind(L),
				TIME_LIMIT_MS / 1000, file_kind(L));
		}
	}
}

static void count_hook(lua_State *L, lua_Debug *ar)
{
	(void)ar;
	charge(L, INSN_STEP);
}

/* suggest(word, kind): the hardpoint name or alias of a corner of that
 * kind ("double_wishbone") word is a slip of, or nil: the guess the
 * commands give (gram_suggest). */
static int l_suggest(lua_State *L)
{
	const char *known[2 * SUSP_MAXPTS], *guess;
	int k = susp_kind_named(luaL_checkstring(L, 2));
	if (k < 0 || !(guess = gram_suggest(luaL_checkstring(L, 1), known,
			susp_point_words(susp_layout((enum susp_kind)k), known))))
		return 0;
	lua_pushstring(L, guess);
	return 1;
}

/* where(level): "chunk:line" of the function at that stack level. */
static int l_where(lua_State *L)
{
	lua_Debug ar;
	int level = (int)luaL_optinteger(L, 1, 1);
	if (lua_getstack(L, level, &ar) && lua_getinfo(L, "Sl", &ar) && ar.currentline > 0)
		lua_pushfstring(L, "%s:%d", ar.short_src, ar.currentline);
	else if (lua_getfield(L, LUA_REGISTRYINDEX, "kinestat.path") != LUA_TSTRING)
		lua_pushliteral(L, "?"); /* a tail call (return vehicle {...}) has no line: the file */
	return 1;
}

/* pcall for vehicle files: it cannot catch a limit (else `while true do
 * pcall(loop) end` would run for ever) */
static int l_pcall(lua_State *L)
{
	struct budget *b;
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

/* the vehicle{} keys of corners and their names: front = "front corner FL",
 * rear = "rear corner RL", FL = "front corner FL", ... */
static void push_corner_keys(lua_State *L)
{
	lua_newtable(L);
	for (int i = 0; i < KS_NCORNERS; i++) {
		const char *axle = ks_axle_names[ks_axle_of(i)];
		lua_pushfstring(L, "%s corner %s", axle, ks_corner_names[i]);
		lua_setfield(L, -2, ks_corner_names[i]);
		if (!ks_is_right(i)) {
			lua_pushfstring(L, "%s corner %s", axle, ks_corner_names[i]);
			lua_setfield(L, -2, axle);
		}
	}
}

static void push_layouts(lua_State *L)
{
	lua_newtable(L);
	for (int k = 0; k < susp_nkinds(); k++) {
		const struct susp_layout *lay = susp_layout((enum susp_kind)k);
		lua_newtable(L);
		lua_newtable(L);
		for (int i = 0; i < lay->npts; i++) {
			lua_pushstring(L, lay->pt[i]);
			lua_rawseti(L, -2, i + 1);
		}
		lua_setfield(L, -2, "names");
		lua_newtable(L);
		for (int i = 0; i < lay->npts; i++) {
			lua_pushstring(L, lay->alias[i]);
			lua_rawseti(L, -2, i + 1);
		}
		lua_setfield(L, -2, "aliases");
		lua_newtable(L);
		for (int i = 0, n = 0; i < lay->npts; i++)
			if (lay->optional[i]) {
				lua_pushstring(L, lay->pt[i]);
				lua_rawseti(L, -2, ++n);
			}
		lua_setfield(L, -2, "optional");
		lua_newtable(L); /* where its strut may sit */
		for (int m = 0; m < SPRING_NMOUNTS; m++)
			if (m != SPRING_ON_LOWER_ARM || (lay->lower_arm >= 0 && lay->strut_chain < 0)) {
				lua_pushstring(L, susp_spring_mounts[m]);
				lua_rawseti(L, -2, (lua_Integer)lua_rawlen(L, -2) + 1);
			}
		lua_setfield(L, -2, "mounts");
		lua_pushstring(L, lay->name);
		lua_setfield(L, -2, "kind");
		lua_newtable(L); /* the bushings' keys and the links' names, one a constraint line */
		lua_newtable(L);
		for (int w = 0; w < SUSP_NWRENCH; w++) {
			char name[48];
			susp_wrench_name(lay, w, name, sizeof name);
			lua_pushstring(L, name);
			lua_rawseti(L, -2, w + 1);
			lua_pushstring(L, cmpl_bushing_key(lay, w));
			lua_rawseti(L, -3, w + 1);
		}
		lua_setfield(L, -3, "link_names");
		lua_setfield(L, -2, "links");
		lua_setfield(L, -2, lay->name);
	}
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

/* ---- reading the checked table ---------------------------------------- */

static void read_vec(lua_State *L, int idx, const char *field, double out[3])
{
	lua_getfield(L, idx, field);
	for (int i = 0; i < 3; i++) {
		lua_rawgeti(L, -1, i + 1);
		out[i] = lua_tonumber(L, -1);
		lua_pop(L, 1);
	}
	lua_pop(L, 1);
}

static double read_number(lua_State *L, int idx, const char *field)
{
	double x;
	lua_getfield(L, idx, field);
	x = lua_tonumber(L, -1);
	lua_pop(L, 1);
	return x;
}

static enum spring_mount read_mount(lua_State *L, int idx, const char *field)
{
	enum spring_mount on = SPRING_ON_CARRIER;
	lua_getfield(L, idx, field);
	for (int m = 0; m < SPRING_NMOUNTS; m++)
		if (lua_type(L, -1) == LUA_TSTRING && !strcmp(lua_tostring(L, -1), susp_spring_mounts[m]))
			on = (enum spring_mount)m;
	lua_pop(L, 1);
	return on;
}

/* a rate the file gives (lua/vehicle.lua has checked it is a number):
 * the core's check, since 0 in the model means "none" (a rigid tyre, no
 * bushing); name is the file's key */
static enum ks_status given_rate(lua_State *L, int idx, const char *field, const char *name, double *out,
		struct ks_err *err)
{
	int given = lua_getfield(L, idx, field) == LUA_TNUMBER;
	double x = lua_tonumber(L, -1);
	lua_pop(L, 1);
	if (!given)
		return KS_OK;
	*out = x;
	return susp_rate_check(name, x, "N/mm", SUSP_MAX_RATE, err);
}

/* the tyre rate, the bushings and the bar's end (the bar's values: veh_check's) */
static enum ks_status read_elastic(lua_State *L, int idx, struct corner *c, struct ks_err *err)
{
	const struct susp_layout *lay = susp_layout(c->kind);
	int top = lua_gettop(L);
	double all = 0;
	enum ks_status st;
	c->tyre_rate = 0;
	if ((st = given_rate(L, idx, "tyre_rate", "tyre_rate", &c->tyre_rate, err)) ||
	    (st = given_rate(L, idx, "bushing", "bushing", &all, err)))
		return st;
	c->bushing_each = lua_getfield(L, idx, "bushings") == LUA_TTABLE;
	for (int k = 0; k < SUSP_NWRENCH; k++)
		c->bushing[k] = all;
	if (c->bushing_each)
		for (int k = 0; k < SUSP_NWRENCH; k++) {
			char name[48];
			snprintf(name, sizeof name, "bushings.%s", cmpl_bushing_key(lay, k));
			if ((st = given_rate(L, lua_gettop(L), cmpl_bushing_key(lay, k), name, &c->bushing[k], err))) {
				lua_settop(L, top);
				return st;
			}
		}
	lua_settop(L, top);
	memset(&c->bar, 0, sizeof c->bar);
	if (lua_getfield(L, idx, "antiroll_bar") == LUA_TTABLE) {
		int b = lua_gettop(L);
		c->bar.on = 1;
		read_vec(L, b, "pivot", c->bar.pivot);
		read_vec(L, b, "arm", c->bar.arm);
		read_vec(L, b, "link", c->bar.link);
		c->bar.rate = read_number(L, b, "rate");
		c->bar.diameter = read_number(L, b, "diameter");
		c->bar.active_length = read_number(L, b, "active_length");
		c->bar.link_on = read_mount(L, b, "link_on");
	}
	lua_settop(L, top);
	return KS_OK;
}

/* -1: not a suspension; 1: a rate refused (err) */
static int read_corner(lua_State *L, int idx, struct corner *c, char *where, size_t wn, struct ks_err *err)
{
	const char *kind;
	int k;
	idx = lua_absindex(L, idx);
	lua_getfield(L, idx, "kind");
	kind = lua_tostring(L, -1);
	k = susp_kind_named(kind);
	lua_pop(L, 1);
	if (k < 0)
		return -1;
	c->kind = (enum susp_kind)k;
	lua_getfield(L, idx, "where");
	snprintf(where, wn, "%s", lua_tostring(L, -1) ? lua_tostring(L, -1) : "?");
	lua_pop(L, 1);
	lua_getfield(L, idx, "spring");
	c->ks = lua_tonumber(L, -1);
	lua_pop(L, 1);
	lua_getfield(L, idx, "spring_off");
	c->spring_off = lua_toboolean(L, -1);
	lua_pop(L, 1);
	lua_getfield(L, idx, "tyre_radius");
	c->tyre_radius = lua_tonumber(L, -1);
	lua_pop(L, 1);
	lua_getfield(L, idx, "rack");
	c->rack = lua_tonumber(L, -1);
	lua_pop(L, 1);
	c->spring_on = read_mount(L, idx, "spring_on");
	if (read_elastic(L, idx, c, err))
		return 1;
	lua_getfield(L, idx, "points");
	for (int i = 0; i < susp_layout(c->kind)->npts; i++) {
		const struct susp_layout *lay = susp_layout(c->kind);
		if (lay->optional[i]) {
			int given = lua_getfield(L, -1, lay->pt[i]) == LUA_TTABLE;
			lua_pop(L, 1);
			if (!given)
				continue;
			c->given |= 1u << i;
		}
		read_vec(L, -1, lay->pt[i], c->pt[i]);
	}
	lua_pop(L, 1);
	return 0;
}

/* The axle's strut_box (lua/vehicle.lua has checked min <= max, finite
 * numbers and three axes; veh_check checks it whole). */
static void read_box(lua_State *L, int idx, struct strut_box *b)
{
	lua_getfield(L, idx, "strut_box");
	if (lua_istable(L, -1)) {
		b->set = 1;
		for (int j = 0; j < 2; j++) {
			lua_getfield(L, -1, j ? "N3" : "N1");
			for (int a = 0; a < 3; a++) {
				lua_rawgeti(L, -1, a + 1);
				lua_rawgeti(L, -1, 1);
				b->lo[j][a] = lua_tonumber(L, -1);
				lua_rawgeti(L, -2, 2);
				b->hi[j][a] = lua_tonumber(L, -1);
				lua_pop(L, 3);
			}
			lua_pop(L, 1);
		}
	}
	lua_pop(L, 1);
}

static enum ks_status read_vehicle(lua_State *L, const char *path, struct vehicle *v, struct ks_err *err)
{
	char where[KS_NCORNERS][256];
	int t = lua_gettop(L);

	if (!lua_istable(L, t))
		return ks_fail(err, KS_EINPUT, "%s: the file must end with 'return vehicle { ... }'", path);
	lua_getfield(L, t, "where");
	if (lua_type(L, -1) != LUA_TSTRING) {
		lua_pop(L, 1);
		return ks_fail(err, KS_EINPUT, "%s: the file must end with 'return vehicle { ... }'", path);
	}
	lua_pop(L, 1);
	memset(v, 0, sizeof *v);
	/* the Lua string for now (UTF-8 text without NUL: lua/vehicle.lua has
	 * checked it); kept by veh_name once the vehicle is whole */
	lua_getfield(L, t, "name");
	v->name = lua_tostring(L, -1) ? lua_tostring(L, -1) : "";
	lua_pop(L, 1);
	lua_getfield(L, t, "mass");
	v->mass = lua_tonumber(L, -1);
	lua_pop(L, 1);
	read_vec(L, t, "cg", v->cg);
	lua_getfield(L, t, "tyre_radius");
	v->tyre_radius = lua_tonumber(L, -1);
	lua_pop(L, 1);
	for (int i = 0; i < KS_NCORNERS; i++) {
		int explicit_corner, mirror;
		lua_getfield(L, t, ks_corner_names[i]);
		explicit_corner = lua_istable(L, -1);
		if (!explicit_corner) {
			lua_pop(L, 1);
			lua_getfield(L, t, ks_axle_names[ks_axle_of(i)]);
		}
		mirror = !explicit_corner && (i == KS_FR || i == KS_RR);
		switch (read_corner(L, -1, &v->corner[i], where[i], sizeof where[i], err)) {
		case 0: break;
		case 1: ks_err_prefix(err, "%s: %s", where[i], ks_corner_label(i)); return KS_EINPUT;
		default: return ks_fail(err, KS_EINPUT, "%s: %s: not a suspension", path, ks_corner_names[i]);
		}
		if (mirror)
			susp_mirror(&v->corner[i], &v->corner[i]);
		susp_wheel_defaults(&v->corner[i], v->tyre_radius);
		if (!ks_is_right(i))
			read_box(L, lua_gettop(L), &v->box[ks_axle_of(i)]);
		lua_pop(L, 1);
	}
	{
		/* checked once, by the core; the message gets the file and line
		 * of the corner (or of the axle's left corner, for its box) */
		struct veh_fault at;
		enum ks_status st = veh_check(v, &at, err);
		if (st) {
			int c = at.corner >= 0 ? at.corner : at.axle >= 0 ? ks_corner_at(at.axle, 0) : -1;
			if (c >= 0)
				ks_err_prefix(err, "%s", where[c]);
			else
				ks_err_prefix(err, "%s", path);
			return st;
		}
	}
	return KS_OK;
}

struct read_args {
	const char *path;
	struct vehicle *v;
	struct ks_err *err;
	enum ks_status st;
};

static int l_read_vehicle(lua_State *L)
{
	struct read_args *a = lua_touserdata(L, 1);
	lua_remove(L, 1);
	/* the value the file returned is a token of vehicle{}: read the checked
	 * copy the vocabulary kept, never the file's own tables */
	lua_getfield(L, LUA_REGISTRYINDEX, "kinestat.fetch");
	lua_insert(L, 1);
	lua_call(L, 1, 1);
	a->st = read_vehicle(L, a->path, a->v, a->err);
	if (a->st == KS_OK)
		a->v->name = veh_name(a->v->name, strlen(a->v->name));
	return 0;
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
static char *file_text(const char *path, size_t max, const char *what, size_t *len, struct ks_err *err)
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
static lua_State *new_state(struct budget *b, int utf8)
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
static char *past_source(char *m, const char *path)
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
static enum ks_status run_sandboxed(lua_State *L, struct budget *b, const char *path, const char *text, size_t len,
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
			st = ks_fail(err, KS_EINPUT, "the %s uses too much memory (more than %u MiB)", what, MEM_LIMIT >> 20);
		else if (strstr(m, "binary chunk"))
			st = ks_fail(err, KS_EINPUT, "a compiled Lua chunk (the output of luac), not the text of a %s", what);
		else
			st = ks_fail(err, KS_EINPUT, "%s", m);
		if (!past_source(err->msg, path))
			ks_err_prefix(err, "%s", path);
		return st;
	}
	push_sandbox(L, vocab);
	lua_setupvalue(L, -2, 1);
	lua_pushcfunction(L, file_msgh);
	lua_insert(L, -2);
	b->deadline = ks_now_ms() + TIME_LIMIT_MS;
	load_stop = 0;
	loading = 1;
	lua_sethook(L, count_hook, LUA_MASKCOUNT, INSN_STEP);
	rc = lua_pcall(L, 0, 1, -2);
	if (rc) {
		const char *m = lua_tostring(L, -1);
		enum ks_status st;
		if (rc == LUA_ERRMEM || b->denied || !m)
			st = ks_fail(err, KS_EINPUT, "the %s uses too much memory (more than %u MiB)", what, MEM_LIMIT >> 20);
		else
			st = ks_fail(err, KS_EINPUT, "%s", m);
		/* every message names the file */
		if (!past_source(err->msg, path))
			ks_err_prefix(err, "%s", path);
		return st;
	}
	return KS_OK;
}

/* The field a message "SRC:LINE: CONTEXT: FIELD: ..." is about, into
 * buf ("N6", "strut_box.N1", "antiroll_bar.rate"; "" for none): the
 * vocabulary's and the core's messages name the corner (or "vehicle"),
 * then the field, or say "unknown hardpoint 'NAME'" of one. */
/* past "unknown hardpoint '" (field, joint) at s: the name's start, or NULL */
static const char *after_unknown(const char *s)
{
	static const char *const unknown[] = { "unknown hardpoint '", "unknown field '", "unknown joint '" };
	for (size_t u = 0; u < sizeof unknown / sizeof unknown[0]; u++)
		if (!strncmp(s, unknown[u], strlen(unknown[u])))
			return s + strlen(unknown[u]);
	return NULL;
}

static void field_of(const char *rest, char *buf, size_t n)
{
	size_t k = 0;
	const char *q = after_unknown(rest);
	buf[0] = 0;
	if (!strncmp(rest, "joints ", 7)) /* "joints N51 and N52 coincide": the first */
		rest += 7;
	if (!q) {
		while (k + 1 < n && (isalnum((unsigned char)rest[k]) || rest[k] == '_' || rest[k] == '.'))
			buf[k] = rest[k], k++;
		buf[k] = 0;
		if (!k || (rest[k] != ':' && rest[k] != ' ') || !(isalpha((unsigned char)buf[0]) || buf[0] == '_')) {
			buf[0] = 0;
			return;
		}
		if (strncmp(rest + k, ": ", 2))
			return;
		rest += k + 2; /* a table's field may name one of its own: "strut_box: unknown joint 'N2'" */
		q = after_unknown(rest);
		if (!q && *rest == '\'')
			q = rest + 1;
		if (!q)
			return;
		if (k + 1 < n)
			buf[k++] = '.';
	}
	while (k + 1 < n && *q && *q != '\'' && (isalnum((unsigned char)*q) || *q == '_'))
		buf[k++] = *q++;
	buf[k] = 0;
	if (*q != '\'') /* not a name */
		buf[0] = 0;
}

/* The context a message of the vocabulary or of the core's check starts
 * with ("front corner FL", "front", "front axle", "vehicle"), followed by
 * ": "; its length, or 0 for any other message (Lua's own, a file's
 * error()). */
static size_t known_context(const char *rest)
{
	char c[64];
	if (!strncmp(rest, "vehicle: ", 9))
		return 7;
	for (int a = 0; a < KS_NAXLES; a++) {
		for (int k = 0; k < 2; k++) {
			size_t n = (size_t)snprintf(c, sizeof c, "%s%s: ", ks_axle_names[a], k ? " axle" : "");
			if (!strncmp(rest, c, n))
				return n - 2;
		}
	}
	for (int i = 0; i < KS_NCORNERS; i++) {
		size_t n = (size_t)snprintf(c, sizeof c, "%s: ", ks_corner_label(i));
		if (!strncmp(rest, c, n))
			return n - 2;
	}
	return 0;
}

/* A message on a field of a table names the table's constructor line (the
 * line Lua knows, of the call); the field's own line, found in the text,
 * is the one to fix: the message is given that line.  A hardpoint the file
 * writes by its alias is found by it too. */
static void point_at_field(const char *path, const char *text, size_t len, struct ks_err *err)
{
	char *m = err->msg, *p, *end, field[96], *own = NULL;
	long line;
	const char *rest;
	size_t ctx;
	int at;
	/* SRC:LINE: CONTEXT: REST */
	if (!(p = past_source(m, path)))
		return;
	line = strtol(p, &end, 10);
	if (end == p || line < 1 || line > INT_MAX || strncmp(end, ": ", 2) || !(ctx = known_context(end + 2)))
		return;
	rest = end + 2 + ctx + 2;
	field_of(rest, field, sizeof field);
	if (!field[0])
		return;
	if (!(own = malloc(len + 1)))
		return;
	memcpy(own, text, len);
	own[len] = 0;
	text = own;
	{
		struct lua_text t = { text, len };
		at = lua_field_line(&t, (int)line, field);
		/* a hardpoint by its alias (the corner's kind is not known here:
		 * each kind's alias of the name, in the corner's own table) */
		for (int k = 0; !at && !strchr(field, '.') && k < susp_nkinds(); k++) {
			int i = susp_point_index((enum susp_kind)k, field);
			const struct susp_layout *L = susp_layout((enum susp_kind)k);
			if (i >= 0 && strcmp(L->alias[i], field))
				at = lua_field_line(&t, (int)line, L->alias[i]);
		}
	}
	free(own);
	if (at > 0 && at != line) {
		char tail[sizeof err->msg];
		snprintf(tail, sizeof tail, "%s", end);
		snprintf(p, sizeof err->msg - (size_t)(p - m), "%d%s", at, tail);
	}
}

/* the text of len bytes named path */
static enum ks_status load(const char *path, const char *text, size_t len, struct vehicle *out,
		struct ks_err *err)
{
	struct budget b = { 0 };
	lua_State *L = new_state(&b, 1);
	struct vehicle v;
	enum ks_status st = KS_OK;
	int vocab;

	if (!L)
		return ks_fail(err, KS_ENOMEM, "%s: out of memory", path);
	if (luaL_loadbufferx(L, (const char *)ks_vocab_luac, ks_vocab_luac_size, "=lua/vehicle.lua", "b")) {
		st = ks_fail(err, KS_EINPUT, "vocabulary: %s", lua_tostring(L, -1));
		goto done;
	}
	push_layouts(L);
	push_corner_keys(L);
	lua_pushcfunction(L, l_where);
	lua_pushcfunction(L, l_suggest);
	if (lua_pcall(L, 4, 2, 0)) {
		st = ks_fail(err, KS_EINPUT, "vocabulary: %s", lua_tostring(L, -1));
		goto done;
	}
	lua_setfield(L, LUA_REGISTRYINDEX, "kinestat.fetch"); /* the checked vehicle of a token */
	vocab = lua_gettop(L);
	lua_pushstring(L, path);
	lua_setfield(L, LUA_REGISTRYINDEX, "kinestat.path");
	if ((st = run_sandboxed(L, &b, path, text, len, vocab, "vehicle file", err)))
		goto done;
	/* the hook stays on: reading the table is protected and under the
	 * limits (it reads only the vocabulary's own checked tables) */
	{
		struct read_args a = { path, &v, err, KS_OK };
		lua_pushcfunction(L, l_read_vehicle);
		lua_pushlightuserdata(L, &a);
		lua_pushvalue(L, -3);
		if (lua_pcall(L, 2, 0, 0)) {
			const char *m = lua_tostring(L, -1);
			st = ks_fail(err, KS_EINPUT, "%s: %s", path, m ? m : "the vehicle file uses too much memory");
		} else if ((st = a.st) == KS_OK) {
			*out = v;
		}
	}
done:
	loading = 0;
	lua_close(L);
	if (st)
		point_at_field(path, text, len, err);
	return st;
}

enum ks_status vfile_load(const char *path, struct vehicle *out, struct ks_err *err)
{
	size_t len;
	char *text = file_text(path, FILE_MAX, "vehicle file", &len, err);
	enum ks_status st;
	if (!text)
		return KS_EIO;
	st = load(path, text, len, out, err);
	free(text);
	return st;
}

enum ks_status vfile_load_text(const char *name, const char *text, size_t len, struct vehicle *out,
		struct ks_err *err)
{
	return load(name, text, len, out, err);
}

/* ---- designs of experiments (issue 13) -------------------------------- */

struct design_args {
	const char *path;
	struct design_file *d;
};

/* a number of the design table, raw (no metamethod of the file runs) */
static double design_num(lua_State *L, int t, lua_Integer i, const char *field, const char *path, const char *what)
{
	double x;
	if (field)
		lua_pushstring(L, field), lua_rawget(L, t);
	else
		lua_rawgeti(L, t, i);
	if (lua_type(L, -1) != LUA_TNUMBER)
		luaL_error(L, "%s: %s must be a number", path, what);
	x = lua_tonumber(L, -1);
	lua_pop(L, 1);
	if (!isfinite(x))
		luaL_error(L, "%s: %s must be a finite number", path, what);
	return x;
}

static int l_read_design(lua_State *L)
{
	struct design_args *a = lua_touserdata(L, 1);
	struct design_file *d = a->d;
	const char *path = a->path;
	int t = 2;
	memset(d, 0, sizeof *d);
	d->seed = -1;
	if (!lua_istable(L, t))
		return luaL_error(L, "%s: a design file returns a table: return { factors = { {\"front.N3.z\", 650, "
			"700, 10}, ... } }", path);
	lua_pushliteral(L, "factors");
	lua_rawget(L, t);
	if (!lua_istable(L, -1))
		return luaL_error(L, "%s: factors: a list of {\"POINT.AXIS\", FROM, TO, STEP} is missing", path);
	{
		int ft = lua_gettop(L);
		lua_Integer n = (lua_Integer)lua_rawlen(L, ft);
		if (n < 1 || n > DESIGN_MAXFACTORS)
			return luaL_error(L, "%s: factors: 1 to %d factors, not %d", path, DESIGN_MAXFACTORS, (int)n);
		for (lua_Integer i = 1; i <= n; i++) {
			char what[48];
			int f;
			size_t len;
			const char *w;
			lua_rawgeti(L, ft, i);
			f = lua_gettop(L);
			if (!lua_istable(L, f))
				return luaL_error(L, "%s: factors[%d] must be {\"POINT.AXIS\", FROM, TO, STEP}", path, (int)i);
			lua_rawgeti(L, f, 1);
			w = lua_type(L, -1) == LUA_TSTRING ? lua_tolstring(L, -1, &len) : NULL;
			if (!w || len >= sizeof d->factor[0].coord)
				return luaL_error(L, "%s: factors[%d][1] must be a coordinate such as \"front.N3.z\"", path, (int)i);
			memcpy(d->factor[i - 1].coord, w, len + 1);
			lua_pop(L, 1);
			snprintf(what, sizeof what, "factors[%d][2] (FROM)", (int)i);
			d->factor[i - 1].from = design_num(L, f, 2, NULL, path, what);
			snprintf(what, sizeof what, "factors[%d][3] (TO)", (int)i);
			d->factor[i - 1].to = design_num(L, f, 3, NULL, path, what);
			lua_rawgeti(L, f, 4);
			d->factor[i - 1].has_step = !lua_isnil(L, -1);
			lua_pop(L, 1);
			if (d->factor[i - 1].has_step) {
				snprintf(what, sizeof what, "factors[%d][4] (STEP)", (int)i);
				d->factor[i - 1].step = design_num(L, f, 4, NULL, path, what);
			}
			lua_pop(L, 1);
		}
		d->nfactors = (int)n;
	}
	lua_pop(L, 1);
	lua_pushliteral(L, "lhs");
	lua_rawget(L, t);
	if (!lua_isnil(L, -1)) {
		double x = design_num(L, t, 0, "lhs", path, "lhs");
		if (x != floor(x) || x < 1 || x > 1e6)
			return luaL_error(L, "%s: lhs must be a whole number from 1 to 1000000", path);
		d->lhs = (long)x;
	}
	lua_pop(L, 1);
	lua_pushliteral(L, "seed");
	lua_rawget(L, t);
	if (!lua_isnil(L, -1)) {
		d->seed = design_num(L, t, 0, "seed", path, "seed");
		if (d->seed != floor(d->seed) || d->seed < 0 || d->seed > 9007199254740992.0)
			return luaL_error(L, "%s: seed must be a whole number >= 0", path);
	}
	lua_pop(L, 1);
	lua_pushliteral(L, "quantities");
	lua_rawget(L, t);
	if (!lua_isnil(L, -1)) {
		int qt = lua_gettop(L);
		lua_Integer n = lua_istable(L, qt) ? (lua_Integer)lua_rawlen(L, qt) : -1;
		if (n < 1 || n > DESIGN_MAXQ)
			return luaL_error(L, "%s: quantities must be a list of 1 to %d names", path, DESIGN_MAXQ);
		for (lua_Integer i = 1; i <= n; i++) {
			size_t len;
			const char *w;
			lua_rawgeti(L, qt, i);
			w = lua_type(L, -1) == LUA_TSTRING ? lua_tolstring(L, -1, &len) : NULL;
			if (!w || len >= sizeof d->quantity[0])
				return luaL_error(L, "%s: quantities[%d] must be a quantity's name", path, (int)i);
			memcpy(d->quantity[i - 1], w, len + 1);
			lua_pop(L, 1);
		}
		d->nq = (int)n;
	}
	lua_pop(L, 1);
	return 0;
}

enum ks_status vfile_load_design(const char *path, struct design_file *out, struct ks_err *err)
{
	struct budget b = { 0 };
	size_t len;
	char *text = file_text(path, FILE_MAX, "design file", &len, err);
	lua_State *L = text ? new_state(&b, 0) : NULL;
	enum ks_status st;
	if (!text)
		return KS_EIO;
	if (!L) {
		free(text);
		return ks_fail(err, KS_ENOMEM, "%s: out of memory", path);
	}
	lua_newtable(L); /* no constructors: a design is a plain table */
	if ((st = run_sandboxed(L, &b, path, text, len, 1, "design file", err)) == KS_OK) {
		struct design_args a = { path, out };
		lua_pushcfunction(L, l_read_design);
		lua_pushlightuserdata(L, &a);
		lua_pushvalue(L, -3);
		if (lua_pcall(L, 2, 0, 0)) {
			const char *m = lua_tostring(L, -1);
			st = ks_fail(err, KS_EINPUT, "%s", m ? m : "the design file uses too much memory");
		}
	}
	loading = 0;
	lua_close(L);
	free(text);
	return st;
}

/* ---- writing ------------------------------------------------------------ */

static void write_vec(FILE *f, const double *x, int n)
{
	char b[32];
	fputc('{', f);
	for (int i = 0; i < n; i++)
		fprintf(f, "%s%s", i ? ", " : "", num_shortest(b, x[i]));
	fputc('}', f);
}

/* the tyre rate, the bushings and the bar's end, as lua/vehicle.lua reads them */
static void write_elastic(FILE *f, const struct corner *c)
{
	char b[32];
	const struct susp_layout *L = susp_layout(c->kind);
	if (c->tyre_rate > 0)
		fprintf(f, "    tyre_rate = %s,\n", num_shortest(b, c->tyre_rate));
	if (cmpl_has_bushings(c) && !c->bushing_each) {
		fprintf(f, "    bushing = %s,\n", num_shortest(b, c->bushing[0]));
	} else if (cmpl_has_bushings(c)) {
		fprintf(f, "    bushings = {");
		for (int k = 0; k < SUSP_NWRENCH; k++) {
			const char *key = cmpl_bushing_key(L, k);
			int seen = 0;
			for (int j = 0; j < k; j++)
				seen |= !strcmp(key, cmpl_bushing_key(L, j));
			if (!seen)
				fprintf(f, "%s %s = %s", k ? "," : "", key, num_shortest(b, c->bushing[k]));
		}
		fprintf(f, " },\n");
	}
	if (c->bar.on) {
		fprintf(f, "    antiroll_bar = {\n      pivot = ");
		write_vec(f, c->bar.pivot, 3);
		fprintf(f, ", arm = ");
		write_vec(f, c->bar.arm, 3);
		fprintf(f, ", link = ");
		write_vec(f, c->bar.link, 3);
		fprintf(f, ",\n      ");
		if (c->bar.diameter > 0) {
			fprintf(f, "diameter = %s, ", num_shortest(b, c->bar.diameter));
			fprintf(f, "active_length = %s,", num_shortest(b, c->bar.active_length));
		} else
			fprintf(f, "rate = %s,", num_shortest(b, c->bar.rate));
		if (c->bar.link_on != SPRING_ON_CARRIER)
			fprintf(f, " link_on = \"%s\",", susp_spring_mounts[c->bar.link_on]);
		fprintf(f, "\n    },\n");
	}
}

static void write_corner(FILE *f, const char *key, const struct corner *c, const struct strut_box *box)
{
	char b[32];
	const struct susp_layout *L = susp_layout(c->kind);
	fprintf(f, "  %s = %s {\n    spring = %s,%s\n", key, L->name, num_shortest(b, c->ks), c->spring_off ? " spring_off = true," : "");
	if (c->spring_on != SPRING_ON_CARRIER)
		fprintf(f, "    spring_on = \"%s\",\n", susp_spring_mounts[c->spring_on]);
	if (c->tyre_radius > 0)
		fprintf(f, "    tyre_radius = %s,\n", num_shortest(b, c->tyre_radius));
	if (c->rack != 0)
		fprintf(f, "    rack = %s, -- mm: the steered position (steer)\n", num_shortest(b, c->rack));
	for (int i = 0; i < L->npts; i++) {
		if (L->optional[i] && !(c->given & (1u << i)))
			continue;
		fprintf(f, "    %s = ", L->pt[i]);
		write_vec(f, c->pt[i], 3);
		fprintf(f, ",\n");
	}
	write_elastic(f, c);
	if (box && box->set) {
		fprintf(f, "    strut_box = {\n");
		for (int j = 0; j < 2; j++) {
			fprintf(f, "      %s = {", j ? "N3" : "N1");
			for (int a = 0; a < 3; a++) {
				double r[2] = { box->lo[j][a], box->hi[j][a] };
				fprintf(f, "%s", a ? ", " : "");
				write_vec(f, r, 2);
			}
			fprintf(f, "},\n");
		}
		fprintf(f, "    },\n");
	}
	fprintf(f, "  },\n");
}

int vfile_write(FILE *f, const struct vehicle *v)
{
	fprintf(f, VFILE_MARKER "\nreturn vehicle {\n");
	char b[32];
	fprintf(f, "  name = \"");
	for (const unsigned char *s = (const unsigned char *)(v->name ? v->name : ""); *s; s++) {
		if (*s == '"' || *s == '\\')
			fprintf(f, "\\%c", *s);
		else if (*s < 0x20 || *s == 0x7f)
			fprintf(f, "\\%03d", *s); /* Lua's decimal escape */
		else
			fputc(*s, f);
	}
	fprintf(f, "\",\n  mass = %s,\n  cg = ", num_shortest(b, v->mass));
	write_vec(f, v->cg, 3);
	fprintf(f, ",\n");
	if (v->tyre_radius > 0)
		fprintf(f, "  tyre_radius = %s,\n", num_shortest(b, v->tyre_radius));
	for (int a = 0; a < KS_NAXLES; a++) {
		const struct corner *l = &v->corner[ks_corner_at(a, 0)], *r = &v->corner[ks_corner_at(a, 1)];
		struct corner m;
		write_corner(f, ks_axle_names[a], l, &v->box[a]);
		susp_mirror(l, &m);
		if (!susp_corner_equal(&m, r))
			write_corner(f, ks_corner_names[ks_corner_at(a, 1)], r, NULL);
	}
	fprintf(f, "}\n");
	return ferror(f) ? -1 : 0;
}
