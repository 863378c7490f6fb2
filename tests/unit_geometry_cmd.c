/* unit_geometry_cmd.c - the wheel geometry commands through the command
 * layer: the grammar of the QUANTITY words (G_MANY: none or more words of a
 * set, before the positionals that take the last words), its completion, and
 * the tables of geometry, travel and steer within 80 columns (fitted
 * records). */
#include "check.h"
#include "commands.h"
#include "render.h"
#include "travel.h"

#include <stdlib.h>

static struct session s;

static enum ks_status parse(const char *line, struct cmd_args *a, struct ks_err *err, char ***argv, int *argc)
{
	*argc = cmd_split(line, argv);
	return gram_parse(cmd_find((*argv)[0]), &s, *argc, *argv, a, err);
}

/* the widest line of a command's table */
static int widest(const char *line)
{
	struct ks_err err;
	struct rec *r = NULL;
	char *t;
	int w = 0, col = 0;
	if (cmd_exec(&s, line, &r, &err)) {
		printf("     %s: %s\n", line, err.msg);
		return 1000;
	}
	t = rec_to_table(r);
	for (const char *p = t; *p; p++) {
		col = *p == '\n' ? 0 : col + 1;
		if (col > w)
			w = col;
	}
	free(t);
	rec_free(r);
	return w;
}

static int has(char **list, const char *word)
{
	for (int i = 0; list && list[i]; i++)
		if (!strcmp(list[i], word))
			return 1;
	return 0;
}

