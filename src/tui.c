/* tui.c - the dashboard: title bar, hardpoints of the selected axle or
 * corner, the four corners' motion ratio and K, the last cornering result,
 * the output panel, a message line, a status bar and the command line.
 *
 *   row 0              title: vehicle, file, mass, CG
 *   rows 1..ph         hardpoints (left) | corners, the selected corner's
 *                      screws S_H and r_s [v; w], cornering (right)
 *   row ph+1           the output panel's rule
 *   rows ph+2..H-3-m   output: what commands and scripts printed, a line
 *                      wider than the screen wrapped onto continuation rows
 *                      indented by two (scrolling counts screen rows)
 *   rows H-2-m..H-3    message line: m rows, 1 to 3 for a long message
 *                      (then its last row shows the end after "...")
 *   row H-2            status bar
 *   row H-1            command line (drawn for repl.c's line editor)
 *
 * Every panel is drawn from a command record: nothing here computes. */
#include "tui.h"
#include "commands.h"
#include "frontend.h"
#include "term.h"

#include <errno.h>
#include <fcntl.h>
#include <locale.h>
#include <poll.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <unistd.h>
#include <wchar.h>

#define PANEL_ROWS 16
#define LOG_MAX 4000

static struct {
	int active;
	SCREEN *scr;
	FILE *termout;              /* the terminal, for curses */
	int saved_out, saved_err;   /* the real stdout and stderr */
	int cap;                    /* the scratch file stdout/stderr go to */
	struct termios tio;         /* the terminal as we found it */
	int have_tio;
	int color;
	/* records the panels show */
	struct rec *hp, *corners, *veh, *corn;
	int selected;
	char err[600];              /* why the panels are empty */
	/* the output panel: the lines as printed, each with the screen rows it
	 * takes wrapped at wrap_w columns; top is a screen row, not a line */
	struct logline { char *text; int rows; } log[LOG_MAX];
	int nlog, cmd_start, top;
	int wrap_w, nrows;          /* the width rows were counted at, all lines' rows */
	char partial[4096];         /* a last line without its newline */
	/* message line (wrapped onto up to MSG_ROWS rows), status */
	char msg[4096];
	int msg_error;
	char progress[128];
	/* command line */
	char prompt[256], *line;    /* the line: any length */
	size_t line_cap;
	int point;
} T = { .saved_out = -1, .saved_err = -1, .cap = -1 };

enum { C_BAR = 1, C_TITLE, C_ERR, C_OK, C_HEAD };

/* ---- restoring the terminal, whatever happens ------------------------------ */

static void restore_fds(void)
{
	fflush(stdout);
	fflush(stderr);
	if (T.saved_out >= 0) {
		dup2(T.saved_out, 1);
		close(T.saved_out);
		T.saved_out = -1;
	}
	if (T.saved_err >= 0) {
		dup2(T.saved_err, 2);
		close(T.saved_err);
		T.saved_err = -1;
	}
}

void tui_end(void)
{
	if (!T.active)
		return;
	T.active = 0;
	endwin();
	if (T.termout)
		fflush(T.termout);
	if (T.have_tio)
		tcsetattr(0, TCSANOW, &T.tio);
	restore_fds();
	if (T.cap >= 0)
		close(T.cap);
	T.cap = -1;
	if (T.scr)
		delscreen(T.scr);
	T.scr = NULL;
	if (T.termout)
		fclose(T.termout);
	T.termout = NULL;
	rec_free(T.hp);
	rec_free(T.corners);
	rec_free(T.veh);
	rec_free(T.corn);
	T.hp = T.corners = T.veh = T.corn = NULL;
	for (int i = 0; i < T.nlog; i++)
		free(T.log[i].text);
	T.nlog = T.nrows = T.wrap_w = T.top = T.cmd_start = 0;
	free(T.line);
	T.line = NULL;
	T.line_cap = 0;
}

/* SIGSEGV, SIGABRT, SIGTERM, SIGPIPE, SIGUSR1 ... (every signal that
 * would end the process): give the terminal back, then die of the same
 * signal (htop's fail() calls CRT_done() first). */
static void fatal_signal(int sig)
{
	static const char msg[] = "kinestat: fatal signal; the terminal was restored\n";
	if (T.active) {
		T.active = 0;
		endwin();
		if (T.have_tio)
			tcsetattr(0, TCSANOW, &T.tio);
		if (T.saved_out >= 0)
			dup2(T.saved_out, 1);
		if (T.saved_err >= 0)
			dup2(T.saved_err, 2);
		if (sig != SIGTERM && sig != SIGHUP)
			(void)!write(2, msg, sizeof msg - 1);
	}
	signal(sig, SIG_DFL);
	raise(sig);
}

