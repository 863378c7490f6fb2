/* plot_opt.c - plot opt and export opt: the curves of the last opt
 * points=... targets=... (its record's "curves", computed by the command),
 * one row per value of the range, each target's quantity before and after
 * and its target value. */
#include "chart_record.h"
#include "synth_cmd.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void synth_keep_record(struct session *s, const struct rec *r)
{
	rec_free(s->opt);
	s->opt = rec_clone(r, NULL);
}

enum ks_status chart_opt(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const struct rec *curves = s->opt ? rec_get(s->opt, "curves") : NULL, *first;
	struct rec *ch, *rows;
	char title[200], xlabel[64], lab[64];
	const char *along, *x;

	gram_label(a->cmd, a->form, lab, sizeof lab);
	if (!s->opt)
		return ks_fail(err, KS_EINPUT, "%s: no %s points=... yet (run it first)", lab, gram_command_name(a, KC_OPT));
	if (!curves || !curves->first)
		return ks_fail(err, KS_EINPUT, "%s: the last %s has no curve (its targets do not change with the wheel's "
			"travel, %s)", lab, gram_command_name(a, KC_OPT), rec_get_str(s->opt, "over", ""));
	along = rec_get_str(s->opt, "curves_along", "wheel travel (mm)");
	x = rec_get_str(s->opt, "curves_x", "travel_mm");
	snprintf(title, sizeof title, "%s: before and after, %s", gram_command_name(a, KC_OPT),
		rec_get_str(s->opt, "over", ""));
	snprintf(xlabel, sizeof xlabel, "%s", along);
	ch = chart_record(ks_chart_names[CH_OPT], title, x, xlabel);
	rows = rec_label(rec_arr(ch, "rows"), "data");
	first = curves->first;
	/* the rows of the first quantity give the abscissae; every quantity's
	 * rows come in the same order */
	for (const struct rec *c = curves->first; c; c = c->next) {
		const char *q = rec_get_str(c, "quantity", "");
		if (strcmp(q, rec_get_str(first, "quantity", "")))
			break;
		{
			double at = rec_get_num(c, "at", NAN);
			const struct rec *atn = rec_get(c, "at");
			struct rec *row = rec_obj(rows, NULL);
			chart_num(row, x, at, atn ? atn->unit : NULL, along);
			for (const struct rec *d = curves->first; d; d = d->next) {
				const struct rec *b = rec_get(d, "before");
				char key[96], l[120];
				if (rec_get_num(d, "at", NAN) != at)
					continue;
				static const char *const which[5] = { "before", "after", "target", "low", "high" };
				q = rec_get_str(d, "quantity", "");
				for (int k = 0; k < 5; k++) {
					if (!rec_get(d, which[k]))
						continue;
					snprintf(key, sizeof key, "%s_%s", which[k], rec_get_str(d, "key", q));
					snprintf(l, sizeof l, "%s %s", q, which[k]);
					chart_num(row, key, rec_get_num(d, which[k], NAN), b ? b->unit : NULL, l);
				}
			}
		}
	}
	*out = ch;
	return KS_OK;
}
