/* lua_api.c - the Lua 5.4 binding: the `kinestat` module for studies and
 * the REPL.  Every command of the table is a function of the module that
 * runs on the live model (kinestat.corner(3.0).roll_deg) and a method of
 * vehicle objects (local v = kinestat.load(path); v:corner(3)); each returns
 * the command's record as a table with the JSON's keys. */
#include "frontend.h"

#include <lauxlib.h>
#include <lua.h>
#include <lualib.h>

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define VEHICLE_MT "kinestat.vehicle"

static lua_State *gL;
static struct session *live;

struct lvehicle {
	struct session *s;
	int owned;
};

#define checkvehicle(L, i) ((struct lvehicle *)luaL_checkudata(L, i, VEHICLE_MT))

/* ---- records to tables -------------------------------------------------- */

static void push_rec(lua_State *L, const struct rec *r)
{
	int i = 1;
	luaL_checkstack(L, 4, "record too deep");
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
			push_rec(L, c);
			if (r->type == REC_ARR)
				lua_rawseti(L, -2, i);
			else
				lua_setfield(L, -2, c->key);
		}
		break;
	}
}

/* A record table prints as the command's table: tostring(kinestat.corner(3))
 * (and so the REPL's `kinestat.corner(3)`) shows what the command shows.
 * Its metatable's __tostring holds the record, rendered only when asked. */
#define RECORD_MT "kinestat.record"

struct lrecord {
	struct rec *r;
};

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

/* give the table on top a metatable that renders r; takes r */
static void attach_rendering(lua_State *L, struct rec *r)
{
	struct lrecord *p;
	lua_createtable(L, 0, 1);
	p = lua_newuserdatauv(L, sizeof *p, 0);
	p->r = r;
	luaL_setmetatable(L, RECORD_MT);
	lua_pushcclosure(L, l_record_tostring, 1);
	lua_setfield(L, -2, "__tostring");
	lua_setmetatable(L, -2);
}

/* ---- running commands from Lua ------------------------------------------ */

/* the words of a call: numbers, strings, {x, y, z} tables (expanded) and
 * {key = value} option tables (key=value words) */
static int add_word(lua_State *L, int idx, char **argv, int argc, int max)
{
	if (argc >= max)
		luaL_error(L, "too many arguments");
	if (lua_type(L, idx) == LUA_TNUMBER) {
		char buf[64];
		if (lua_isinteger(L, idx))
			snprintf(buf, sizeof buf, "%lld", (long long)lua_tointeger(L, idx));
		else
			snprintf(buf, sizeof buf, "%.17g", lua_tonumber(L, idx));
		argv[argc] = strdup(buf);
	} else if (lua_type(L, idx) == LUA_TBOOLEAN) {
		argv[argc] = strdup(lua_toboolean(L, idx) ? "on" : "off");
	} else {
		argv[argc] = strdup(luaL_tolstring(L, idx, NULL));
		lua_pop(L, 1);
	}
	return argc + 1;
}

static int run_command(lua_State *L, struct session *s, const char *name, int first)
{
	char *argv[64];
	int argc = 0, top = lua_gettop(L);
	struct rec *r = NULL;
	struct ks_err err;
	enum ks_status st;

	argv[argc++] = strdup(name);
	for (int i = first; i <= top; i++) {
		if (lua_istable(L, i)) {
			lua_Integer n = luaL_len(L, i);
			for (lua_Integer k = 1; k <= n; k++) {
				lua_rawgeti(L, i, k);
				argc = add_word(L, -1, argv, argc, 60);
				lua_pop(L, 1);
			}
			lua_pushnil(L);
			while (lua_next(L, i)) {
				if (lua_type(L, -2) == LUA_TSTRING) {
					char buf[256];
					const char *v = luaL_tolstring(L, -1, NULL);
					snprintf(buf, sizeof buf, "%s=%s", lua_tostring(L, -3), v);
					lua_pop(L, 1);
					if (argc < 60)
						argv[argc++] = strdup(buf);
				}
				lua_pop(L, 1);
			}
		} else if (!lua_isnil(L, i)) {
			argc = add_word(L, i, argv, argc, 60);
		}
	}
	argv[argc] = NULL;
	st = cmd_execv(s, argc, argv, &r, &err);
	for (int i = 0; i < argc; i++)
		free(argv[i]);
	if (st) {
		rec_free(r);
		return luaL_error(L, "%s", err.msg);
	}
	push_rec(L, r);
	if (lua_istable(L, -1))
		attach_rendering(L, r);   /* keeps r */
	else
		rec_free(r);
	return 1;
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
	char *argv[] = { "load", (char *)path, NULL };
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
	struct lvehicle *v = checkvehicle(L, 1);
	if (v->owned && v->s) {
		session_free(v->s);
		free(v->s);
	}
	v->s = NULL;
	return 0;
}