static void install_fatal_handlers(void)
{
	/* every signal whose default ends the process */
	static const int sigs[] = { SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE,
		SIGXCPU, SIGXFSZ, SIGUSR1, SIGUSR2, SIGALRM, SIGVTALRM, SIGPROF, SIGSYS, SIGTRAP, SIGPOLL,
#ifdef SIGSTKFLT
		SIGSTKFLT,
#endif
#ifdef SIGPWR
		SIGPWR,
#endif
	};
	static int registered;
	struct sigaction sa;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = fatal_signal;
	sigemptyset(&sa.sa_mask);
	sa.sa_flags = SA_RESETHAND;
	for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++)
		sigaction(sigs[i], &sa, NULL);
	for (int sig = SIGRTMIN; sig <= SIGRTMAX; sig++) /* the real-time signals end it too */
		sigaction(sig, &sa, NULL);
	if (!registered)
		atexit(tui_end);
	registered = 1;
}

/* ---- start -------------------------------------------------------------- */

int tui_start(void)
{
	const char *term = getenv("TERM");
	char path[] = "/tmp/kinestat-out.XXXXXX";
	const char *tmpdir = getenv("TMPDIR");
	char tpath[1100];
	int fd;

	if (T.active)
		return 0;
	if (!term || !*term || !strcmp(term, "dumb") || !isatty(0) || !isatty(1))
		return -1;
	setlocale(LC_CTYPE, "");
	T.have_tio = tcgetattr(0, &T.tio) == 0;
	fd = dup(1);
	if (fd >= 0)
		fcntl(fd, F_SETFD, FD_CLOEXEC);  /* children write to stdout, not past it */
	if (fd < 0 || !(T.termout = fdopen(fd, "w"))) {
		if (fd >= 0)
			close(fd);
		return -1;
	}
	if (!(T.scr = newterm(NULL, T.termout, stdin))) {
		fclose(T.termout);
		T.termout = NULL;
		return -1;
	}
	/* stdout and stderr into a scratch file for the output panel */
	snprintf(tpath, sizeof tpath, "%s/kinestat-out.XXXXXX", tmpdir && *tmpdir ? tmpdir : "/tmp");
	T.cap = mkstemp(tpath);
	if (T.cap < 0) {
		T.cap = mkstemp(path);
		snprintf(tpath, sizeof tpath, "%s", path);
	}
	if (T.cap >= 0) {
		unlink(tpath);
		fflush(stdout);
		fflush(stderr);
		T.saved_out = fcntl(1, F_DUPFD_CLOEXEC, 3);
		T.saved_err = fcntl(2, F_DUPFD_CLOEXEC, 3);
		fcntl(T.cap, F_SETFD, FD_CLOEXEC);
		dup2(T.cap, 1);
		dup2(T.cap, 2);
	}
	T.active = 1;
	install_fatal_handlers();
	cbreak();               /* Ctrl-C stays SIGINT, Ctrl-Z stays SIGTSTP */
	noecho();
	nonl();
	keypad(stdscr, FALSE);  /* readline reads the raw escape sequences */
	meta(stdscr, TRUE);
	set_escdelay(25);
	timeout(250);           /* wake up now and then to look at Ctrl-C */
	if (has_colors()) {
		int bg;
		start_color();
		bg = use_default_colors() == OK ? -1 : COLOR_BLACK;
		init_pair(C_BAR, COLOR_BLACK, COLOR_CYAN);
		init_pair(C_TITLE, COLOR_WHITE, COLOR_BLUE);
		init_pair(C_ERR, COLOR_RED, bg);
		init_pair(C_OK, COLOR_GREEN, bg);
		init_pair(C_HEAD, COLOR_CYAN, bg);
		T.color = 1;
	}
	return 0;
}

/* ---- drawing helpers -------------------------------------------------------- */

static int attr_of(int pair, int extra)
{
	return (T.color ? COLOR_PAIR(pair) : (pair == C_BAR || pair == C_TITLE ? A_REVERSE : 0)) | extra;
}

static size_t visible(char *out, const char *l, size_t n);

/* the bottom of the area being drawn (a panel's last row + 1): put() draws
 * nothing below it */
