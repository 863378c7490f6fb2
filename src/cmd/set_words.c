/* set_words.c - set's words beyond its grammar (commands.h): a bare point
 * name is the selection's, and the forms that add an anti-roll bar or take
 * a part away.  Apart from cmd_model.c because the command table's code
 * calls them before it parses set's words. */
#include "commands.h"
#include "model_edit.h"
#include "warnings.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* the change taken, and its record */
static enum ks_status commit(struct session *s, const struct vehicle *next, const char *what, struct rec **out,
		struct ks_err *err)
{
	enum ks_status st = session_commit(s, next, what, err);
	if (st)
		return st;
	*out = rec_obj(NULL, NULL);
	rec_label(rec_bool(*out, "ok", 1), "ok");
	rec_label(rec_str(*out, "changed", what), "changed");
	return KS_OK;
}

/* a number word of set's whole-part forms, or a message naming it */
static enum ks_status part_number(const char *cmd, const char *word, const char *what, const char *w, double *x,
		struct ks_err *err)
{
	char *end;
	if (!w)
		return ks_fail(err, KS_EINPUT, "%s %s: %s is missing", cmd, word, what);
	*x = strtod(w, &end);
	if (end == w || *end || !isfinite(*x))
		return ks_fail(err, KS_EINPUT, "%s %s: %s must be a finite number, not '%s'", cmd, word, what, w);
	return KS_OK;
}

/* set T.antiroll_bar pivot X Y Z arm X Y Z link X Y Z rate R: a bar added
 * (or replaced); set T.antiroll_bar|tyre_rate|bushing|bushings.JOINT none:
 * the part taken away */
static enum ks_status set_whole(struct session *s, int target, int argc, char **argv, struct rec **out,
		struct ks_err *err)
{
	static const char *const keys[4] = { "pivot", "arm", "link", "rate" };
	const char *cmd = argv[0], *word = argv[1], *part = strchr(word, '.') + 1;
	double v[4][3];
	int seen[4] = { 0 };
	char what[512];
	size_t n;
	struct vehicle next;
	enum ks_status st;
	if (argc == 3 && !strcmp(argv[2], "none")) {
		if ((st = model_remove_part(&s->model.veh, target, part, &next, err))) {
			ks_err_prefix(err, "%s %s", cmd, word);
			return st;
		}
		snprintf(what, sizeof what, "%s %s none", cmd, word);
		return commit(s, &next, what, out, err);
	}
	for (int i = 2; i < argc;) {
		int k = 0;
		while (k < 4 && strcmp(argv[i], keys[k]))
			k++;
		if (k == 4)
			return ks_fail(err, KS_EINPUT, "%s %s: unknown word '%s' (a bar is pivot X Y Z arm X Y Z link X Y Z "
				"rate R, or none)", cmd, word, argv[i]);
		for (int j = 0; j < (k == 3 ? 1 : 3); j++) {
			char label[48];
			snprintf(label, sizeof label, k == 3 ? "%s (N m/deg)" : "%s's %c (mm)", keys[k], "XYZ"[j]);
			if ((st = part_number(cmd, word, label, i + 1 + j < argc ? argv[i + 1 + j] : NULL, &v[k][j], err)))
				return st;
		}
		seen[k] = 1;
		i += k == 3 ? 2 : 4;
	}
	for (int k = 0; k < 4; k++)
		if (!seen[k])
			return ks_fail(err, KS_EINPUT, "%s %s: %s is missing (a bar is pivot X Y Z arm X Y Z link X Y Z rate R)",
				cmd, word, keys[k]);
	if ((st = model_add_bar(&s->model.veh, target, v[0], v[1], v[2], v[3][0], &next, err))) {
		ks_err_prefix(err, "%s %s", cmd, ks_target_names[target]);
		return st;
	}
	n = (size_t)snprintf(what, sizeof what, "%s %s", cmd, word);
	for (int k = 0; k < 4 && n < sizeof what; k++)
		n += (size_t)(k == 3 ? snprintf(what + n, sizeof what - n, " rate %.10g", v[3][0]) :
			snprintf(what + n, sizeof what - n, " %s %.10g %.10g %.10g", keys[k], v[k][0], v[k][1], v[k][2]));
	if ((st = commit(s, &next, what, out, err)))
		return st;
	rec_plausibility(*out, &s->model.veh, NULL);
	return KS_OK;
}

int cmd_set_whole_part(struct session *s, int argc, char **argv, struct rec **out, struct ks_err *err,
		enum ks_status *st)
{
	const char *dot = argc >= 3 ? strchr(argv[1], '.') : NULL;
	int t;
	if (!dot || !s->model.loaded)
		return 0;
	for (t = 0; t < KS_NTARGETS; t++)
		if (strlen(ks_target_names[t]) == (size_t)(dot - argv[1]) && !strncmp(ks_target_names[t], argv[1], dot - argv[1]))
			break;
	if (t == KS_NTARGETS || (strcmp(dot + 1, "antiroll_bar") && !(argc == 3 && !strcmp(argv[2], "none"))))
		return 0;
	*st = set_whole(s, t, argc, argv, out, err);
	return 1;
}

char *cmd_set_selected_word(const struct session *s, const char *word)
{
	const char *dot = strchr(word, '.');
	size_t n = dot ? (size_t)(dot - word) : strlen(word);
	char *q;
	if (!s->selection_made || !s->model.loaded || !*word || strchr(word, '=') ||
	    (unsigned)s->selected >= (unsigned)KS_NTARGETS)
		return NULL;
	for (int t = 0; t < KS_NTARGETS; t++) /* already an axle's or a corner's */
		if (strlen(ks_target_names[t]) == n && !strncmp(ks_target_names[t], word, n))
			return NULL;
	n = strlen(ks_target_names[s->selected]) + 1 + strlen(word) + 1;
	if (!(q = malloc(n)))
		return NULL;
	snprintf(q, n, "%s.%s", ks_target_names[s->selected], word);
	return q;
}
