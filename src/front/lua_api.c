/* lua_api.c - the Lua 5.4 binding: the `kinestat` module for studies and
 * the REPL.  Every command of the table is a function of the module that
 * runs on the live model (kinestat.corner(3.0).roll_deg) and a method of
 * vehicle objects (local v = kinestat.load(path); v:corner(3)); each returns
 * the command's record as a table with the JSON's keys. */
#include "frontend.h"
#include "render.h"
#include "lua_sandbox.h"
#include "lua_vehicle.h"
#include "parallel.h"
#include "sbuf.h"
#include "grammar.h"

#include <lauxlib.h>
#include <lua.h>
#include <lualib.h>

#include <ctype.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define VEHICLE_MT "kinestat.vehicle"

static lua_State *study_lua;
static struct session *live;

struct lvehicle {
	struct session *s;
	int owned;
};

/* a vehicle object that is still there: after its __gc ran (a finaliser
 * that kept it, or __gc called by hand through the debug library) every
 * use raises this error instead of touching the freed session */
static struct lvehicle *checkvehicle(lua_State *L, int i)
{
	struct lvehicle *v = luaL_checkudata(L, i, VEHICLE_MT);
	if (!v->s)
		luaL_error(L, "the vehicle object is gone");
	return v;
}

/* ---- records to tables -------------------------------------------------- */

/* A record's table answers a key it does not have with an error that
 * guesses the key meant (kinestat.corner(3).roll: "no field 'roll'; did
 * you mean 'roll_deg'?") instead of nil, so that a mistyped key fails where
 * it is written and not three lines later on "attempt to do arithmetic on
 * a nil value".  Every object of the record (r, r.corners, r.corners.FL)
 * does so.  A key that the record has with no value (its JSON's null:
 * roll_axis of a chart without one) or that the script set to nil reads as
 * nil; a key that the record does not have at all (an optional member,
 * "note") is tested with kinestat.has(r, "note") or rawget(r, "note").
 * Keys that are not strings (r[1], ipairs over an object) or not Lua names
 * (changed["FL.N1"], a key of data that a dot cannot write) read as nil.
 *
 * The objects' __index closures share two upvalues: the record's keeper
 * (a RECORD_MT userdata, kept alive by every table of the record) and a
 * weak-keyed map from each object table to its node of the record. */
#define RECORD_MT "kinestat.record"

struct lrecord {
	struct rec *r;
};

/* how far key is from word, for the guess: the edits from one to the
 * other, or less when one starts with the other (roll for roll_deg) */
static int key_distance(const char *word, const char *key)
{
	size_t n = strlen(word), m = strlen(key);
	int d = gram_edits(word, key, 64);
	if (n >= 2 && m > n && !strncmp(key, word, n))
		return d < 1 ? d : 1;
	if (m >= 3 && n > m && !strncmp(word, key, m))
		return d < 1 ? d : 1;
	return d;
}

/* the error for the string key k that the object at t (absolute) with the
 * record node o does not have */
static int no_field(lua_State *L, int t, const struct rec *o, const char *k)
{
	const char *best = NULL;
	int bestd = INT_MAX, most = gram_slip_edits(k) > 0 ? gram_slip_edits(k) : 1;
	luaL_Buffer b;
	for (const struct rec *c = o ? o->first : NULL; c; c = c->next) {
		int d = c->key ? key_distance(k, c->key) : INT_MAX;
		if (d < bestd)
			bestd = d, best = c->key;
	}
	lua_pushnil(L);
	while (lua_next(L, t)) { /* the keys a script added */
		if (lua_type(L, -2) == LUA_TSTRING) {
			int d = key_distance(k, lua_tostring(L, -2));
			if (d < bestd)
				bestd = d, best = lua_tostring(L, -2);
		}
		lua_pop(L, 1);
	}
	if (best && bestd <= most)
		return luaL_error(L, "no field '%s'; did you mean '%s'?", k, best);
	luaL_buffinit(L, &b);
	luaL_where(L, 1);
	luaL_addvalue(&b);
	lua_pushfstring(L, "no field '%s' (the fields: ", k);
	luaL_addvalue(&b);
	{
		int n = 0, more = 0;
		for (const struct rec *c = o ? o->first : NULL; c; c = c->next) {
			if (!c->key)
				continue;
			if (n >= 40) {
				more++;
				continue;
			}
			if (n++)
				luaL_addstring(&b, ", ");
			luaL_addstring(&b, c->key);
		}
		if (!n)
			luaL_addstring(&b, "none");
		if (more) {
			lua_pushfstring(L, " and %d more", more);
			luaL_addvalue(&b);
		}
	}
	luaL_addchar(&b, ')');
	luaL_pushresult(&b);
	return lua_error(L);
}

/* k is a Lua name (r.roll_deg can be written): only those are guessed */
static int is_name(const char *k)
{
	if (!isalpha((unsigned char)*k) && *k != '_')
		return 0;
	while (*++k)
		if (!isalnum((unsigned char)*k) && *k != '_')
			return 0;
	return 1;
}

/* __index of a record's object: nil for a key of its node, a key that is
 * no string or no Lua name, else the error that guesses */
static int l_record_index(lua_State *L)
{
	const struct rec *o = NULL;
	const char *k;
	struct lrecord *keep = lua_touserdata(L, lua_upvalueindex(1));
	if (lua_type(L, 2) != LUA_TSTRING || !keep || !keep->r)
		return 0;
	k = lua_tostring(L, 2);
	if (!is_name(k)) /* a key of data, not a field (changed["FL.N1"]) */
		return 0;
	lua_pushvalue(L, 1);
	if (lua_rawget(L, lua_upvalueindex(2)) == LUA_TLIGHTUSERDATA)
		o = lua_touserdata(L, -1);
	lua_pop(L, 1);
	for (const struct rec *c = o ? o->first : NULL; c; c = c->next)
		if (c->key && !strcmp(c->key, k))
			return 0;
	return no_field(L, 1, o, k);
}