static int clip_y = 1 << 30;

/* text at (y, x), at most w columns and above clip_y (names and messages
 * may hold anything: visible() shows it) */
static void put(int y, int x, int w, int attr, const char *fmt, ...) __attribute__((format(printf, 5, 6)));
static void put(int y, int x, int w, int attr, const char *fmt, ...)
{
	char buf[1024], vis[1024];
	va_list ap;
	if (w <= 0 || y < 0 || y >= LINES || y >= clip_y || x >= COLS)
		return;
	if (x + w > COLS)
		w = COLS - x;
	va_start(ap, fmt);
	vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
	visible(vis, buf, strlen(buf));
	if (attr)
		attron(attr);
	mvaddnstr(y, x, vis, w);
	if (attr)
		attroff(attr);
}

/* a full-width bar */
static void bar(int y, int pair, const char *text)
{
	int a = attr_of(pair, 0);
	char vis[1024];
	snprintf(vis, sizeof vis, "%s", text);
	visible(vis, vis, strlen(vis)); /* in place: it never grows */
	attron(a);
	mvhline(y, 0, ' ', COLS);
	mvaddnstr(y, 0, vis, COLS);
	attroff(a);
}

static const struct rec *child(const struct rec *r, const char *key)
{
	return r ? rec_get(r, key) : NULL;
}

static double num(const struct rec *r, const char *key)
{
	return r ? rec_get_num(r, key, 0.0 / 0.0) : 0.0 / 0.0;
}

static int boolean(const struct rec *r, const char *key)
{
	const struct rec *b = child(r, key);
	return b && b->type == REC_BOOL && b->ival;
}

static const char *str(const struct rec *r, const char *key)
{
	const struct rec *c = child(r, key);
	return c && c->type == REC_STR ? c->str : "";
}

/* ---- long lines: display columns, wrapping ------------------------------------ */

#define WRAP_INDENT 2   /* a wrapped line's continuation rows start this far in */
#define MSG_ROWS 3      /* a long message takes up to this many rows */

/* the next character of s: its display columns (UTF-8 in a UTF-8 locale),
 * its bytes in *len */
static int char_cols(const char *s, int *len)
{
	mbstate_t st;
	wchar_t wc;
	size_t k;
	int cw;
	memset(&st, 0, sizeof st);
	k = mbrtowc(&wc, s, MB_CUR_MAX, &st);
	if (k == (size_t)-1 || k == (size_t)-2 || k == 0) {
		*len = 1;
		return 1;
	}
	cw = wcwidth(wc);
	*len = (int)k;
	return cw < 0 ? 1 : cw;
}

/* display columns of the first n bytes of s */
static int columns(const char *s, int n)
{
	int w = 0, k;
	while (n > 0 && *s) {
		w += char_cols(s, &k);
		s += k;
		n -= k;
	}
	return w;
}

/* bytes of the next character of s */
static int char_len(const char *s)
{
	int k;
	char_cols(s, &k);
	return k;
}

/* One screen row of s in at most w columns: the bytes to show (without
 * trailing spaces), and in *next where the following row starts (spaces
 * skipped).  A row ends after the last word that fits; a word is cut only
 * if it alone is wider than the row. */
static int wrap_span(const char *s, int w, int *next)
{
	int n = 0, col = 0, brk = 0, text = 0, k, cw;
	while (s[n]) {
		cw = char_cols(s + n, &k);
		if (col + cw > w)
			break;
		if (s[n] != ' ')
			text = 1;
		else if (text)          /* a space after some text: a place to break */
			brk = n;
		col += cw;
		n += k;
	}
	if (s[n] && s[n] != ' ' && brk > 0)
		n = brk;
	if (n == 0 && s[0])         /* not even one character fits */
		n = char_len(s);
	*next = n;
	while (s[*next] == ' ')
		(*next)++;
	while (n > 0 && s[n - 1] == ' ')
		n--;
	return n;
}

/* Row by row through the line *s at w columns (*row 0 before the first
 * call): each call sets *p and *n to the next row's bytes and returns the
 * column it starts at (continuation rows are indented), or -1 after the
 * last row.  An empty line has one (empty) row. */
static int wrap_row(const char **s, int *row, int w, const char **p, int *n)
{
	int indent = *row && w > WRAP_INDENT ? WRAP_INDENT : 0, next;
	if (*row && !**s)
		return -1;
	*p = *s;
	*n = wrap_span(*s, w - indent, &next);
	*s += next;
	(*row)++;
	return indent;
}

