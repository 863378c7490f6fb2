/* fuzz_vehicle.c - libFuzzer target: the vehicle-file loader (make fuzz,
 * tests/fuzz/run).  The input is the text of a vehicle file, any bytes; it
 * is loaded as vfile_load loads a file (vfile_load_text: the same sandbox,
 * limits and checks).  Besides a crash, a sanitizer report, a leak or a
 * hang (beyond the loader's own 3 s limit), the target fails when the
 * loader breaks its contract:
 *   - a refused file has a message that names the file;
 *   - a loaded vehicle passes the core's checks (veh_check), its name is
 *     UTF-8 text, and save writes it back to a file that loads to the same
 *     text again (the round trip of save). */
#include "lua_vehicle.h"
#include "sbuf.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define NAME "fuzz.lua"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void broken(const char *what, const char *detail)
{
	fprintf(stderr, "fuzz_vehicle: %s: %s\n", what, detail);
	abort();
}

/* v as save writes it (malloc'd) */
static char *saved(const struct vehicle *v, size_t *len)
{
	char *text = NULL;
	FILE *f = open_memstream(&text, len);
	if (!f || vfile_write(f, v) || fclose(f))
		broken("save", "vfile_write failed");
	return text;
}

static int is_utf8(const char *s)
{
	for (int n; *s; s += n)
		if (!(n = utf8_char_len(s)))
			return 0;
	return 1;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct vehicle v, again;
	struct veh_fault at;
	struct ks_err err;
	if (vfile_load_text(NAME, (const char *)data, size, &v, &err)) {
		if (!strstr(err.msg, NAME))
			broken("a refusal that does not name the file", err.msg);
	} else {
		size_t len, len2;
		char *text, *text2;
		if (veh_check(&v, &at, &err))
			broken("a loaded vehicle the core refuses", err.msg);
		if (!is_utf8(v.name))
			broken("a loaded vehicle's name is not UTF-8", v.name);
		text = saved(&v, &len);
		if (vfile_load_text("saved.lua", text, len, &again, &err))
			broken("the saved vehicle does not load", err.msg);
		text2 = saved(&again, &len2);
		if (len != len2 || memcmp(text, text2, len))
			broken("the saved vehicle loads to another", text2);
		free(text);
		free(text2);
	}
	veh_names_free(); /* nothing holds a vehicle now */
	return 0;
}
