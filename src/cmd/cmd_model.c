/* cmd_model.c - the commands that read or change the live model: load,
 * save, show, set, select, spring, undo, redo. */
#include "commands.h"
#include "datadir.h"
#include "file_replace.h"
#include "lua_vehicle.h"
#include "assemble.h"
#include "model_edit.h"
#include "warnings.h"
#include "save_patch.h"
#include "sbuf.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static struct rec *changed(const char *what)
{
	struct rec *r = rec_obj(NULL, NULL);
	rec_label(rec_bool(r, "ok", 1), "ok");
	rec_label(rec_str(r, "changed", what), "changed");
	return r;
}

/* a change of the vehicle, and its record */
static enum ks_status commit(struct session *s, const struct vehicle *next, const char *what,
		struct rec **out, struct ks_err *err)
{
	enum ks_status st = session_commit(s, next, what, err);
	if (st)
		return st;
	*out = changed(what);
	return KS_OK;
}

enum ks_status cmd_load(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	char found[1024];
	/* a shipped vehicle by name, from any directory (datadir.h) */
	const char *file = ks_find_file(args_word(a, A_FILE, ""), KS_FIND_VEHICLE, found, sizeof found);
	struct vehicle v;
	char what[1100];
	enum ks_status st;
	if ((st = vfile_load(file, &v, err)))
		return st;
	snprintf(what, sizeof what, "%s %s", a->cmd->name, file);
	if ((st = commit(s, &v, what, out, err)))
		return st;
	rec_label(rec_str(*out, "vehicle", v.name), "vehicle");
	rec_label(rec_str(*out, "file", file), "file");
	session_vehicle_replaced(s, file, gram_command_name(a, KC_BASELINE), *out);
	snprintf(s->model.path, sizeof s->model.path, "%s", file);
	model_mark_saved(&s->model);
	rec_plausibility(*out, &s->model.veh, NULL);
	return KS_OK;
}

static int write_vehicle(FILE *f, void *v)
{
	return vfile_write(f, v);
}

static int write_text(FILE *f, void *text)
{
	fputs(text, f);
	return ferror(f) ? -1 : 0;
}

enum ks_status cmd_save(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const char *file = args_word(a, A_FILE, "");
	char *text = NULL, forcing[1100];
	int rewritten = 0, parts = 0;
	enum ks_status st;
	/* a file written by hand keeps its comments and layout (only the numbers
	 * that changed are rewritten, the parts added or taken away written in or
	 * taken out), or the save is refused; the message names the words that
	 * write it anew (forcing: "save FILE force") */
	snprintf(forcing, sizeof forcing, "%s %s %s", a->cmd->name, file, gram_opt_key(a->form, A_FORCE));
	if ((st = save_plan(file, &s->model.veh, args_has(a, A_FORCE), forcing, &text, &rewritten, &parts, err))) {
		ks_err_prefix(err, "%s", a->cmd->name);
		return st;
	}
	/* a new file renamed into place (a link's target; never a device) */
	st = text ? file_replace(file, 0, write_text, text, err) : file_replace(file, 0, write_vehicle, &s->model.veh, err);
	free(text);
	if (st) {
		ks_err_prefix(err, "%s", a->cmd->name);
		return st;
	}
	snprintf(s->model.path, sizeof s->model.path, "%s", file);
	model_mark_saved(&s->model);
	*out = rec_obj(NULL, NULL);
	rec_bool(*out, "ok", 1);
	rec_label(rec_str(*out, "saved", file), "saved to");
	if (text) {
		rec_label(rec_int(*out, "rewritten", rewritten), "numbers rewritten in place (comments kept)");
		rec_label(rec_int(*out, "parts", parts), "parts written in or taken out");
	}
	return KS_OK;
}

/* a corner's parts beyond its hardpoints, by the names set takes
 * (names.h: "rocker.rod1", "heave_spring.left", "ujoint.chassis"): the
 * rocker, the axle's heave spring (as the file gives it), the link that
 * carries the spring and its universal joint's axes */