/* the screen rows of s wrapped at w columns */
static int count_rows(const char *s, int w)
{
	const char *p;
	int row = 0, n;
	while (wrap_row(&s, &row, w, &p, &n) >= 0)
		;
	return row;
}

/* n bytes of p at (y, x): the caller has made sure they fit */
static void put_row(int y, int x, int attr, const char *p, int n)
{
	if (attr)
		attron(attr);
	mvaddnstr(y, x, p, n);
	if (attr)
		attroff(attr);
}

/* count every line's rows again if the width changed (a resize) */
static void rewrap(void)
{
	if (T.wrap_w == COLS)
		return;
	T.wrap_w = COLS;
	T.nrows = 0;
	for (int i = 0; i < T.nlog; i++) {
		T.log[i].rows = count_rows(T.log[i].text, COLS);
		T.nrows += T.log[i].rows;
	}
}

/* the first screen row of log line i */
static int row_of(int i)
{
	int r = 0;
	rewrap();
	for (int k = 0; k < i && k < T.nlog; k++)
		r += T.log[k].rows;
	return r;
}

/* ---- the panels ------------------------------------------------------------- */

static void draw_title(void)
{
	char t[512];
	if (T.veh)
		snprintf(t, sizeof t, " kinestat | %s | mass %.0f kg | CG %.1f %.1f %.1f mm | %s", str(T.veh, "name"),
			num(T.veh, "mass"), num(T.veh, "cg.0"), num(T.veh, "cg.1"), num(T.veh, "cg.2"),
			str(T.veh, "file"));
	else
		snprintf(t, sizeof t, " kinestat %s | no vehicle loaded (load FILE)", KS_VERSION);
	bar(0, C_TITLE, t);
}

static void draw_hardpoints(int y, int x, int w, int h)
{
	int c = ks_target_corner(T.selected);
	const struct rec *o;
	int row = y;
	if (c < 0 || c >= KS_NCORNERS)
		c = 0;
	o = child(T.hp, "hardpoints") ? rec_get(rec_get(T.hp, "hardpoints"), ks_corner_names[c]) : NULL;
	if (T.selected < KS_NAXLES)
		put(row++, x, w, attr_of(C_HEAD, A_BOLD), "hardpoints: %s (%s; %s mirrored)", ks_target_names[T.selected],
			ks_corner_names[c], ks_corner_names[c + 1]);
	else
		put(row++, x, w, attr_of(C_HEAD, A_BOLD), "hardpoints: corner %s", ks_corner_names[c]);
	if (!o) {
		put(row, x, w, 0, "%s", T.err[0] ? T.err : "no vehicle loaded");
		return;
	}
	put(row++, x, w, 0, "%s, strut spring %.3g N/mm %s", str(o, "type"), num(o, "spring"),
		boolean(o, "spring_active") ? "on" : "OFF");
	put(row++, x, w, A_UNDERLINE, "%-12s %9s %9s %9s", "point (mm)", "X", "Y", "Z");
	for (const struct rec *p = o->first; p && row < y + h; p = p->next) {
		if (p->type != REC_ARR || p->n != 3)
			continue;
		put(row++, x, w, 0, "%-12s %9.3f %9.3f %9.3f", p->key, p->first->num, p->first->next->num,
			p->first->next->next->num);
	}
}

static void draw_corners(int y, int x, int w)
{
	const struct rec *cs = child(T.corners, "corners");
	put(y, x, w, attr_of(C_HEAD, A_BOLD), "corners (eq. 25: K = ks ratio^2)");
	put(y + 1, x, w, A_UNDERLINE, "%-6s %8s %7s %9s %6s %4s", "corner", "ks N/mm", "ratio", "K N/mm", "spring",
		"rank");
	for (int i = 0; i < KS_NCORNERS; i++) {
		const struct rec *c = cs ? rec_get(cs, ks_corner_names[i]) : NULL;
		char key[32];
		snprintf(key, sizeof key, "springs.%s.on", ks_corner_names[i]);
		if (!c) {
			put(y + 2 + i, x, w, 0, "%-6s %8s", ks_corner_names[i], "-");
			continue;
		}
		put(y + 2 + i, x, w, 0, "%-6s %8.3f %7.4f %9.3f %6s %4lld", ks_corner_names[i], num(c, "ks"),
			num(c, "motion_ratio"), num(c, "K"), boolean(T.veh, key) ? "on" : "OFF",
			child(c, "rank") ? child(c, "rank")->ival : 0LL);
	}
}

