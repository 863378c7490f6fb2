/* save_patch.c - `save` over a vehicle file a person wrote keeps
 * it as it was written (its comments, its layout, its order) and rewrites
 * only the numbers that changed; when that cannot be done, the save is
 * refused unless forced (see save_patch.h). */
#include "save_patch.h"
#include "lua_scan.h"
#include "lua_vehicle.h"
#include "sbuf.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* ---- the file's fields: where each number is ---------------------------------- */

#define MAXFIELDS 512
#define MAXDEPTH 16

struct span {
	size_t at, len;
};

/* key = number, key = true|false, key = "string", or key = { number,
 * number, number } */
#define F_STRING (-1)
struct field {
	char path[96];      /* the tables around it: "vehicle.front" */
	char key[40];
	int n;              /* numbers: 1 or 3; 0 for a boolean, F_STRING for a string */
	struct span v[3];
};

struct scan {
	struct lua_text text;
	struct field f[MAXFIELDS];
	int nf;
	int ok;             /* 0: something the scan does not follow */
};

struct frame {
	char key[40];
	int nums;           /* its numbers, as long as it holds nothing else */
	int other;
	int tables;         /* the tables in it without a key (a rocker's rod = { {..}, {..} }) */
	struct span v[3];
};

static void path_of(const struct frame *st, int depth, char *buf, size_t n)
{
	size_t k = 0;
	buf[0] = 0;
	for (int d = 0; d < depth && k < n; d++)
		k += (size_t)snprintf(buf + k, n - k, "%s%s", d ? "." : "", st[d].key);
}

static void add_field(struct scan *s, const struct frame *st, int depth, const char *key, int n,
		const struct span *v)
{
	struct field *f;
	if (s->nf >= MAXFIELDS) {
		s->ok = 0;
		return;
	}
	f = &s->f[s->nf++];
	path_of(st, depth, f->path, sizeof f->path);
	snprintf(f->key, sizeof f->key, "%s", key);
	f->n = n;
	memcpy(f->v, v, sizeof f->v);
}

/* Walk the text: every table opened by `key = {` or `key = name {` or
 * `name {` is a frame named key (or name); a `key = number`, `key =
 * true|false`, `key = "string"` or a table of exactly three numbers is a
 * field. */
static void scan_text(struct scan *s)
{
	struct frame st[MAXDEPTH];
	int depth = 0, kind;
	size_t i = 0, at, end;
	char key[40] = "", name[40] = "";
	int prev = 0;        /* the token before */
	int after_eq = 0;    /* right after `key =` (key set) */
	s->ok = 1;
	s->nf = 0;
	while ((kind = lua_token(&s->text, &i, &at, &end))) {
		size_t len = end - at;
		if (kind == 'i' && len < sizeof name) {
			char w[40];
			snprintf(w, sizeof w, "%.*s", (int)len, s->text.t + at);
			if (after_eq && (!strcmp(w, "true") || !strcmp(w, "false"))) {
				struct span v[3] = { { at, len } };
				if (depth > 0)
					add_field(s, st, depth, key, 0, v);
				after_eq = 0;
			} else if (!after_eq) {
				snprintf(name, sizeof name, "%s", w); /* a key, or a constructor's name */
			} else {
				snprintf(name, sizeof name, "%s", w); /* key = constructor {: the frame is key's */
			}
			prev = 'i';
			continue;
		}
		if (kind == '=' && prev == 'i' && !after_eq) {
			snprintf(key, sizeof key, "%s", name);
			after_eq = 1;
			prev = '=';
			continue;
		}
		if (kind == '-' && (prev == '=' || prev == '{' || prev == ',')) { /* a negative number */
			size_t j = i, a2, e2;
			if (lua_token(&s->text, &j, &a2, &e2) == 'n') {
				kind = 'n';
				i = j;
				end = e2;
				len = end - at;
			}
		}
		if (kind == 'n') {
			struct span v[3] = { { at, len } };
			if (after_eq && depth > 0 && prev == '=')
				add_field(s, st, depth, key, 1, v);
			else if (depth > 0 && !after_eq) {
				struct frame *f = &st[depth - 1];
				if (f->nums < 3)
					f->v[f->nums] = v[0];
				f->nums++;
			}
			after_eq = 0;
			prev = 'n';
			continue;
		}
		if (kind == '{') {
			struct frame *f;
			if (depth >= MAXDEPTH) {
				s->ok = 0;
				return;
			}
			if (depth > 0)
				st[depth - 1].other = 1;
			f = &st[depth++];
			memset(f, 0, sizeof *f);
			snprintf(f->key, sizeof f->key, "%s", after_eq ? key : prev == 'i' ? name : "");
			/* a table without a key in a table is its position: "rod.1", "rod.2" */
			if (!f->key[0] && depth > 1)
				snprintf(f->key, sizeof f->key, "%d", ++st[depth - 2].tables);
			after_eq = 0;
			prev = '{';
			continue;
		}
		if (kind == '}') {
			struct frame *f;
			if (depth == 0) {
				s->ok = 0;
				return;
			}
			f = &st[--depth];
			if (f->nums == 3 && !f->other && depth > 0 && f->key[0])
				add_field(s, st, depth, f->key, 3, f->v);
			if (depth > 0 && (f->nums || f->other))
				st[depth - 1].other = 1;
			after_eq = 0;
			prev = '}';
			continue;
		}
		if (kind == 's' && after_eq && prev == '=' && depth > 0) {
			struct span v[3] = { { at, len } };
			add_field(s, st, depth, key, F_STRING, v);
		}
		if (depth > 0 && kind != ',' && kind != ';')
			st[depth - 1].other = 1;
		after_eq = 0;
		prev = kind;
	}
	if (depth)
		s->ok = 0;
}