/* push r as tables; its objects below the top one get the metatable at
 * mt and a place in the map at map (both absolute; 0: none) */
static void push_rec_in(lua_State *L, const struct rec *r, int map, int mt, int depth)
{
	int i = 1;
	luaL_checkstack(L, 6, "record too deep");
	switch (r->type) {
	case REC_NULL: lua_pushnil(L); break;
	case REC_NUM: lua_pushnumber(L, r->num); break;
	case REC_INT: lua_pushinteger(L, (lua_Integer)r->ival); break;
	case REC_BOOL: lua_pushboolean(L, (int)r->ival); break;
	case REC_STR: lua_pushstring(L, r->str); break;
	case REC_ARR:
	case REC_OBJ:
		lua_createtable(L, r->type == REC_ARR ? r->n : 0, r->type == REC_OBJ ? r->n : 0);
		for (const struct rec *c = r->first; c; c = c->next, i++) {
			push_rec_in(L, c, map, mt, depth + 1);
			if (r->type == REC_ARR)
				lua_rawseti(L, -2, i);
			else
				lua_setfield(L, -2, c->key);
		}
		if (r->type == REC_OBJ && map) {
			lua_pushvalue(L, -1);
			lua_pushlightuserdata(L, (void *)r);
			lua_rawset(L, map);
			if (depth > 0) {
				lua_pushvalue(L, mt);
				lua_setmetatable(L, -2);
			}
		}
		break;
	}
}

static int l_record_gc(lua_State *L)
{
	struct lrecord *p = luaL_checkudata(L, 1, RECORD_MT);
	rec_free(p->r);
	p->r = NULL;
	return 0;
}

static int l_record_tostring(lua_State *L)
{
	struct lrecord *p = lua_touserdata(L, lua_upvalueindex(1));
	char *t = p && p->r ? rec_to_table(p->r) : NULL;
	size_t n = t ? strlen(t) : 0;
	if (!t)
		return luaL_error(L, "the record is gone");
	lua_pushlstring(L, t, n && t[n - 1] == '\n' ? n - 1 : n);
	free(t);
	return 1;
}

/* the record r of the keeper at index keeper as tables on top: the top one
 * renders the record (__tostring) and every object guesses mistyped keys */
static void push_record_tables(lua_State *L, const struct rec *r, int keeper)
{
	int map, nested;
	keeper = lua_absindex(L, keeper);
	lua_newtable(L); /* the map, weak in its keys */
	lua_createtable(L, 0, 1);
	lua_pushliteral(L, "k");
	lua_setfield(L, -2, "__mode");
	lua_setmetatable(L, -2);
	map = lua_gettop(L);
	lua_createtable(L, 0, 1); /* the nested objects' metatable */
	lua_pushvalue(L, keeper);
	lua_pushvalue(L, map);
	lua_pushcclosure(L, l_record_index, 2);
	lua_setfield(L, -2, "__index");
	nested = lua_gettop(L);
	push_rec_in(L, r, map, nested, 0);
	if (lua_istable(L, -1)) {
		lua_createtable(L, 0, 2);
		lua_pushvalue(L, keeper);
		lua_pushcclosure(L, l_record_tostring, 1);
		lua_setfield(L, -2, "__tostring");
		if (r->type == REC_OBJ) {
			lua_getfield(L, nested, "__index");
			lua_setfield(L, -2, "__index");
		}
		lua_setmetatable(L, -2);
	}
	lua_replace(L, map);
	lua_settop(L, map);
}

/* kinestat.has(t, key): whether the table t holds key, without the error a
 * record gives for a key it does not have */
static int l_has(lua_State *L)
{
	luaL_checktype(L, 1, LUA_TTABLE);
	luaL_checkany(L, 2);
	lua_pushvalue(L, 2);
	lua_pushboolean(L, lua_rawget(L, 1) != LUA_TNIL);
	return 1;
}

/* ---- Lua values as JSON (--json) ----------------------------------------- */

/* Under --json every line of standard output is one JSON value: a value a
 * Lua line gives back is its JSON, and so is each value a study hands to
 * kinestat.emit (which writes JSON without --json too); print's text goes
 * to standard error, as print writes it.  A record
 * table (kinestat.corner(3)) is the command's own JSON, its keys in the
 * record's order (a key set to nil: null; keys added after it: sorted);
 * another table is an array when its keys are 1..n, else an object of its
 * keys as text, sorted; a function or a userdata is its tostring text; a
 * number that is not finite is null, as everywhere in kinestat's JSON.  The
 * conversion runs protected, its tree held by a record keeper (collected
 * on an error). */
static int json_mode;

#define JSON_MAXDEPTH 100

/* the record that the record table at idx renders, or NULL */
static const struct rec *table_record(lua_State *L, int idx)
{
	const struct rec *r = NULL;
	if (!lua_getmetatable(L, idx))
		return NULL;
	lua_pushliteral(L, "__tostring");
	if (lua_rawget(L, -2) == LUA_TFUNCTION && lua_tocfunction(L, -1) == l_record_tostring &&
	    lua_getupvalue(L, -1, 1)) {
		struct lrecord *p = luaL_testudata(L, -1, RECORD_MT);
		r = p ? p->r : NULL;
		lua_pop(L, 1);
	}
	lua_pop(L, 2);
	return r;
}

static int cmp_key(const void *a, const void *b)
{
	return strcmp((*(struct rec *const *)a)->key, (*(struct rec *const *)b)->key);
}

