/* model_edit.c - one change of a vehicle (a hardpoint, a rate, a bar
 * end), checked before it is taken (see model_edit.h). */
#include "model_edit.h"

#include "antiroll.h"
#include "compliance.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum ks_status model_set_point(const struct vehicle *v, int target, const char *point, const double xyz[3],
		struct vehicle *out, struct ks_err *err)
{
	int cs[2], n = ks_target_corners(target, cs);
	struct vehicle next = *v;
	enum ks_status st;
	if (!n)
		return ks_fail(err, KS_EINPUT, "no such axle or corner");
	for (int j = 0; j < 3; j++)
		if (!isfinite(xyz[j]))
			return ks_fail(err, KS_EINPUT, "%s: coordinate %c is not a finite number", point, "xyz"[j]);
	if (n == 2 && next.corner[cs[0]].kind != next.corner[cs[1]].kind)
		return ks_fail(err, KS_EINPUT, "the %s axle's corners are of two types (%s %s, %s %s): a point "
			"cannot be mirrored from one to the other; move it on each corner (%s.%s, %s.%s)",
			ks_axle_names[ks_axle_of(cs[0])], ks_corner_names[cs[0]], susp_layout(next.corner[cs[0]].kind)->title,
			ks_corner_names[cs[1]], susp_layout(next.corner[cs[1]].kind)->title,
			ks_corner_names[cs[0]], point, ks_corner_names[cs[1]], point);
	for (int k = 0; k < n; k++) {
		struct corner *c = &next.corner[cs[k]];
		int idx = susp_point_index(c->kind, point);
		if (idx < 0) {
			const struct susp_layout *L = susp_layout(c->kind);
			char names[320] = "";
			for (int i = 0; i < L->npts; i++) {
				strncat(names, i ? ", " : "", sizeof names - strlen(names) - 1);
				strncat(names, L->pt[i], sizeof names - strlen(names) - 1);
			}
			return ks_fail(err, KS_EINPUT, "unknown hardpoint '%s' (a %s has %s)", point, L->title, names);
		}
		memcpy(c->pt[idx], xyz, sizeof(vec3));
		if (susp_layout(c->kind)->optional[idx])
			c->given |= 1u << idx;
		/* the right side of an axle is the mirror of the left */
		if (n == 2 && ks_is_right(cs[k]))
			c->pt[idx][1] = -xyz[1];
	}
	if ((st = veh_validate(&next, err)))
		return st;
	*out = next;
	return KS_OK;
}

/* ---- the elastic parts: tyres, bushings, anti-roll bars ------------------ */

static enum ks_status commit_checked(struct vehicle *next, struct vehicle *out, struct ks_err *err)
{
	enum ks_status st = veh_validate(next, err);
	if (st)
		return st;
	*out = *next;
	return KS_OK;
}