static const struct field *find(const struct scan *s, const char *path, const char *key, int n)
{
	const struct field *hit = NULL;
	for (int i = 0; i < s->nf; i++)
		if (s->f[i].n == n && !strcmp(s->f[i].path, path) && !strcmp(s->f[i].key, key))
			hit = &s->f[i]; /* (the last, as Lua keeps it) */
	return hit;
}

/* ---- the rewrite -------------------------------------------------------------- */

struct edit {
	struct span at;
	char text[32];
};

struct patch {
	struct edit e[MAXFIELDS * 3];
	int n;
	char why[200];     /* the change that cannot be written in place */
};

/* the value the file gives at a span */
static double number_at(const struct scan *s, struct span sp)
{
	char b[64];
	snprintf(b, sizeof b, "%.*s", (int)(sp.len < 63 ? sp.len : 63), s->text.t + sp.at);
	return strtod(b, NULL);
}

/* a field to hold x (n numbers): each number that differs from the file's
 * rewritten, the others left as they are written (205 stays 205) */
static int want(struct patch *p, const struct scan *s, const char *path, const char *key, const double *x, int n)
{
	const struct field *f = find(s, path, key, n);
	if (!f)
		return -1;
	for (int k = 0; k < n; k++) {
		if (number_at(s, f->v[k]) == x[k])
			continue;
		if (p->n >= (int)(sizeof p->e / sizeof p->e[0]))
			return -1;
		p->e[p->n].at = f->v[k];
		num_shortest(p->e[p->n++].text, x[k]);
	}
	return 0;
}

/* an edit of the value at sp to text (a word, a boolean) */
static int put(struct patch *p, struct span sp, const char *text)
{
	if (p->n >= (int)(sizeof p->e / sizeof p->e[0]))
		return -1;
	p->e[p->n].at = sp;
	snprintf(p->e[p->n++].text, sizeof p->e[0].text, "%s", text);
	return 0;
}

/* a field written key = true|false to hold on */
static int want_flag(struct patch *p, const struct scan *s, const char *path, const char *key, int on)
{
	const struct field *f = find(s, path, key, 0);
	return f ? put(p, f->v[0], on ? "true" : "false") : -1;
}

/* a field written key = "word" to hold word */
static int want_word(struct patch *p, const struct scan *s, const char *path, const char *key, const char *word)
{
	const struct field *f = find(s, path, key, F_STRING);
	char q[32];
	snprintf(q, sizeof q, "\"%s\"", word);
	return f ? put(p, f->v[0], q) : -1;
}

/* n numbers (1 or 3) of the table `sub` of a corner block (key "1", "2":
 * the pair's first and second), from was to now */
static int patch_sub(struct patch *p, const struct scan *s, const char *path, const char *sub, const char *key,
		const double *was, const double *now, int n, const char *label)
{
	char at[160];
	if (!memcmp(was, now, (size_t)n * sizeof(double)))
		return 0;
	snprintf(at, sizeof at, "%s.%s", path, sub);
	if (!want(p, s, at, key, now, n))
		return 0;
	if (isdigit((unsigned char)key[0]))
		snprintf(p->why, sizeof p->why, "%s's %s is not written as %s = { {x, y, z}, {x, y, z} } in the file", label,
			sub, sub);
	else
		snprintf(p->why, sizeof p->why, "%s's %s.%s is not written as %s = %s in the file", label, sub, key, key,
			n == 3 ? "{x, y, z}" : "N");
	return -1;
}

