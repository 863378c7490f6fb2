/* cmd_model.c - the commands that read or change the live model: load,
 * save, show, set, select, spring, undo, redo. */
#include "commands.h"
#include "file_replace.h"
#include "lua_vehicle.h"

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

/* a change of the vehicle invalidates the last cornering result */
static enum ks_status commit(struct session *s, const struct vehicle *next, const char *what,
		struct rec **out, struct ks_err *err)
{
	enum ks_status st = model_commit(&s->model, next, what, err);
	if (st)
		return st;
	free(s->corner);
	s->corner = NULL;
	*out = changed(what);
	return KS_OK;
}

enum ks_status cmd_load(struct session *s, int argc, char **argv, struct rec **out, struct ks_err *err)
{
	struct vehicle v;
	char what[1100];
	enum ks_status st;
	if (argc != 2)
		return ks_fail(err, KS_EINPUT, "usage: load FILE");
	if ((st = vfile_load(argv[1], &v, err)))
		return st;
	snprintf(what, sizeof what, "load %s", argv[1]);
	if ((st = commit(s, &v, what, out, err)))
		return st;
	snprintf(s->model.path, sizeof s->model.path, "%s", argv[1]);
	rec_label(rec_str(*out, "vehicle", v.name), "vehicle");
	rec_label(rec_str(*out, "file", argv[1]), "file");
	return KS_OK;
}

static int write_vehicle(FILE *f, void *v)
{
	return vfile_write(f, v);
}

enum ks_status cmd_save(struct session *s, int argc, char **argv, struct rec **out, struct ks_err *err)
{
	enum ks_status st;
	if (argc != 2)
		return ks_fail(err, KS_EINPUT, "usage: save FILE");
	/* a new file renamed into place (a link's target; never a device) */
	if ((st = file_replace(argv[1], 0, write_vehicle, &s->model.veh, err))) {
		ks_err_prefix(err, "save");
		return st;
	}
	snprintf(s->model.path, sizeof s->model.path, "%s", argv[1]);
	*out = rec_obj(NULL, NULL);
	rec_bool(*out, "ok", 1);
	rec_label(rec_str(*out, "saved", argv[1]), "saved to");
	return KS_OK;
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
}

enum ks_status cmd_show(struct session *s, int argc, char **argv, struct rec **out, struct ks_err *err)
{
	const struct vehicle *v = &s->model.veh;
	const char *what = argc > 1 ? argv[1] : "vehicle";
	struct rec *r;
	if (argc > 2)
		return ks_fail(err, KS_EINPUT, "usage: show [hardpoints|corners|vehicle|result]");
	if (!strcmp(what, "hardpoints")) {
		r = rec_obj(NULL, NULL);
		struct rec *h = rec_obj(r, "hardpoints");
		for (int i = 0; i < KS_NCORNERS; i++)
			hardpoints(h, v, i);
	} else if (!strcmp(what, "corners")) {
		struct vehicle_config cfg;
		struct vehicle_kin k;
		enum ks_status st;
		veh_config_design(&cfg);
		if ((st = veh_kinematics(v, &cfg, &k, err)))
			return st;
		r = rec_obj(NULL, NULL);
		rec_corners(r, v, &k);
	} else if (!strcmp(what, "vehicle")) {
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
		rec_label(rec_int(r, "undo", s->model.nundo), "changes to undo");
		rec_label(rec_int(r, "redo", s->model.nredo), "changes to redo");
	} else if (!strcmp(what, "result")) {
		if (!s->corner)
			return ks_fail(err, KS_EINPUT, "show result: no cornering result yet (run corner AY first)");
		r = rec_cornering(v, s->corner);
	} else {
		return ks_fail(err, KS_EINPUT, "show: unknown '%s' (hardpoints, corners, vehicle, result)", what);
	}
	*out = r;
	return KS_OK;
}