int main(void)
{
	struct ks_err err;
	struct rec *r = NULL;
	struct cmd_args a;
	char **argv;
	int argc, q[8];

	session_init(&s);
	if (cmd_exec(&s, "load vehicles/zhou2020.lua", &r, &err)) {
		printf("cannot load the paper's vehicle: %s\n", err.msg);
		return 1;
	}
	rec_free(r);

	TEST("the table: every row where enum ks_command puts it, each name once; the charts' leads their names") {
		static const struct { int id; const char *name; } rows[] = {
			{ KC_LOAD, "load" }, { KC_SHOW, "show" }, { KC_CORNER, "corner" }, { KC_SWEEP, "sweep" },
			{ KC_MC, "mc" }, { KC_PLOT, "plot" }, { KC_EXPORT, "export" }, { KC_HELP, "help" },
			{ KC_QUIT_NOW, "quit!" },
		};
		CHECK(ks_ncommands == KC_NCOMMANDS);
		for (int i = 0; i < ks_ncommands; i++) {
			CHECK(ks_commands[i].name && ks_commands[i].run && cmd_find(ks_commands[i].name) == &ks_commands[i]);
			CHECK(gram_nforms(&ks_commands[i]) >= 1 && gram_nforms(&ks_commands[i]) <= G_MAXFORMS);
			for (int f = 0; f < gram_nforms(&ks_commands[i]); f++) { /* (counted past the parser's limits) */
				const struct gform *g = &ks_commands[i].forms[f];
				int np = 0, no = 0;
				while (g->pos && np <= G_MAXPOS && g->pos[np].name)
					np++;
				while (g->opts && no <= G_MAXOPTS && g->opts[no])
					no++;
				CHECK(np <= G_MAXPOS && no <= G_MAXOPTS);
			}
		}
		CHECK(gram_nforms(&ks_commands[KC_PLOT]) == CH_NKINDS && gram_nforms(&ks_commands[KC_LOAD]) == 1);
		for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++)
			CHECK(!strcmp(ks_commands[rows[i].id].name, rows[i].name));
		for (int k = 0; k < CH_NKINDS; k++)
			CHECK(!strcmp(gram_lead(&ks_commands[KC_PLOT].forms[k]), ks_chart_names[k]) &&
			      ks_commands[KC_EXPORT].forms[k].id == k);
		CHECK(!strcmp(gram_lead(&ks_commands[KC_EXPLAIN].forms[EXPLAIN_OPT]), "opt"));
	}
	TEST("grammar: plot travel takes QUANTITY words in order; without them none") {
		CHECK(parse("plot travel FL -10 10 5 toe camber to x.png", &a, &err, &argv, &argc) == KS_OK);
		CHECK(args_indices(&a, A_QUANTITY, q, 8) == 2 && q[0] == TQ_TOE && q[1] == TQ_CAMBER);
		CHECK(args_num(&a, A_STEP, 0) == 5 && !strcmp(args_word(&a, A_DEST, ""), "x.png"));
		cmd_free_words(argc, argv);
		CHECK(parse("plot travel FL -10 10 5 mode=roll", &a, &err, &argv, &argc) == KS_OK);
		CHECK(args_indices(&a, A_QUANTITY, q, 8) == 0 && args_index(&a, A_MODE, -1) == TRAVEL_ROLL);
		cmd_free_words(argc, argv);
	}
	TEST("grammar: export travel leaves FILE.csv the last word after the QUANTITY words") {
		CHECK(parse("export travel front -10 10 5 camber K out.csv", &a, &err, &argv, &argc) == KS_OK);
		CHECK(args_indices(&a, A_QUANTITY, q, 8) == 2 && q[0] == TQ_CAMBER && q[1] == TQ_K);
		CHECK(!strcmp(args_word(&a, A_FILE, ""), "out.csv"));
		cmd_free_words(argc, argv);
		CHECK(parse("export steer -10 10 5 out.csv", &a, &err, &argv, &argc) == KS_OK);
		CHECK(args_indices(&a, A_QUANTITY, q, 8) == 0 && !strcmp(args_word(&a, A_FILE, ""), "out.csv"));
		cmd_free_words(argc, argv);
	}
	TEST("grammar: a QUANTITY word twice, or one not in the set, is refused naming it and listing the set") {
		CHECK(parse("plot travel FL -10 10 5 camber camber", &a, &err, &argv, &argc) == KS_EINPUT);
		CHECK(strstr(err.msg, "plot travel: quantity 'camber' is given twice") != NULL);
		cmd_free_words(argc, argv);
		CHECK(parse("plot steer -10 10 5 camber", &a, &err, &argv, &argc) == KS_EINPUT);
		CHECK(strstr(err.msg, "unknown quantity 'camber' (accepted: angle_left, angle_right,") != NULL);
		cmd_free_words(argc, argv);
		CHECK(parse("export travel FL -10 10 5", &a, &err, &argv, &argc) == KS_EINPUT);
		CHECK(strstr(err.msg, "FILE.csv is missing") != NULL);
		cmd_free_words(argc, argv);
	}
	TEST("grammar: the usage says [QUANTITY...]") {
		CHECK(strstr(cmd_usage(cmd_find("plot"), CH_TRAVEL), "plot travel AXLE_OR_CORNER FROM TO STEP [QUANTITY...] "
			"[mode=bump|roll]") != NULL);
		CHECK(!strcmp(cmd_usage(cmd_find("travel"), 0), "travel AXLE_OR_CORNER FROM TO STEP [mode=bump|roll]"));
	}
	TEST("completion: after STEP the QUANTITY words; for export also file names") {
		char *w1[] = { "travel", "FL", "-10", "10", "5" }, *w2[] = { "travel", "FL", "-10", "10", "5", "camber" };
		int files = 0;
		char **l = cmd_complete(&s, 0, NULL, &files);
		CHECK(has(l, "geometry") && has(l, "travel") && has(l, "steer"));
		gram_free_list(l);
		{
			char *words[] = { "plot", w1[0], w1[1], w1[2], w1[3], w1[4] };
			l = cmd_complete(&s, 6, words, &files);
			CHECK(has(l, "camber") && has(l, "roll_centre") && has(l, "mode=bump") && !files);
			gram_free_list(l);
		}
		{
			char *words[] = { "export", w2[0], w2[1], w2[2], w2[3], w2[4], w2[5] };
			l = cmd_complete(&s, 7, words, &files);
			CHECK(has(l, "toe") && files);
			gram_free_list(l);
		}
		{
			char *words[] = { "steer" };
			l = cmd_complete(&s, 1, words, &files);
			CHECK(has(l, "curve"));
			gram_free_list(l);
		}
	}
	TEST("80 columns: the tables of geometry, travel, steer and steer curve") {
		static const char *const lines[] = {
			"geometry", "geometry front", "geometry RL", "travel FL -80 80 10", "travel RR -20 20 10 mode=roll",
			"travel FL 250 400 50", "steer curve -30 30 10", "steer curve 0 300 50 axle=rear", "steer 10",
			"geometry", "steer -10",
		};
		for (size_t i = 0; i < sizeof lines / sizeof lines[0]; i++) {
			int w = widest(lines[i]);
			if (w > 80)
				printf("     %s: %d columns\n", lines[i], w);
			CHECK(w <= 80);
		}
	}
	session_free(&s);
	veh_names_free();
	return check_report();
}
