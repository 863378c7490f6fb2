/* lua_design.c - a design of experiments as a Lua file of data (see
 * lua_design.h), run in the vehicle files' sandbox. */
#include "lua_design.h"
#include "lua_sandbox.h"

#include <lauxlib.h>
#include <lua.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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

enum ks_status design_file_load(const char *path, struct design_file *out, struct ks_err *err)
{
	struct sandbox_budget b = { 0 };
	size_t len;
	char *text = sandbox_file_text(path, SANDBOX_FILE_MAX, "design file", &len, err);
	lua_State *L = text ? sandbox_new(&b, 0) : NULL;
	enum ks_status st;
	if (!text)
		return KS_EIO;
	if (!L) {
		free(text);
		return ks_fail(err, KS_ENOMEM, "%s: out of memory", path);
	}
	lua_newtable(L); /* no constructors: a design is a plain table */
	if ((st = sandbox_run(L, &b, path, text, len, 1, "design file", err)) == KS_OK) {
		struct design_args a = { path, out };
		lua_pushcfunction(L, l_read_design);
		lua_pushlightuserdata(L, &a);
		lua_pushvalue(L, -3);
		if (lua_pcall(L, 2, 0, 0)) {
			const char *m = lua_tostring(L, -1);
			st = ks_fail(err, KS_EINPUT, "%s", m ? m : "the design file uses too much memory");
		}
	}
	sandbox_close(L);
	free(text);
	return st;
}