static void hardpoint_parts(struct rec *o, const struct corner *c)
{
	if (c->rocker.on) {
		rec_str(o, "rocker.rod_on", rocker_members[c->rocker.rod_on]);
		for (int k = 0; k < 2; k++)
			rec_vec(o, ks_part_names[KS_PART_ROCKER_ROD1 + k], c->rocker.rod[k], 3, "mm");
		for (int k = 0; k < 2; k++)
			rec_vec(o, ks_part_names[KS_PART_ROCKER_AXIS1 + k], c->rocker.axis[k], 3, "mm");
		for (int k = 0; k < 2; k++)
			rec_vec(o, ks_part_names[KS_PART_ROCKER_SPRING1 + k], c->rocker.spring[k], 3, "mm");
	}
	if (c->heave.on) {
		rec_num(o, ks_part_names[KS_PART_HEAVE_RATE], c->heave.rate, "N/mm");
		rec_vec(o, ks_part_names[KS_PART_HEAVE_LEFT], c->heave.left, 3, "mm");
		rec_vec(o, ks_part_names[KS_PART_HEAVE_RIGHT], c->heave.right, 3, "mm");
	}
	if (c->spring_on == SPRING_ON_LINK) {
		const struct susp_layout *L = susp_layout(c->kind);
		if ((unsigned)c->ulink.chain < (unsigned)L->nchains)
			rec_str(o, "spring_link", L->pt[L->chain[c->ulink.chain].a]);
		rec_vec(o, ks_part_names[KS_PART_UJOINT_CHASSIS], c->ulink.chassis, 3, NULL);
		rec_vec(o, ks_part_names[KS_PART_UJOINT_LINK], c->ulink.link, 3, NULL);
	}
}

static void hardpoints(struct rec *parent, const struct vehicle *v, int i)
{
	const struct corner *c = &v->corner[i];
	const struct susp_layout *L = susp_layout(c->kind);
	struct rec *o = rec_obj(parent, ks_corner_names[i]);
	rec_str(o, "type", L->name);
	rec_num(o, "spring", c->ks, "N/mm");
	rec_bool(o, "spring_active", !c->spring_off);
	rec_str(o, "spring_on", susp_spring_mounts[c->spring_on]);
	rec_num(o, "tyre_radius", susp_tyre_radius(c), "mm");
	for (int k = 0; k < L->npts; k++)
		rec_vec(o, L->pt[k], c->pt[k], 3, "mm");
	hardpoint_parts(o, c);
}

/* each corner's points' descriptive aliases by their names (the dashboard's
 * second column): beside the hardpoints, which hold only points, and left
 * out of the table */
static void hardpoint_aliases(struct rec *parent, const struct vehicle *v)
{
	struct rec *al = rec_table(rec_obj(parent, "aliases"), REC_T_HIDE);
	for (int i = 0; i < KS_NCORNERS; i++) {
		const struct susp_layout *L = susp_layout(v->corner[i].kind);
		struct rec *o = rec_obj(al, ks_corner_names[i]);
		for (int k = 0; k < L->npts; k++)
			rec_str(o, L->pt[k], L->alias[k]);
	}
}

/* The load setup: brake bias, drive (and its front share), brakes per
 * axle, gravity; a field the vehicle file leaves out says "(default)" in
 * the table (in its unit's place) and is listed in defaults (its key, for
 * the JSON and Lua).  A drive, brakes or gravity the file gives as its
 * default is the default: the vehicle is the same. */
struct setup {
	const char *dflt[KS_NAXLES + 4];
	int n;
};

static void setup_field(struct setup *u, struct rec *node, const char *label, int dflt, const char *key)
{
	rec_label(node, label);
	if (!dflt)
		return;
	node->unit = "(default)";
	if (u->n < (int)(sizeof u->dflt / sizeof u->dflt[0]))
		u->dflt[u->n++] = key;
}