/* the members of o after its first keep in the order of their keys */
static void sort_members(lua_State *L, struct rec *o, int keep)
{
	int n = o->n - keep;
	struct rec **m, *c = o->first, *before = NULL;
	if (n < 2)
		return;
	m = lua_newuserdatauv(L, (size_t)n * sizeof *m, 0);
	for (int i = 0; i < keep; i++, c = c->next)
		before = c;
	for (int i = 0; i < n; i++, c = c->next)
		m[i] = c;
	qsort(m, (size_t)n, sizeof *m, cmp_key);
	for (int i = 0; i < n; i++)
		m[i]->next = i + 1 < n ? m[i + 1] : NULL;
	*(before ? &before->next : &o->first) = m[0];
	o->last = m[n - 1];
	lua_pop(L, 1);
}

/* 1 if the key at idx is the key of a member of shape */
static int shape_has(lua_State *L, const struct rec *shape, int idx)
{
	if (!shape || lua_type(L, idx) != LUA_TSTRING)
		return 0;
	for (const struct rec *c = shape->first; c; c = c->next)
		if (c->key && !strcmp(c->key, lua_tostring(L, idx)))
			return 1;
	return 0;
}

/* the keys of the table at idx (absolute) are 1..n, n > 0 */
static int is_sequence(lua_State *L, int idx)
{
	lua_Integer n = (lua_Integer)lua_rawlen(L, idx), keys = 0;
	int top = lua_gettop(L), seq = n > 0;
	lua_pushnil(L);
	while (seq && lua_next(L, idx)) {
		seq = lua_isinteger(L, -2) && lua_tointeger(L, -2) >= 1 && lua_tointeger(L, -2) <= n;
		keys++;
		lua_pop(L, 1);
	}
	lua_settop(L, top);
	return seq && keys == n;
}

static void value_rec(lua_State *L, int idx, struct rec *parent, const char *key, const struct rec *shape, int depth);

/* the table at idx into parent; shape (a record's node, or NULL) gives its
 * kind and its keys' order */
static void table_rec(lua_State *L, int idx, struct rec *parent, const char *key, const struct rec *shape, int depth)
{
	const struct rec *own = table_record(L, idx);
	int top = lua_gettop(L), shaped;
	struct rec *o;
	if (depth > JSON_MAXDEPTH)
		luaL_error(L, "--json: a table nested more than %d deep (does it hold itself?)", JSON_MAXDEPTH);
	luaL_checkstack(L, 8, "--json: a table nested too deep");
	if (own)
		shape = own;
	if (shape && shape->type != REC_ARR && shape->type != REC_OBJ)
		shape = NULL;
	if (shape ? shape->type == REC_ARR : is_sequence(L, idx)) {
		const struct rec *sc = shape ? shape->first : NULL;
		lua_Integer n = (lua_Integer)lua_rawlen(L, idx);
		if (shape && shape->n > n) /* (a null element is a hole in the Lua table) */
			n = shape->n;
		o = rec_arr(parent, key);
		for (lua_Integer i = 1; i <= n; i++, sc = sc ? sc->next : NULL) {
			lua_rawgeti(L, idx, i);
			value_rec(L, top + 1, o, NULL, sc, depth + 1);
			lua_settop(L, top);
		}
		return;
	}
	o = rec_obj(parent, key);
	shaped = shape ? shape->n : 0;
	for (const struct rec *c = shape ? shape->first : NULL; c; c = c->next) {
		lua_pushstring(L, c->key ? c->key : "");
		lua_rawget(L, idx);
		value_rec(L, top + 1, o, c->key ? c->key : "", c, depth + 1);
		lua_settop(L, top);
	}
	lua_pushnil(L);
	while (lua_next(L, idx)) { /* the key at top + 1, its value at top + 2 */
		if (!shape_has(L, shape, top + 1)) {
			const char *k;
			lua_pushvalue(L, top + 1); /* the key as text (a copy: lua_next needs it as it is) */
			k = lua_type(L, -1) == LUA_TNUMBER || lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1)
				: luaL_tolstring(L, -1, NULL);
			value_rec(L, top + 2, o, k, NULL, depth + 1);
		}
		lua_settop(L, top + 1);
	}
	sort_members(L, o, shaped);
}

static void value_rec(lua_State *L, int idx, struct rec *parent, const char *key, const struct rec *shape, int depth)
{
	switch (lua_type(L, idx)) {
	case LUA_TNIL: rec_null(parent, key); break;
	case LUA_TBOOLEAN: rec_bool(parent, key, lua_toboolean(L, idx)); break;
	case LUA_TNUMBER:
		if (lua_isinteger(L, idx))
			rec_int(parent, key, (long long)lua_tointeger(L, idx));
		else
			rec_num(parent, key, lua_tonumber(L, idx), NULL);
		break;
	case LUA_TSTRING: rec_str(parent, key, lua_tostring(L, idx)); break;
	case LUA_TTABLE: table_rec(L, idx, parent, key, shape, depth); break;
	default:
		rec_str(parent, key, luaL_tolstring(L, idx, NULL));
		lua_pop(L, 1);
		break;
	}
}

static struct lrecord *push_keeper(lua_State *L);

/* each element of the array a on a line of standard output, as JSON */
static void json_lines(const struct rec *a)
{
	for (const struct rec *c = a->first; c; c = c->next) {
		char *t = rec_to_json(c);
		fputs(t, stdout);
		fputc('\n', stdout);
		free(t);
	}
	fe_output_check();
}

/* each argument, a line of JSON (the values of a Lua line under --json) */
static int l_json_values(lua_State *L)
{
	int n = lua_gettop(L);
	struct lrecord *keep = push_keeper(L);
	keep->r = rec_arr(NULL, NULL);
	for (int i = 1; i <= n; i++)
		value_rec(L, i, keep->r, NULL, NULL, 0);
	json_lines(keep->r);
	rec_free(keep->r);
	keep->r = NULL;
	return 0;
}

