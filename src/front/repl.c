/* repl.c - the workbench's command line, structured like lua.c's REPL:
 * a line that starts with a command of the table runs as that command; any
 * other line runs as Lua, and a Lua chunk that is not finished (the
 * "<eof>" syntax error) continues on the secondary prompt.  SIGINT stops
 * what runs and returns to the prompt; at the prompt it only drops the line.
 *
 * Three ways in:
 *   - the dashboard (a terminal, not --plain): readline's callback interface
 *     fed by the dashboard's keys, the dashboard redrawn after every line;
 *   - plain in a terminal (--plain): readline's callback interface reading
 *     the terminal itself, polled so that Ctrl-C is seen, plain output;
 *   - plain without a terminal (a pipe, CI): getline, no prompt.
 * History ($KINESTAT_HISTORY, else ~/.kinestat_history) and completion
 * (commands, corners, hardpoints, file names, from the command table) serve
 * both readline modes. */
#include "frontend.h"
#include "lineedit.h"
#include "tui.h"

#include <errno.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define PROMPT1 "kinestat> "
#define PROMPT2 ">> "
#define HISTORY_KEEP 1000

static volatile sig_atomic_t got_sigint;
static struct session *repl_session;      /* the session the loop runs commands on */
static const struct options *repl_opts;  /* the command line's options (--json) */
static int dashboard;      /* the dashboard runs */
static int edit;           /* readline (a terminal) */
static int status;         /* plain, non-terminal: 1 once something failed */
static int eof;
static int line_error;     /* the line being run has said an error (the message line holds it) */
static char *pending;      /* an unfinished Lua chunk */
static char history_path[1200];
/* why the history is not kept this session ("": it is), said once the
 * session's messages have their place */
static char history_note[1300];
/* the benchmark's figures (KINESTAT_TIMING=FILE) */
static double t_start, t_prompt, t_prompt_epoch, upd_sum, upd_max;
static int nupd;

static void on_sigint(int sig)
{
	(void)sig;
	got_sigint = 1;
	lapi_interrupt();
}

static const char *prompt(void)
{
	return pending ? PROMPT2 : PROMPT1;
}

/* ---- running one line ------------------------------------------------------ */

static void show_error(const char *msg)
{
	if (dashboard)
		tui_error("error: %s", msg);
}

static void run_command(const char *line)
{
	struct rec *r = NULL;
	struct ks_err err;
	if (cmd_exec(repl_session, line, &r, &err)) {
		fe_error(&err);
		status = 1;
	} else {
		if ((!repl_session->quit || repl_opts->json) && fe_print(r, repl_opts->json))
			status = 1;
		if (dashboard) {
			const struct rec *c = rec_get(r, "changed"), *stop = rec_get(r, "stopped");
			if (stop && stop->type == REC_STR) /* a sweep that kept the rows before a failing step */
				tui_error("stopped %s", stop->str);
			else
				tui_message(0, "%s: %s", c && c->type == REC_STR ? "changed" : "done",
					c && c->type == REC_STR ? c->str : line);
		}
	}
	rec_free(r);
}

static void run_lua(const char *line)
{
	char *chunk = NULL;
	int st;
	if (pending) {
		size_t n = strlen(pending) + strlen(line) + 2;
		chunk = malloc(n);
		if (!chunk)
			return;
		snprintf(chunk, n, "%s\n%s", pending, line);
		free(pending);
		pending = NULL;
	} else {
		chunk = strdup(line);
		if (!chunk)
			return;
	}
	st = lapi_run_line(chunk);
	if (st == 2) {
		pending = chunk;       /* wait for the rest */
		if (dashboard)
			tui_message(0, "unfinished Lua chunk: go on (Ctrl-C drops it)");
		return;
	}
	if (st == 1)
		status = 1;
	else if (dashboard)
		tui_message(0, "Lua: done");
	free(chunk);
}