static int l_vehicle_tostring(lua_State *L)
{
	struct lvehicle *v = checkvehicle(L, 1);
	lua_pushfstring(L, "kinestat vehicle: %s", v->s && v->s->model.loaded ? v->s->model.veh.name : "(none)");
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
	if (cmd_find(k) && strcmp(k, "quit") && strcmp(k, "run")) {
		lua_pushstring(L, k);
		lua_pushcclosure(L, l_vehicle_command, 1);
		return 1;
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

static int open_kinestat(lua_State *L)
{
	lua_newtable(L);
	for (int i = 0; i < ks_ncommands; i++) {
		const char *n = ks_commands[i].name;
		if (!strcmp(n, "quit") || !strcmp(n, "run") || !strcmp(n, "load"))
			continue;
		lua_pushstring(L, n);
		lua_pushcclosure(L, l_module_command, 1);
		lua_setfield(L, -2, n);
	}
	lua_pushcfunction(L, l_load);
	lua_setfield(L, -2, "load");
	lua_pushcfunction(L, l_live);
	lua_setfield(L, -2, "vehicle");
	lua_pushstring(L, KS_VERSION);
	lua_setfield(L, -2, "version");
	/* kinestat.commands: name -> {usage, summary, help}, from the table */
	lua_createtable(L, 0, ks_ncommands);
	for (int i = 0; i < ks_ncommands; i++) {
		lua_createtable(L, 0, 3);
		lua_pushstring(L, ks_commands[i].usage);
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
	if (gL && running)
		lua_sethook(gL, stop_hook, LUA_MASKCALL | LUA_MASKRET | LUA_MASKCOUNT, 1);
}

static int msghandler(lua_State *L)
{
	const char *msg = lua_tostring(L, 1);
	if (!msg)
		msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
	luaL_traceback(L, L, msg, 1);
	return 1;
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

static char lasterr[512]; /* the last script error, for `run` */

static enum ks_status run_script_hook(struct session *s, int argc, char **argv, struct rec **out,
		struct ks_err *err)
{
	(void)s;
	if (lapi_run_file(argv[0], argc - 1, argv + 1))
		return ks_fail(err, KS_EINPUT, "run %s: %.*s", argv[0], (int)strcspn(lasterr, "\n"), lasterr);
	*out = rec_obj(NULL, NULL);
	rec_bool(*out, "ok", 1);
	rec_str(*out, "script", argv[0]);
	return KS_OK;
}

int lapi_init(struct session *s)
{
	lua_State *L = luaL_newstate();
	if (!L)
		return -1;
	live = s;
	s->run_script = run_script_hook;
	luaL_openlibs(L);
	luaL_newmetatable(L, VEHICLE_MT);
	luaL_setfuncs(L, vehicle_meta, 0);
	lua_pop(L, 1);
	luaL_newmetatable(L, RECORD_MT);
	lua_pushcfunction(L, l_record_gc);
	lua_setfield(L, -2, "__gc");
	lua_pop(L, 1);
	luaL_requiref(L, "kinestat", open_kinestat, 1);
	lua_pop(L, 1);
	gL = L;
	return 0;
}

void lapi_close(void)
{
	if (gL)
		lua_close(gL);
	gL = NULL;
}

int lapi_run_file(const char *path, int argc, char **argv)
{
	lua_State *L = gL;
	lua_createtable(L, argc, 1);
	lua_pushstring(L, path);
	lua_rawseti(L, -2, 0);
	for (int i = 0; i < argc; i++) {
		lua_pushstring(L, argv[i]);
		lua_rawseti(L, -2, i + 1);
	}
	lua_setglobal(L, "arg");
	if (luaL_loadfile(L, path) || docall(L, 0, 0)) {
		snprintf(lasterr, sizeof lasterr, "%s", lua_tostring(L, -1) ? lua_tostring(L, -1) : "error");
		fe_error_msg(lua_tostring(L, -1) ? lua_tostring(L, -1) : lasterr);
		lua_pop(L, 1);
		return 1;
	}
	return 0;
}

int lapi_run_line(const char *chunk)
{
	lua_State *L = gL;
	int st, n;
	const char *ret = lua_pushfstring(L, "return %s;", chunk);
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
			fe_error_msg(lua_tostring(L, -1));
			lua_pop(L, 1);
			return 1;
		}
	}
	n = lua_gettop(L) - 1;
	if (docall(L, 0, LUA_MULTRET)) {
		fe_error_msg(lua_tostring(L, -1));
		lua_pop(L, 1);
		return 1;
	}
	n = lua_gettop(L) - n;
	if (n > 0) {
		lua_getglobal(L, "print");
		lua_insert(L, -(n + 1));
		if (lua_pcall(L, n, 0, 0)) {
			fe_error_msg(lua_tostring(L, -1));
			lua_pop(L, 1);
		}
	}
	return 0;
}
