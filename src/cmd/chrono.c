/* chrono.c - Chrono::Vehicle suspension and vehicle files into kinestat
 * corners (see chrono.h); the JSON itself is read by chrono_json.c. */
#include "chrono.h"

#include "chrono_json.h"
#include "sbuf.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define SPINDLE_INBOARD 100.0 /* mm: the spindle point on the spin axis, inboard of W */

/* ---- the templates ----------------------------------------------------------- */

struct tpl_point {
	const char *obj, *key, *pt, *what;
};
struct tpl_lower {              /* where the spring's lower seat N1 may be */
	const char *key;
	enum spring_mount on;
};
struct tpl {
	const char *name;
	enum susp_kind kind;
	struct tpl_point pt[12];
	struct tpl_lower lower[2];
};

static const struct tpl templates[] = {
	{ "DoubleWishbone", SUSP_DOUBLE_WISHBONE, {
		{ "Upper Control Arm", "Location Upright", "N4", "the upper ball joint N4" },
		{ "Upper Control Arm", "Location Chassis Back", "N51", "the upper arm's rear pivot N51" },
		{ "Upper Control Arm", "Location Chassis Front", "N52", "the upper arm's front pivot N52" },
		{ "Lower Control Arm", "Location Upright", "N8", "the lower ball joint N8" },
		{ "Lower Control Arm", "Location Chassis Back", "N91", "the lower arm's rear pivot N91" },
		{ "Lower Control Arm", "Location Chassis Front", "N92", "the lower arm's front pivot N92" },
		{ "Tierod", "Location Upright", "N6", "the tie rod's outer joint N6" },
		{ "Tierod", "Location Chassis", "N7", "the tie rod's inner joint N7" },
		{ "Spring", "Location Chassis", "N3", "the spring's upper seat N3" },
		{ "Spindle", "COM", "wheel_center", "the wheel centre" },
	  }, { { "Location Arm", SPRING_ON_LOWER_ARM }, { "Location Upright", SPRING_ON_CARRIER } } },
	{ "MacPhersonStrut", SUSP_MACPHERSON, {
		{ "Control Arm", "Location Upright", "N8", "the lower ball joint N8" },
		{ "Control Arm", "Location Chassis Back", "N91", "the lower arm's rear pivot N91" },
		{ "Control Arm", "Location Chassis Front", "N92", "the lower arm's front pivot N92" },
		{ "Tierod", "Location Upright", "N6", "the tie rod's outer joint N6" },
		{ "Tierod", "Location Chassis", "N7", "the tie rod's inner joint N7" },
		{ "Spring", "Location Chassis", "N3", "the top mount N3" },
		{ "Spindle", "COM", "wheel_center", "the wheel centre" },
	  }, { { "Location Upright", SPRING_ON_CARRIER } } },
	{ "MultiLink", SUSP_MULTILINK, {
		/* the layout's links 1 and 2 (N4-N5, N6-N7) share the carrier joint
		 * N4 = N6: Chrono's "Upper Arm"; link 3 (N8-N9) is the layout's
		 * steering link: Chrono's "Tierod" */
		{ "Upper Arm", "Location Upright", "N4", "the upper arm's ball joint N4 (and N6)" },
		{ "Upper Arm", "Location Chassis Back", "N5", "the upper arm's rear pivot N5" },
		{ "Upper Arm", "Location Upright", "N6", "the upper arm's ball joint N6 (and N4)" },
		{ "Upper Arm", "Location Chassis Front", "N7", "the upper arm's front pivot N7" },
		{ "Tierod", "Location Upright", "N8", "the tie rod's outer joint N8" },
		{ "Tierod", "Location Chassis", "N9", "the tie rod's inner joint N9" },
		{ "Lateral", "Location Upright", "N10", "the lateral link's outer joint N10" },
		{ "Lateral", "Location Chassis", "N11", "the lateral link's inner joint N11" },
		{ "Trailing Link", "Location Upright", "N12", "the trailing link's outer joint N12" },
		{ "Trailing Link", "Location Chassis", "N13", "the trailing link's inner joint N13" },
		{ "Spring", "Location Chassis", "N3", "the spring's upper seat N3" },
		{ "Spindle", "COM", "wheel_center", "the wheel centre" },
	  }, { { "Location Link", SPRING_ON_LINK } } },
	{ "SemiTrailingArm", SUSP_SEMI_TRAILING_ARM, {
		/* the arm is the carrier: its revolute about the chassis axis
		 * Outer-Inner; its "Location Spindle" is a point of the arm */
		{ "Trailing Arm", "Location Chassis Outer", "NA", "the arm's outer pivot NA" },
		{ "Trailing Arm", "Location Chassis Inner", "NB", "the arm's inner pivot NB" },
		{ "Spring", "Location Chassis", "N3", "the spring's upper seat N3" },
		{ "Spindle", "COM", "wheel_center", "the wheel centre" },
	  }, { { "Location Arm", SPRING_ON_CARRIER } } },
	{ "ThreeLinkIRS", SUSP_THREE_LINK, {
		/* the trailing arm is the carrier, on a ball joint at the chassis;
		 * the links' universal joints at the chassis make the same
		 * constraint line as an SS link */
		{ "Trailing Arm", "Location Chassis", "NA", "the arm's ball joint NA" },
		{ "Upper Link", "Location Arm", "N4", "the upper link's joint on the arm N4" },
		{ "Upper Link", "Location Chassis", "N5", "the upper link's chassis joint N5" },
		{ "Lower Link", "Location Arm", "N6", "the lower link's joint on the arm N6" },
		{ "Lower Link", "Location Chassis", "N7", "the lower link's chassis joint N7" },
		{ "Spring", "Location Chassis", "N3", "the spring's upper seat N3" },
		{ "Spindle", "COM", "wheel_center", "the wheel centre" },
	  }, { { "Location Arm", SPRING_ON_CARRIER } } },
};
#define NTEMPLATES (int)(sizeof templates / sizeof templates[0])