static void load_setup(struct rec *r, const struct vehicle *v)
{
	static const char *const brake_keys[KS_NAXLES] = { "brakes.front", "brakes.rear" };
	const struct driveline *d = &v->drive;
	struct setup u = { { 0 }, 0 };
	struct rec *b, *list;
	setup_field(&u, rec_num(r, "brake_bias", veh_brake_bias(v), NULL), "bias: braking, front share", !d->has_bias,
		"brake_bias");
	setup_field(&u, rec_str(r, "drive", ks_drive_names[d->drive]), "drive", d->drive == KS_DRIVE_REAR, "drive");
	setup_field(&u, rec_num(r, "drive_front", veh_drive_front(v), NULL), "drive, front share",
		d->drive == KS_DRIVE_ALL && !d->has_drive_front, "drive_front");
	b = rec_label(rec_obj(r, "brakes"), "brakes");
	for (int a = 0; a < KS_NAXLES; a++)
		setup_field(&u, rec_str(b, ks_axle_names[a], ks_brakes_names[d->brakes[a]]), ks_axle_names[a],
			d->brakes[a] == KS_BRAKES_OUTBOARD, brake_keys[a]);
	setup_field(&u, rec_bool(r, "gravity", d->gravity), "gravity (weight, preload)", !d->gravity, "gravity");
	list = rec_table(rec_arr(r, "defaults"), REC_T_HIDE);
	for (int k = 0; k < u.n; k++)
		rec_str(list, NULL, u.dflt[k]);
}

enum ks_status cmd_show(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const struct vehicle *v = &s->model.veh;
	int what = args_index(a, A_TOPIC, SHOW_VEHICLE);
	struct rec *r;
	if (what == SHOW_HARDPOINTS) {
		r = rec_obj(NULL, NULL);
		struct rec *h = rec_obj(r, "hardpoints");
		for (int i = 0; i < KS_NCORNERS; i++)
			hardpoints(h, v, i);
		hardpoint_aliases(r, v);
	} else if (what == SHOW_CORNERS) {
		struct vehicle_config cfg;
		struct vehicle_kin k;
		enum ks_status st;
		if ((st = veh_config_rest(v, &cfg, err)) || (st = veh_kinematics(v, &cfg, &k, err)))
			return st;
		r = rec_obj(NULL, NULL);
		rec_corners(r, v, &k);
		rec_plausibility(r, v, &k);
	} else if (what == SHOW_VEHICLE) {
		r = rec_obj(NULL, NULL);
		rec_label(rec_str(r, "name", v->name), "vehicle");
		rec_label(rec_str(r, "file", s->model.path), "file");
		rec_label(rec_num(r, "mass", v->mass, "kg"), "mass");
		rec_label(rec_vec(r, "cg", v->cg, 3, "mm"), "CG");
		{
			struct rec *sp = rec_label(rec_obj(r, "springs"), "strut springs");
			for (int i = 0; i < KS_NCORNERS; i++) {
				struct rec *o = rec_obj(sp, ks_corner_names[i]);
				rec_str(o, "type", susp_layout(v->corner[i].kind)->name);
				rec_num(o, "rate", v->corner[i].ks, "N/mm");
				rec_bool(o, "on", !v->corner[i].spring_off);
			}
		}
		load_setup(r, v);
		rec_label(rec_int(r, "undo", s->model.nundo), "changes to undo");
		rec_label(rec_int(r, "redo", s->model.nredo), "changes to redo");
		rec_label(rec_bool(r, "modified", model_modified(&s->model)), "differs from its file");
		rec_plausibility(r, v, NULL);
	} else {
		enum ks_status st;
		if ((st = need_cornering(s, a, ks_show_topics[what], err)))
			return st;
		r = rec_cornering(v, s->cornering);
		if (what == SHOW_ITERATIONS) { /* the iterations alone, as a table (not corner's whole record) */
			struct rec *h = rec_obj(NULL, NULL);
			rec_label(rec_num(h, "ay", s->cornering->ay, "m/s^2"), "lateral acceleration AY");
			rec_label(rec_str(h, "model", corn_model_names[s->cornering->model]), "load model");
			rec_table(rec_clone(rec_get(r, "history"), h), 0);
			rec_free(r);
			r = h;
		}
	}
	*out = r;
	return KS_OK;
}