static void handle_line(const char *line)
{
	const char *p = line;
	double t0;
	while (*p == ' ' || *p == '\t')
		p++;
	if (!pending && !*p)
		return;
	line_error = 0;
	if (!pending && cmd_is_command(p))
		run_command(p);
	else
		run_lua(line);
	if (got_sigint) {
		got_sigint = 0;
		free(pending);
		pending = NULL;
		if (dashboard && !line_error) /* (an error that says where it stopped stays on the message line) */
			tui_error("interrupted (Ctrl-C): back at the prompt, the model intact");
		else
			fprintf(stderr, "kinestat: interrupted\n");
	}
	if (dashboard) {
		t0 = ks_now_ms();
		tui_progress(-1, NULL);  /* a finished command's progress goes */
		tui_collect_output();
		tui_update(repl_session);
		t0 = ks_now_ms() - t0;
		upd_sum += t0;
		if (t0 > upd_max)
			upd_max = t0;
		nupd++;
	}
}

/* ---- completion, from the command table -------------------------------------- */

static char *cand[512];
static int ncand;

static void cand_clear(void)
{
	for (int i = 0; i < ncand; i++)
		free(cand[i]);
	ncand = 0;
}

static void cand_add(const char *a, const char *b)
{
	size_t n = strlen(a) + (b ? strlen(b) : 0) + 1;
	if (ncand == (int)(sizeof cand / sizeof cand[0]) || !(cand[ncand] = malloc(n)))
		return;
	snprintf(cand[ncand++], n, "%s%s", a, b ? b : "");
}

static char *cand_gen(const char *text, int state)
{
	static int i;
	static size_t len;
	if (!state) {
		i = 0;
		len = strlen(text);
	}
	while (i < ncand) {
		const char *c = cand[i++];
		if (!strncmp(c, text, len))
			return strdup(c);
	}
	return NULL;
}

/* a candidate once */
static void cand_once(const char *a)
{
	for (int i = 0; i < ncand; i++)
		if (!strcmp(cand[i], a))
			return;
	cand_add(a, NULL);
}

/* The grammar's candidates for the word being typed: hardpoints come in
 * two steps, first the axle or corner and its dot (no space after it),
 * then (Tab again) the point. */
static void cand_grammar(char **list, const char *text)
{
	int dotted = 0;
	for (int i = 0; list && list[i]; i++) {
		const char *dot = strchr(list[i], '.');
		if (dot && !strchr(text, '.') && !strncmp(list[i], text, strlen(text))) {
			char pre[64];
			snprintf(pre, sizeof pre, "%.*s", (int)(dot - list[i] + 1), list[i]);
			cand_once(pre);
			dotted = 1;
		} else {
			cand_once(list[i]);
		}
	}
	if (dotted)
		le_set_append_char(0);
}

/* set's point named bare: the selected axle's or corner's points and parts
 * (the grammar's "front.N1" without "front."), as set takes them
 * (cmd_set_selected_word) */
static void cand_selected(char **list, const char *text)
{
	const char *sel;
	size_t n;
	if (!repl_session->selection_made || strchr(text, '.') ||
	    (unsigned)repl_session->selected >= (unsigned)KS_NTARGETS)
		return;
	sel = ks_target_names[repl_session->selected];
	n = strlen(sel);
	for (int i = 0; list && list[i]; i++)
		if (!strncmp(list[i], sel, n) && list[i][n] == '.' && !strncmp(list[i] + n + 1, text, strlen(text)))
			cand_once(list[i] + n + 1);
}