/* print under --json: its text on standard error, as Lua's print writes
 * it, so that standard output holds JSON lines alone (a study's results
 * through kinestat.emit, the values of Lua lines) */
static int l_json_print(lua_State *L)
{
	int n = lua_gettop(L);
	for (int i = 1; i <= n; i++) {
		size_t len;
		const char *t = luaL_tolstring(L, i, &len);
		if (i > 1)
			fputc('\t', stderr);
		fwrite(t, 1, len, stderr);
		lua_pop(L, 1);
	}
	fputc('\n', stderr);
	fflush(stderr);
	return 0;
}

/* kinestat.emit(v): v (a table, a record table, a number, ...) as one line
 * of JSON on standard output, converted as the values of Lua lines are
 * under --json: how a study gives its result to a program */
static int l_emit(lua_State *L)
{
	struct lrecord *keep;
	if (lua_gettop(L) != 1)
		return luaL_error(L, "usage: kinestat.emit(VALUE) (one value, a line of JSON)");
	keep = push_keeper(L);
	keep->r = rec_arr(NULL, NULL);
	value_rec(L, 1, keep->r, NULL, NULL, 0);
	json_lines(keep->r);
	rec_free(keep->r);
	keep->r = NULL;
	return 0;
}

void lapi_json(int on)
{
	json_mode = on;
}

/* ---- running commands from Lua ------------------------------------------ */

/* at most this many words after the command's name */
#define MAX_WORDS 60

/* push the word for the value at idx: numbers (integers exactly, floats in
 * the fewest digits that read back as the same double), booleans as
 * on/off, anything else by tostring (its __tostring may raise: nothing is
 * allocated yet) */
static void push_word(lua_State *L, int idx)
{
	idx = lua_absindex(L, idx);
	if (lua_type(L, idx) == LUA_TNUMBER) {
		if (lua_isinteger(L, idx))
			lua_pushfstring(L, "%I", (LUAI_UACINT)lua_tointeger(L, idx));
		else {
			char buf[32];
			double x = lua_tonumber(L, idx);
			/* (NaN as "nan" whatever its sign bit: the C library writes 0/0 as "-nan") */
			lua_pushstring(L, isnan(x) ? "nan" : num_shortest(buf, x));
		}
	} else if (lua_type(L, idx) == LUA_TBOOLEAN) {
		lua_pushstring(L, lua_toboolean(L, idx) ? "on" : "off");
	} else {
		luaL_tolstring(L, idx, NULL);
	}
}

/* push an option's value: a word, or a table's items (v:opt{points =
 * {"front.N7.z", "front.N91+N92.z"}, targets = {bump_steer_FL = 0}}) as one
 * word of comma-separated items, its array's words first, then KEY=VALUE
 * for its string keys */
static void push_value(lua_State *L, int idx)
{
	luaL_Buffer b;
	lua_Integer len;
	int first = 1;
	idx = lua_absindex(L, idx);
	if (!lua_istable(L, idx) || luaL_getmetafield(L, idx, "__tostring") != LUA_TNIL) {
		if (lua_istable(L, idx))
			lua_pop(L, 1); /* (the metafield) */
		push_word(L, idx); /* (by its __tostring) */
		return;
	}
	len = luaL_len(L, idx);
	luaL_buffinit(L, &b);
	for (lua_Integer k = 1; k <= len; k++) {
		if (!first)
			luaL_addchar(&b, ',');
		first = 0;
		lua_geti(L, idx, k);
		push_word(L, -1);
		lua_remove(L, -2);
		luaL_addvalue(&b);
	}
	lua_pushnil(L);
	while (lua_next(L, idx)) {
		if (lua_type(L, -2) == LUA_TSTRING) {
			if (!first)
				luaL_addchar(&b, ',');
			first = 0;
			lua_pushvalue(L, -2);
			luaL_addvalue(&b);
			luaL_addchar(&b, '=');
			push_word(L, -1);
			luaL_addvalue(&b);
		}
		lua_pop(L, 1);
	}
	luaL_pushresult(&b);
}

/* append the string on top to the word list at index words (n words so far) */
static int add_word(lua_State *L, int words, int n)
{
	if (n >= MAX_WORDS)
		return luaL_error(L, "too many arguments (at most %d words)", MAX_WORDS);
	lua_rawseti(L, words, n + 1);
	return n + 1;
}

/* The words of a call: numbers, strings, {x, y, z} tables (expanded) and
 * {key = value} option tables (key=value words).  First every word is
 * collected as a Lua string in a table (any Lua error on the way, a
 * metamethod's or "too many arguments", leaves nothing to free), then argv
 * is built and the command runs with no Lua call between the allocation
 * and the free. */
static int collect_words(lua_State *L, int first)
{
	int top = lua_gettop(L), words, n = 0;
	lua_createtable(L, 8, 0);
	words = lua_gettop(L);
	for (int i = first; i <= top; i++) {
		if (lua_istable(L, i)) {
			lua_Integer len = luaL_len(L, i);
			for (lua_Integer k = 1; k <= len; k++) {
				lua_geti(L, i, k);
				push_word(L, -1);
				lua_remove(L, -2);
				n = add_word(L, words, n);
			}
			lua_pushnil(L);
			while (lua_next(L, i)) {
				if (lua_type(L, -2) == LUA_TSTRING) {
					lua_pushvalue(L, -2);       /* key */
					lua_pushliteral(L, "=");
					push_value(L, -3);          /* value */
					lua_concat(L, 3);
					n = add_word(L, words, n);
				}
				lua_pop(L, 1);
			}
		} else if (!lua_isnil(L, i)) {
			push_word(L, i);
			n = add_word(L, words, n);
		}
	}
	return n;
}

