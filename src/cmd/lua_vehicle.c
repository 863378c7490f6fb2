/* lua_vehicle.c - vehicle files: a sandboxed Lua loader and the writer. */
#include "lua_vehicle.h"
#include "lua_sandbox.h"
#include "grammar.h"
#include "lua_scan.h"
#include "sbuf.h"
#include "session.h"
#include "antiroll.h"
#include "clock.h"
#include "compliance.h"
#include "rocker.h"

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

static void push_list(lua_State *L, const char *const *names, int n, const char *field)
{
	lua_newtable(L);
	for (int i = 0; i < n; i++) {
		lua_pushstring(L, names[i]);
		lua_rawseti(L, -2, i + 1);
	}
	lua_setfield(L, -2, field);
}

/* the load setup's words: { drive = {"rear", ...}, brakes = {"outboard",
 * ...}, axles = {"front", "rear"}, all = "all" }, each list led by the
 * default (the zero of its enum) */
static void push_load_words(lua_State *L)
{
	lua_newtable(L);
	push_list(L, ks_drive_names, KS_NDRIVES, "drive");
	push_list(L, ks_brakes_names, KS_NBRAKES, "brakes");
	push_list(L, ks_axle_names, KS_NAXLES, "axles");
	lua_pushstring(L, ks_drive_names[KS_DRIVE_ALL]);
	lua_setfield(L, -2, "all");
}

/* 1 if the layout has an SS rod (a spring may sit on it: ulink.h) */
static int layout_has_rod(const struct susp_layout *lay)
{
	for (int k = 0; k < lay->nchains; k++)
		if (lay->chain[k].kind == CHAIN_ROD)
			return 1;
	return 0;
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
		lua_newtable(L); /* where its strut may sit, and its anti-roll bar's drop link */
		for (int m = 0; m < SPRING_NMOUNTS; m++)
			if ((m != SPRING_ON_LOWER_ARM || (lay->lower_arm >= 0 && lay->strut_chain < 0)) &&
			    (m != SPRING_ON_LINK || (layout_has_rod(lay) && lay->strut_chain < 0))) {
				lua_pushstring(L, susp_spring_mounts[m]);
				lua_rawseti(L, -2, (lua_Integer)lua_rawlen(L, -2) + 1);
			}
		lua_pushvalue(L, -1);
		lua_setfield(L, -3, "mounts");
		lua_setfield(L, -2, "bar_mounts");
		lua_newtable(L); /* the rods a spring may sit on, by their carrier points */
		for (int ch = 0; ch < lay->nchains; ch++)
			if (lay->chain[ch].kind == CHAIN_ROD) {
				lua_pushstring(L, lay->pt[lay->chain[ch].a]);
				lua_rawseti(L, -2, (lua_Integer)lua_rawlen(L, -2) + 1);
			}
		lua_setfield(L, -2, "rods");
		lua_newtable(L); /* the members a rocker's rod may sit on */
		for (int m = 0; m < ROCKER_NMEMBERS; m++) {
			if (susp_rocker_chain((enum susp_kind)k, (enum rocker_member)m) != -2) {
				lua_pushstring(L, rocker_members[m]);
				lua_rawseti(L, -2, (lua_Integer)lua_rawlen(L, -2) + 1);
			}
		}
		lua_setfield(L, -2, "rocker_on");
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

/* ---- reading the checked table ---------------------------------------- */

static void read_vec(lua_State *L, int idx, const char *field, double out[3]);

/* the spring's link and its universal joint (spring_on = link): the rod
 * chain whose carrier point spring_link names (-1: none, which the core
 * refuses naming the type's rods) */
static void read_ulink(lua_State *L, int idx, struct corner *c)
{
	const struct susp_layout *lay = susp_layout(c->kind);
	const char *name;
	memset(&c->ulink, 0, sizeof c->ulink);
	if (c->spring_on != SPRING_ON_LINK)
		return;
	c->ulink.chain = -1;
	lua_getfield(L, idx, "spring_link");
	name = lua_tostring(L, -1);
	for (int k = 0; name && k < lay->nchains; k++)
		if (lay->chain[k].kind == CHAIN_ROD && !strcmp(lay->pt[lay->chain[k].a], name))
			c->ulink.chain = k;
	lua_pop(L, 1);
	if (lua_getfield(L, idx, "ujoint") == LUA_TTABLE) {
		int t = lua_gettop(L);
		read_vec(L, t, "chassis", c->ulink.chassis);
		read_vec(L, t, "link", c->ulink.link);
	}
	lua_pop(L, 1);
}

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

/* the index in names[n] of the word the field holds; 0 (the default) when
 * it holds none of them or is not given */
static int read_word(lua_State *L, int idx, const char *field, const char *const *names, int n)
{
	int k = 0;
	lua_getfield(L, idx, field);
	for (int i = 0; i < n; i++)
		if (lua_type(L, -1) == LUA_TSTRING && !strcmp(lua_tostring(L, -1), names[i]))
			k = i;
	lua_pop(L, 1);
	return k;
}

static enum spring_mount read_mount(lua_State *L, int idx, const char *field)
{
	return (enum spring_mount)read_word(L, idx, field, susp_spring_mounts, SPRING_NMOUNTS);
}

/* a front share the file gives (lua/vehicle.lua has checked 0 .. 1); a
 * -0 is 0, which save writes as it reads back */
static int read_share(lua_State *L, int idx, const char *field, double *out)
{
	int given = lua_getfield(L, idx, field) == LUA_TNUMBER;
	double x = lua_tonumber(L, -1);
	lua_pop(L, 1);
	*out = given && x != 0 ? x : 0.0;
	return given;
}

/* the load setup: what the file leaves out stays zero, the default */
static void read_driveline(lua_State *L, int idx, struct driveline *d)
{
	memset(d, 0, sizeof *d);
	d->has_bias = read_share(L, idx, "brake_bias", &d->brake_bias);
	d->drive = (enum ks_drive)read_word(L, idx, "drive", ks_drive_names, KS_NDRIVES);
	d->has_drive_front = read_share(L, idx, "drive_front", &d->drive_front);
	if (lua_getfield(L, idx, "brakes") == LUA_TTABLE)
		for (int a = 0; a < KS_NAXLES; a++)
			d->brakes[a] = (enum ks_brakes)read_word(L, lua_gettop(L), ks_axle_names[a], ks_brakes_names,
				KS_NBRAKES);
	lua_pop(L, 1);
	lua_getfield(L, idx, "gravity");
	d->gravity = lua_toboolean(L, -1);
	lua_pop(L, 1);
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
		lua_getfield(L, b, "link_on");
		c->bar.link_rocker = lua_type(L, -1) == LUA_TSTRING && !strcmp(lua_tostring(L, -1), "rocker");
		lua_pop(L, 1);
	}
	lua_settop(L, top);
	memset(&c->heave, 0, sizeof c->heave);
	if (lua_getfield(L, idx, "heave_spring") == LUA_TTABLE) {
		int h = lua_gettop(L);
		c->heave.on = 1;
		c->heave.rate = read_number(L, h, "rate");
		read_vec(L, h, "left", c->heave.left);
		read_vec(L, h, "right", c->heave.right);
	}
	lua_settop(L, top);
	return KS_OK;
}