/* a corner's parts beyond its hardpoints: the bar end, the rocker, the
 * heave spring, the universal joint's axes (the file must give each part
 * that changed; one it adds or takes away is no number to rewrite) */
static int patch_parts(struct patch *p, const struct scan *s, const char *path, const struct corner *was,
		const struct corner *now, const char *label)
{
	static const char *const pos[2] = { "1", "2" };
	if (was->bar.on != now->bar.on) {
		snprintf(p->why, sizeof p->why, "%s's anti-roll bar is %s (a part, not a number of the file)", label,
			now->bar.on ? "added" : "taken away");
		return -1;
	}
	if (was->bar.on && now->bar.on &&
	    (patch_sub(p, s, path, "antiroll_bar", "pivot", was->bar.pivot, now->bar.pivot, 3, label) ||
	     patch_sub(p, s, path, "antiroll_bar", "arm", was->bar.arm, now->bar.arm, 3, label) ||
	     patch_sub(p, s, path, "antiroll_bar", "link", was->bar.link, now->bar.link, 3, label) ||
	     patch_sub(p, s, path, "antiroll_bar", "rate", &was->bar.rate, &now->bar.rate, 1, label)))
		return -1;
	if (was->rocker.on && now->rocker.on)
		for (int k = 0; k < 2; k++)
			if (patch_sub(p, s, path, "rocker.rod", pos[k], was->rocker.rod[k], now->rocker.rod[k], 3, label) ||
			    patch_sub(p, s, path, "rocker.axis", pos[k], was->rocker.axis[k], now->rocker.axis[k], 3, label) ||
			    patch_sub(p, s, path, "rocker.spring", pos[k], was->rocker.spring[k], now->rocker.spring[k], 3,
				    label))
				return -1;
	if (was->heave.on && now->heave.on &&
	    (patch_sub(p, s, path, "heave_spring", "rate", &was->heave.rate, &now->heave.rate, 1, label) ||
	     patch_sub(p, s, path, "heave_spring", "left", was->heave.left, now->heave.left, 3, label) ||
	     patch_sub(p, s, path, "heave_spring", "right", was->heave.right, now->heave.right, 3, label)))
		return -1;
	if (was->spring_on == SPRING_ON_LINK && now->spring_on == SPRING_ON_LINK &&
	    (patch_sub(p, s, path, "ujoint", "chassis", was->ulink.chassis, now->ulink.chassis, 3, label) ||
	     patch_sub(p, s, path, "ujoint", "link", was->ulink.link, now->ulink.link, 3, label)))
		return -1;
	return 0;
}

/* the numbers of one corner block (path "vehicle.front", "vehicle.FR") from
 * the file's corner was to the model's now */
static int patch_corner(struct patch *p, const struct scan *s, const char *path, const struct corner *was,
		const struct corner *now, const char *label)
{
	const struct susp_layout *L = susp_layout(now->kind);
	if (was->kind != now->kind) {
		snprintf(p->why, sizeof p->why, "%s changed its type", label);
		return -1;
	}
	for (int j = 0; j < L->npts; j++) {
		if (!memcmp(was->pt[j], now->pt[j], sizeof(vec3)))
			continue;
		if (want(p, s, path, L->pt[j], now->pt[j], 3) && want(p, s, path, L->alias[j], now->pt[j], 3)) {
			snprintf(p->why, sizeof p->why, "%s.%s is not written as %s = {x, y, z} in the file", label,
				L->pt[j], L->pt[j]);
			return -1;
		}
	}
	if (was->ks != now->ks && want(p, s, path, "spring", &now->ks, 1)) {
		snprintf(p->why, sizeof p->why, "%s's spring rate is not written as spring = N", label);
		return -1;
	}
	if (was->spring_off != now->spring_off && want_flag(p, s, path, "spring_off", now->spring_off)) {
		snprintf(p->why, sizeof p->why, "%s's spring %s, and the file says nothing of spring_off", label,
			now->spring_off ? "is off" : "is on");
		return -1;
	}
	if ((was->tyre_rate > 0) != (now->tyre_rate > 0)) {
		snprintf(p->why, sizeof p->why, "%s's tyre rate is %s (a part, not a number of the file)", label,
			now->tyre_rate > 0 ? "added" : "taken away");
		return -1;
	}
	if (was->tyre_rate != now->tyre_rate && want(p, s, path, "tyre_rate", &now->tyre_rate, 1)) {
		snprintf(p->why, sizeof p->why, "%s's tyre rate is not written as tyre_rate = N", label);
		return -1;
	}
	return patch_parts(p, s, path, was, now, label);
}