enum ks_status model_set_rate(const struct vehicle *v, int target, const char *name, double value,
		struct vehicle *out, struct ks_err *err)
{
	int cs[2], n = ks_target_corners(target, cs);
	const char *key;
	int part = ks_part_find(name, &key);
	struct vehicle next = *v;
	enum ks_status st;
	if (!n)
		return ks_fail(err, KS_EINPUT, "no such axle or corner");
	if (part < 0 || ks_part_values(part) != 1)
		return ks_fail(err, KS_EINPUT, "unknown rate '%s' (%s, %s, %s.JOINT, %s, %s)", name,
			ks_part_names[KS_PART_TYRE_RATE], ks_part_names[KS_PART_BUSHING], ks_part_names[KS_PART_BUSHINGS],
			ks_part_names[KS_PART_BAR_RATE], ks_part_names[KS_PART_HEAVE_RATE]);
	/* (checked here too, as the file's are when read: 0 would mean "none") */
	if ((st = susp_rate_check(name, value, ks_part_unit(part), part == KS_PART_BAR_RATE ? ARB_MAX_RATE : SUSP_MAX_RATE,
			err)))
		return st;
	if ((part == KS_PART_BAR_RATE || part == KS_PART_HEAVE_RATE) && n == 1) { /* the bar (the heave spring) is one piece */
		cs[0] = ks_corner_at(ks_axle_of(cs[0]), 0);
		cs[1] = cs[0] + 1;
		n = 2;
	}
	for (int k = 0; k < n; k++) {
		struct corner *c = &next.corner[cs[k]];
		const struct susp_layout *L = susp_layout(c->kind);
		if (part == KS_PART_TYRE_RATE) {
			c->tyre_rate = value;
		} else if (part == KS_PART_BUSHING) {
			for (int w = 0; w < SUSP_NWRENCH; w++)
				c->bushing[w] = value;
			c->bushing_each = 0;
		} else if (part == KS_PART_BUSHINGS) {
			int hit = 0, idx = susp_point_index(c->kind, key); /* (an alias names the joint too) */
			for (int w = 0; w < SUSP_NWRENCH; w++)
				if (idx >= 0 && !strcmp(cmpl_bushing_key(L, w), L->pt[idx])) {
					c->bushing[w] = value;
					hit = 1;
				}
			if (!hit)
				return ks_fail(err, KS_EINPUT, "%s: '%s' is not a link's body joint of a %s (%s, %s, %s, %s, %s)",
					name, key, L->title, cmpl_bushing_key(L, 0), cmpl_bushing_key(L, 1),
					cmpl_bushing_key(L, 2), cmpl_bushing_key(L, 3), cmpl_bushing_key(L, 4));
			c->bushing_each = 1;
		} else if (part == KS_PART_HEAVE_RATE) {
			if (!c->heave.on)
				return ks_fail(err, KS_EINPUT, "%s: the %s axle has no heave spring (it comes from the vehicle "
					"file)", name, ks_axle_names[ks_axle_of(cs[k])]);
			c->heave.rate = value;
		} else {
			if (!c->bar.on)
				return ks_fail(err, KS_EINPUT, "%s: the %s axle has no anti-roll bar (its points come from "
					"the vehicle file)", name, ks_axle_names[ks_axle_of(cs[k])]);
			c->bar.rate = value;
			c->bar.diameter = c->bar.active_length = 0;
		}
	}
	return commit_checked(&next, out, err);
}

/* the point of corner c that part names, and whether c has it (NULL: not) */
static double *part_point(struct corner *c, int part)
{
	switch (part) {
	case KS_PART_BAR_PIVOT: return c->bar.on ? c->bar.pivot : NULL;
	case KS_PART_BAR_ARM: return c->bar.on ? c->bar.arm : NULL;
	case KS_PART_BAR_LINK: return c->bar.on ? c->bar.link : NULL;
	case KS_PART_ROCKER_ROD1: case KS_PART_ROCKER_ROD2:
		return c->rocker.on ? c->rocker.rod[part - KS_PART_ROCKER_ROD1] : NULL;
	case KS_PART_ROCKER_AXIS1: case KS_PART_ROCKER_AXIS2:
		return c->rocker.on ? c->rocker.axis[part - KS_PART_ROCKER_AXIS1] : NULL;
	case KS_PART_ROCKER_SPRING1: case KS_PART_ROCKER_SPRING2:
		return c->rocker.on ? c->rocker.spring[part - KS_PART_ROCKER_SPRING1] : NULL;
	case KS_PART_HEAVE_LEFT: return c->heave.on ? c->heave.left : NULL;
	case KS_PART_HEAVE_RIGHT: return c->heave.on ? c->heave.right : NULL;
	case KS_PART_UJOINT_CHASSIS: return c->spring_on == SPRING_ON_LINK ? c->ulink.chassis : NULL;
	case KS_PART_UJOINT_LINK: return c->spring_on == SPRING_ON_LINK ? c->ulink.link : NULL;
	default: return NULL;
	}
}

