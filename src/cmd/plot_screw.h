/* plot_screw.h - the chart of `plot screw CORNER` and `export screw`: one
 * corner's five constraint wrenches (the links' lines) and its
 * instantaneous screw axis S_H with its pitch, in 3-D, beside `show screw`. */
#ifndef KS_PLOT_SCREW_H
#define KS_PLOT_SCREW_H

#include "commands.h"
#include "plot.h"

/* The rows of the 3-D charts (geometry, screw): a point, or one end of a
 * segment (seg numbers its polyline: the row count when it began, so each
 * is new); corner -1 for none */
void geo_row(struct rec *rows, const char *element, int corner, const char *point, int seg, const vec3 p);
void geo_segment(struct rec *rows, const char *element, int corner, const char *pa, const vec3 a, const char *pb,
		const vec3 b);
/* the part of the line through p along d inside the box lo..hi: 1 and its
 * ends, or 0 when it misses the box */
int geo_clip_line(const vec3 p, const vec3 d, const double lo[3], const double hi[3], vec3 a, vec3 b);
/* The chart record (*rec, heap) and its 3-D spec of the corner the
 * arguments name, the linkage in the design position. */
enum ks_status chart_screw(struct session *s, const struct cmd_args *a, struct rec **rec, struct plot_spec *spec,
		struct ks_err *err);

#endif