/* the record's keeper (a RECORD_MT userdata without a record yet) on top */
static struct lrecord *push_keeper(lua_State *L)
{
	struct lrecord *keep = lua_newuserdatauv(L, sizeof *keep, 0);
	keep->r = NULL;
	luaL_setmetatable(L, RECORD_MT);
	return keep;
}

/* the record of the keeper on top as a table that prints as the record */
static int push_result(lua_State *L, const struct rec *r)
{
	push_record_tables(L, r, -1); /* the keeper on top renders r */
	return 1;
}

static int run_command(lua_State *L, struct session *s, const char *name, int first)
{
	char *argv[MAX_WORDS + 2];
	int argc = 0, oom = 0, n = collect_words(L, first), words = lua_gettop(L);
	struct rec *r = NULL;
	struct lrecord *keep;
	struct ks_err err;
	enum ks_status st;

	/* the record's keeper, made before the command runs: if turning the
	 * record into tables raises, collecting the keeper frees the record */
	keep = push_keeper(L);

	/* from here to the free: no Lua call that can raise (lua_rawgeti and
	 * lua_tostring of a string neither allocate nor run metamethods) */
	argv[argc++] = strdup(name);
	for (int k = 1; k <= n; k++) {
		lua_rawgeti(L, words, k);
		argv[argc++] = strdup(lua_tostring(L, -1));
		lua_pop(L, 1);
	}
	argv[argc] = NULL;
	for (int k = 0; k < argc; k++)
		oom |= !argv[k];
	st = oom ? KS_EINPUT : cmd_execv(s, argc, argv, &r, &err);
	for (int k = 0; k < argc; k++)
		free(argv[k]);
	if (oom)
		return luaL_error(L, "out of memory");
	if (st) {
		rec_free(r);
		return luaL_error(L, "%s", err.msg);
	}
	keep->r = r;
	return push_result(L, r);
}

static int l_module_command(lua_State *L)
{
	return run_command(L, live, lua_tostring(L, lua_upvalueindex(1)), 1);
}

static int l_vehicle_command(lua_State *L)
{
	struct lvehicle *v = checkvehicle(L, 1);
	return run_command(L, v->s, lua_tostring(L, lua_upvalueindex(1)), 2);
}

/* ---- vehicle objects ------------------------------------------------------ */

static struct lvehicle *new_vehicle(lua_State *L, struct session *s, int owned)
{
	struct lvehicle *v = lua_newuserdatauv(L, sizeof *v, 0);
	v->s = s;
	v->owned = owned;
	luaL_setmetatable(L, VEHICLE_MT);
	return v;
}

static int l_load(lua_State *L)
{
	const char *path = luaL_checkstring(L, 1);
	struct session *s = malloc(sizeof *s);
	char *argv[] = { (char *)ks_commands[KC_LOAD].name, (char *)path, NULL };
	struct rec *r = NULL;
	struct ks_err err;
	if (!s)
		return luaL_error(L, "out of memory");
	session_init(s);
	s->interrupted = live->interrupted;
	if (cmd_execv(s, 2, argv, &r, &err)) {
		session_free(s);
		free(s);
		return luaL_error(L, "%s", err.msg);
	}
	rec_free(r);
	new_vehicle(L, s, 1);
	return 1;
}

static int l_vehicle_gc(lua_State *L)
{
	struct lvehicle *v = luaL_checkudata(L, 1, VEHICLE_MT);
	if (v->owned && v->s) {
		session_free(v->s);
		free(v->s);
	}
	v->s = NULL;
	return 0;
}

/* tostring alone works on a vehicle object that is gone, for messages */
static int l_vehicle_tostring(lua_State *L)
{
	struct lvehicle *v = luaL_checkudata(L, 1, VEHICLE_MT);
	lua_pushfstring(L, "kinestat vehicle: %s", !v->s ? "(gone)"
		: v->s->model.loaded ? v->s->model.veh.name : "(none)");
	return 1;
}

/* v:copy() - an independent vehicle object with the same model */
static int l_vehicle_copy(lua_State *L)
{
	struct lvehicle *v = checkvehicle(L, 1);
	struct session *s = malloc(sizeof *s);
	if (!s)
		return luaL_error(L, "out of memory");
	session_init(s);
	s->interrupted = live->interrupted;
	s->model.veh = v->s->model.veh;
	s->model.loaded = v->s->model.loaded;
	snprintf(s->model.path, sizeof s->model.path, "%s", v->s->model.path);
	new_vehicle(L, s, 1);
	return 1;
}

static int l_vehicle_index(lua_State *L)
{
	struct lvehicle *v = checkvehicle(L, 1);
	const char *k = luaL_checkstring(L, 2);
	if (!strcmp(k, "name")) {
		lua_pushstring(L, v->s->model.veh.name);
		return 1;
	}
	if (!strcmp(k, "file")) {
		lua_pushstring(L, v->s->model.path);
		return 1;
	}
	if (!strcmp(k, "copy")) {
		lua_pushcfunction(L, l_vehicle_copy);
		return 1;
	}
	if (cmd_find(k) && (cmd_find(k)->flags & CMD_SESSION))
		return luaL_error(L, "'%s' is not a vehicle method: it is kinestat.%s(), of the session", k, k);
	if (cmd_find(k)) {
		lua_pushstring(L, k);
		lua_pushcclosure(L, l_vehicle_command, 1);
		return 1;
	}
	{ /* a slip of a command's name or of the object's own keys */
		static const char *const own[] = { "name", "file", "copy" };
		const char *guess = cmd_suggest(k);
		if (!guess || (cmd_find(guess)->flags & CMD_SESSION))
			guess = gram_suggest(k, own, 3);
		if (guess)
			return luaL_error(L, "a kinestat vehicle has no method '%s'; did you mean '%s'?", k, guess);
	}
	return luaL_error(L, "a kinestat vehicle has no method '%s' (it has name, file, copy and the commands)", k);
}