/* the screws of the selected corner (an axle: its left corner) */
static void draw_screws(int y, int x, int w)
{
	static const char *const key[2] = { "SH", "rs" }, *const name[2] = { "S_H", "r_s" };
	int c = ks_target_corner(T.selected);
	const struct rec *cs = child(T.corners, "corners");
	const struct rec *o = cs && c >= 0 && c < KS_NCORNERS ? rec_get(cs, ks_corner_names[c]) : NULL;
	for (int k = 0; k < 2 && o; k++) {
		const struct rec *v = child(o, key[k]);
		double q[6] = { 0 };
		int i = 0;
		if (!v || v->type != REC_ARR || v->n != 6)
			continue;
		for (const struct rec *e = v->first; e && i < 6; e = e->next)
			q[i++] = e->num;
		if (k == 0) /* a twist [v; w]: v in mm (per rad), w a unit vector */
			put(y, x, w, 0, "%s %s %7.1f %7.1f %7.1f %6.3f %6.3f %6.3f", name[k], ks_corner_names[c],
				q[0], q[1], q[2], q[3], q[4], q[5]);
		else        /* a line [s; r x s]: s a unit vector, the moment in mm */
			put(y + 1, x, w, 0, "%s %s %6.3f %6.3f %6.3f %7.1f %7.1f %7.1f", name[k], ks_corner_names[c],
				q[0], q[1], q[2], q[3], q[4], q[5]);
	}
}

static void draw_cornering(int y, int x, int w)
{
	const struct rec *r = T.corn;
	put(y, x, w, attr_of(C_HEAD, A_BOLD), "cornering (last corner AY)");
	if (!r) {
		put(y + 1, x, w, 0, "no result yet: corner 3.0 solves at AY = 3 m/s^2");
		return;
	}
	put(y + 1, x, w, 0, "AY %.3f m/s^2   load model %s", num(r, "ay"), str(r, "model"));
	put(y + 2, x, w, A_BOLD, "roll  %10.4f deg", num(r, "roll_deg"));
	put(y + 3, x, w, 0, "pitch %10.4f deg", num(r, "pitch_deg"));
	put(y + 4, x, w, 0, "heave %10.4f mm", num(r, "heave_mm"));
	put(y + 5, x, w, 0, "CG    %10.2f %9.2f %9.2f mm", num(r, "cg.0"), num(r, "cg.1"), num(r, "cg.2"));
	put(y + 6, x, w, boolean(r, "converged") ? attr_of(C_OK, 0) : attr_of(C_ERR, A_BOLD),
		"%s after %lld iterations", boolean(r, "converged") ? "converged" : "NOT converged",
		child(r, "iterations") ? child(r, "iterations")->ival : 0LL);
}

static int panel_rows(void)
{
	int ph = LINES >= 24 ? PANEL_ROWS : LINES - 8;
	return ph > 0 ? ph : 0;
}

/* the output panel's rows with a one-row message line */
static int base_log_rows(void)
{
	int ph = panel_rows();
	int n = LINES - 4 - (ph > 0 ? ph + 1 : 1);
	return n > 0 ? n : 0;
}

/* the message line's rows: a long message takes up to MSG_ROWS, and the
 * output panel keeps at least one */
static int msg_rows(void)
{
	int most = base_log_rows() < MSG_ROWS ? base_log_rows() : MSG_ROWS;
	int need = count_rows(T.msg, COLS);
	if (most < 1)
		most = 1;
	return need < most ? need : most;
}

static int log_rows(void)
{
	return base_log_rows() - (msg_rows() - 1);
}

static void clamp_top(void)
{
	int max;
	rewrap();
	max = T.nrows - log_rows();
	if (max < 0)
		max = 0;
	if (T.top > max)
		T.top = max;
	if (T.top < 0)
		T.top = 0;
}

