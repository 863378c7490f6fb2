/* cmd_import.c - `import chrono FILE.json [axle=front|rear] [tyre_radius=MM]`
 * a Project Chrono suspension template replaces one axle of the
 * live model, a Chrono vehicle file the whole model (chrono.h does the
 * reading and the placing); one undoable change, and a record that says per
 * axle what was read, where the spring rate came from, how the axle was
 * placed, what is approximate and what was not taken. */
#include "chrono.h"
#include "commands.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const rate_keys[] = { "Spring Coefficient", "Spring Curve Data" };

/* what the import of one axle read and did */
static void axle_record(struct rec *o, const struct chrono_axle *a)
{
	rec_label(rec_str(o, "file", a->file), "file");
	rec_label(rec_str(o, "template", a->template_name), "Chrono template");
	rec_label(rec_str(o, "name", a->name), "its name");
	rec_label(rec_str(o, "type", susp_layout(a->kind)->name), "kinestat type");
	rec_label(rec_str(o, "read", a->read), "points read (m, now mm)");
	rec_label(rec_str(o, "spring_on", susp_spring_mounts[a->spring_on]), "spring on");
	rec_label(rec_num(o, "rate", a->rate, "N/mm"), "spring rate");
	rec_label(rec_str(o, "rate_from", rate_keys[a->rate_from]), "rate from");
	rec_label(rec_str(o, "rate_note", a->rate_note), "rate");
	rec_label(rec_num(o, "design_length", a->design_length, "mm"), "spring's points apart");
	if (a->free_length > 0)
		rec_label(rec_num(o, "free_length", a->free_length, "mm"), "free length");
	rec_label(rec_num(o, "camber_deg", a->camber, "deg"), "camber (the template's)");
	rec_label(rec_num(o, "toe_deg", a->toe, "deg"), "toe (the template's)");
	rec_label(rec_num(o, "tyre_radius", a->tyre_radius, "mm"), "tyre radius");
	rec_label(rec_str(o, "tyre_radius_from", a->radius_from), "tyre radius from");
	rec_label(rec_vec(o, "offset", a->offset, 3, "mm"), "template + offset = vehicle");
	rec_label(rec_str(o, "placed", a->placed), "placed");
	rec_label(rec_str(o, "approximations", "none"), "approximations");
	rec_label(rec_str(o, "not_taken", a->not_taken), "what was not taken");
}

enum ks_status cmd_import(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const char *file = args_word(a, A_FILE, "");
	const struct garg *ax = args_get(a, A_AXLE), *tr = args_get(a, A_TYRE_RADIUS);
	struct chrono_options o = { ax ? ax->index : -1, tr ? tr->num : 0, gram_opt_key(a->form, A_AXLE),
		gram_opt_key(a->form, A_TYRE_RADIUS) };
	struct vehicle *next = malloc(sizeof *next);
	struct chrono_import *info = malloc(sizeof *info);
	char what[1200];
	size_t len;
	enum ks_status st;
	struct rec *r, *axles;

	if (!next || !info) {
		free(next);
		free(info);
		return ks_fail(err, KS_ENOMEM, "out of memory");
	}
	/* what the undo history calls this change: the words as given */
	len = (size_t)snprintf(what, sizeof what, "%s %s %s", a->cmd->name, gram_lead(a->form), file);
	if (ax && len < sizeof what)
		len += (size_t)snprintf(what + len, sizeof what - len, " %s=%s", ax->name, ax->word);
	if (tr && len < sizeof what)
		snprintf(what + len, sizeof what - len, " %s=%s", tr->name, tr->word);
	if ((st = chrono_import(file, s->model.loaded ? &s->model.veh : NULL, &o, next, info, err)) ||
	    (st = session_commit(s, next, what, err))) {
		free(next);
		free(info);
		return st;
	}
	r = rec_obj(NULL, NULL);
	rec_label(rec_bool(r, "ok", 1), "ok");
	rec_label(rec_str(r, "changed", what), "changed");
	rec_label(rec_str(r, "vehicle", next->name), "vehicle");
	rec_label(rec_str(r, "file", file), "file");
	if (info->naxles == KS_NAXLES) { /* a vehicle file: the model is now its vehicle (one axle: a design change) */
		rec_label(rec_str(r, "vehicle_name", info->vehicle_name), "Chrono vehicle");
		rec_label(rec_str(r, "vehicle_note", info->vehicle_note), "vehicle file");
		session_vehicle_replaced(s, file, gram_command_name(a, KC_BASELINE), r);
		snprintf(s->model.path, sizeof s->model.path, "%s", file);
	}
	if (*info->warning) /* (a name repaired: said on stderr too) */
		rec_label(rec_str(r, "warning", info->warning), "warning");
	axles = rec_label(rec_obj(r, "axles"), "axles");
	for (int k = 0; k < KS_NAXLES; k++)
		for (int i = 0; i < info->naxles; i++)
			if (info->a[i].axle == k)
				axle_record(rec_label(rec_obj(axles, ks_axle_names[k]), ks_axle_names[k]), &info->a[i]);
	free(next);
	free(info);
	*out = r;
	return KS_OK;
}