/* the slope of the piecewise-linear curve (x increasing) at x0 */
static double curve_slope(const double (*p)[2], int n, double x0, int *outside)
{
	*outside = x0 < p[0][0] || x0 > p[n - 1][0];
	if (x0 <= p[0][0])
		return (p[1][1] - p[0][1]) / (p[1][0] - p[0][0]);
	for (int i = 1; i < n; i++) {
		double s = (p[i][1] - p[i - 1][1]) / (p[i][0] - p[i - 1][0]);
		if (x0 < p[i][0])
			return s;
		if (x0 == p[i][0] && i + 1 < n) /* a knot: the mean of its two segments */
			return 0.5 * (s + (p[i + 1][1] - p[i][1]) / (p[i + 1][0] - p[i][0]));
	}
	return (p[n - 1][1] - p[n - 2][1]) / (p[n - 1][0] - p[n - 2][0]);
}

#define MAX_CURVE 256

static enum ks_status spring_rate(struct cj_doc *d, json_object *spring, struct chrono_axle *info,
		struct ks_err *err)
{
	static const char *const curves[] = { "Spring Curve Data", "Curve Data" };
	json_object *v;
	double k, free_m, (*pts)[2];
	int present, n, outside;
	char kp[160];
	enum ks_status st;

	if ((st = cj_number(d, spring, "\"Spring\"", "Spring Coefficient", "the spring rate in N/m", 0, &k, &present,
			err)))
		return st;
	if (present) {
		if (k < 0)
			return ks_fail(err, KS_EINPUT, "%s: \"Spring\".\"Spring Coefficient\": %g N/m is negative", d->path, k);
		info->rate = k / 1000;
		info->rate_from = CHRONO_RATE_COEFFICIENT;
		snprintf(info->rate_note, sizeof info->rate_note, "spring rate %.6g N/mm from \"Spring Coefficient\" (%.6g N/m)",
			info->rate, k);
		return KS_OK;
	}
	for (int c = 0; c < 2; c++) {
		if (!cj_member(d, spring, curves[c], &v))
			continue;
		cj_keypath("\"Spring\"", curves[c], kp, sizeof kp);
		if (!json_object_is_type(v, json_type_array) || (n = (int)json_object_array_length(v)) < 2 || n > MAX_CURVE)
			return ks_fail(err, KS_EINPUT, "%s: %s: expected 2 to %d [deformation in m, force in N] pairs, got %s",
				d->path, kp, MAX_CURVE, json_object_is_type(v, json_type_array) ? "fewer or more" : cj_type(v));
		if ((st = cj_number(d, spring, "\"Spring\"", "Free Length", "the spring's free length in m, from which "
				"the curve's deformation is counted", 1, &free_m, NULL, err)))
			return st;
		if (!(pts = malloc(sizeof *pts * (size_t)n)))
			return ks_fail(err, KS_ENOMEM, "%s: out of memory", d->path);
		for (int i = 0; i < n; i++) {
			json_object *e = json_object_array_get_idx(v, (size_t)i);
			for (int j = 0; j < 2; j++) {
				json_object *x = json_object_is_type(e, json_type_array) && json_object_array_length(e) == 2 ?
					json_object_array_get_idx(e, (size_t)j) : NULL;
				if (!x || (!json_object_is_type(x, json_type_double) && !json_object_is_type(x, json_type_int)) ||
				    !isfinite(json_object_get_double(x))) {
					free(pts);
					return ks_fail(err, KS_EINPUT, "%s: %s[%d]: expected [deformation in m, force in N], two "
						"finite numbers", d->path, kp, i);
				}
				pts[i][j] = json_object_get_double(x);
			}
			if (i > 0 && !(pts[i][0] > pts[i - 1][0])) {
				ks_fail(err, KS_EINPUT, "%s: %s[%d]: the deformations must increase (%g after %g)", d->path, kp, i,
					pts[i][0], pts[i - 1][0]);
				free(pts); /* (after the message, which reads it) */
				return KS_EINPUT;
			}
		}
		info->free_length = cj_mm(free_m);
		k = curve_slope((const double (*)[2])pts, n, (info->design_length - info->free_length) / 1000, &outside);
		free(pts);
		if (!(k >= 0))
			return ks_fail(err, KS_EINPUT, "%s: %s: the slope at the design length is %g N/m, negative", d->path, kp,
				k);
		info->rate = k / 1000;
		info->rate_from = CHRONO_RATE_CURVE;
		snprintf(info->rate_note, sizeof info->rate_note,
			"spring rate %.6g N/mm: the slope of \"%s\" at the design length %.6g mm (deformation %.6g mm from "
			"the free length %.6g mm)%s", info->rate, curves[c], info->design_length,
			info->design_length - info->free_length, info->free_length,
			outside ? ", beyond the curve's ends: its end segment" : "");
		return KS_OK;
	}
	if (cj_member(d, spring, "Map Data", &v))
		return ks_fail(err, KS_EINPUT, "%s: \"Spring\".\"Map Data\": a spring mapped by deformation and speed is not "
			"read (give \"Spring Coefficient\" or \"Spring Curve Data\")", d->path);
	return ks_fail(err, KS_EINPUT, "%s: \"Spring\": no \"Spring Coefficient\" (N/m) or \"Spring Curve Data\": the "
		"spring rate is missing", d->path);
}