/* the output panel: rows (screen rows) from T.top on */
static void draw_log(int y, int rows)
{
	char rule[160];
	int i = 0, skip, r = 0;
	clamp_top();
	snprintf(rule, sizeof rule, "-- output%s ", T.top + rows < T.nrows ? " (more below: PgDn)" :
		T.top > 0 ? " (PgUp scrolls back)" : "");
	attron(attr_of(C_HEAD, 0));
	mvhline(y - 1, 0, '-', COLS);
	mvaddnstr(y - 1, 0, rule, COLS);
	attroff(attr_of(C_HEAD, 0));
	/* the line that holds screen row T.top, and how far into it that is */
	for (skip = T.top; i < T.nlog && skip >= T.log[i].rows; i++)
		skip -= T.log[i].rows;
	for (; r < rows && i < T.nlog; i++) {
		const char *s = T.log[i].text, *p;
		int prompt = !strncmp(s, "kinestat> ", 10) || !strncmp(s, ">> ", 3), row = 0, n, x;
		while (r < rows && (x = wrap_row(&s, &row, COLS, &p, &n)) >= 0) {
			if (skip > 0) {
				skip--;
				continue;
			}
			put_row(y + r++, x, prompt ? A_BOLD : 0, p, n);
		}
	}
}

static void draw_status(void)
{
	char t[512];
	snprintf(t, sizeof t, " %s%s%sselected %s | undo %lld redo %lld | %dx%d | Tab completes, Ctrl-R searches, "
		"PgUp/PgDn scroll, Ctrl-C stops, quit leaves",
		T.progress[0] ? "[" : "", T.progress, T.progress[0] ? "] " : "",
		ks_target_names[T.selected >= 0 && T.selected < KS_NTARGETS ? T.selected : 0],
		child(T.veh, "undo") ? child(T.veh, "undo")->ival : 0LL,
		child(T.veh, "redo") ? child(T.veh, "redo")->ival : 0LL, COLS, LINES);
	bar(LINES - 2, C_BAR, t);
}

/* the message line, wrapped; if it needs more than its rows, the last row
 * shows the message's end after "..." */
static void draw_message(void)
{
	int m = msg_rows(), y = LINES - 2 - m, attr = T.msg_error ? attr_of(C_ERR, A_BOLD) : 0, row = 0, n, x;
	const char *s = T.msg, *p;
	for (int r = 0; r < m; r++) {
		move(y + r, 0);
		clrtoeol();
	}
	for (int r = 0; r < m && (x = wrap_row(&s, &row, COLS, &p, &n)) >= 0; r++) {
		if (r == m - 1 && *s && COLS - x > 8) {
			int room = COLS - x - 3, cols = columns(p, (int)strlen(p)), k;
			const char *sp;
			while (cols > room) {
				cols -= char_cols(p, &k);
				p += k;
			}
			/* start at a word if one starts soon */
			if (p > T.msg && p[-1] != ' ' && (sp = strchr(p, ' ')) && sp - p < 16)
				p = sp + 1;
			put_row(y + r, x, attr, "...", 3);
			x += 3;
			n = (int)strlen(p);
		}
		put_row(y + r, x, attr, p, n);
	}
}

static void draw_cmdline(void)
{
	const char *line = T.line ? T.line : "";
	int y = LINES - 1, len = (int)strlen(line), start = 0, end, cols, w = 0, k;
	int pw = columns(T.prompt, (int)strlen(T.prompt)), room = COLS - pw - 1;
	if (y < 0)
		return;
	move(y, 0);
	clrtoeol();
	if (room < 1)
		room = 1;
	/* scroll the line horizontally so the cursor stays visible: the
	 * columns up to the cursor are counted once, then less each character
	 * scrolled out (a pasted line of any length costs its length) */
	cols = columns(line, T.point);
	while (start < T.point && cols > room) {
		cols -= char_cols(line + start, &k);
		start += k;
	}
	for (end = start; end < len; end += k) {
		int cw = char_cols(line + end, &k);
		if (w + cw > room)
			break;
		w += cw;
	}
	attron(A_BOLD);
	mvaddnstr(y, 0, T.prompt, COLS);
	attroff(A_BOLD);
	if (pw < COLS)
		mvaddnstr(y, pw, line + start, end - start);
	move(y, pw + cols < COLS ? pw + cols : COLS - 1);
}

static void draw_all(void)
{
	int ph = panel_rows(), lw = COLS >= 92 ? 46 : COLS / 2;
	erase();
	if (COLS < 20 || LINES < 5) {
		put(0, 0, COLS, 0, "terminal too small");
		draw_cmdline();
		return;
	}
	draw_title();
	if (ph > 0) {
		clip_y = 1 + ph; /* a short terminal cuts the panels, not the output below them */
		draw_hardpoints(1, 1, lw - 2, ph);
		draw_corners(1, lw + 1, COLS - lw - 2);
		if (ph >= 16) {
			draw_screws(7, lw + 1, COLS - lw - 2);
			draw_cornering(10, lw + 1, COLS - lw - 2);
		} else if (ph >= 14) {
			draw_cornering(8, lw + 1, COLS - lw - 2);
		}
		clip_y = 1 << 30;
	}
	if (log_rows() > 0)
		draw_log(ph + 2, log_rows());
	draw_message();
	draw_status();
	draw_cmdline();
}

