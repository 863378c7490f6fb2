/* unit_loader_text.c - vfile_load_text, the loader's entry point for the
 * text of a vehicle file (what the fuzz target feeds): the same vehicle as
 * vfile_load of the file, the same messages with the same file and line
 * (a '#' first line and a byte order mark count as luaL_loadfile counts
 * them), and every refusal names the file (a compiled chunk, a parse that
 * needs more than the memory limit). */
#include "lua_sandbox.h"
#include "check.h"
#include "fixtures.h"
#include "lua_vehicle.h"

#include <stdlib.h>
#include <string.h>

#define PAPER "vehicles/zhou2020.lua"

static char *slurp(const char *path, size_t *len)
{
	FILE *f = fopen(path, "rb");
	char *text = NULL;
	size_t cap = 0, n;
	*len = 0;
	if (!f)
		return NULL;
	do {
		if (*len + 4096 > cap && !(text = realloc(text, cap = 2 * cap + 4096)))
			exit(1);
		n = fread(text + *len, 1, 4096, f);
		*len += n;
	} while (n);
	fclose(f);
	return text;
}

static char *saved(const struct vehicle *v)
{
	char *text = NULL;
	size_t len;
	FILE *f = open_memstream(&text, &len);
	if (!f || vfile_write(f, v) || fclose(f))
		exit(1);
	return text;
}

/* the message of loading text both ways: by vfile_load_text named path,
 * and by vfile_load of the file path holding it */
#define MSG sizeof ((struct ks_err *)0)->msg
static void both(const char *path, const char *text, size_t len, char by_text[MSG], char by_file[MSG])
{
	struct vehicle v;
	struct ks_err err;
	FILE *f = fopen(path, "wb");
	if (!f || fwrite(text, 1, len, f) != len || fclose(f))
		exit(1);
	by_text[0] = by_file[0] = 0;
	if (vfile_load_text(path, text, len, &v, &err))
		snprintf(by_text, MSG, "%s", err.msg);
	if (vfile_load(path, &v, &err))
		snprintf(by_file, MSG, "%s", err.msg);
	remove(path);
}

int main(void)
{
	size_t len;
	char *paper = slurp(PAPER, &len);
	char a[MSG], b[MSG];
	CHECK(paper != NULL);
	sandbox_set_time_limit(0); /* the memory limit decides, however slow the machine */
	TEST("the paper's vehicle from its text is the vehicle of the file") {
		struct vehicle byfile, bytext;
		struct ks_err err;
		char *s1, *s2;
		fixture_load(PAPER, &byfile);
		CHECK(vfile_load_text(PAPER, paper, len, &bytext, &err) == KS_OK);
		s1 = saved(&byfile);
		s2 = saved(&bytext);
		CHECK(!strcmp(s1, s2));
		CHECK(!strcmp(byfile.name, "Zhou, Kim & Choi 2020, Tables 1-3"));
		free(s1);
		free(s2);
	}
	TEST("an error on line 3 after a '#' first line: the same file and line both ways") {
		static const char t[] = "#!/usr/bin/env kinestat\nlocal x = 1\nreturn vehicle { mass = , }\n";
		both("build/tests/out/unit_text_hash.lua", t, sizeof t - 1, a, b);
		CHECK(!strcmp(a, b));
		CHECK(!strncmp(a, "build/tests/out/unit_text_hash.lua:3: ", 38));
	}
	TEST("a byte order mark: the same both ways") {
		static const char t[] = "\xEF\xBB\xBF\nerror('at two')\n";
		both("build/tests/out/unit_text_bom.lua", t, sizeof t - 1, a, b);
		CHECK(!strcmp(a, b));
		CHECK(!strcmp(a, "build/tests/out/unit_text_bom.lua:2: at two"));
	}
	TEST("a compiled chunk is refused, naming the file") {
		static const char t[] = "\033Lua";
		both("build/tests/out/unit_text_luac.lua", t, sizeof t - 1, a, b);
		CHECK(!strcmp(a, b));
		CHECK(!strcmp(a, "build/tests/out/unit_text_luac.lua: a compiled Lua chunk (the output of luac), not the text of "
			"a vehicle file"));
	}
	TEST("a parse that needs more than 64 MiB is refused, naming the file") {
		size_t n = 40u << 20;
		char *t = malloc(n + 32);
		CHECK(t != NULL);
		memcpy(t, "local s = \"", 11);
		memset(t + 11, 'x', n);
		memcpy(t + 11 + n, "\"\nreturn s\n", 11);
		both("build/tests/out/unit_text_big.lua", t, n + 22, a, b);
		CHECK(!strcmp(a, b));
		CHECK(!strcmp(a, "build/tests/out/unit_text_big.lua: the vehicle file uses too much memory (more than 64 MiB)"));
		free(t);
	}
	free(paper);
	return check_report();
}