/* The "Name" of obj, if it is a string, into out (n bytes) as text: a
 * byte that is not UTF-8 (a file in Latin-1, say) or a NUL becomes its
 * decimal escape \ddd, as a terminal shows it, so that the name saves and
 * loads again; what was repaired is said in warn (wn bytes, appended). */
static void take_name(struct cj_doc *d, json_object *obj, const char *kp, char *out, size_t n, char *warn,
		size_t wn)
{
	struct sbuf b = { 0 };
	json_object *v;
	const char *s;
	int len, first = 0, cut;
	char *t;
	if (!json_object_object_get_ex(obj, "Name", &v) || !json_object_is_type(v, json_type_string))
		return;
	cj_take(d, obj, "Name");
	s = json_object_get_string(v);
	len = json_object_get_string_len(v);
	for (int i = 0, k; i < len; i += k) {
		if (!s[i] || !(k = utf8_char_len(s + i))) {
			sb_printf(&b, "\\%03d", (unsigned char)s[i]);
			k = 1;
			first = first ? first : i + 1;
		} else {
			sb_putn(&b, s + i, (size_t)k);
		}
	}
	t = sb_take(&b);
	if ((cut = strlen(t) >= n)) { /* between characters */
		size_t at = n - 1;
		while (at > 0 && ((unsigned char)t[at] & 0xc0) == 0x80)
			at--;
		t[at] = 0;
	}
	snprintf(out, n, "%s", t);
	if (first || cut) {
		size_t wl = strlen(warn);
		snprintf(warn + wl, wn - wl, "%s%s: %s: ", wl ? "; " : "", d->path, kp);
		wl = strlen(warn);
		if (first)
			snprintf(warn + wl, wn - wl, "byte %d is not UTF-8 text: taken as '%s' (each such byte as its decimal "
				"escape)", first, out);
		else
			snprintf(warn + wl, wn - wl, "longer than %zu bytes: cut to '%s'", n - 1, out);
	}
	free(t);
}

/* the spin axis (left, pointing outboard) of Chrono's spindle turned by
 * Rz(-toe) Rx(-camber): + camber top outboard, + toe-in */
static void spin_axis(double camber_deg, double toe_deg, vec3 a)
{
	double c = camber_deg * M_PI / 180, t = toe_deg * M_PI / 180;
	v3_set(a, cos(c) * sin(t), cos(c) * cos(t), -sin(c));
}

/* the template of d into two corners, template frame */
static enum ks_status read_template(struct cj_doc *d, double R, struct corner out[2], struct chrono_axle *info,
		struct ks_err *err)
{
	const struct tpl *T = NULL;
	const struct susp_layout *L;
	const char *s;
	json_object *obj, *spring;
	struct corner c;
	char kp[160], accepted[128] = "";
	enum ks_status st;
	size_t len;
	int have;
	vec3 a, dn;

