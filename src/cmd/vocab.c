/* vocab.c - the value sets of the command table's words (commands.c), for
 * the commands that switch on them; the model's own names are in names.c. */
#include "commands.h"

const char *const ks_show_topics[SHOW_NTOPICS] = { "hardpoints", "corners", "vehicle", "result",
	"iterations" };
const char *const ks_chart_names[CH_NKINDS] = { "roll", "springs", "cg", "gradient", "geometry", "sweep",
	"loads", "travel", "steer", "mc", "pitch", "gg", "forces", "screw", "opt" };
const char *const ks_objective_names[OBJ_N] = { "K", "roll" };
const char *const ks_over_names[3] = { "travel", "steer", "ay" };
const char *const ks_opt_axle_names[KS_NAXLES + 1] = { "front", "rear", "both" };
const char *const ks_spring_settings[SPRING_NSETTINGS] = { "off", "on" };
const char *const ks_switch_names[SWITCH_N] = { "off", "on" };
const char *const ks_plot_dests[DEST_N] = { "window", "terminal" };
/* the columns of travel and steer rows a chart draws */
const char *const ks_travel_quantities[TQ_N] = { "camber", "toe", "caster", "kpi", "scrub", "trail",
	"kingpin_offset", "camber_gain", "bump_steer", "motion_ratio", "K", "roll_centre", "roll_centre_lateral",
	"track_change", "other_travel", "other_camber", "other_toe", "body_roll", "roll_centre_body", "side_view_slope_P",
	"side_view_slope_W", "roll_camber", "roll_steer", "wheelbase_change", "anti_braking", "anti_traction",
	"rocker_rate", "rocker_angle", "spring_length" };
const char *const ks_steer_quantities[SQ_N] = { "angle_left", "angle_right", "inner", "outer", "ackermann",
	"ratio", "ratio_left", "ratio_right", "camber_left", "camber_right", "caster_left", "caster_right",
	"jacking_left", "jacking_right", "roll_centre" };
/* the studies' words: which side a point moves on, how its deviations are spread */
const char *const ks_side_names[SIDE_N] = { "both", "left" };
const char *const ks_dist_names[DIST_N] = { "normal", "uniform" };
const char *const ks_keep_names[KEEP_N] = { "parts", "points" };
/* doe's factor words (commands.h), parsed by gram_word: here, not in the
 * command table, so that cmd_doe.o needs nothing of commands.o */
const struct gspec ks_doe_factor[4] = {
	{ "POINT.AXIS", G_POINT, NULL, 0, 0, 0, NULL, G_WITH_AXIS, NULL, A_FACTOR },
	{ "FROM", G_NUMBER, NULL, 0, 0, 0, "mm", 0, NULL, A_FROM },
	{ "TO", G_NUMBER, NULL, 0, 0, 0, "mm", 0, NULL, A_TO },
	{ "STEP", G_NUMBER, NULL, 0, 0, 0, "mm", 0, NULL, A_STEP },
};
/* where plot geometry looks from (view=) */
const char *const ks_plot_views[4] = { "3d", "front", "side", "top" };
const char *const ks_along_names[ALONG_N] = { "ay", "ax" };
/* what plot sweep draws besides the sweep's own columns */
const char *const ks_sweep_charts[1] = { "loads" };
