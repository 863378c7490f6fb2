/* fuzz_cmdline.c - libFuzzer target: the command line (make fuzz,
 * tests/fuzz/run).  The input is a few lines of words (at most MAX_LINES,
 * cut at newlines), each run as a workbench command on the paper's
 * vehicle, as -e runs it; each result is rendered as a table and as JSON,
 * and each line is also completed as the line editor would.  Besides a
 * crash, a sanitizer report, a leak or a hang, the target fails when a
 * command breaks the house rules:
 *   - a failed command leaves the live model exactly as it was (its saved
 *     text is the same) and says why (a message);
 *   - a record holds no NaN.
 * The commands run in a private temporary folder (every '/' of the input
 * is a '_', so that no file is written elsewhere; the folder is emptied
 * after each input), with no gnuplot on PATH, and a long command is
 * interrupted after MAX_STEPS steps of progress (as Ctrl-C would), so that
 * one input takes at most a few seconds.  KS_FUZZ_VEHICLE names another
 * vehicle file to start from. */
#include "commands.h"
#include "lua_vehicle.h"
#include "render.h"

#include <dirent.h>
#include <fcntl.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define MAX_LINES 8
#define MAX_STEPS 200

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static struct vehicle start;
static char folder[256];
static int home = -1; /* the working folder libFuzzer reads and writes in */
static volatile sig_atomic_t stop;
static int steps;

static void broken(const char *what, const char *line, const char *detail)
{
	fprintf(stderr, "fuzz_cmdline: %s: '%s': %s\n", what, line, detail);
	abort();
}

static void empty_folder(void)
{
	DIR *d = opendir(".");
	struct dirent *e;
	if (!d)
		return;
	while ((e = readdir(d)))
		if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
			unlink(e->d_name);
	closedir(d);
}

static void remove_folder(void)
{
	if (chdir(folder) == 0)
		empty_folder();
	if (home >= 0 && fchdir(home) == 0)
		rmdir(folder);
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
	const char *path = getenv("KS_FUZZ_VEHICLE"), *tmp = getenv("TMPDIR");
	struct ks_err err;
	(void)argc;
	(void)argv;
	if (!path)
		path = "vehicles/zhou2020.lua";
	if (vfile_load(path, &start, &err)) {
		fprintf(stderr, "fuzz_cmdline: %s\n", err.msg);
		exit(1);
	}
	snprintf(folder, sizeof folder, "%s/ks_fuzz.XXXXXX", tmp && *tmp ? tmp : "/tmp");
	if (!mkdtemp(folder) || (home = open(".", O_RDONLY | O_DIRECTORY | O_CLOEXEC)) < 0) {
		perror("fuzz_cmdline: a private folder");
		exit(1);
	}
	atexit(remove_folder);
	setenv("PATH", "/nonexistent", 1); /* plot: no gnuplot, at once */
	return 0;
}

/* the progress of a long command: interrupted after MAX_STEPS steps */
static void progress(struct session *s, double fraction, const char *what)
{
	(void)s;
	(void)fraction;
	(void)what;
	if (++steps > MAX_STEPS)
		stop = 1;
}

static char *model_text(const struct session *s)
{
	char *text = NULL;
	size_t len;
	FILE *f = open_memstream(&text, &len);
	if (!f || vfile_write(f, &s->model.veh) || fclose(f))
		broken("save", "", "vfile_write failed");
	return text;
}

static const char *nan_in(const struct rec *r)
{
	if (r->type == REC_NUM && isnan(r->num))
		return r->key ? r->key : "(an element)";
	for (const struct rec *c = r->first; c; c = c->next) {
		const char *k = nan_in(c);
		if (k)
			return k;
	}
	return NULL;
}

static void complete(struct session *s, const char *line)
{
	char **words, **cands;
	int n = cmd_split(line, &words), files;
	if (n < 0)
		return;
	if ((cands = cmd_complete(s, n, words, &files)))
		gram_free_list(cands);
	cmd_free_words(n, words);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct session s;
	struct ks_err err;
	char *text = malloc(size + 1), *line, *next;
	int n = 0;
	memcpy(text, data, size);
	text[size] = 0;
	for (size_t i = 0; i < size; i++)
		if (text[i] == '/')
			text[i] = '_';
	if (chdir(folder))
		broken("the private folder", folder, "cannot enter it");
	session_init(&s);
	if (session_commit(&s, &start, "load", &err))
		broken("the start", "", err.msg);
	s.interrupted = &stop;
	s.progress = progress;
	for (line = text; line && n < MAX_LINES && !s.quit; line = next, n++) {
		struct rec *r = NULL;
		char *before = model_text(&s);
		enum ks_status st;
		if ((next = strchr(line, '\n')))
			*next++ = 0;
		complete(&s, line);
		stop = 0;
		steps = 0;
		err.msg[0] = 0;
		st = cmd_exec(&s, line, &r, &err);
		if (st) {
			char *after = model_text(&s);
			if (strcmp(before, after))
				broken("a failed command changed the model", line, err.msg);
			if (!err.msg[0])
				broken("a failed command without a message", line, "");
			free(after);
		} else if (r) {
			const char *k = nan_in(r);
			char *t = rec_to_table(r), *j = rec_to_json(r);
			if (k)
				broken("a NaN in the record", line, k);
			free(t);
			free(j);
		}
		rec_free(r);
		free(before);
	}
	session_free(&s);
	free(text);
	empty_folder();
	if (fchdir(home))
		broken("the working folder", "", "cannot go back to it");
	return 0;
}