	if ((st = cj_string(d, d->root, "", "Template", "the suspension's template", &s, err)))
		return st;
	for (int i = 0; i < NTEMPLATES; i++) {
		if (!strcmp(s, templates[i].name))
			T = &templates[i];
		snprintf(accepted + strlen(accepted), sizeof accepted - strlen(accepted), "%s%s", i ? ", " : "",
			templates[i].name);
	}
	if (!T)
		return ks_fail(err, KS_EINPUT, "%s: \"Template\": '%s' is not a suspension kinestat has a model for "
			"(accepted: %s)", d->path, s, accepted);
	snprintf(info->template_name, sizeof info->template_name, "%s", T->name);
	info->kind = T->kind;
	L = susp_layout(T->kind);
	take_name(d, d->root, "\"Name\"", info->name, sizeof info->name, info->warning, sizeof info->warning);
	memset(&c, 0, sizeof c);
	c.kind = T->kind;
	for (int i = 0; i < 12 && T->pt[i].obj; i++) {
		char ctx[64];
		snprintf(ctx, sizeof ctx, "\"%s\"", T->pt[i].obj);
		if ((st = cj_object(d, d->root, "", T->pt[i].obj, &obj, err)) ||
		    (st = cj_vec3(d, obj, ctx, T->pt[i].key, T->pt[i].what, c.pt[susp_point_index(T->kind, T->pt[i].pt)],
				err)))
			return st;
		len = strlen(info->read);
		snprintf(info->read + len, sizeof info->read - len, "%s%s %s.\"%s\"", i ? ", " : "", T->pt[i].pt, ctx,
			T->pt[i].key);
	}
	/* the spring's lower seat */
	if ((st = cj_object(d, d->root, "", "Spring", &spring, err)))
		return st;
	have = 0;
	for (int i = 0; i < 2 && T->lower[i].key && !have; i++) {
		json_object *v;
		if (!cj_member(d, spring, T->lower[i].key, &v))
			continue;
		cj_keypath("\"Spring\"", T->lower[i].key, kp, sizeof kp);
		if ((st = cj_vec3_of(d, v, kp, "the spring's lower seat N1", c.pt[L->strut[0]], err)))
			return st;
		c.spring_on = T->lower[i].on;
		if (c.spring_on == SPRING_ON_LINK) {
			/* a point of the trailing link N12-N13, which turns with its
			 * universal joint at the chassis: its two axes */
			static const char *const ax[2] = { "Universal Joint Axis Chassis", "Universal Joint Axis Link" };
			json_object *tl;
			c.ulink.chain = -1;
			for (int k = 0; k < L->nchains; k++)
				if (L->chain[k].kind == CHAIN_ROD && !strcmp(L->pt[L->chain[k].a], "N12"))
					c.ulink.chain = k;
			if ((st = cj_object(d, d->root, "", "Trailing Link", &tl, err)) ||
			    (st = cj_vec3(d, tl, "\"Trailing Link\"", ax[0], "the universal joint's chassis axis", c.ulink.chassis,
					err)) ||
			    (st = cj_vec3(d, tl, "\"Trailing Link\"", ax[1], "the universal joint's link axis", c.ulink.link, err)))
				return st;
			/* directions, not points: the file's own numbers (cj_vec3 gives mm) */
			for (int k = 0; k < 3; k++)
				c.ulink.chassis[k] /= 1000, c.ulink.link[k] /= 1000;
			len = strlen(info->read);
			snprintf(info->read + len, sizeof info->read - len, ", the spring's link N12-N13 on its universal joint "
				"\"Trailing Link\".\"%s\" and \"%s\"", ax[0], ax[1]);
		}
		len = strlen(info->read);
		snprintf(info->read + len, sizeof info->read - len, ", %s %s", L->pt[L->strut[0]], kp);
		have = 1;
	}
	if (!have)
		return ks_fail(err, KS_EINPUT, "%s: \"Spring\".\"%s\": missing (the spring's lower seat N1, [x, y, z] in m)%s%s%s",
			d->path, T->lower[0].key, T->lower[1].key ? "; or \"" : "", T->lower[1].key ? T->lower[1].key : "",
			T->lower[1].key ? "\"" : "");
	info->spring_on = c.spring_on;
	info->design_length = v3_dist(c.pt[L->strut[0]], c.pt[L->strut[1]]);
	if ((st = spring_rate(d, spring, info, err)))
		return st;
	c.ks = info->rate;
	/* the wheel: W, its spin axis, the spindle point and the contact point */
	if ((st = cj_number(d, d->root, "", "Camber Angle (deg)", "the camber in degrees", 0, &info->camber, NULL, err)) ||
	    (st = cj_number(d, d->root, "", "Toe Angle (deg)", "the toe in degrees", 0, &info->toe, NULL, err)))
		return st;
	if (fabs(info->camber) > 45 || fabs(info->toe) > 45)
		return ks_fail(err, KS_EINPUT, "%s: \"%s\": %g deg is beyond 45 deg", d->path,
			fabs(info->camber) > 45 ? "Camber Angle (deg)" : "Toe Angle (deg)",
			fabs(info->camber) > 45 ? info->camber : info->toe);
	spin_axis(info->camber, info->toe, a);
	{
		const double *W = c.pt[L->wheel_center];
		double *S = c.pt[L->spindle], *P = c.pt[SUSP_CONTACT];
		/* the lowest point of the wheel circle: d normal to a, most negative z */
		v3_set(dn, a[2] * a[0], a[2] * a[1], a[2] * a[2] - 1);
		v3_normalize(dn, dn);
		for (int j = 0; j < 3; j++) {
			S[j] = W[j] - SPINDLE_INBOARD * a[j];
			P[j] = W[j] + R * dn[j];
		}
	}
	c.given = (1u << L->wheel_center) | (1u << L->spindle);
	c.tyre_radius = R;
	out[0] = c;
	susp_mirror(&c, &out[1]);
	return KS_OK;
}

static enum ks_status check_radius(const char *path, double R, struct ks_err *err)
{
	if (!isfinite(R) || R <= 0 || R > CHRONO_MAX_TYRE_RADIUS)
		return ks_fail(err, KS_EINPUT, "%s: tyre_radius: give the tyre radius in mm, more than 0 and at most %g (a "
			"Chrono suspension file has none)", path, CHRONO_MAX_TYRE_RADIUS);
	return KS_OK;
}

/* the tyre radius a vehicle states for the left corner of an axle (its
 * tyre_radius, or its wheel_center above the contact point, or the
 * vehicle's tyre_radius), or 0 where it states none; what stated it in why */
static double stated_radius(const struct vehicle *v, int axle, char *why, size_t n)
{
	const struct corner *c = &v->corner[ks_corner_at(axle, 0)];
	const char *corner = ks_corner_names[ks_corner_at(axle, 0)];
	if (c->tyre_radius > 0) {
		snprintf(why, n, "of the %s axle replaced: %s's tyre_radius", ks_axle_names[axle], corner);
		return c->tyre_radius;
	}
	if (c->given & (1u << susp_layout(c->kind)->wheel_center)) {
		snprintf(why, n, "of the %s axle replaced: %s's wheel_center above its contact point", ks_axle_names[axle],
			corner);
		return susp_tyre_radius(c);
	}
	if (v->tyre_radius > 0) {
		snprintf(why, n, "of the vehicle replaced: its tyre_radius");
		return v->tyre_radius;
	}
	return 0;
}

/* the "Type" of a file: Suspension or Vehicle */
static enum ks_status file_type(struct cj_doc *d, const char *want, const char **type, struct ks_err *err)
{
	enum ks_status st = cj_string(d, d->root, "", "Type", "what the file holds: Suspension or Vehicle", type, err);
	if (!st && want && strcmp(*type, want))
		st = ks_fail(err, KS_EINPUT, "%s: \"Type\": '%s', expected '%s'", d->path, *type, want);
	return st;
}

