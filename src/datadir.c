/* datadir.c - the shipped vehicles and scripts by name (datadir.h). */
#include "datadir.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef KS_DATADIR
#define KS_DATADIR "/usr/local/share/kinestat"
#endif

const char *ks_datadir(void)
{
	return KS_DATADIR;
}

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
	char self[PATH_MAX], lua[PATH_MAX];
	const char *dirs[3];
	ssize_t k;
	if (!name || !*name || strchr(name, '/') || readable(name))
		return name;
	snprintf(lua, sizeof lua, "%s.lua", name);
	if (readable(lua)) {
		snprintf(buf, n, "%s", lua);
		return buf;
	}
	dirs[0] = getenv("KINESTAT_DATA");
	dirs[1] = KS_DATADIR;
	dirs[2] = NULL;
	/* beside the program: the build tree's vehicles/ and scripts/ */
	if ((k = readlink("/proc/self/exe", self, sizeof self - 1)) > 0) {
		char *slash;
		self[k] = 0;
		if ((slash = strrchr(self, '/'))) {
			*slash = 0;
			dirs[2] = self;
		}
	}
	for (int d = 0; d < 3; d++)
		for (int s = 0; s < 3 && subs[kind != KS_FIND_VEHICLE][s]; s++)
			if (try_in(dirs[d], subs[kind != KS_FIND_VEHICLE][s], name, buf, n))
				return buf;
	return name;
}
