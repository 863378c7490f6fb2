/* datadir.c - the shipped vehicles and scripts by name (datadir.h). */
#include "datadir.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static int readable(const char *p)
{
	return access(p, R_OK) == 0;
}

/* dir/sub/name or dir/sub/name.lua into buf; 1 if readable */
static int try_in(const char *dir, const char *sub, const char *name, char *buf, size_t n)
{
	if (!dir || !*dir)
		return 0;
	snprintf(buf, n, "%s/%s/%s", dir, sub, name);
	if (readable(buf))
		return 1;
	snprintf(buf, n, "%s/%s/%s.lua", dir, sub, name);
	return readable(buf);
}

const char *ks_find_file(const char *name, int kind, char *buf, size_t n)
{
	static const char *const subs[2][3] = { { "vehicles", NULL, NULL }, { "scripts", "scripts/lessons", NULL } };
	char exe[PATH_MAX], lua[PATH_MAX], share[PATH_MAX + 32], tree[PATH_MAX + 8], real[PATH_MAX];
	const char *dirs[4] = { getenv("KINESTAT_DATA"), NULL, NULL, NULL };
	ssize_t k;
	if (!name || !*name || strchr(name, '/') || readable(name))
		return name;
	snprintf(lua, sizeof lua, "%s.lua", name);
	if (readable(lua)) {
		snprintf(buf, n, "%s", lua);
		return buf;
	}
	/* where the program is: PREFIX/bin, so PREFIX/share/kinestat; or the
	 * source tree's build/, its vehicles/ and scripts/ one up (or beside
	 * a program copied to the top of the tree) */
	if ((k = readlink("/proc/self/exe", exe, sizeof exe - 1)) > 0) {
		char *slash;
		exe[k] = 0;
		if ((slash = strrchr(exe, '/'))) {
			*slash = 0;
			snprintf(share, sizeof share, "%s/../share/kinestat", exe);
			if (realpath(share, real)) /* (PREFIX/share/kinestat, said plainly) */
				snprintf(share, sizeof share, "%s", real);
			dirs[1] = share;
			dirs[2] = exe;
			snprintf(tree, sizeof tree, "%s/..", exe);
			dirs[3] = tree;
		}
	}
	for (int d = 0; d < 4; d++)
		for (int s = 0; s < 3 && subs[kind != KS_FIND_VEHICLE][s]; s++)
			if (try_in(dirs[d], subs[kind != KS_FIND_VEHICLE][s], name, buf, n))
				return buf;
	return name;
}
