/* lineedit.h - the one line-editing shim (after lua.c's lua_readline
 * macros): GNU readline in a terminal, a plain getline reader for anything
 * else (a pipe, CI, tests).  Only repl.c includes it; nothing else knows
 * readline.
 *
 * Two ways to read:
 *   le_read(prompt, 0)     one line of any length, blocking, by getline
 *                          (non-terminal input);
 *   le_cb_start_plain      readline's callback interface in a plain terminal
 *                          (--plain): the caller polls, so Ctrl-C is seen;
 *   le_cb_start            readline's callback interface for the dashboard:
 *                          the dashboard reads keys itself and feeds them in
 *                          (rl_getc_function), and draws the line itself
 *                          (rl_redisplay_function); readline never touches
 *                          the terminal (rl_prep_term_function is a no-op).
 */
#ifndef KS_LINEEDIT_H
#define KS_LINEEDIT_H

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <termios.h>
#include <unistd.h>

#include <readline/history.h>
#include <readline/readline.h>

typedef char *le_generator(const char *text, int state);
typedef char **le_completer(const char *text, int start, int end);

/* ---- set-up, history, completion ------------------------------------------ */

static inline void le_setup(const char *appname, le_completer *complete)
{
	rl_readline_name = appname;             /* $if kinestat in ~/.inputrc */
	rl_attempted_completion_function = complete;
	rl_catch_signals = 0;                   /* the workbench handles SIGINT */
	rl_catch_sigwinch = 0;                  /* and SIGWINCH (curses does) */
	rl_change_environment = 0;              /* no LINES/COLUMNS from readline */
	using_history();
}

/* The history file is read and written only when it is a regular file or
 * not there yet: a FIFO (or a device) would block the start or the end of
 * the session for ever.  0, or -1 when path names something else. */
static inline int le_history_usable(const char *path)
{
	struct stat st;
	return stat(path, &st) == 0 && !S_ISREG(st.st_mode) ? -1 : 0;
}

static inline int le_history_load(const char *path)
{
	if (!path || !*path)
		return 0;
	if (le_history_usable(path))
		return -1;
	read_history(path);
	return 0;
}

/* add a line unless it repeats the last one */
static inline void le_history_add(const char *line)
{
	HIST_ENTRY *last;
	if (!line || !*line)
		return;
	last = history_length > 0 ? history_get(history_base + history_length - 1) : NULL;
	if (!last || strcmp(last->line, line))
		add_history(line);
}

static inline int le_history_save(const char *path, int keep)
{
	if (!path || !*path)
		return 0;
	if (le_history_usable(path) || write_history(path))
		return -1;
	history_truncate_file(path, keep);
	return 0;
}

static inline char **le_matches(const char *text, le_generator *gen)
{
	return rl_completion_matches(text, gen);
}

static inline char *le_filename_generator(const char *text, int state)
{
	return rl_filename_completion_function(text, state);
}

/* completion: say that no default (file name) completion should follow */
static inline void le_no_default_completion(void)
{
	rl_attempted_completion_over = 1;
}

static inline void le_set_append_char(int c)
{
	rl_completion_append_character = c;
}

static inline const char *le_buffer(void)
{
	return rl_line_buffer;
}

/* ---- blocking reads -------------------------------------------------------- */

/* One line of any length without its line end (malloc'd), or NULL at end
 * of input (or an error: errno says which, EINTR for a signal). */
static inline char *le_read(const char *prompt, int edit)
{
	char *line = NULL;
	size_t cap = 0;
	ssize_t n;
	if (edit)
		return readline(prompt);
	if (prompt && *prompt) {
		fputs(prompt, stdout);
		fflush(stdout);
	}
	n = getline(&line, &cap, stdin);
	if (n < 0) {
		free(line);
		return NULL;
	}
	if (n > 0 && line[n - 1] == '\n')
		line[--n] = 0;
	if (n > 0 && line[n - 1] == '\r')
		line[--n] = 0;
	return line;
}

/* ---- the callback interface, for the dashboard ----------------------------- */

static int le_cb_pending = EOF;

static inline int le_cb_getc(FILE *f)
{
	int c = le_cb_pending;
	(void)f;
	le_cb_pending = EOF;
	return c == EOF ? '\n' : c;
}

static inline int le_cb_available(void)
{
	return le_cb_pending != EOF;
}

static inline void le_cb_noterm(int meta)
{
	(void)meta;
}

static inline void le_cb_nodeprep(void)
{
}

typedef void le_line_handler(char *line);
typedef void le_redisplay(void);
typedef void le_show_matches(char **matches, int n, int longest);