static char **complete(const char *text, int start, int end)
{
	const char *buf = le_buffer();
	char *words[64];
	int nw = 0, i = 0, files = 0;
	char **list;
	(void)end;
	cand_clear();
	/* the words before the one being completed */
	while (i < start && nw < 64) {
		int b;
		while (i < start && (buf[i] == ' ' || buf[i] == '\t'))
			i++;
		if (i >= start)
			break;
		b = i;
		while (i < start && buf[i] != ' ' && buf[i] != '\t')
			i++;
		words[nw++] = strndup(buf + b, (size_t)(i - b));
	}
	if (!strncmp(text, "kinestat.", 9) && (nw == 0 || pending || !cmd_find(words[0])))
		for (int k = 0; k < ks_ncommands; k++)
			cand_add("kinestat.", ks_commands[k].name);
	list = pending || (nw > 0 && !cmd_find(words[0])) ? NULL : cmd_complete(repl_session, nw, words, &files);
	cand_grammar(list, text);
	if (nw == 1 && cmd_find(words[0]) == &ks_commands[KC_SET])
		cand_selected(list, text);
	gram_free_list(list);
	for (int k = 0; k < nw; k++)
		free(words[k]);
	if (files) { /* and the file names */
		char *m;
		for (int state = 0; (m = le_filename_generator(text, state)); state++) {
			cand_once(m);
			free(m);
		}
	}
	le_no_default_completion();
	return ncand ? le_matches(text, cand_gen) : NULL;
}

/* the dashboard lists the matches in its output panel */
static void show_matches(char **m, int n, int longest)
{
	char line[256] = "";
	size_t len = 0;
	(void)longest;
	tui_entry(); /* the view shows the list from its first row */
	tui_print("completions:");
	for (int i = 1; i <= n; i++) {
		size_t w = strlen(m[i]);
		if (len && len + w + 2 > 100) {
			strcat(line, "\n");
			tui_print(line);
			line[0] = 0;
			len = 0;
		}
		if (w + 3 < sizeof line - len) {
			strcat(line, "  ");
			strcat(line, m[i]);
			len += w + 2;
		}
	}
	if (len)
		tui_print(line);
	tui_message(0, "%d completions", n);
}

/* ---- history ----------------------------------------------------------------- */

static void history_open(void)
{
	const char *h = getenv("KINESTAT_HISTORY"), *home = getenv("HOME");
	if (h)
		snprintf(history_path, sizeof history_path, "%s", h); /* "" : no history */
	else if (home && *home)
		snprintf(history_path, sizeof history_path, "%s/.kinestat_history", home);
	if (le_history_load(history_path)) {
		snprintf(history_note, sizeof history_note, "history: %s is not a regular file: the history is "
			"neither read nor kept this session", history_path);
		history_path[0] = 0;
	}
}

static void history_say(void)
{
	if (history_note[0])
		fe_error_msg(history_note);
}

static void history_close(void)
{
	static int done;
	if (done || !edit)
		return;
	done = 1;
	le_history_save(history_path, HISTORY_KEEP);
}

/* ---- the configuration file ------------------------------------------------------ */

/* $KINESTAT_INIT (a file; empty: none), else ~/.config/kinestat/init.lua
 * ($XDG_CONFIG_HOME) if it exists: Lua run at the start of a workbench
 * session, on the live model (key bindings go to ~/.inputrc) */
static void run_init(void)
{
	const char *e = getenv("KINESTAT_INIT"), *xdg = getenv("XDG_CONFIG_HOME"), *home = getenv("HOME");
	char path[1200];
	if (e)
		snprintf(path, sizeof path, "%s", e);
	else if (xdg && *xdg)
		snprintf(path, sizeof path, "%s/kinestat/init.lua", xdg);
	else if (home && *home)
		snprintf(path, sizeof path, "%s/.config/kinestat/init.lua", home);
	else
		return;
	if (!*path || (!e && access(path, R_OK) != 0))
		return;
	if (lapi_run_file(path, 0, NULL))
		status = 1;
}

/* ---- the dashboard ------------------------------------------------------------ */

static void redisplay(void)
{
	const char *p, *l;
	int point;
	le_cb_state(&p, &l, &point);
	tui_cmdline(p, l, point);
}

static void on_line(char *line)
{
	if (!line) {                 /* Ctrl-D at an empty prompt */
		eof = 1;
		return;
	}
	got_sigint = 0;    /* a Ctrl-C from now on is for this line */
	le_history_add(line);
	tui_echo(prompt(), line);
	handle_line(line);
	free(line);
	le_cb_prompt(prompt());
}

static void on_progress(struct session *s, double fraction, const char *what)
{
	(void)s;
	tui_check_resize();  /* a resize during a long command redraws at once */
	fe_progress_paced(fraction, what, tui_progress);
}