/* the suspension file d into two corners (template frame) and info */
static enum ks_status doc_template(struct cj_doc *d, double R, struct corner out[2], struct chrono_axle *info,
		struct ks_err *err)
{
	const char *type;
	enum ks_status st;
	memset(info, 0, sizeof *info);
	snprintf(info->file, sizeof info->file, "%s", d->path);
	if (!(st = file_type(d, "Suspension", &type, err)) && !(st = read_template(d, R, out, info, err)))
		cj_not_taken(d, "", info->not_taken, sizeof info->not_taken);
	return st;
}

static enum ks_status load_template(const char *path, double R, struct corner out[2], struct chrono_axle *info,
		struct ks_err *err)
{
	struct cj_doc d;
	enum ks_status st;
	if ((st = cj_load(path, &d, err)))
		return st;
	st = doc_template(&d, R, out, info, err);
	cj_free(&d);
	return st;
}

enum ks_status chrono_read_suspension(const char *path, double tyre_radius, struct corner out[2],
		struct chrono_axle *info, struct ks_err *err)
{
	struct corner c[2];
	struct chrono_axle a;
	enum ks_status st;
	if ((st = check_radius(path, tyre_radius, err)) || (st = load_template(path, tyre_radius, c, &a, err)))
		return st;
	snprintf(a.placed, sizeof a.placed, "in the template's own frame (mm)");
	out[0] = c[0];
	out[1] = c[1];
	*info = a;
	return KS_OK;
}

/* ---- placing --------------------------------------------------------------- */

static void shift_corner(struct corner *c, const vec3 d)
{
	const struct susp_layout *L = susp_layout(c->kind);
	for (int i = 0; i < L->npts; i++) /* (decimal mm stay decimal: 1194.6 + 47.2 is 1241.8) */
		for (int j = 0; j < 3; j++)
			c->pt[i][j] = num_decimal_sum(c->pt[i][j], d[j]);
}

static void axle_corners(struct vehicle *v, int axle, const struct corner c[2])
{
	v->corner[ks_corner_at(axle, 0)] = c[0];
	v->corner[ks_corner_at(axle, 1)] = c[1];
}

static enum ks_status finish(const char *path, struct vehicle *next, struct ks_err *err)
{
	enum ks_status st = veh_validate(next, err);
	if (st)
		ks_err_prefix(err, "%s", path);
	return st;
}

/* "PATH: \"key\"...": "PATH: front corners FL and FR: \"key\"...", for a
 * template read for an axle (the key names the point; not for the file's
 * "Type" and "Template", which are no corner's) */
static void name_corners(const char *path, int axle, struct ks_err *err)
{
	size_t n = strlen(path);
	const char *rest = err->msg + n + 2;
	if (strncmp(err->msg, path, n) || strncmp(err->msg + n, ": \"", 3) || !strncmp(rest, "\"Type\"", 6) ||
	    !strncmp(rest, "\"Template\"", 10))
		return;
	memmove(err->msg, rest, strlen(rest) + 1);
	ks_err_prefix(err, "%s: %s corners %s and %s", path, ks_axle_names[axle], ks_corner_names[ks_corner_at(axle, 0)],
		ks_corner_names[ks_corner_at(axle, 1)]);
}

static enum ks_status import_template(struct cj_doc *doc, const struct vehicle *base, const struct chrono_options *opt,
		struct vehicle *out, struct chrono_import *info, struct ks_err *err)
{
	const char *path = doc->path;
	struct vehicle *next;
	struct corner c[2];
	struct chrono_axle a;
	const struct corner *old;
	enum ks_status st;
	char why[160];
	double R;
	vec3 d;

	if (!base)
		return ks_fail(err, KS_EINPUT, "%s: a suspension template replaces one axle of the vehicle: load a vehicle "
			"first (or import a Chrono vehicle file, which brings both axles)", path);
	if (opt->axle != KS_FRONT && opt->axle != KS_REAR)
		return ks_fail(err, KS_EINPUT, "%s: axle: say which axle the suspension template replaces (%s%s%s or "
			"%s%s%s)", path, opt->axle_key ? opt->axle_key : "", opt->axle_key ? "=" : "", ks_axle_names[KS_FRONT],
			opt->axle_key ? opt->axle_key : "", opt->axle_key ? "=" : "", ks_axle_names[KS_REAR]);
	R = opt->tyre_radius;
	snprintf(why, sizeof why, "given");
	if (R == 0 && !(R = stated_radius(base, opt->axle, why, sizeof why)))
		return ks_fail(err, KS_EINPUT, "%s: tyre_radius: a Chrono suspension file gives no tyre radius and the %s "
			"axle it replaces states none (no tyre_radius or wheel_center in its vehicle file): give it%s%s%s",
			path, ks_axle_names[opt->axle], opt->tyre_radius_key ? " as " : "",
			opt->tyre_radius_key ? opt->tyre_radius_key : "", opt->tyre_radius_key ? "=MM" : " (mm)");
	if ((st = check_radius(path, R, err)))
		return st;
	if ((st = doc_template(doc, R, c, &a, err))) {
		name_corners(path, opt->axle, err);
		return st;
	}
	a.axle = opt->axle;
	a.tyre_radius = R;
	snprintf(a.radius_from, sizeof a.radius_from, "%s", why);
	old = &base->corner[2 * opt->axle];
	/* the wheel centre keeps the axle's x; the contact points on the ground */
	d[0] = num_decimal_sum(old->pt[susp_layout(old->kind)->wheel_center][0],
		-c[0].pt[susp_layout(c[0].kind)->wheel_center][0]);
	d[1] = 0;
	d[2] = -c[0].pt[SUSP_CONTACT][2];
	shift_corner(&c[0], d);
	shift_corner(&c[1], d);
	v3_copy(d, a.offset);
	snprintf(a.placed, sizeof a.placed, "the wheel centre keeps the %s axle's x (%.6g mm), the contact points on "
		"the ground (tyre radius %.6g mm, %s): template + (%.6g, %.6g, %.6g) mm%s", ks_axle_names[opt->axle],
		old->pt[susp_layout(old->kind)->wheel_center][0], R, why, d[0], d[1], d[2],
		base->box[opt->axle].set ? "; the axle's strut_box is dropped (it belonged to the suspension replaced)" : "");
	if (!(next = malloc(sizeof *next)))
		return ks_fail(err, KS_ENOMEM, "out of memory");
	*next = *base;
	axle_corners(next, opt->axle, c);
	memset(&next->box[opt->axle], 0, sizeof next->box[opt->axle]);
	if ((st = finish(path, next, err))) {
		free(next);
		return st;
	}
	*out = *next;
	free(next);
	memset(info, 0, sizeof *info);
	info->naxles = 1;
	info->a[0] = a;
	return KS_OK;
}