/* ---- what repl.c calls -------------------------------------------------------- */

static struct rec *fetch(struct session *s, const char *cmd)
{
	struct rec *r = NULL;
	struct ks_err err;
	if (cmd_exec(s, cmd, &r, &err)) {
		snprintf(T.err, sizeof T.err, "%s", err.msg);
		rec_free(r);
		return NULL;
	}
	return r;
}

void tui_update(struct session *s)
{
	if (!T.active)
		return;
	rec_free(T.hp);
	rec_free(T.corners);
	rec_free(T.veh);
	rec_free(T.corn);
	T.hp = T.corners = T.veh = T.corn = NULL;
	T.err[0] = 0;
	T.selected = s->selected;
	if (s->model.loaded) {
		T.veh = fetch(s, "show vehicle");
		T.hp = fetch(s, "show hardpoints");
		T.corners = fetch(s, "show corners");
		if (s->cornering)
			T.corn = rec_cornering(&s->model.veh, s->cornering);
	}
	draw_all();
	refresh();
}

/* n bytes of l as the screen may show them, into out (n + 1 bytes): tabs
 * to spaces, control characters and whatever is not a printable character
 * here to '?'; returns the bytes written */
static size_t visible(char *out, const char *l, size_t n)
{
	char *o = out;
	size_t i = 0;
	while (i < n) {
		unsigned char b = (unsigned char)l[i];
		mbstate_t st;
		wchar_t wc;
		size_t k;
		if (b < 128) {
			*o++ = b == '\t' ? ' ' : b < 32 || b == 127 ? '?' : (char)b;
			i++;
			continue;
		}
		memset(&st, 0, sizeof st);
		k = mbrtowc(&wc, l + i, n - i, &st);
		if (k == (size_t)-1 || k == (size_t)-2 || k == 0 || wcwidth(wc) < 0) {
			*o++ = '?';
			i++;
			continue;
		}
		memmove(o, l + i, k);
		o += k;
		i += k;
	}
	*o = 0;
	return (size_t)(o - out);
}

/* a line for the output panel: as visible() shows it, no trailing spaces */
static void log_line(const char *l, size_t n)
{
	char *c, *o;
	rewrap();
	if (T.nlog == LOG_MAX) {
		int drop = LOG_MAX / 4;
		for (int k = 0; k < drop; k++) {
			T.nrows -= T.log[k].rows;
			free(T.log[k].text);
		}
		memmove(T.log, T.log + drop, (size_t)(LOG_MAX - drop) * sizeof *T.log);
		T.nlog -= drop;
		T.cmd_start = T.cmd_start > drop ? T.cmd_start - drop : 0;
	}
	c = malloc(n + 1);
	if (!c)
		return;
	o = c + visible(c, l, n);
	while (o > c && o[-1] == ' ')
		o--;
	*o = 0;
	T.log[T.nlog].text = c;
	T.log[T.nlog].rows = count_rows(c, T.wrap_w);
	T.nrows += T.log[T.nlog++].rows;
}

/* text as printed: whole lines to the log, the rest kept in T.partial (a
 * line longer than T.partial goes to the log in pieces) */
static void log_text(const char *text, size_t n)
{
	const char *p = text, *end = text + n;
	while (p < end) {
		const char *nl = memchr(p, '\n', (size_t)(end - p));
		size_t add = (size_t)((nl ? nl : end) - p), have, room;
		if (nl && !T.partial[0]) {
			log_line(p, add);
			p = nl + 1;
			continue;
		}
		have = strlen(T.partial);
		room = sizeof T.partial - 1 - have;
		if (add > room)
			add = room;
		memcpy(T.partial + have, p, add);
		T.partial[have + add] = 0;
		p += add;
		if (p == nl || have + add == sizeof T.partial - 1) {
			log_line(T.partial, have + add);
			T.partial[0] = 0;
			if (p == nl)
				p++;
		}
	}
}