/* what a corner without the part lacks, for the message */
static const char *part_owner(int part)
{
	return part <= KS_PART_BAR_LINK ? "anti-roll bar end" : part <= KS_PART_ROCKER_SPRING2 ? "rocker" :
		part <= KS_PART_HEAVE_RIGHT ? "heave spring" : "link that carries its spring (spring_link, ujoint)";
}

enum ks_status model_set_part_point(const struct vehicle *v, int target, const char *name,
		const double xyz[3], struct vehicle *out, struct ks_err *err)
{
	int cs[2], n = ks_target_corners(target, cs);
	const char *key;
	int part = ks_part_find(name, &key), heave;
	struct vehicle next = *v;
	if (!n)
		return ks_fail(err, KS_EINPUT, "no such axle or corner");
	if (part < 0 || ks_part_values(part) != 3)
		return ks_fail(err, KS_EINPUT, "%s: unknown point of a part (%s, .arm, .link, %s, .rod2, .axis1, .axis2, "
			".spring1, .spring2, %s, .right, %s, .link)", name, ks_part_names[KS_PART_BAR_PIVOT],
			ks_part_names[KS_PART_ROCKER_ROD1], ks_part_names[KS_PART_HEAVE_LEFT],
			ks_part_names[KS_PART_UJOINT_CHASSIS]);
	for (int j = 0; j < 3; j++)
		if (!isfinite(xyz[j]))
			return ks_fail(err, KS_EINPUT, "%s: coordinate %c is not a finite number", name, "xyz"[j]);
	/* the heave spring is the axle's: both corners hold it as given, not mirrored */
	heave = part == KS_PART_HEAVE_LEFT || part == KS_PART_HEAVE_RIGHT;
	if (heave && n == 1) {
		cs[0] = ks_corner_at(ks_axle_of(cs[0]), 0);
		cs[1] = cs[0] + 1;
		n = 2;
	}
	for (int k = 0; k < n; k++) {
		struct corner *c = &next.corner[cs[k]];
		double *p = part_point(c, part);
		if (!p)
			return ks_fail(err, KS_EINPUT, "%s: %s has no %s", name, ks_corner_label(cs[k]), part_owner(part));
		memcpy(p, xyz, sizeof(vec3));
		if (!heave && n == 2 && ks_is_right(cs[k]))
			p[1] = -xyz[1];
	}
	if (part > KS_PART_BAR_LINK && veh_validate(&next, err)) { /* (the message names the point moved) */
		if (!strstr(err->msg, name))
			ks_err_prefix(err, "%s", name);
		return KS_EINPUT;
	}
	return commit_checked(&next, out, err);
}

enum ks_status model_set_bar_point(const struct vehicle *v, int target, const char *name,
		const double xyz[3], struct vehicle *out, struct ks_err *err)
{
	const char *key;
	int part = ks_part_find(name, &key);
	if (part < KS_PART_BAR_PIVOT || part > KS_PART_BAR_LINK)
		return ks_fail(err, KS_EINPUT, "%s: unknown point of a bar (%s, .arm, .link)", name,
			ks_part_names[KS_PART_BAR_PIVOT]);
	return model_set_part_point(v, target, name, xyz, out, err);
}

/* the two corners of the axle of target (a bar is one piece) */
static int axle_corners(int target, int cs[2])
{
	int n = ks_target_corners(target, cs);
	if (n == 1) {
		cs[0] = ks_corner_at(ks_axle_of(cs[0]), 0);
		cs[1] = cs[0] + 1;
		n = 2;
	}
	return n;
}