/* the parent of directory dir (of n bytes) in place: its last component
 * dropped ("a/b" -> "a", "a" -> ".", "/a" -> "/"), or ".." added where
 * the path's text has no parent to give ("." -> "..", "../.." -> "../../..") */
static void parent_dir(char *dir, size_t n)
{
	size_t len = strlen(dir);
	char *slash, *last;
	while (len > 1 && dir[len - 1] == '/')
		dir[--len] = 0;
	last = (slash = strrchr(dir, '/')) ? slash + 1 : dir;
	if (!strcmp(last, ".") || !strcmp(last, "..")) {
		if (!strcmp(dir, "."))
			snprintf(dir, n, "..");
		else if (len + 3 < n)
			memcpy(dir + len, "/..", 4);
	} else if (!slash) {
		snprintf(dir, n, ".");
	} else {
		*(slash == dir ? slash + 1 : slash) = 0;
	}
}

/* name looked up beside from and in its parent directories, up to the
 * root (from's own text first, then "..": a relative path climbs past
 * the working directory as an absolute one does) */
static int resolve(const char *from, const char *name, char *out, size_t n)
{
	char dir[1024];
	struct stat sb, root, here;
	char *slash;
	if (name[0] == '/') {
		snprintf(out, n, "%s", name);
		return stat(out, &sb) == 0 && S_ISREG(sb.st_mode) ? 0 : -1;
	}
	if (stat("/", &root) != 0)
		return -1;
	snprintf(dir, sizeof dir, "%s", from);
	if ((slash = strrchr(dir, '/')))
		*(slash == dir ? slash + 1 : slash) = 0;
	else
		snprintf(dir, sizeof dir, ".");
	for (int up = 0; up < 256; up++) {
		if ((size_t)snprintf(out, n, "%s/%s", dir, name) < n && stat(out, &sb) == 0 && S_ISREG(sb.st_mode)) {
			if (!strncmp(out, "//", 2)) /* (beside a file in the root) */
				memmove(out, out + 1, strlen(out));
			return 0;
		}
		if (stat(dir, &here) != 0 || (here.st_dev == root.st_dev && here.st_ino == root.st_ino))
			return -1;
		parent_dir(dir, sizeof dir);
	}
	return -1;
}

/* the chassis file's mass and centroid (chassis frame, mm) */
static enum ks_status read_chassis(const char *path, double *mass, vec3 cg, char *nt, size_t ntn,
		struct ks_err *err)
{
	struct cj_doc d;
	json_object *comps;
	const char *type;
	enum ks_status st;
	double m = 0;
	vec3 s = { 0, 0, 0 };
	size_t n;

	if ((st = cj_load(path, &d, err)))
		return st;
	if ((st = file_type(&d, "Chassis", &type, err)))
		goto done;
	cj_take(&d, d.root, "Name");
	cj_take(&d, d.root, "Template");
	if (!cj_member(&d, d.root, "Components", &comps)) {
		st = ks_fail(err, KS_EINPUT, "%s: \"Components\": missing (the chassis's masses and their centroids)", path);
		goto done;
	}
	if (!json_object_is_type(comps, json_type_array) || !(n = json_object_array_length(comps))) {
		st = ks_fail(err, KS_EINPUT, "%s: \"Components\": expected an array of components, got %s", path,
			json_object_is_type(comps, json_type_array) ? "an empty one" : cj_type(comps));
		goto done;
	}
	for (size_t i = 0; i < n; i++) {
		json_object *c = json_object_array_get_idx(comps, i), *frame, *vd;
		char ctx[64], fctx[96];
		double mi;
		vec3 p;
		snprintf(ctx, sizeof ctx, "\"Components\"[%zu]", i);
		snprintf(fctx, sizeof fctx, "%s.\"Centroidal Frame\"", ctx);
		if (!json_object_is_type(c, json_type_object)) {
			st = ks_fail(err, KS_EINPUT, "%s: %s: expected an object, got %s", path, ctx, cj_type(c));
			goto done;
		}
		if ((st = cj_number(&d, c, ctx, "Mass", "the component's mass in kg", 1, &mi, NULL, err)) ||
		    (st = cj_object(&d, c, ctx, "Centroidal Frame", &frame, err)) ||
		    (st = cj_vec3(&d, frame, fctx, "Location", "the component's centroid", p, err)))
			goto done;
		if (cj_member(&d, c, "Void", &vd) && json_object_get_boolean(vd))
			mi = -mi; /* a void takes its mass away */
		m += mi;
		for (int j = 0; j < 3; j++)
			s[j] += mi * p[j];
	}
	if (!(m > 0)) {
		st = ks_fail(err, KS_EINPUT, "%s: \"Components\": the chassis's mass is %g kg, not more than 0", path, m);
		goto done;
	}
	*mass = m;
	for (int j = 0; j < 3; j++)
		cg[j] = s[j] / m;
	cj_not_taken(&d, "chassis ", nt, ntn);
done:
	cj_free(&d);
	return st;
}