static int l_live(lua_State *L)
{
	new_vehicle(L, live, 0);
	return 1;
}

static const luaL_Reg vehicle_meta[] = {
	{ "__index", l_vehicle_index },
	{ "__gc", l_vehicle_gc },
	{ "__tostring", l_vehicle_tostring },
	{ NULL, NULL },
};

static int l_run(lua_State *L);
static int l_quit(lua_State *L);

/* kinestat.shard(): K and N of kinestat --shard K/N (1, 1 without it);
 * kinestat.shard(COUNT): the first and last (1-based, inclusive) of this
 * shard's contiguous share of COUNT items, as mc and doe share theirs
 * (first > last when the share is empty) */
static int l_shard(lua_State *L)
{
	int k = live->shard_n > 0 ? live->shard_k : 1, n = live->shard_n > 0 ? live->shard_n : 1;
	long first, last;
	lua_Integer count;
	if (lua_isnoneornil(L, 1)) {
		lua_pushinteger(L, k);
		lua_pushinteger(L, n);
		return 2;
	}
	count = luaL_checkinteger(L, 1);
	luaL_argcheck(L, count >= 0 && count <= 2000000000, 1, "a count from 0 to 2000000000");
	par_shard((long)count, k, n, &first, &last);
	lua_pushinteger(L, first + 1);
	lua_pushinteger(L, last);
	return 2;
}

/* kinestat.fixed(x [, decimals]): x as text with that many decimals (4 if
 * not given), never -0.0000, as the tables and explain write numbers;
 * "unknown" for NaN */
static int l_fixed(lua_State *L)
{
	double x = luaL_checknumber(L, 1);
	lua_Integer dec = luaL_optinteger(L, 2, 4);
	char buf[400];
	luaL_argcheck(L, dec >= 0 && dec <= 17, 2, "decimals from 0 to 17");
	lua_pushstring(L, isnan(x) ? "unknown" : num_fixed(buf, sizeof buf, x, (int)dec));
	return 1;
}

static int open_kinestat(lua_State *L)
{
	lua_newtable(L);
	for (int i = 0; i < ks_ncommands; i++) {
		const char *n = ks_commands[i].name;
		if (i == KC_QUIT || i == KC_RUN || i == KC_LOAD) /* functions of their own, below */
			continue;
		lua_pushstring(L, n);
		lua_pushcclosure(L, l_module_command, 1);
		lua_setfield(L, -2, n);
	}
	lua_pushcfunction(L, l_load);
	lua_setfield(L, -2, ks_commands[KC_LOAD].name);
	lua_pushcfunction(L, l_run);
	lua_setfield(L, -2, ks_commands[KC_RUN].name);
	lua_pushcfunction(L, l_quit);
	lua_setfield(L, -2, ks_commands[KC_QUIT].name);
	lua_pushcfunction(L, l_live);
	lua_setfield(L, -2, "vehicle");
	lua_pushcfunction(L, l_shard);
	lua_setfield(L, -2, "shard");
	lua_pushcfunction(L, l_fixed);
	lua_setfield(L, -2, "fixed");
	lua_pushcfunction(L, l_has);
	lua_setfield(L, -2, "has");
	lua_pushcfunction(L, l_emit);
	lua_setfield(L, -2, "emit");
	lua_pushstring(L, KS_VERSION);
	lua_setfield(L, -2, "version");
	/* kinestat.commands: name -> {usage, summary, help}, from the table */
	lua_createtable(L, 0, ks_ncommands);
	for (int i = 0; i < ks_ncommands; i++) {
		lua_createtable(L, 0, 3);
		lua_pushstring(L, cmd_usage(&ks_commands[i], -1));
		lua_setfield(L, -2, "usage");
		lua_pushstring(L, ks_commands[i].summary);
		lua_setfield(L, -2, "summary");
		lua_pushstring(L, ks_commands[i].help);
		lua_setfield(L, -2, "help");
		lua_setfield(L, -2, ks_commands[i].name);
	}
	lua_setfield(L, -2, "commands");
	return 1;
}

/* ---- interrupt (as lua.c does it) ----------------------------------------- */

static void stop_hook(lua_State *L, lua_Debug *ar)
{
	(void)ar;
	lua_sethook(L, NULL, 0, 0);
	luaL_error(L, "interrupted!");
}

static volatile sig_atomic_t running; /* Lua code is running: Ctrl-C stops it */

void lapi_interrupt(void)
{
	vfile_interrupt(); /* a vehicle file loading (load, kinestat.load) */
	if (study_lua && running)
		lua_sethook(study_lua, stop_hook, LUA_MASKCALL | LUA_MASKRET | LUA_MASKCOUNT, 1);
}

/* as lua.c's: an error object that is not a string is shown by its
 * __tostring if it has one that gives a string (running under the interrupt
 * hook like the code that raised it) */
static int msghandler(lua_State *L)
{
	const char *msg = lua_tostring(L, 1);
	if (!msg) {
		if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING)
			return 1;
		msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
	}
	luaL_traceback(L, L, msg, 1);
	return 1;
}

/* the message of a failed docall on top (always a string after msghandler,
 * but for a memory error or an error in the handler itself) */
static const char *error_text(lua_State *L)
{
	const char *m = lua_tostring(L, -1);
	return m ? m : "(error object is not a string)";
}

static int docall(lua_State *L, int narg, int nres)
{
	int base = lua_gettop(L) - narg, st;
	sig_atomic_t was = running;
	lua_pushcfunction(L, msghandler);
	lua_insert(L, base);
	running = 1;
	if (live && session_interrupted(live)) /* Ctrl-C came just before */
		lapi_interrupt();
	st = lua_pcall(L, narg, nres, base);
	running = was;
	lua_remove(L, base);
	if (!was)
		lua_sethook(L, NULL, 0, 0);
	return st;
}