/* a front share (brake_bias, drive_front) from the file's was to the
 * model's now: rewritten where the file writes it; one the file gives and
 * the model leaves to its default cannot be taken out */
static int patch_share(struct patch *p, const struct scan *s, const char *key, int had, double was, int has,
		double now, const char *what)
{
	if (had == has && was == now)
		return 0;
	if (!has)
		snprintf(p->why, sizeof p->why, "the file gives %s and the model leaves it to its default", key);
	else if (!want(p, s, "vehicle", key, &now, 1))
		return 0;
	else
		snprintf(p->why, sizeof p->why, "the %s is not written as %s = N", what, key);
	return -1;
}

/* the load setup (a field the file does not write cannot be added in place) */
static int patch_driveline(struct patch *p, const struct scan *s, const struct driveline *was,
		const struct driveline *now)
{
	if (patch_share(p, s, "brake_bias", was->has_bias, was->brake_bias, now->has_bias, now->brake_bias,
		    "front share of the braking") ||
	    patch_share(p, s, "drive_front", was->has_drive_front, was->drive_front, now->has_drive_front,
		    now->drive_front, "front share of the traction"))
		return -1;
	if (was->drive != now->drive && want_word(p, s, "vehicle", "drive", ks_drive_names[now->drive])) {
		snprintf(p->why, sizeof p->why, "the drive is now %s, and the file does not write drive = \"...\"",
			ks_drive_names[now->drive]);
		return -1;
	}
	for (int a = 0; a < KS_NAXLES; a++)
		if (was->brakes[a] != now->brakes[a] &&
		    want_word(p, s, "vehicle.brakes", ks_axle_names[a], ks_brakes_names[now->brakes[a]])) {
			snprintf(p->why, sizeof p->why, "the %s brakes are now %s, and the file does not write brakes = { "
				"%s = \"...\" }", ks_axle_names[a], ks_brakes_names[now->brakes[a]], ks_axle_names[a]);
			return -1;
		}
	if (was->gravity != now->gravity && want_flag(p, s, "vehicle", "gravity", now->gravity)) {
		snprintf(p->why, sizeof p->why, "gravity is now %s, and the file does not write gravity = true|false",
			now->gravity ? "on" : "off");
		return -1;
	}
	return 0;
}

static int patch_vehicle(struct patch *p, const struct scan *s, const struct vehicle *was, const struct vehicle *now)
{
	if (was->mass != now->mass && want(p, s, "vehicle", "mass", &now->mass, 1)) {
		snprintf(p->why, sizeof p->why, "the mass is not written as mass = N");
		return -1;
	}
	if (memcmp(was->cg, now->cg, sizeof now->cg) && want(p, s, "vehicle", "cg", now->cg, 3)) {
		snprintf(p->why, sizeof p->why, "the CG is not written as cg = {x, y, z}");
		return -1;
	}
	for (int a = 0; a < KS_NAXLES; a++) {
		int l = ks_corner_at(a, 0), r = ks_corner_at(a, 1);
		char path[64], rpath[64];
		struct corner mirror;
		snprintf(path, sizeof path, "vehicle.%s", ks_axle_names[a]);
		snprintf(rpath, sizeof rpath, "vehicle.%s", ks_corner_names[r]);
		if (patch_corner(p, s, path, &was->corner[l], &now->corner[l], ks_corner_names[l]))
			return -1;
		susp_mirror(&now->corner[l], &mirror);
		/* the right corner: its own block, or the mirror of the left */
		if (find(s, rpath, susp_layout(now->corner[r].kind)->pt[0], 3) ||
		    find(s, rpath, susp_layout(now->corner[r].kind)->alias[0], 3)) {
			if (patch_corner(p, s, rpath, &was->corner[r], &now->corner[r], ks_corner_names[r]))
				return -1;
		} else if (!susp_corner_same_points(&mirror, &now->corner[r]) || mirror.ks != now->corner[r].ks ||
			   mirror.spring_off != now->corner[r].spring_off) {
			snprintf(p->why, sizeof p->why, "%s is no longer the mirror of %s, and the file gives no %s of its own",
				ks_corner_names[r], ks_corner_names[l], ks_corner_names[r]);
			return -1;
		}
	}
	return patch_driveline(p, s, &was->drive, &now->drive);
}

static int by_place(const void *a, const void *b)
{
	const struct edit *x = a, *y = b;
	return x->at.at < y->at.at ? -1 : x->at.at > y->at.at;
}

/* ---- two vehicles alike -------------------------------------------------------- */