/* "dx=, dy=, dz=": the keys of set's offsets, for its messages */
static const char *offset_keys(const struct cmd_args *a, char *buf, size_t n)
{
	snprintf(buf, n, "%s=, %s=, %s=", gram_opt_key(a->form, A_DX), gram_opt_key(a->form, A_DY),
		gram_opt_key(a->form, A_DZ));
	return buf;
}

/* set TARGET.PART RATE | X Y Z: the rate of a tyre, a bushing or an
 * anti-roll bar, or a point of a bar end (the grammar hands a rate in A_X) */
static enum ks_status set_part(struct session *s, const struct cmd_args *a, const struct garg *p,
		struct rec **out, struct ks_err *err)
{
	double xyz[3] = { args_num(a, A_X, 0), args_num(a, A_Y, 0), args_num(a, A_Z, 0) };
	int rate = ks_part_values(p->part) == 1;
	char what[256], keys[64];
	struct vehicle next;
	enum ks_status st;
	if (args_has(a, A_DX) || args_has(a, A_DY) || args_has(a, A_DZ))
		return ks_fail(err, KS_EINPUT, "%s %s: %s move a hardpoint; give %s", a->cmd->name, p->word,
			offset_keys(a, keys, sizeof keys), rate ? "the RATE" : "X Y Z");
	if (!args_has(a, A_X))
		return ks_fail(err, KS_EINPUT, "%s %s: X Y Z (where to) is missing", a->cmd->name, p->word);
	st = rate ? model_set_rate(&s->model.veh, p->index, p->point, xyz[0], &next, err) :
		model_set_part_point(&s->model.veh, p->index, p->point, xyz, &next, err);
	if (st) { /* (the model's message names the part, and the corner where it matters) */
		ks_err_prefix(err, "%s %s", a->cmd->name, ks_target_names[p->index]);
		return st;
	}
	if (rate)
		snprintf(what, sizeof what, "%s %s %.10g", a->cmd->name, p->word, xyz[0]);
	else
		snprintf(what, sizeof what, "%s %s %.10g %.10g %.10g", a->cmd->name, p->word, xyz[0], xyz[1], xyz[2]);
	return commit(s, &next, what, out, err);
}

/* set POINT dx= dy= dz=: the point of the target's (first)
 * corner moved by the offsets; 0 if no offset is given */
static int relative_move(const struct session *s, const struct cmd_args *a, const struct garg *p, double xyz[3],
		char *desc, size_t n)
{
	static const int ids[3] = { A_DX, A_DY, A_DZ };
	const double *now = s->model.veh.corner[ks_target_corner(p->index)].pt[p->pt];
	int any = 0;
	size_t len = 0;
	desc[0] = 0;
	for (int j = 0; j < 3; j++) {
		const struct garg *d = args_get(a, ids[j]);
		xyz[j] = d ? num_decimal_sum(now[j], d->num) : now[j]; /* (205.1 dz=+0.2 is 205.3) */
		if (d) {
			len += (size_t)snprintf(desc + len, len < n ? n - len : 0, " %s=%s", gram_opt_key(a->form, ids[j]),
				d->word);
			any = 1;
		}
	}
	return any;
}