/* ---- the study runner and the REPL's Lua lines ------------------------------ */

static lua_State *state(void);

/* scripts that run scripts (kinestat.run, run): at most this deep */
#define MAX_RUN_DEPTH 20
static int run_depth;

/* Run the file path with the table on top (popped) as its `arg`; the
 * caller's `arg` is back afterwards.  traceback: the error gets the stack
 * (a study's own failure); else it stays as raised (kinestat.run, whose
 * caller gets it).  0, or nonzero with the error on top. */
static int run_file(lua_State *L, const char *path, int traceback)
{
	int st;
	lua_getglobal(L, "arg");
	lua_insert(L, -2);
	lua_setglobal(L, "arg");            /* the old arg stays on the stack */
	st = vfile_loadfile(L, path, NULL); /* (never waits on a FIFO) */
	if (st == LUA_OK)
		st = traceback ? docall(L, 0, 0) : lua_pcall(L, 0, 0, 0);
	lua_pushvalue(L, st ? -2 : -1);
	lua_setglobal(L, "arg");
	lua_remove(L, st ? -2 : -1);
	return st;
}

/* arg for a script run from C: arg[0] the script, then its words */
static void push_arg(lua_State *L, const char *path, int argc, char **argv)
{
	lua_createtable(L, argc, 1);
	lua_pushstring(L, path);
	lua_rawseti(L, -2, 0);
	for (int i = 0; i < argc; i++) {
		lua_pushstring(L, argv[i]);
		lua_rawseti(L, -2, i + 1);
	}
}

/* 1 (and the message) if one more script would go beyond MAX_RUN_DEPTH */
static int run_too_deep(struct ks_err *err, const char *path)
{
	if (run_depth < MAX_RUN_DEPTH)
		return 0;
	ks_fail(err, KS_EINPUT, "%s %s: scripts run from scripts more than %d deep (does a script run itself?)",
		ks_commands[KC_RUN].name, path, MAX_RUN_DEPTH);
	return 1;
}

/* the record of `run`: {ok = true, script = path} */
static struct rec *run_record(const char *path)
{
	struct rec *r = rec_obj(NULL, NULL);
	rec_bool(r, "ok", 1);
	rec_str(r, "script", path);
	return r;
}

/* the run command (the workbench's line, -e): a failing study prints its
 * traceback as -s does, and the command fails with its first line */
static enum ks_status run_script_hook(struct session *s, int argc, char **argv, struct rec **out,
		struct ks_err *err)
{
	lua_State *L = state();
	int st;
	(void)s;
	if (run_too_deep(err, argv[0]))
		return KS_EINPUT;
	push_arg(L, argv[0], argc - 1, argv + 1);
	run_depth++;
	st = run_file(L, argv[0], 1);
	run_depth--;
	if (st) {
		/* the message with its traceback, said once by whoever shows the
		 * command's error (a traceback too long for it is cut at a line) */
		const char *msg = error_text(L);
		int n = snprintf(err->msg, sizeof err->msg, "%s %s: %s", ks_commands[KC_RUN].name, argv[0], msg);
		if (n >= (int)sizeof err->msg) {
			static const char more[] = "\n\t...";
			char *cut = err->msg + sizeof err->msg - sizeof more;
			*cut = 0;
			if ((cut = strrchr(err->msg, '\n')) && cut > err->msg + strcspn(err->msg, "\n"))
				*cut = 0;
			strcat(err->msg, more);
		}
		lua_pop(L, 1);
		return KS_EINPUT;
	}
	*out = run_record(argv[0]);
	return KS_OK;
}

/* kinestat.run(SCRIPT, ARGS...): the run command as a function.  The
 * script's words are as a command's (numbers, strings, tables); its error
 * comes back to the caller as it was raised. */
static int l_run(lua_State *L)
{
	struct ks_err err;
	struct lrecord *keep;
	int n = collect_words(L, 1), words = lua_gettop(L), st;
	if (n < 1)
		return luaL_error(L, "usage: kinestat.run(SCRIPT.lua, ARGS...)");
	lua_rawgeti(L, words, 1);
	if (run_too_deep(&err, lua_tostring(L, -1)))
		return luaL_error(L, "%s", err.msg);
	/* arg: the words from 0 (the script) on; the script's name is kept
	 * on the stack (at -2) for the record */
	lua_createtable(L, n - 1, 1);
	for (int k = 1; k <= n; k++) {
		lua_rawgeti(L, words, k);
		lua_rawseti(L, -2, k - 1);
	}
	run_depth++;
	st = run_file(L, lua_tostring(L, -2), 0);
	run_depth--;
	if (st)
		return lua_error(L);
	keep = push_keeper(L);
	keep->r = run_record(lua_tostring(L, -2));
	return push_result(L, keep->r);
}

/* kinestat.quit(): the quit command as a function: the session ends after
 * the line (the workbench) or the study (-s) that called it; what follows
 * in the chunk still runs.  Returns nothing. */
static int l_quit(lua_State *L)
{
	if (lua_gettop(L) > 0)
		return luaL_error(L, "usage: kinestat.quit()");
	live->quit = 1;
	return 0;
}

/* The Lua state is made when a Lua line, a study or a script first needs
 * it: a run of commands alone (kinestat -e 'corner 3.0') never pays for
 * it (making it is a tenth of such a run's instructions). */