enum ks_status model_add_bar(const struct vehicle *v, int target, const double pivot[3], const double arm[3],
		const double link[3], double rate, struct vehicle *out, struct ks_err *err)
{
	static const char *const names[3] = { "antiroll_bar.pivot", "antiroll_bar.arm", "antiroll_bar.link" };
	const double *p[3] = { pivot, arm, link };
	int cs[2], n = axle_corners(target, cs);
	struct vehicle next = *v;
	enum ks_status st;
	if (!n)
		return ks_fail(err, KS_EINPUT, "no such axle or corner");
	for (int k = 0; k < 3; k++)
		for (int j = 0; j < 3; j++)
			if (!isfinite(p[k][j]))
				return ks_fail(err, KS_EINPUT, "%s: coordinate %c is not a finite number", names[k], "xyz"[j]);
	if ((st = susp_rate_check(ks_part_names[KS_PART_BAR_RATE], rate, ks_part_unit(KS_PART_BAR_RATE), ARB_MAX_RATE,
			err)))
		return st;
	for (int k = 0; k < n; k++) {
		struct susp_bar *b = &next.corner[cs[k]].bar;
		memset(b, 0, sizeof *b);
		b->on = 1;
		memcpy(b->pivot, pivot, sizeof(vec3));
		memcpy(b->arm, arm, sizeof(vec3));
		memcpy(b->link, link, sizeof(vec3));
		if (ks_is_right(cs[k]))
			b->pivot[1] = -b->pivot[1], b->arm[1] = -b->arm[1], b->link[1] = -b->link[1];
		b->rate = rate;
	}
	if ((st = veh_validate(&next, err))) {
		if (!strstr(err->msg, "antiroll_bar"))
			ks_err_prefix(err, "antiroll_bar");
		return st;
	}
	*out = next;
	return KS_OK;
}

enum ks_status model_remove_part(const struct vehicle *v, int target, const char *name, struct vehicle *out,
		struct ks_err *err)
{
	int cs[2], n = ks_target_corners(target, cs), had = 0;
	const char *key = NULL;
	int part = strcmp(name, "antiroll_bar") ? ks_part_find(name, &key) : KS_PART_BAR_RATE;
	struct vehicle next = *v;
	if (!n)
		return ks_fail(err, KS_EINPUT, "no such axle or corner");
	if (part != KS_PART_BAR_RATE && part != KS_PART_TYRE_RATE && part != KS_PART_BUSHING && part != KS_PART_BUSHINGS)
		return ks_fail(err, KS_EINPUT, "%s: not a part that can be taken away (antiroll_bar, %s, %s, %s.JOINT)",
			name, ks_part_names[KS_PART_TYRE_RATE], ks_part_names[KS_PART_BUSHING], ks_part_names[KS_PART_BUSHINGS]);
	if (part == KS_PART_BAR_RATE)
		n = axle_corners(target, cs);
	for (int k = 0; k < n; k++) {
		struct corner *c = &next.corner[cs[k]];
		const struct susp_layout *L = susp_layout(c->kind);
		if (part == KS_PART_BAR_RATE) {
			had |= c->bar.on;
			memset(&c->bar, 0, sizeof c->bar);
		} else if (part == KS_PART_TYRE_RATE) {
			had |= c->tyre_rate > 0;
			c->tyre_rate = 0;
		} else if (part == KS_PART_BUSHING) {
			for (int w = 0; w < SUSP_NWRENCH; w++) {
				had |= c->bushing[w] != 0;
				c->bushing[w] = 0;
			}
			c->bushing_each = 0;
		} else {
			int idx = susp_point_index(c->kind, key), hit = 0;
			for (int w = 0; w < SUSP_NWRENCH; w++)
				if (idx >= 0 && !strcmp(cmpl_bushing_key(L, w), L->pt[idx])) {
					had |= c->bushing[w] != 0;
					c->bushing[w] = 0;
					hit = 1;
				}
			if (!hit)
				return ks_fail(err, KS_EINPUT, "%s: '%s' is not a link's body joint of a %s", name, key ? key : "",
					L->title);
			c->bushing_each = 1;
		}
	}
	if (!had)
		return ks_fail(err, KS_EINPUT, "the %s%s has no %s to take away", ks_target_is_axle(target) ? "" : "corner ",
			ks_target_names[target],
			part == KS_PART_BAR_RATE ? "anti-roll bar" : part == KS_PART_TYRE_RATE ? "tyre rate" : "bushing");
	return commit_checked(&next, out, err);
}