/* quit with unsaved changes: the question on the message line, y or n */
static int dashboard_confirm(struct session *s, const char *question)
{
	(void)s;
	tui_message(1, "%s", question);
	for (;;) {
		int k = tui_getkey();
		if (k == 'y' || k == 'Y')
			return 1;
		if (k == 'n' || k == 'N' || k == 27 || k == '\r' || k == '\n' || k == 3 || k == TUI_KEY_EOF || got_sigint) {
			got_sigint = 0;
			return 0;
		}
		if (k == TUI_KEY_RESIZE) {
			tui_resize();
			tui_message(1, "%s", question);
		}
	}
}

/* the same in a plain terminal: a line read from it (readline is off while
 * a line runs, the terminal cooked) */
static int plain_confirm(struct session *s, const char *question)
{
	char ans[64];
	(void)s;
	fprintf(le_term_out(), "kinestat: %s ", question);
	fflush(le_term_out());
	if (!fgets(ans, sizeof ans, stdin)) {
		clearerr(stdin);
		return 0;
	}
	return ans[0] == 'y' || ans[0] == 'Y';
}

static int next_panels(int count, int key)
{
	(void)count;
	(void)key;
	tui_next_page();
	return 0;
}

static int zoom_output(int count, int key)
{
	(void)count;
	(void)key;
	tui_toggle_full(repl_session);
	return 0;
}

static void on_error(const char *msg)
{
	line_error = 1;
	show_error(msg);
}

static int page_up(int count, int key)
{
	(void)count;
	(void)key;
	tui_scroll(-1);
	return 0;
}

static int page_down(int count, int key)
{
	(void)count;
	(void)key;
	tui_scroll(1);
	return 0;
}

static void run_dashboard(void)
{
	le_cb_start(PROMPT1, on_line, redisplay, show_matches);
	le_bind("\033[5~", page_up);
	le_bind("\033[6~", page_down);
	le_bind("\033OQ", next_panels);   /* F2 (xterm, screen) */
	le_bind("\033[12~", next_panels); /* F2 (rxvt) */
	le_bind("\033OR", zoom_output);   /* F3 (xterm, screen) */
	le_bind("\033[13~", zoom_output); /* F3 (rxvt) */
	repl_session->selection_made = 1;  /* the status bar shows one: set takes its bare point names */
	repl_session->progress = on_progress;
	repl_session->confirm = dashboard_confirm;
	fe_error_hook = on_error;
	if (repl_session->model.loaded)
		tui_message(0, "type a command (%s lists them) or Lua; Tab completes", ks_commands[KC_HELP].name);
	else
		tui_message(0, "no vehicle: %s (Tab completes file names)", cmd_usage(&ks_commands[KC_LOAD], -1));
	history_say();
	run_init();
	tui_collect_output();
	tui_update(repl_session);
	redisplay();
	t_prompt = ks_now_ms();
	{
		struct timespec ts;
		clock_gettime(CLOCK_REALTIME, &ts);
		t_prompt_epoch = ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
	}
	while (!repl_session->quit && !eof) {
		int k = tui_getkey();
		if (got_sigint) {    /* Ctrl-C at the prompt: drop the line, stay */
			const char *p, *l;
			int point, had;
			got_sigint = 0;
			le_cb_state(&p, &l, &point);
			had = *l || pending;
			le_cb_cancel();
			free(pending);
			pending = NULL;
			le_cb_prompt(PROMPT1);
			tui_message(0, had ? "Ctrl-C: line dropped" : "Ctrl-C: nothing runs (quit or Ctrl-D leaves)");
			redisplay();
		}
		if (k == TUI_KEY_EOF)
			break;
		if (k == TUI_KEY_NONE)
			continue;
		if (k == TUI_KEY_RESIZE) {
			tui_resize();
			redisplay();
			continue;
		}
		le_cb_feed(k);
	}
	le_cb_stop();
	fe_error_hook = NULL;
	repl_session->progress = NULL;
	repl_session->confirm = NULL;
	tui_end();
}