static enum ks_status import_vehicle(struct cj_doc *d, const struct vehicle *base, const struct chrono_options *opt,
		struct vehicle *out, struct chrono_import *info, struct ks_err *err)
{
	struct chrono_import *ci;
	struct vehicle *next;
	struct corner c[KS_NAXLES][2];
	json_object *axles, *chassis;
	const char *s;
	char chassis_nt[CHRONO_NOTE] = "", file[1024];
	double mass = 0, dz[KS_NAXLES], x[KS_NAXLES];
	int order[KS_NAXLES] = { 0, 1 };
	enum ks_status st;
	int cg_lent = 0;      /* mass and CG of the vehicle loaded (CG height above the ground) */
	vec3 cg = { 0, 0, 0 }, loc[KS_NAXLES];

	if (opt->axle >= 0)
		return ks_fail(err, KS_EINPUT, "%s: axle: a vehicle file brings both axles (an axle is named for a "
			"suspension template only)", d->path);
	if (opt->tyre_radius == 0)
		return ks_fail(err, KS_EINPUT, "%s: tyre_radius: a Chrono vehicle file gives no tyre radius (its tyres are "
			"files of their own): give it%s%s%s", d->path, opt->tyre_radius_key ? " as " : "",
			opt->tyre_radius_key ? opt->tyre_radius_key : "", opt->tyre_radius_key ? "=MM" : " (mm)");
	if ((st = cj_string(d, d->root, "", "Template", "the vehicle's template", &s, err)))
		return st;
	if (strcmp(s, "WheeledVehicle") && strcmp(s, "Vehicle"))
		return ks_fail(err, KS_EINPUT, "%s: \"Template\": '%s' is not a wheeled vehicle (accepted: WheeledVehicle)",
			d->path, s);
	if (!cj_member(d, d->root, "Axles", &axles))
		return ks_fail(err, KS_EINPUT, "%s: \"Axles\": missing (the vehicle's axles)", d->path);
	if (!json_object_is_type(axles, json_type_array))
		return ks_fail(err, KS_EINPUT, "%s: \"Axles\": expected an array of two axles, got %s", d->path,
			cj_type(axles));
	if (json_object_array_length(axles) != KS_NAXLES)
		return ks_fail(err, KS_EINPUT, "%s: \"Axles\": %zu axles; kinestat holds a vehicle of two (front and rear)",
			d->path, json_object_array_length(axles));
	if (!(ci = calloc(1, sizeof *ci)))
		return ks_fail(err, KS_ENOMEM, "out of memory");
	for (int k = 0; k < KS_NAXLES; k++) {
		json_object *ax = json_object_array_get_idx(axles, (size_t)k);
		char ctx[32];
		snprintf(ctx, sizeof ctx, "\"Axles\"[%d]", k);
		if (!json_object_is_type(ax, json_type_object)) {
			st = ks_fail(err, KS_EINPUT, "%s: %s: expected an object, got %s", d->path, ctx, cj_type(ax));
			goto fail;
		}
		if ((st = cj_string(d, ax, ctx, "Suspension Input File", "the axle's suspension template", &s, err)) ||
		    (st = cj_vec3(d, ax, ctx, "Suspension Location", "the suspension's place in the chassis frame", loc[k],
				err)))
			goto fail;
		if (resolve(d->path, s, file, sizeof file)) {
			st = ks_fail(err, KS_EIO, "%s: %s.\"Suspension Input File\": '%s' not found (looked beside the vehicle "
				"file and in its parent directories, as in Chrono's data directory)", d->path, ctx, s);
			goto fail;
		}
		if ((st = load_template(file, opt->tyre_radius, c[k], &ci->a[k], err))) {
			ks_err_prefix(err, "%s: %s", d->path, ctx);
			goto fail;
		}
		for (int side = 0; side < 2; side++)
			shift_corner(&c[k][side], loc[k]);
		x[k] = c[k][0].pt[SUSP_CONTACT][0];
	}
	if (x[1] > x[0]) {
		order[0] = 1;
		order[1] = 0;
	} else if (x[1] == x[0]) {
		st = ks_fail(err, KS_EINPUT, "%s: \"Axles\": both axles' wheels are at x = %g mm: which is the front?", d->path,
			x[0]);
		goto fail;
	}
	/* mass and CG: the chassis's, else the vehicle's being replaced */
	if (cj_member(d, d->root, "Chassis", &chassis)) {
		if (!json_object_is_type(chassis, json_type_object)) {
			st = ks_fail(err, KS_EINPUT, "%s: \"Chassis\": expected an object, got %s", d->path, cj_type(chassis));
			goto fail;
		}
		if ((st = cj_string(d, chassis, "\"Chassis\"", "Input File", "the chassis file", &s, err)))
			goto fail;
		if (resolve(d->path, s, file, sizeof file)) {
			st = ks_fail(err, KS_EIO, "%s: \"Chassis\".\"Input File\": '%s' not found (looked beside the vehicle file "
				"and in its parent directories, as in Chrono's data directory)", d->path, s);
			goto fail;
		}
		if ((st = read_chassis(file, &mass, cg, chassis_nt, sizeof chassis_nt, err)))
			goto fail;
	} else if (base) {
		mass = base->mass;
		v3_set(cg, 0, 0, base->cg[2]);
		cg_lent = 1;
	} else {
		st = ks_fail(err, KS_EINPUT, "%s: \"Chassis\": missing, and no vehicle loaded to lend mass and CG", d->path);
		goto fail;
	}
	/* each axle's contact points on the ground; O below the CG */
	for (int k = 0; k < KS_NAXLES; k++) {
		vec3 sh;
		dz[k] = -c[k][0].pt[SUSP_CONTACT][2];
		v3_set(sh, -cg[0], 0, dz[k]);
		for (int side = 0; side < 2; side++)
			shift_corner(&c[k][side], sh);
		for (int j = 0; j < 3; j++)
			ci->a[k].offset[j] = num_decimal_sum(loc[k][j], sh[j]);
	}
	if (!(next = calloc(1, sizeof *next))) {
		st = ks_fail(err, KS_ENOMEM, "out of memory");
		goto fail;
	}
	take_name(d, d->root, "\"Name\"", ci->vehicle_name, sizeof ci->vehicle_name, ci->warning, sizeof ci->warning);
	{
		const char *nm = *ci->vehicle_name ? ci->vehicle_name : d->path;
		next->name = veh_name(nm, strlen(nm));
	}
	next->mass = mass;
	v3_set(next->cg, 0, cg[1], cg_lent ? cg[2] : cg[2] + 0.5 * (dz[0] + dz[1]));
	next->tyre_radius = opt->tyre_radius;
	for (int k = 0; k < KS_NAXLES; k++) {
		struct chrono_axle *a = &ci->a[k];
		a->axle = order[k];
		a->tyre_radius = opt->tyre_radius;
		snprintf(a->radius_from, sizeof a->radius_from, "given");
		axle_corners(next, order[k], c[k]);
		snprintf(a->placed, sizeof a->placed, "%s axle: \"Axles\"[%d] at its \"Suspension Location\", O below the CG, "
			"the contact points on the ground (tyre radius %.6g mm): template + (%.6g, %.6g, %.6g) mm",
			ks_axle_names[order[k]], k, opt->tyre_radius, a->offset[0], a->offset[1], a->offset[2]);
	}
	if ((st = finish(d->path, next, err))) {
		free(next);
		goto fail;
	}
	{
		size_t len;
		if (*chassis_nt)
			snprintf(ci->vehicle_note, sizeof ci->vehicle_note, "mass %.6g kg and CG (%.6g, %.6g, %.6g) mm of the "
				"chassis frame from the chassis file (its components); O below the CG", mass, cg[0], cg[1], cg[2]);
		else
			snprintf(ci->vehicle_note, sizeof ci->vehicle_note, "no chassis file: mass %.6g kg and CG height of the "
				"vehicle loaded; O at the chassis frame's x = 0", mass);
		if (fabs(dz[0] - dz[1]) > 1e-6) {
			len = strlen(ci->vehicle_note);
			snprintf(ci->vehicle_note + len, sizeof ci->vehicle_note - len, "; the axles' wheels sit at "
				"different heights in the chassis frame: each axle raised by its own amount (%.6g and %.6g mm), "
				"the body's pitch between them neglected", dz[0], dz[1]);
		}
		len = strlen(ci->vehicle_note);
		cj_not_taken(d, "; vehicle file ", ci->vehicle_note + len, sizeof ci->vehicle_note - len);
		if (*chassis_nt) {
			len = strlen(ci->vehicle_note);
			snprintf(ci->vehicle_note + len, sizeof ci->vehicle_note - len, "; %s", chassis_nt);
		}
	}
	ci->naxles = KS_NAXLES;
	*out = *next;
	*info = *ci;
	free(next);
	free(ci);
	return KS_OK;
fail:
	free(ci);
	return st;
}

enum ks_status chrono_import(const char *path, const struct vehicle *base, const struct chrono_options *opt,
		struct vehicle *out, struct chrono_import *info, struct ks_err *err)
{
	struct cj_doc d;
	const char *type;
	enum ks_status st;

	if ((opt->tyre_radius != 0 && (st = check_radius(path, opt->tyre_radius, err))) || (st = cj_load(path, &d, err)))
		return st;
	if (!(st = file_type(&d, NULL, &type, err))) {
		if (!strcmp(type, "Suspension"))
			st = import_template(&d, base, opt, out, info, err);
		else if (!strcmp(type, "Vehicle"))
			st = import_vehicle(&d, base, opt, out, info, err);
		else
			st = ks_fail(err, KS_EINPUT, "%s: \"Type\": '%s' is neither a suspension nor a vehicle file (accepted: "
				"Suspension, Vehicle)", path, type);
	}
	cj_free(&d);
	for (int k = 0; !st && k < info->naxles; k++) /* the axles' warnings with the vehicle file's */
		if (*info->a[k].warning) {
			size_t wl = strlen(info->warning);
			snprintf(info->warning + wl, sizeof info->warning - wl, "%s%s", wl ? "; " : "", info->a[k].warning);
		}
	return st;
}