/* the rocker the file gives (lua/vehicle.lua has checked its shape; its
 * values are the core's to check: susp_validate) */
static void read_rocker(lua_State *L, int idx, struct susp_rocker *r)
{
	static const char *const pair[3] = { "rod", "axis", "spring" };
	double (*dst[3])[3] = { r->rod, r->axis, r->spring };
	int top = lua_gettop(L);
	memset(r, 0, sizeof *r);
	if (lua_getfield(L, idx, "rocker") != LUA_TTABLE) {
		lua_settop(L, top);
		return;
	}
	r->on = 1;
	r->rod_on = (enum rocker_member)read_word(L, top + 1, "rod_on", rocker_members, ROCKER_NMEMBERS);
	for (int k = 0; k < 3; k++) {
		lua_getfield(L, top + 1, pair[k]);
		for (int j = 0; j < 2; j++) {
			lua_rawgeti(L, -1, j + 1);
			for (int i = 0; i < 3; i++) {
				lua_rawgeti(L, -1, i + 1);
				dst[k][j][i] = lua_tonumber(L, -1);
				lua_pop(L, 1);
			}
			lua_pop(L, 1);
		}
		lua_pop(L, 1);
	}
	lua_settop(L, top);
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
	c->ks = read_number(L, idx, "spring");
	lua_getfield(L, idx, "spring_off");
	c->spring_off = lua_toboolean(L, -1);
	lua_pop(L, 1);
	c->tyre_radius = read_number(L, idx, "tyre_radius");
	c->rack = read_number(L, idx, "rack");
	c->spring_on = read_mount(L, idx, "spring_on");
	read_rocker(L, idx, &c->rocker);
	read_ulink(L, idx, c);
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
	v->mass = read_number(L, t, "mass");
	read_vec(L, t, "cg", v->cg);
	v->tyre_radius = read_number(L, t, "tyre_radius");
	read_driveline(L, t, &v->drive);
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

/* The field a message "SRC:LINE: CONTEXT: FIELD: ..." is about, into
 * buf ("N6", "strut_box.N1", "antiroll_bar.rate"; "" for none): the
 * vocabulary's and the core's messages name the corner (or "vehicle"),
 * then the field, or say "unknown hardpoint 'NAME'" of one. */
/* past "unknown hardpoint '" (field, joint) at s: the name's start, or NULL */
static const char *after_unknown(const char *s)
{
	static const char *const unknown[] = { "unknown hardpoint '", "unknown field '", "unknown joint '",
		"unknown axle '" };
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

/* The line of the field (a path as lua_field_line takes it) in the file's
 * one vehicle{} table: `return vehicle { ... }` is a tail call, of which Lua
 * knows no line.  0 when no table opened by `vehicle {` (or `vehicle({`) at
 * the start of its line holds the field, or more than one does, or the
 * file makes more than a few (each is scanned: a file of a million would
 * take a million scans of the text). */
#define VEHICLE_TABLES_SCANNED 16
static int vehicle_field_line(const struct lua_text *t, const char *field)
{
	size_t i = 0, at, end, counted = 0;
	int kind, after = 0, line = 1, found = 0, hits = 0, seen = 0;
	while ((kind = lua_token(t, &i, &at, &end))) {
		if (kind == '{' && after && ++seen > VEHICLE_TABLES_SCANNED)
			return 0;
		if (kind == '{' && after) {
			size_t ls = at, j, a2, e2;
			int l, k;
			for (; counted < at; counted++)
				line += t->t[counted] == '\n';
			while (ls > 0 && t->t[ls - 1] != '\n')
				ls--;
			j = ls;
			while ((k = lua_token(t, &j, &a2, &e2)) && k != '{' && a2 < at)
				;
			if (k == '{' && a2 == at && (l = lua_field_line(t, line, field)) > 0) {
				found = l;
				hits++;
			}
		}
		after = kind == 'i' ? end - at == 7 && !memcmp(t->t + at, "vehicle", 7) : kind == '(' && after;
	}
	return hits == 1 ? found : 0;
}

/* A message on a field of a table names the table's constructor line (the
 * line Lua knows, of the call); the field's own line, found in the text,
 * is the one to fix: the message is given that line.  A hardpoint the file
 * writes by its alias is found by it too.  A message of vehicle{} without
 * a line (its call a tail call) gets the line of the field, when the file
 * has one vehicle{} table that holds it. */
static void point_at_field(const char *path, const char *text, size_t len, struct ks_err *err)
{
	static const char top[] = " vehicle: ";
	char *m = err->msg, *p, *end, field[96], *own = NULL;
	long line;
	const char *rest;
	size_t ctx;
	int at;
	/* SRC:LINE: CONTEXT: REST, or SRC: vehicle: REST */
	if (!(p = sandbox_past_source(m, path)))
		return;
	line = strtol(p, &end, 10);
	if (end == p && !strncmp(p, top, sizeof top - 1)) {
		line = 0;
		end = p - 1; /* (": vehicle: REST", the line to go before it) */
		ctx = strlen("vehicle");
	} else if (end == p || line < 1 || line > INT_MAX || strncmp(end, ": ", 2) || !(ctx = known_context(end + 2)))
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
		at = line ? lua_field_line(&t, (int)line, field) : vehicle_field_line(&t, field);
		/* a hardpoint by its alias (the corner's kind is not known here:
		 * each kind's alias of the name, in the corner's own table) */
		for (int k = 0; line && !at && !strchr(field, '.') && k < susp_nkinds(); k++) {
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
	struct sandbox_budget b = { 0 };
	lua_State *L = sandbox_new(&b, 1);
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
	push_load_words(L);
	if (lua_pcall(L, 5, 2, 0)) {
		st = ks_fail(err, KS_EINPUT, "vocabulary: %s", lua_tostring(L, -1));
		goto done;
	}
	lua_setfield(L, LUA_REGISTRYINDEX, "kinestat.fetch"); /* the checked vehicle of a token */
	vocab = lua_gettop(L);
	lua_pushstring(L, path);
	lua_setfield(L, LUA_REGISTRYINDEX, "kinestat.path");
	if ((st = sandbox_run(L, &b, path, text, len, vocab, "vehicle file", err)))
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
	sandbox_close(L);
	if (st)
		point_at_field(path, text, len, err);
	return st;
}

enum ks_status vfile_load(const char *path, struct vehicle *out, struct ks_err *err)
{
	size_t len;
	char *text = sandbox_file_text(path, SANDBOX_FILE_MAX, "vehicle file", &len, err);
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
		if (c->bar.link_rocker)
			fprintf(f, " link_on = \"rocker\",");
		else if (c->bar.link_on != SPRING_ON_CARRIER)
			fprintf(f, " link_on = \"%s\",", susp_spring_mounts[c->bar.link_on]);
		fprintf(f, "\n    },\n");
	}
	if (c->heave.on) {
		fprintf(f, "    heave_spring = { rate = %s, left = ", num_shortest(b, c->heave.rate));
		write_vec(f, c->heave.left, 3);
		fprintf(f, ", right = ");
		write_vec(f, c->heave.right, 3);
		fprintf(f, " },\n");
	}
}

static void write_corner(FILE *f, const char *key, const struct corner *c, const struct strut_box *box)
{
	char b[32];
	const struct susp_layout *L = susp_layout(c->kind);
	fprintf(f, "  %s = %s {\n    spring = %s,%s\n", key, L->name, num_shortest(b, c->ks), c->spring_off ? " spring_off = true," : "");
	if (c->spring_on != SPRING_ON_CARRIER)
		fprintf(f, "    spring_on = \"%s\",\n", susp_spring_mounts[c->spring_on]);
	if (c->spring_on == SPRING_ON_LINK && (unsigned)c->ulink.chain < (unsigned)L->nchains) {
		fprintf(f, "    spring_link = \"%s\", -- N1 is a point of this link\n", L->pt[L->chain[c->ulink.chain].a]);
		fprintf(f, "    ujoint = { chassis = ");
		write_vec(f, c->ulink.chassis, 3);
		fprintf(f, ", link = ");
		write_vec(f, c->ulink.link, 3);
		fprintf(f, " },\n");
	}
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
	if (c->rocker.on) {
		static const char *const pair[3] = { "rod", "axis", "spring" };
		const double (*pts[3])[3] = { c->rocker.rod, c->rocker.axis, c->rocker.spring };
		fprintf(f, "    rocker = {\n      rod_on = \"%s\",\n", rocker_members[c->rocker.rod_on]);
		for (int k = 0; k < 3; k++) {
			fprintf(f, "      %s = {", pair[k]);
			write_vec(f, pts[k][0], 3);
			fprintf(f, ", ");
			write_vec(f, pts[k][1], 3);
			fprintf(f, "},\n");
		}
		fprintf(f, "    },\n");
	}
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

int vfile_write_corner(FILE *f, const char *key, const struct corner *c)
{
	write_corner(f, key, c, NULL);
	return ferror(f) ? -1 : 0;
}

/* the load setup, each field only as the vehicle gives it (the defaults are
 * zeroes and written as nothing, so that the file reads back to the same bits) */
static void write_driveline(FILE *f, const struct driveline *d)
{
	char b[32];
	int inboard = 0;
	if (d->has_bias)
		fprintf(f, "  brake_bias = %s, -- front share of the braking force\n", num_shortest(b, d->brake_bias));
	if (d->drive != KS_DRIVE_REAR)
		fprintf(f, "  drive = \"%s\",\n", ks_drive_names[d->drive]);
	if (d->drive == KS_DRIVE_ALL && d->has_drive_front)
		fprintf(f, "  drive_front = %s, -- front share of the traction force\n", num_shortest(b, d->drive_front));
	for (int a = 0; a < KS_NAXLES; a++)
		if (d->brakes[a] != KS_BRAKES_OUTBOARD)
			fprintf(f, "%s %s = \"%s\"", inboard++ ? "," : "  brakes = {", ks_axle_names[a],
				ks_brakes_names[d->brakes[a]]);
	if (inboard)
		fprintf(f, " },\n");
	if (d->gravity)
		fprintf(f, "  gravity = true,\n");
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
	write_driveline(f, &v->drive);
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