enum ks_status cmd_set(struct session *s, int argc, char **argv, struct rec **out, struct ks_err *err)
{
	static const char usage[] = "usage: set AXLE_OR_CORNER.POINT X Y Z (e.g. set front.N3 1401.5 420 700)";
	char target[64], what[256];
	const char *dot;
	double xyz[3];
	struct vehicle next;
	enum ks_status st;
	if (argc != 5 || !(dot = strchr(argv[1], '.')) || dot == argv[1] || (size_t)(dot - argv[1]) >= sizeof target)
		return ks_fail(err, KS_EINPUT, "%s", usage);
	memcpy(target, argv[1], (size_t)(dot - argv[1]));
	target[dot - argv[1]] = 0;
	for (int j = 0; j < 3; j++)
		if ((st = arg_number("set", j == 0 ? "X (mm)" : j == 1 ? "Y (mm)" : "Z (mm)", argv[2 + j], &xyz[j], err)))
			return st;
	if ((st = model_set_point(&s->model.veh, target, dot + 1, xyz, &next, err)))
		return st;
	snprintf(what, sizeof what, "set %s %.10g %.10g %.10g", argv[1], xyz[0], xyz[1], xyz[2]);
	return commit(s, &next, what, out, err);
}

enum ks_status cmd_select(struct session *s, int argc, char **argv, struct rec **out, struct ks_err *err)
{
	int cs[2], n;
	if (argc != 2 || !(n = model_target(argv[1], cs)))
		return ks_fail(err, KS_EINPUT, "usage: select front|rear|FL|FR|RL|RR");
	s->selected = n == 2 ? cs[0] / 2 : KS_NAXLES + cs[0];
	*out = rec_obj(NULL, NULL);
	rec_bool(*out, "ok", 1);
	rec_label(rec_str(*out, "selected", argv[1]), "selected");
	return KS_OK;
}

enum ks_status cmd_spring(struct session *s, int argc, char **argv, struct rec **out, struct ks_err *err)
{
	static const char usage[] = "usage: spring FL|FR|RL|RR|front|rear off|on|RATE (RATE in N/mm)";
	struct vehicle next = s->model.veh;
	int cs[2], n;
	char what[128];
	if (argc != 3 || !(n = model_target(argv[1], cs)))
		return ks_fail(err, KS_EINPUT, "%s", usage);
	for (int k = 0; k < n; k++) {
		struct corner *c = &next.corner[cs[k]];
		if (!strcmp(argv[2], "off"))
			c->spring_off = 1;
		else if (!strcmp(argv[2], "on"))
			c->spring_off = 0;
		else {
			double rate;
			enum ks_status st = arg_number("spring", "RATE (N/mm), on or off", argv[2], &rate, err);
			if (st)
				return st;
			if (rate < 0)
				return ks_fail(err, KS_EINPUT, "spring: the rate must be >= 0 N/mm");
			c->ks = rate;
			c->spring_off = 0;
		}
	}
	snprintf(what, sizeof what, "spring %s %s", argv[1], argv[2]);
	return commit(s, &next, what, out, err);
}

static enum ks_status undo_redo(struct session *s, int argc, int redo, struct rec **out, struct ks_err *err)
{
	char what[128];
	if (argc != 1)
		return ks_fail(err, KS_EINPUT, "usage: %s", redo ? "redo" : "undo");
	if ((redo ? model_redo : model_undo)(&s->model, what, sizeof what))
		return ks_fail(err, KS_EINPUT, "%s: nothing to %s", redo ? "redo" : "undo", redo ? "redo" : "undo");
	free(s->corner);
	s->corner = NULL;
	*out = rec_obj(NULL, NULL);
	rec_bool(*out, "ok", 1);
	rec_label(rec_str(*out, redo ? "redone" : "undone", what), redo ? "redone" : "undone");
	return KS_OK;
}

enum ks_status cmd_undo(struct session *s, int argc, char **argv, struct rec **out, struct ks_err *err)
{
	(void)argv;
	return undo_redo(s, argc, 0, out, err);
}

enum ks_status cmd_redo(struct session *s, int argc, char **argv, struct rec **out, struct ks_err *err)
{
	(void)argv;
	return undo_redo(s, argc, 1, out, err);
}