/* ---- plain line mode ------------------------------------------------------------- */

/* a line in the plain terminal: the terminal is given back to cooked mode
 * while the line runs, so Ctrl-C and output behave as usual */
static void on_plain_line(char *line)
{
	got_sigint = 0;
	le_cb_stop();
	if (!line) {
		eof = 1;
		fputc('\n', le_term_out());
		return;
	}
	le_history_add(line);
	handle_line(line);
	free(line);
	if (!repl_session->quit)
		le_cb_start_plain(prompt(), on_plain_line);
}

static void run_plain(void)
{
	history_say();
	run_init();
	t_prompt = ks_now_ms();
	if (edit) {
		if (isatty(2))
			repl_session->progress = fe_progress_stderr;
		repl_session->confirm = plain_confirm;
		le_cb_start_plain(PROMPT1, on_plain_line);
		while (!repl_session->quit && !eof) {
			struct pollfd p = { .fd = 0, .events = POLLIN };
			int r = poll(&p, 1, -1);
			if (got_sigint) {   /* Ctrl-C at the plain prompt: a fresh line */
				got_sigint = 0;
				free(pending);
				pending = NULL;
				le_cb_interrupt_plain("^C (quit or Ctrl-D leaves)\n", PROMPT1);
				continue;
			}
			if (r > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL)) && !(p.revents & POLLIN))
				break;
			if (r > 0)
				le_cb_read();
		}
		if (!eof && !repl_session->quit)
			le_cb_stop();
		repl_session->progress = NULL;
		repl_session->confirm = NULL;
		return;
	}
	while (!repl_session->quit) {
		char *line = le_read(NULL, 0);
		if (!line) {
			if (got_sigint && errno == EINTR) { /* kill -INT while waiting */
				got_sigint = 0;
				clearerr(stdin);
				continue;
			}
			break;
		}
		got_sigint = 0;
		handle_line(line);
		free(line);
	}
}

/* ---- entry --------------------------------------------------------------------- */

static void write_timing(void)
{
	const char *path = getenv("KINESTAT_TIMING");
	FILE *f;
	if (!path || !*path || !(f = fopen(path, "w")))
		return;
	fprintf(f, "startup_to_prompt_ms %.3f\n", t_prompt - t_start);
	fprintf(f, "prompt_epoch_ms %.3f\n", t_prompt_epoch);
	fprintf(f, "dashboard_updates %d\n", nupd);
	fprintf(f, "dashboard_update_mean_ms %.3f\n", nupd ? upd_sum / nupd : 0.0);
	fprintf(f, "dashboard_update_max_ms %.3f\n", upd_max);
	fprintf(f, "dashboard %s\n", dashboard ? "yes" : "no");
	fprintf(f, "cmdline_chars_measured %ld\n", tui_cmdline_work());
	fclose(f);
}

int repl_main(struct session *s, const struct options *o)
{
	struct sigaction sa;
	t_start = fe_start_ms ? fe_start_ms : ks_now_ms();
	repl_session = s;
	repl_opts = o;
	s->interrupted = &got_sigint;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_sigint;   /* no SA_RESTART: a read returns EINTR */
	sigemptyset(&sa.sa_mask);
	sigaction(SIGINT, &sa, NULL);

	dashboard = !o->plain && !o->json && tui_start() == 0;
	edit = dashboard || isatty(0);
	if (edit) {
		le_setup("kinestat", complete);
		if (o->json)
			le_set_term_out(stderr);
		history_open();
		atexit(history_close);   /* also after os.exit() in a script */
	}
	if (dashboard)
		run_dashboard();
	else
		run_plain();
	if (pending && !repl_session->quit) { /* the input ended inside a Lua chunk */
		lapi_incomplete(pending);
		status = 1;
	}
	history_close();
	write_timing();
	free(pending);
	pending = NULL;
	cand_clear();
	signal(SIGINT, SIG_DFL);
	s->interrupted = NULL;
	/* in a terminal the session ends well when the user leaves it; without
	 * one, a failed line makes the exit status 1 (like -e) */
	return edit ? 0 : status;
}