static int same_driveline(const struct driveline *a, const struct driveline *b)
{
	if (a->has_bias != b->has_bias || a->brake_bias != b->brake_bias || a->drive != b->drive ||
	    a->has_drive_front != b->has_drive_front || a->drive_front != b->drive_front || a->gravity != b->gravity)
		return 0;
	for (int x = 0; x < KS_NAXLES; x++)
		if (a->brakes[x] != b->brakes[x])
			return 0;
	return 1;
}

static int same_vehicle(const struct vehicle *a, const struct vehicle *b)
{
	if (strcmp(a->name ? a->name : "", b->name ? b->name : "") || a->mass != b->mass ||
	    memcmp(a->cg, b->cg, sizeof a->cg) || a->tyre_radius != b->tyre_radius ||
	    !same_driveline(&a->drive, &b->drive))
		return 0;
	for (int i = 0; i < KS_NCORNERS; i++)
		if (!susp_corner_equal(&a->corner[i], &b->corner[i]))
			return 0;
	for (int x = 0; x < KS_NAXLES; x++)
		if (a->box[x].set != b->box[x].set || (a->box[x].set && (memcmp(a->box[x].lo, b->box[x].lo,
			sizeof a->box[x].lo) || memcmp(a->box[x].hi, b->box[x].hi, sizeof a->box[x].hi))))
			return 0;
	return 1;
}

/* ---- the entry ------------------------------------------------------------------- */

enum ks_status save_plan(const char *file, const struct vehicle *now, int force, const char *forcing, char **text,
		int *rewritten, struct ks_err *err)
{
	size_t len;
	char *old;
	struct scan *s;
	struct patch *p;
	struct vehicle was, back;
	struct ks_err e;
	struct stat sb;
	char why[200];
	*text = NULL;
	*rewritten = 0;
	/* (only a regular file we may replace is read: a FIFO would block, and
	 * file_replace refuses, with its own reason, what is not one, a
	 * read-only file and another user's) */
	if (force || stat(file, &sb) || !S_ISREG(sb.st_mode) || !(sb.st_mode & 0222) || access(file, W_OK) ||
	    (geteuid() != 0 && sb.st_uid != geteuid()))
		return KS_OK;                        /* a new file, or forced: written anew */
	if (!(old = sb_read_path(file, 0, &len, why, sizeof why))) /* (one it cannot judge is not replaced unasked) */
		return ks_fail(err, KS_EIO, "%s cannot be read (%s) to tell whether kinestat wrote it: %s replaces it, "
			"or save to another file", file, why, forcing);
	if (len == 0 || !strncmp(old, VFILE_MARKER, sizeof VFILE_MARKER - 1)) {
		free(old);
		return KS_OK;                        /* empty, or one save wrote */
	}
	if (vfile_load_text(file, old, len, &was, &e)) {
		free(old);
		return ks_fail(err, KS_EINPUT, "%s was not written by kinestat and is no vehicle file (%s): %s "
			"replaces it, or save to another file", file, e.msg, forcing);
	}
	s = calloc(1, sizeof *s);
	p = calloc(1, sizeof *p);
	if (!s || !p) {
		free(s);
		free(p);
		free(old);
		return ks_fail(err, KS_ENOMEM, "out of memory");
	}
	s->text.t = old;
	s->text.len = len;
	scan_text(s);
	if (!s->ok)
		snprintf(p->why, sizeof p->why, "its tables could not be followed");
	if (s->ok && !patch_vehicle(p, s, &was, now)) {
		struct sbuf b = { 0 };
		size_t at = 0;
		qsort(p->e, (size_t)p->n, sizeof p->e[0], by_place);
		for (int i = 0; i < p->n; i++) {
			if (p->e[i].at.at > at) /* (the edits are sorted and apart) */
				sb_putn(&b, old + at, p->e[i].at.at - at);
			sb_puts(&b, p->e[i].text);
			at = p->e[i].at.at + p->e[i].at.len;
		}
		sb_putn(&b, old + at, len - at);
		if (!b.s)
			sb_puts(&b, "");
		*text = sb_take(&b);
		*rewritten = p->n;
		/* what is written must load to the model exactly */
		if (vfile_load_text(file, *text, strlen(*text), &back, &e) || !same_vehicle(&back, now)) {
			snprintf(p->why, sizeof p->why, "the file with its numbers rewritten would not load to the model "
				"exactly");
			free(*text);
			*text = NULL;
		}
	}
	free(old);
	free(s);
	if (!*text) {
		ks_fail(err, KS_EINPUT, "%s is a vehicle file written by hand (its comments and layout would be lost) "
			"and the changes cannot be written into it in place: %s; %s rewrites it without its "
			"comments, or save to another file", file, p->why, forcing);
		free(p);
		return KS_EINPUT;
	}
	free(p);
	return KS_OK;
}