enum ks_status cmd_set(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const struct garg *p = args_get(a, A_POINT);
	double xyz[3] = { args_num(a, A_X, 0), args_num(a, A_Y, 0), args_num(a, A_Z, 0) };
	char what[256], rel[96], keys[64];
	struct vehicle next;
	enum ks_status st;
	int parts = args_index(a, A_KEEP, KEEP_POINTS) == KEEP_PARTS;
	if (p->part >= 0 && args_has(a, A_KEEP))
		return ks_fail(err, KS_EINPUT, "%s %s: %s= is for a hardpoint, not a rate", a->cmd->name, p->word,
			gram_opt_key(a->form, A_KEEP));
	if (p->part >= 0)
		return set_part(s, a, p, out, err);
	double moved[3];
	int relative = p->pt >= 0 && relative_move(s, a, p, moved, rel, sizeof rel);
	if (relative && args_has(a, A_X))
		return ks_fail(err, KS_EINPUT, "%s %s: give X Y Z or %s, not both", a->cmd->name, p->word,
			offset_keys(a, keys, sizeof keys));
	if (!relative && !args_has(a, A_X))
		return ks_fail(err, KS_EINPUT, "%s %s: X Y Z (where to) or %s (how far) is missing", a->cmd->name,
			p->word, offset_keys(a, keys, sizeof keys));
	if (relative)
		memcpy(xyz, moved, sizeof xyz);
	/* keep=parts: a body mount moved, the corner reassembled from its parts (assemble.h) */
	if ((st = (parts ? asm_set_mount : model_set_point)(&s->model.veh, p->index, p->point, xyz, &next, err))) {
		ks_err_prefix(err, "%s %s", a->cmd->name, p->word);
		return st;
	}
	if (relative)
		snprintf(what, sizeof what, "%s %s%s (to %.10g %.10g %.10g)%s", a->cmd->name, p->word, rel, xyz[0], xyz[1],
			xyz[2], parts ? " keep=parts" : "");
	else
		snprintf(what, sizeof what, "%s %s %.10g %.10g %.10g%s", a->cmd->name, p->word, xyz[0], xyz[1], xyz[2],
			parts ? " keep=parts" : "");
	if ((st = commit(s, &next, what, out, err)))
		return st;
	rec_plausibility(*out, &s->model.veh, NULL);
	return KS_OK;
}

enum ks_status cmd_select(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	(void)err;
	s->selected = args_index(a, A_TARGET, 0);
	s->selection_made = 1;
	*out = rec_obj(NULL, NULL);
	rec_bool(*out, "ok", 1);
	rec_label(rec_str(*out, "selected", ks_target_names[s->selected]), "selected");
	return KS_OK;
}

enum ks_status cmd_zoom(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	(void)err;
	s->output_full = args_has(a, A_ZOOM) ? args_index(a, A_ZOOM, SWITCH_OFF) == SWITCH_ON : !s->output_full;
	*out = rec_obj(NULL, NULL);
	rec_bool(*out, "ok", 1);
	rec_label(rec_str(*out, "output", s->output_full ? "the whole screen" : "under the panels"), "output panel");
	return KS_OK;
}

enum ks_status cmd_spring(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const struct garg *t = args_get(a, A_TARGET), *set = args_get(a, A_RATE);
	struct vehicle next = s->model.veh;
	int cs[2], n = ks_target_corners(t->index, cs);
	char what[128];
	for (int k = 0; k < n; k++) {
		struct corner *c = &next.corner[cs[k]];
		if (set->index == SPRING_OFF)
			c->spring_off = 1;
		else if (set->index == SPRING_ON)
			c->spring_off = 0;
		else {
			c->ks = set->num;
			c->spring_off = 0;
		}
	}
	snprintf(what, sizeof what, "%s %s %s", a->cmd->name, t->word, set->word);
	return commit(s, &next, what, out, err);
}

static enum ks_status undo_redo(struct session *s, const char *cmd, int redo, struct rec **out, struct ks_err *err)
{
	char what[128];
	if ((redo ? model_redo : model_undo)(&s->model, what, sizeof what))
		return ks_fail(err, KS_EINPUT, "%s: nothing to %s", cmd, cmd);
	session_model_changed(s);
	*out = rec_obj(NULL, NULL);
	rec_bool(*out, "ok", 1);
	rec_label(rec_str(*out, redo ? "redone" : "undone", what), redo ? "redone" : "undone");
	session_baseline_undone(s, *out);
	return KS_OK;
}

enum ks_status cmd_undo(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	return undo_redo(s, a->cmd->name, 0, out, err);
}

enum ks_status cmd_redo(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	return undo_redo(s, a->cmd->name, 1, out, err);
}