static inline void le_cb_start(const char *prompt, le_line_handler *handler, le_redisplay *redisplay,
		le_show_matches *show)
{
	static FILE *devnull;
	if (!devnull)
		devnull = fopen("/dev/null", "we"); /* e: not for children */
	if (devnull)
		rl_outstream = devnull;         /* readline writes nothing itself */
	rl_getc_function = le_cb_getc;
	rl_input_available_hook = le_cb_available;
	rl_redisplay_function = redisplay;
	rl_prep_term_function = le_cb_noterm;
	rl_deprep_term_function = le_cb_nodeprep;
	rl_completion_display_matches_hook = show;
	rl_variable_bind("bell-style", "none");
	rl_callback_handler_install(prompt, handler);
}

/* ---- fatal signals at the plain prompt -------------------------------------- */

/* readline's own signal handling is off (rl_catch_signals = 0), so a signal
 * that ends the process (SIGTERM, SIGHUP, SIGUSR1, a real-time one, ...)
 * would leave the terminal as readline set it (no echo, no line editing):
 * the terminal as it was before readline first took it, then the signal's
 * own end.  (The dashboard gives the terminal back itself, tui.c.) */
static struct termios le_tio;
static int le_have_tio;

static void le_fatal_signal(int sig)
{
	if (le_have_tio)
		tcsetattr(0, TCSANOW, &le_tio);
	signal(sig, SIG_DFL);
	raise(sig);
}

/* every signal whose default ends the process and that nobody handles or
 * ignores already (SIGINT is the workbench's; nohup's SIGHUP stays ignored) */
static inline void le_catch_fatal(void)
{
	static const int harmless[] = { SIGCHLD, SIGCONT, SIGSTOP, SIGTSTP, SIGTTIN, SIGTTOU, SIGURG, SIGWINCH,
		SIGKILL };
	struct sigaction sa;
	if (le_have_tio || tcgetattr(0, &le_tio))
		return;
	le_have_tio = 1;
	for (int sig = 1; sig <= SIGRTMAX; sig++) {
		struct sigaction old;
		int skip = 0;
		for (size_t i = 0; i < sizeof harmless / sizeof harmless[0]; i++)
			skip |= sig == harmless[i];
		/* (sigaction refuses the numbers the C library keeps to itself) */
		if (skip || sigaction(sig, NULL, &old) ||
		    (old.sa_flags & SA_SIGINFO) || old.sa_handler != SIG_DFL)
			continue;
		memset(&sa, 0, sizeof sa);
		sa.sa_handler = le_fatal_signal;
		sigemptyset(&sa.sa_mask);
		sa.sa_flags = SA_RESETHAND;
		sigaction(sig, &sa, NULL);
	}
}

/* where a plain terminal's prompt, echo and Ctrl-C note go: standard
 * output, or standard error when standard output is for machines (--json:
 * every line of it one JSON value) */
static FILE *le_plain_out;
static inline FILE *le_term_out(void)
{
	return le_plain_out ? le_plain_out : stdout;
}
static inline void le_set_term_out(FILE *f)
{
	le_plain_out = f;
}

/* the callback interface in a plain terminal: readline reads and draws
 * itself; the caller polls standard input and calls le_cb_read() */
static inline void le_cb_start_plain(const char *prompt, le_line_handler *handler)
{
	le_catch_fatal();
	rl_outstream = le_term_out();
	rl_getc_function = rl_getc;
	rl_input_available_hook = NULL;
	rl_redisplay_function = rl_redisplay;
	rl_prep_term_function = rl_prep_terminal;
	rl_deprep_term_function = rl_deprep_terminal;
	rl_completion_display_matches_hook = NULL;
	rl_callback_handler_install(prompt, handler);
}

static inline void le_cb_read(void)
{
	rl_callback_read_char();
}

/* Ctrl-C at the plain prompt: drop the line, say so, a fresh prompt */
static inline void le_cb_cancel(void);
static inline void le_cb_interrupt_plain(const char *say, const char *prompt)
{
	le_cb_cancel();
	fputs(say, le_term_out());
	fflush(le_term_out());
	rl_set_prompt(prompt);
	rl_on_new_line();
	rl_redisplay();
}

/* feed one key (a byte) to readline */
static inline void le_cb_feed(int c)
{
	le_cb_pending = c;
	rl_callback_read_char();
}

static inline void le_cb_prompt(const char *prompt)
{
	rl_set_prompt(prompt);
}

/* Ctrl-C at the prompt: drop the line being edited (and any search) */
static inline void le_cb_cancel(void)
{
	rl_callback_sigcleanup();
	rl_free_line_state();
	rl_replace_line("", 0);
	rl_point = rl_end = 0;
	rl_mark = 0;
	rl_done = 0;
}

static inline void le_cb_stop(void)
{
	rl_callback_handler_remove();
}

/* what the redisplay function draws: the prompt in use (also readline's
 * search prompt), the line and the cursor position */
static inline void le_cb_state(const char **prompt, const char **line, int *point)
{
	*prompt = rl_display_prompt ? rl_display_prompt : "";
	*line = rl_line_buffer ? rl_line_buffer : "";
	*point = rl_point;
}

static inline void le_bind(const char *keyseq, int (*fn)(int, int))
{
	rl_bind_keyseq(keyseq, fn);
}

#endif
