/* model_edit.h - one change of a vehicle, checked before it is taken: the
 * caller commits the result to the live model (model_history.h). */
#ifndef KS_MODEL_EDIT_H
#define KS_MODEL_EDIT_H

#include "vehicle.h"

/* Set one hardpoint (by name or alias) of a target (names.h): on an axle
 * both sides, the right mirrored (both must be of one type), on a corner
 * only that corner.  Validates the result; the message names the point. */
enum ks_status model_set_point(const struct vehicle *v, int target, const char *point, const double xyz[3],
		struct vehicle *out, struct ks_err *err);

/* Set a rate of the elastic parts, value > 0:
 *   "tyre_rate"          N/mm, vertical
 *   "bushing"            N/mm on every link of the corner
 *   "bushings.KEY"       N/mm on one link, KEY its body joint (compliance.h: "N51")
 *   "antiroll_bar.rate"  N m/deg; a bar is one piece, so on a corner target
 *                        both ends of its axle
 * and, with model_set_bar_point, the points of a bar end
 * ("antiroll_bar.pivot", ".arm", ".link"; an axle's right end mirrored).
 * On an axle both corners, on a corner only that one.  Validates; a refused
 * change leaves *out untouched. */
enum ks_status model_set_rate(const struct vehicle *v, int target, const char *name, double value,
		struct vehicle *out, struct ks_err *err);
enum ks_status model_set_bar_point(const struct vehicle *v, int target, const char *name,
		const double xyz[3], struct vehicle *out, struct ks_err *err);
/* Any point of a part (names.h): a bar end's, the rocker's ("rocker.rod1",
 * ".rod2", ".axis1", ".axis2", ".spring1", ".spring2": the pairs of the
 * vehicle file's rocker table), the heave spring's ("heave_spring.left",
 * ".right", as the file gives them: the axle's, on a corner target both
 * corners, never mirrored) and the universal joint's axes of a spring on a
 * link ("ujoint.chassis", ".link").  "heave_spring.rate" goes to
 * model_set_rate (the axle's, as the bar's rate).  A corner without the
 * part is refused naming it; validated as model_set_point. */
enum ks_status model_set_part_point(const struct vehicle *v, int target, const char *name,
		const double xyz[3], struct vehicle *out, struct ks_err *err);
/* Give an axle an anti-roll bar, or replace the one it has: the left end's
 * pivot, arm and link points (mm; the right end mirrored, the drop link's
 * lower end on the lower arm or carrier as the file's default) and the
 * bar's rate (N m/deg, > 0).  On a corner target its axle (a bar is one
 * piece).  Checked as the file's bars are: a drop link that cannot close is
 * refused naming the point. */
enum ks_status model_add_bar(const struct vehicle *v, int target, const double pivot[3], const double arm[3],
		const double link[3], double rate, struct vehicle *out, struct ks_err *err);
/* Take an elastic part away: "antiroll_bar" (the axle's whole bar),
 * "tyre_rate" (a rigid tyre again), "bushing" (rigid links) or
 * "bushings.KEY" (one link rigid).  A target without the part is refused
 * naming it; validated as the others. */
enum ks_status model_remove_part(const struct vehicle *v, int target, const char *name, struct vehicle *out,
		struct ks_err *err);

#endif