/* place the view: the newest entry from its start, or the bottom if it fits */
static void place_view(void)
{
	int rows = log_rows(), start = row_of(T.cmd_start);
	if (T.nrows - start > rows)
		T.top = start;
	else
		T.top = T.nrows - rows;
	clamp_top();
}

void tui_collect_output(void)
{
	char buf[8192];
	off_t off = 0, end;
	if (!T.active || T.cap < 0)
		return;
	fflush(stdout);
	fflush(stderr);
	end = lseek(T.cap, 0, SEEK_CUR);
	while (off < end) {
		ssize_t n = pread(T.cap, buf, sizeof buf, off);
		if (n <= 0)
			break;
		log_text(buf, (size_t)n);
		off += n;
	}
	if (T.partial[0]) {
		log_line(T.partial, strlen(T.partial));
		T.partial[0] = 0;
	}
	if (ftruncate(T.cap, 0) == 0)
		lseek(T.cap, 0, SEEK_SET);
	place_view();
}

void tui_echo(const char *prompt, const char *line)
{
	char buf[4400];
	if (!T.active)
		return;
	tui_collect_output();
	snprintf(buf, sizeof buf, "%s%s", prompt, line);
	T.cmd_start = T.nlog;
	log_line(buf, strlen(buf));
	place_view();
	draw_all();
	refresh();
}

void tui_print(const char *text)
{
	if (!T.active)
		return;
	log_text(text, strlen(text));
	if (T.partial[0]) {
		log_line(T.partial, strlen(T.partial));
		T.partial[0] = 0;
	}
	place_view();
	draw_all();
	refresh();
}

void tui_message(int error, const char *fmt, ...)
{
	va_list ap;
	char *nl;
	int rows = 0, at_end = 0;
	size_t n;
	if (T.active) {
		rows = msg_rows();
		clamp_top();
		at_end = T.top + log_rows() >= T.nrows;
	}
	va_start(ap, fmt);
	vsnprintf(T.msg, sizeof T.msg, fmt, ap);
	va_end(ap);
	if ((nl = strchr(T.msg, '\n')))
		*nl = 0;
	for (n = strlen(T.msg); n > 0 && T.msg[n - 1] == ' ';)
		T.msg[--n] = 0;
	T.msg_error = error;
	if (!T.active)
		return;
	if (msg_rows() != rows) {
		/* the output panel shrinks or grows: what showed its end still does */
		if (at_end)
			T.top = T.nrows - log_rows();
		clamp_top();
		draw_all();
	} else {
		draw_message();
		draw_cmdline();
	}
	refresh();
}

void tui_progress(double fraction, const char *what)
{
	if (what && fraction >= 0)
		snprintf(T.progress, sizeof T.progress, "%s %3.0f%%", what, 100 * fraction);
	else if (what)
		snprintf(T.progress, sizeof T.progress, "%s", what);
	else
		T.progress[0] = 0;
	if (!T.active)
		return;
	draw_status();
	draw_cmdline();
	refresh();
}

void tui_cmdline(const char *prompt, const char *line, int point)
{
	size_t n = strlen(line);
	snprintf(T.prompt, sizeof T.prompt, "%s", prompt);
	if (n + 1 > T.line_cap) {
		char *p = realloc(T.line, n + 1);
		if (!p)
			return;
		T.line = p;
		T.line_cap = n + 1;
	}
	memcpy(T.line, line, n + 1);
	T.point = point < 0 ? 0 : point > (int)n ? (int)n : point;
	if (!T.active)
		return;
	draw_cmdline();
	refresh();
}

void tui_scroll(int pages)
{
	int rows = log_rows();
	T.top += pages * (rows > 2 ? rows - 1 : 1);
	clamp_top();
	draw_all();
	refresh();
}

void tui_resize(void)
{
	if (!T.active)
		return;
	place_view();
	clear();            /* repaint every cell */
	draw_all();
	refresh();
}

int tui_getkey(void)
{
	int c;
	if (!T.active)
		return TUI_KEY_EOF;
	c = getch();
	if (c == KEY_RESIZE)
		return TUI_KEY_RESIZE;
	if (c == ERR) {     /* a timeout, a signal, or the terminal went away */
		struct pollfd p = { .fd = 0, .events = POLLIN };
		if (poll(&p, 1, 0) > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL)))
			return TUI_KEY_EOF;
		return TUI_KEY_NONE;
	}
	if (c > 255)        /* keypad is off, but be safe */
		return TUI_KEY_NONE;
	return c;
}
