/* plot_screw.h - the chart of `plot screw CORNER` and `export screw`: one
 * corner's five constraint wrenches (the links' lines) and its
 * instantaneous screw axis S_H with its pitch, in 3-D, beside `show screw`. */
#ifndef KS_PLOT_SCREW_H
#define KS_PLOT_SCREW_H

#include "commands.h"
#include "plot.h"

/* The chart record (*rec, heap) and its 3-D spec of the corner the
 * arguments name, the linkage in the design position. */
enum ks_status chart_screw(struct session *s, const struct cmd_args *a, struct rec **rec, struct plot_spec *spec,
		struct ks_err *err);

#endif