static lua_State *state(void)
{
	lua_State *L;
	if (study_lua)
		return study_lua;
	if (!(L = luaL_newstate())) {
		fprintf(stderr, "kinestat: cannot start Lua (out of memory)\n");
		abort();
	}
	luaL_openlibs(L);
	luaL_newmetatable(L, VEHICLE_MT);
	luaL_setfuncs(L, vehicle_meta, 0);
	lua_pushliteral(L, "kinestat.vehicle");
	lua_setfield(L, -2, "__metatable");
	lua_pop(L, 1);
	luaL_newmetatable(L, RECORD_MT);
	lua_pushcfunction(L, l_record_gc);
	lua_setfield(L, -2, "__gc");
	lua_pop(L, 1);
	luaL_requiref(L, "kinestat", open_kinestat, 1);
	lua_pop(L, 1);
	if (json_mode) {
		lua_pushcfunction(L, l_json_print);
		lua_setglobal(L, "print");
	}
	study_lua = L;
	return L;
}

int lapi_init(struct session *s)
{
	live = s;
	s->run_script = run_script_hook;
	return 0;
}

void lapi_close(void)
{
	if (study_lua)
		lua_close(study_lua);
	study_lua = NULL;
}

int lapi_run_file(const char *path, int argc, char **argv)
{
	lua_State *L = state();
	push_arg(L, path, argc, argv);
	if (run_file(L, path, 1)) {
		fe_error_msg(error_text(L));
		lua_pop(L, 1);
		return 1;
	}
	return 0;
}

void lapi_incomplete(const char *chunk)
{
	lua_State *L = state();
	const char *m;
	if (luaL_loadbuffer(L, chunk, strlen(chunk), "=stdin") == LUA_OK) {
		lua_pop(L, 1);
		return;
	}
	m = lua_pushfstring(L, "%s (the input ended inside this Lua chunk: it did not run)", error_text(L));
	fe_error_msg(m);
	lua_pop(L, 2);
}

/* the identifier that p starts with into word (at most 31 bytes); its length */
static int leading_word(const char *p, char word[32])
{
	int k = 0;
	while (k < 31 && (isalnum((unsigned char)p[k]) || p[k] == '_'))
		word[k] = p[k], k++;
	word[k] = 0;
	return k;
}

/* a line that is one name, no command and no Lua value ("cornr",
 * "analyze" mistyped): the name into word (32 bytes), else 0 */
static int bare_name(const char *chunk, char *word)
{
	static const char *const keywords[] = { "and", "break", "do", "else", "elseif", "end", "false", "for",
		"function", "goto", "if", "in", "local", "nil", "not", "or", "repeat", "return", "then", "true",
		"until", "while" };
	int k;
	while (*chunk == ' ' || *chunk == '\t')
		chunk++;
	if (!isalpha((unsigned char)*chunk) && *chunk != '_')
		return 0;
	k = leading_word(chunk, word);
	for (const char *p = chunk + k; *p; p++)
		if (*p != ' ' && *p != '\t' && *p != ';')
			return 0;
	for (size_t i = 0; i < sizeof keywords / sizeof keywords[0]; i++)
		if (!strcmp(word, keywords[i]))
			return 0;
	return k < 31;
}

int lapi_run_line(const char *chunk)
{
	lua_State *L = state();
	int st, n;
	char name[32];
	const char *ret;
	if (bare_name(chunk, name)) {
		int nil = lua_getglobal(L, name) == LUA_TNIL;
		lua_pop(L, 1);
		if (nil) {
			struct ks_err e;
			if (cmd_suggest(name))
				cmd_unknown(name, &e);
			else
				snprintf(e.msg, sizeof e.msg, "'%s' is no command (%s lists them) and no Lua value", name,
					ks_commands[KC_HELP].name);
			fe_error_msg(e.msg);
			return 1;
		}
	}
	ret = lua_pushfstring(L, "return %s;", chunk);
	st = luaL_loadbuffer(L, ret, strlen(ret), "=stdin");
	lua_remove(L, -2);
	if (st != LUA_OK) {
		lua_pop(L, 1);
		st = luaL_loadbuffer(L, chunk, strlen(chunk), "=stdin");
		if (st == LUA_ERRSYNTAX) {
			size_t lmsg;
			const char *msg = lua_tolstring(L, -1, &lmsg);
			if (lmsg >= 5 && !strcmp(msg + lmsg - 5, "<eof>")) {
				lua_pop(L, 1);
				return 2;
			}
		}
		if (st != LUA_OK) {
			char word[32];
			int k = leading_word(chunk, word), pushed = 1;
			/* "cornr 3": a word, a space, and no Lua: a mistyped command
			 * (said as such, once; Lua's complaint only when no
			 * command comes close) */
			if (k > 0 && k < 31 && chunk[k] == ' ') {
				struct ks_err e;
				if (cmd_find(word)) { /* a command's name, then what makes the line Lua */
					lua_pushfstring(L, "%s (a line of '%s' followed by '=', '(', ':', '[' or '.NAME' is Lua)",
						lua_tostring(L, -1), word);
				} else if (cmd_suggest(word)) {
					cmd_unknown(word, &e);
					lua_pushstring(L, e.msg);
				} else {
					lua_pushfstring(L, "%s ('%s' is no command either: %s lists them)",
						lua_tostring(L, -1), word, ks_commands[KC_HELP].name);
				}
				pushed = 2;
			}
			fe_error_msg(error_text(L));
			lua_pop(L, pushed);
			return 1;
		}
	}
	n = lua_gettop(L) - 1;
	if (docall(L, 0, LUA_MULTRET)) {
		fe_error_msg(error_text(L));
		lua_pop(L, 1);
		return 1;
	}
	n = lua_gettop(L) - n;
	/* the results are printed as the chunk ran: interruptible, and a
	 * failing __tostring fails the line */
	if (n > 0) {
		if (json_mode)
			lua_pushcfunction(L, l_json_values);
		else
			lua_getglobal(L, "print");
		lua_insert(L, -(n + 1));
		if (docall(L, n, 0)) {
			fe_error_msg(error_text(L));
			lua_pop(L, 1);
			return 1;
		}
	}
	return 0;
}
