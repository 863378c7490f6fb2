/* tui.c - the dashboard: title bar, hardpoints of the selected axle or
 * corner, the four corners' motion ratio and K, the last cornering result,
 * the output panel, a message line, a status bar and the command line.
 *
 *   row 0              title: vehicle, file, mass, CG
 *   rows 1..ph         hardpoints (left) | corners, the selected corner's
 *                      screws S_H and r_s [v; w], cornering (right)
 *   row ph+1           the output panel's rule
 *   rows ph+2..H-3-m   output: what commands and scripts printed, and the
 *                      errors the message line said (in the error colour),
 *                      a line wider than the screen wrapped onto
 *                      continuation rows indented by two (scrolling counts
 *                      screen rows)
 *   rows H-2-m..H-3    message line: m rows, 1 to 3 for a long message
 *                      (then its last row shows the end after "...")
 *   row H-2            status bar
 *   row H-1            command line (drawn for repl.c's line editor)
 *
 * Every panel is drawn from a command record (dash_records.c makes them):
 * nothing here computes.  Here are the terminal (taking it over, giving it
 * back, the capture of what commands print) and the drawing; where the
 * panels go is tui_layout.c's, the output panel's scrollback tui_log.c's,
 * the text's display columns and wrapping tui_text.c's. */
#include "tui.h"
#include "tui_layout.h"
#include "tui_log.h"
#include "tui_text.h"
#include "commands.h"
#include "dash_records.h"
#include "frontend.h"
#include "term.h"
#include "sbuf.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <locale.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>
#include <wchar.h>

static struct {
	int active;
	SCREEN *scr;
	FILE *termout;              /* the terminal, for curses */
	int saved_out, saved_err;   /* the real stdout and stderr */
	int cap;                    /* the scratch file stdout/stderr go to */
	struct termios tio;         /* the terminal as we found it */
	int have_tio;
	int color;
	struct session *session;    /* the last tui_update's (a resize sizes its charts) */
	/* the records the panels show (the baseline's: its changes' columns),
	 * and why the panels are empty */
	struct dash_records rec;
	int selected, page;           /* the selection, the page of panels shown (F2) */
	int full;                     /* the output panel has the whole screen (F3, zoom) */
	/* message line (wrapped onto up to MSG_ROWS rows), status */
	char msg[4096];
	int msg_error;
	char progress[128];
	/* command line: the prompt and what shows of the line (tui_cmdline) */
	char prompt[256], *line;    /* the visible part of the line */
	size_t line_cap;
	int line_len, cols;         /* its bytes, the cursor's column in it */
	long measured;              /* characters measured for the command line (tui_cmdline_work) */
} dash = { .saved_out = -1, .saved_err = -1, .cap = -1 };

enum { C_BAR = 1, C_TITLE, C_ERR, C_OK, C_HEAD };

static int msg_rows(void);
static void place_view(void);

/* ---- restoring the terminal, whatever happens ------------------------------ */

static void restore_fds(void)
{
	fflush(stdout);
	fflush(stderr);
	if (dash.saved_out >= 0) {
		dup2(dash.saved_out, 1);
		close(dash.saved_out);
		dash.saved_out = -1;
	}
	if (dash.saved_err >= 0) {
		dup2(dash.saved_err, 2);
		close(dash.saved_err);
		dash.saved_err = -1;
	}
}

void tui_end(void)
{
	if (!dash.active)
		return;
	dash.active = 0;
	endwin();
	if (dash.termout)
		fflush(dash.termout);
	if (dash.have_tio)
		tcsetattr(0, TCSANOW, &dash.tio);
	restore_fds();
	if (dash.cap >= 0)
		close(dash.cap);
	dash.cap = -1;
	if (dash.scr)
		delscreen(dash.scr);
	dash.scr = NULL;
	if (dash.termout)
		fclose(dash.termout);
	dash.termout = NULL;
	dash_records_free(&dash.rec);
	tui_log_free();
	free(dash.line);
	dash.line = NULL;
	dash.line_cap = 0;
}

/* SIGSEGV, SIGABRT, SIGTERM, SIGPIPE, SIGUSR1 ... (every signal that
 * would end the process): give the terminal back, then die of the same
 * signal (htop's fail() calls CRT_done() first). */
static void fatal_signal(int sig)
{
	static const char msg[] = "kinestat: fatal signal; the terminal was restored\n";
	if (dash.active) {
		dash.active = 0;
		endwin();
		if (dash.have_tio)
			tcsetattr(0, TCSANOW, &dash.tio);
		if (dash.saved_out >= 0)
			dup2(dash.saved_out, 1);
		if (dash.saved_err >= 0)
			dup2(dash.saved_err, 2);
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

	if (dash.active)
		return 0;
	if (!term || !*term || !strcmp(term, "dumb") || !isatty(0) || !isatty(1))
		return -1;
	setlocale(LC_CTYPE, "");
	dash.have_tio = tcgetattr(0, &dash.tio) == 0;
	fd = dup(1);
	if (fd >= 0)
		fcntl(fd, F_SETFD, FD_CLOEXEC);  /* children write to stdout, not past it */
	if (fd < 0 || !(dash.termout = fdopen(fd, "w"))) {
		if (fd >= 0)
			close(fd);
		return -1;
	}
	if (!(dash.scr = newterm(NULL, dash.termout, stdin))) {
		fclose(dash.termout);
		dash.termout = NULL;
		return -1;
	}
	/* stdout and stderr into a scratch file for the output panel */
	snprintf(tpath, sizeof tpath, "%s/kinestat-out.XXXXXX", tmpdir && *tmpdir ? tmpdir : "/tmp");
	dash.cap = mkstemp(tpath);
	if (dash.cap < 0) {
		dash.cap = mkstemp(path);
		snprintf(tpath, sizeof tpath, "%s", path);
	}
	if (dash.cap >= 0) {
		unlink(tpath);
		fflush(stdout);
		fflush(stderr);
		dash.saved_out = fcntl(1, F_DUPFD_CLOEXEC, 3);
		dash.saved_err = fcntl(2, F_DUPFD_CLOEXEC, 3);
		fcntl(dash.cap, F_SETFD, FD_CLOEXEC);
		dup2(dash.cap, 1);
		dup2(dash.cap, 2);
	}
	dash.active = 1;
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
		dash.color = 1;
	}
	return 0;
}

/* ---- drawing helpers -------------------------------------------------------- */

static int attr_of(int pair, int extra)
{
	return (dash.color ? COLOR_PAIR(pair) : (pair == C_BAR || pair == C_TITLE ? A_REVERSE : 0)) | extra;
}

/* the bottom of the area being drawn (a panel's last row + 1): put() draws
 * nothing below it */
static int clip_y = 1 << 30;

/* text at (y, x), at most w columns and above clip_y (names and messages
 * may hold anything: tui_visible() shows it) */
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
	tui_visible(vis, buf, strlen(buf));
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
	tui_visible(vis, vis, strlen(vis)); /* in place: it never grows */
	/* too long for the line: its last " | " fields left out whole, not cut */
	while ((int)strlen(vis) > COLS) {
		char *sep = NULL;
		for (char *p = strstr(vis, " | "); p; p = strstr(p + 1, " | "))
			sep = p;
		if (!sep || sep == vis)
			break;
		*sep = 0;
	}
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

/* ---- long lines (tui_text.c) ---------------------------------------------------- */

#define MSG_ROWS 3      /* a long message takes up to this many rows */
#define MIN_CHART_ROWS 20 /* a chart in the terminal: the rows that show its curves */

/* n bytes of p at (y, x): the caller has made sure they fit */
static void put_row(int y, int x, int attr, const char *p, int n)
{
	if (attr)
		attron(attr);
	mvaddnstr(y, x, p, n);
	if (attr)
		attroff(attr);
}

/* ---- the panels ------------------------------------------------------------- */

/* x with dec decimals, never -0.000 (a tiny value prints as 0) */
static const char *fmt(char buf[32], double x, int dec)
{
	if (!isfinite(x))
		return "-";
	return num_fixed(buf, 32, x, dec);
}

/* a change since the baseline: "+0.534", or blank when there is none */
static const char *delta(char buf[32], double d, int dec)
{
	char t[32];
	if (!isfinite(d))
		return "";
	fmt(t, d, dec);
	if (strspn(t, "0.") == strlen(t))
		return "0";
	buf[0] = d > 0 ? '+' : 0;
	buf[1] = 0;
	strncat(buf, t, 30);
	return buf;
}

static void draw_title(void)
{
	char t[512];
	if (dash.rec.veh)
		snprintf(t, sizeof t, " kinestat | %s%s | mass %.0f kg | CG %.1f %.1f %.1f mm | %s%s", str(dash.rec.veh, "name"),
			boolean(dash.rec.veh, "modified") ? " *" : "", num(dash.rec.veh, "mass"), num(dash.rec.veh, "cg.0"), num(dash.rec.veh, "cg.1"),
			num(dash.rec.veh, "cg.2"), str(dash.rec.veh, "file"), boolean(dash.rec.veh, "modified") ? " (modified: * until saved)" : "");
	else
		snprintf(t, sizeof t, " kinestat %s | no vehicle loaded (%s)", KS_VERSION,
			cmd_usage(&ks_commands[KC_LOAD], -1));
	bar(0, C_TITLE, t);
}

/* the panels and where they go (layout) */
static struct tui_layout panels;

/* the panel p's row y: full (the row with its changes since the baseline)
 * when the panel is wide enough for it, else plain (the row without them):
 * at a narrow width the changes go before anything is clipped */
static void put_fit(int y, const struct panel *p, int attr, const char *full, const char *plain)
{
	put(y, p->x, p->w, attr, "%s", tui_columns(full, (int)strlen(full)) <= p->w ? full : plain);
}

/* the row, and tail (its changes) after it if they fit */
static void put_delta(int y, const struct panel *p, int attr, const char *row, const char *tail)
{
	char full[512];
	snprintf(full, sizeof full, "%s%s", row, tail ? tail : "");
	put_fit(y, p, attr, full, row);
}

/* the selected corner (an axle: its left one) and its hardpoints' record */
static int sel_corner(void)
{
	int c = ks_target_corner(dash.selected);
	return c >= 0 && c < KS_NCORNERS ? c : 0;
}

static const struct rec *sel_points(void)
{
	const struct rec *h = child(dash.rec.hp, "hardpoints");
	return h ? rec_get(h, ks_corner_names[sel_corner()]) : NULL;
}

static int npoints(void)
{
	int n = 0;
	for (const struct rec *p = sel_points() ? sel_points()->first : NULL; p; p = p->next)
		n += p->type == REC_ARR && p->n == 3;
	return n;
}

/* the alias of a hardpoint (the record's aliases), or NULL */
static const char *alias_of(const char *name)
{
	const struct rec *al = child(child(dash.rec.hp, "aliases"), ks_corner_names[sel_corner()]);
	const struct rec *a = child(al, name);
	return a && a->type == REC_STR ? a->str : NULL;
}

static int paper_name(const char *name)
{
	return name[0] == 'N' && name[1] >= '0' && name[1] <= '9';
}

/* the change of a hardpoint since the baseline (compare's "changed"), or
 * NULL; its keys hold a dot ("FL.N1"), so they are matched whole, not as
 * a path (rec_get would look for N1 inside FL) */
static const struct rec *moved(const char *name)
{
	char key[64];
	const struct rec *ch = child(dash.rec.cmp, "changed");
	snprintf(key, sizeof key, "%s.%s", ks_corner_names[sel_corner()], name);
	for (const struct rec *m = ch && ch->type == REC_OBJ ? ch->first : NULL; m; m = m->next)
		if (m->key && !strcmp(m->key, key))
			return m;
	return NULL;
}

/* the hardpoints' columns (name, alias, X Y Z), and what the baseline's
 * "moved" adds: |d| in mm, or (wide enough) dX dY dZ */
#define HP_COLS 51
#define MOVED_NARROW 8
#define MOVED_WIDE 22

static void draw_hardpoints(const struct panel *p)
{
	const struct rec *o = sel_points();
	int c = sel_corner(), row = p->y, k = 0, base = dash.rec.cmp != NULL;
	int wide = p->w >= HP_COLS + MOVED_WIDE, room = p->w >= HP_COLS + MOVED_NARROW;
	char b[3][32], d[3][32], head[64] = "";
	if (ks_target_is_axle(dash.selected))
		put(row++, p->x, p->w, attr_of(C_HEAD, A_BOLD), "hardpoints %s%s: %s (%s mirrored)%s", ks_target_names[dash.selected],
			p->from ? " (cont.)" : "", ks_corner_names[c], ks_corner_names[c + 1], o ? "" : "");
	else
		put(row++, p->x, p->w, attr_of(C_HEAD, A_BOLD), "hardpoints corner %s%s", ks_corner_names[c],
			p->from ? " (cont.)" : "");
	if (!o) {
		put(row, p->x, p->w, 0, "%s", dash.rec.err[0] ? dash.rec.err : "no vehicle loaded");
		return;
	}
	if (base && wide)
		snprintf(head, sizeof head, " %8s %6s %6s", "moved dX", "dY", "dZ");
	else if (base && room)
		snprintf(head, sizeof head, " %7s", "moved");
	put(row++, p->x, p->w, A_UNDERLINE, "%-4s %-16s %9s %9s %9s%s", "", str(o, "type"), "X mm", "Y mm", "Z mm", head);
	for (const struct rec *q = o->first; q; q = q->next) {
		const struct rec *mv;
		char line[200], tail[64] = "";
		if (q->type != REC_ARR || q->n != 3)
			continue;
		if (k < p->from || k >= p->from + p->count) {
			k++;
			continue;
		}
		k++;
		if (head[0] && (mv = moved(q->key)) && mv->type == REC_ARR && mv->n == 3) {
			double v[3] = { mv->first->num, mv->first->next->num, mv->first->next->next->num };
			if (wide)
				snprintf(tail, sizeof tail, " %8s %6s %6s", delta(d[0], v[0], 1), delta(d[1], v[1], 1),
					delta(d[2], v[2], 1));
			else
				snprintf(tail, sizeof tail, " %7s", fmt(d[0], sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), 2));
		}
		snprintf(line, sizeof line, "%-4s %-16s %9s %9s %9s", paper_name(q->key) ? q->key : "",
			paper_name(q->key) && alias_of(q->key) ? alias_of(q->key) : q->key, fmt(b[0], q->first->num, 3),
			fmt(b[1], q->first->next->num, 3), fmt(b[2], q->first->next->next->num, 3));
		put_delta(row++, p, tail[0] ? A_BOLD : 0, line, tail);
	}
}

/* a result's change since the baseline (compare's results.NAME.change) */
static double result_change(const char *name)
{
	char key[64];
	snprintf(key, sizeof key, "results.%s.change", name);
	return dash.rec.cmp ? num(dash.rec.cmp, key) : NAN;
}

static void draw_corners(const struct panel *p)
{
	const struct rec *cs = child(dash.rec.corners, "corners");
	int base = dash.rec.cmp != NULL;
	char full[128], plain[128];
	put(p->y, p->x, p->w, attr_of(C_HEAD, A_BOLD), "corners  K wheel rate = ks ratio^2");
	snprintf(full, sizeof full, "%-3s %5s %6s %7s %6s %3s %2s", "", "ks", "ratio", "K N/mm", "dK", "spr", "rk");
	snprintf(plain, sizeof plain, "%-3s %5s %6s %7s %3s %2s", "", "ks", "ratio", "K N/mm", "spr", "rk");
	put_fit(p->y + 1, p, A_UNDERLINE, base ? full : plain, plain);
	for (int i = 0; i < KS_NCORNERS; i++) {
		const struct rec *c = cs ? rec_get(cs, ks_corner_names[i]) : NULL;
		char key[32], b[4][32], q[32];
		const char *ks, *ratio, *K;
		long long rank = child(c, "rank") ? child(c, "rank")->ival : 0LL;
		snprintf(key, sizeof key, "springs.%s.on", ks_corner_names[i]);
		if (!c) {
			put(p->y + 2 + i, p->x, p->w, 0, "%-3s %5s", ks_corner_names[i], "-");
			continue;
		}
		snprintf(q, sizeof q, "K_%s", ks_corner_names[i]);
		ks = fmt(b[0], num(c, "ks"), 1);
		ratio = fmt(b[1], num(c, "motion_ratio"), 4);
		K = fmt(b[2], num(c, "K"), 3);
		snprintf(full, sizeof full, "%-3s %5s %6s %7s %6s %3s %2lld", ks_corner_names[i], ks, ratio, K,
			delta(b[3], result_change(q), 3), boolean(dash.rec.veh, key) ? "on" : "OFF", rank);
		snprintf(plain, sizeof plain, "%-3s %5s %6s %7s %3s %2lld", ks_corner_names[i], ks, ratio, K,
			boolean(dash.rec.veh, key) ? "on" : "OFF", rank);
		put_fit(p->y + 2 + i, p, i == sel_corner() ? A_BOLD : 0, base ? full : plain, plain);
	}
}

/* the screws of the selected corner: S_H [v; w] and r_s [s; r x s] */
static void draw_screws(const struct panel *p)
{
	static const char *const key[2] = { "SH", "rs" };
	int c = sel_corner();
	const struct rec *cs = child(dash.rec.corners, "corners");
	const struct rec *o = cs ? rec_get(cs, ks_corner_names[c]) : NULL;
	put(p->y, p->x, p->w, attr_of(C_HEAD, A_BOLD), "%s: S_H wheel's screw, r_s strut line", ks_corner_names[c]);
	for (int k = 0; k < 2 && o; k++) {
		const struct rec *v = child(o, key[k]);
		double q[6] = { 0 };
		char b[6][32];
		int i = 0;
		if (!v || v->type != REC_ARR || v->n != 6)
			continue;
		for (const struct rec *e = v->first; e && i < 6; e = e->next)
			q[i++] = e->num;
		if (k == 0) { /* a twist [v; w]: v in mm (per rad), w a unit vector */
			put(p->y + 1, p->x, p->w, 0, "S_H v %7s %7s %7s mm/rad", fmt(b[0], q[0], 1), fmt(b[1], q[1], 1),
				fmt(b[2], q[2], 1));
			put(p->y + 2, p->x, p->w, 0, "    w %7s %7s %7s", fmt(b[3], q[3], 3), fmt(b[4], q[4], 3), fmt(b[5], q[5], 3));
		} else { /* a line [s; r x s]: s a unit vector, the moment in mm */
			put(p->y + 3, p->x, p->w, 0, "r_s s %7s %7s %7s", fmt(b[0], q[0], 3), fmt(b[1], q[1], 3), fmt(b[2], q[2], 3));
			put(p->y + 4, p->x, p->w, 0, "  r x s %7s %7s %7s mm", fmt(b[3], q[3], 1), fmt(b[4], q[4], 1),
				fmt(b[5], q[5], 1));
		}
	}
}

/* The last load case: its accelerations, roll, pitch and heave (with
 * their change since the baseline's own solve of the same load case), the
 * CG, and the signs of the figures shown. */
static void draw_cornering(const struct panel *p)
{
	const struct rec *r = dash.rec.corn;
	double ay = r ? num(r, "ay") : 0, ax = r ? num(r, "ax") : 0;
	char b[4][32], d[32];
	int y = p->y;
	if (!r || ax == 0)
		put(y++, p->x, p->w, attr_of(C_HEAD, A_BOLD), "cornering (the last %s AY)", ks_commands[KC_CORNER].name);
	else if (ay != 0)
		put(y++, p->x, p->w, attr_of(C_HEAD, A_BOLD), "combined (the last %s AY ax=AX)",
			ks_commands[KC_CORNER].name);
	else if (ax < 0)
		put(y++, p->x, p->w, attr_of(C_HEAD, A_BOLD), "braking (the last %s DECEL)", ks_commands[KC_BRAKE].name);
	else
		put(y++, p->x, p->w, attr_of(C_HEAD, A_BOLD), "traction (the last %s AX)", ks_commands[KC_ACCEL].name);
	if (!r) {
		put(y++, p->x, p->w, 0, "no result yet: %s 3 solves at", ks_commands[KC_CORNER].name);
		put(y++, p->x, p->w, 0, "AY = 3 m/s^2");
		y += 4;
	} else {
		/* the figure a case is about in bold: the roll of a cornering, the
		 * pitch of a braking or traction, both of a combined case */
		struct { const char *key, *row; int attr; } f[] = {
			{ "roll_deg", "roll  %10s deg", ay != 0 || ax == 0 ? A_BOLD : 0 },
			{ "pitch_deg", "pitch %10s deg", ax != 0 ? A_BOLD : 0 },
			{ "heave_mm", "heave %10s mm ", 0 },
		};
		if (ax == 0)
			put(y++, p->x, p->w, 0, "AY %s m/s^2, load model %s", fmt(b[0], ay, 3), str(r, "model"));
		else if (ay == 0)
			put(y++, p->x, p->w, 0, "AX %s m/s^2, load model %s", fmt(b[0], ax, 3), str(r, "model"));
		else
			put(y++, p->x, p->w, 0, "AY %s AX %s m/s^2, %s", fmt(b[0], ay, 3), fmt(b[1], ax, 3), str(r, "model"));
		for (size_t i = 0; i < sizeof f / sizeof f[0]; i++) {
			char row[64], tail[40] = "";
			snprintf(row, sizeof row, f[i].row, fmt(b[1], num(r, f[i].key), 4));
			if (dash.rec.cmp)
				snprintf(tail, sizeof tail, " %s", delta(d, num(r, f[i].key) - num(dash.rec.bcorn, f[i].key), 4));
			put_delta(y++, p, f[i].attr, row, tail);
		}
		put(y++, p->x, p->w, 0, "CG %s %s %s mm", fmt(b[0], num(r, "cg.0"), 2), fmt(b[1], num(r, "cg.1"), 2),
			fmt(b[2], num(r, "cg.2"), 2));
		put(y++, p->x, p->w, boolean(r, "converged") ? attr_of(C_OK, 0) : attr_of(C_ERR, A_BOLD),
			"%s after %lld iterations", boolean(r, "converged") ? "converged" : "NOT converged",
			child(r, "iterations") ? child(r, "iterations")->ival : 0LL);
	}
	/* the sign conventions, under the figures they are about (AX's with a
	 * longitudinal case) */
	put(y++, p->x, p->w, A_DIM, "AY>0 left turn; roll>0 left side up;");
	if (ax == 0) {
		put(y++, p->x, p->w, A_DIM, "pitch>0 nose down; strut forces are");
		put(y++, p->x, p->w, A_DIM, "changes from static, compression>0");
	} else {
		put(y++, p->x, p->w, A_DIM, "AX>0 accelerating; pitch>0 nose down;");
		put(y++, p->x, p->w, A_DIM, "struts: force change, compression>0");
	}
}

/* a number of a record at a path built from parts, or NAN */
static double num_at(const struct rec *r, const char *a, const char *b, const char *c)
{
	char key[128];
	snprintf(key, sizeof key, "%s%s%s%s%s", a, b ? "." : "", b ? b : "", c ? "." : "", c ? c : "");
	return r ? rec_get_num(r, key, NAN) : NAN;
}

/* geometry's record: the selected corner's wheel angles */
static int have_geometry(void)
{
	return dash.rec.geo && isfinite(num_at(dash.rec.geo, "corners", ks_corner_names[sel_corner()], "camber_deg"));
}

/* a figure's row: label, value, unit, and (a baseline pinned, its record
 * there) the change since the baseline, when the panel has room for it */
static void put_figure(int y, const struct panel *p, const char *label, double x, double x0, const char *unit, int dec)
{
	char row[128], tail[48] = "", b[32], d[32];
	snprintf(row, sizeof row, "%-17s %8s %s", label, fmt(b, x, dec), unit);
	if (dash.rec.cmp)
		snprintf(tail, sizeof tail, "%*s %7s", 3 - (int)strlen(unit), "", delta(d, x - x0, dec));
	put_delta(y, p, 0, row, tail);
}

static void draw_geometry(const struct panel *p)
{
	static const struct { const char *key, *label, *unit; int dec; } f[] = {
		{ "camber_deg", "camber", "deg", 3 }, { "toe_deg", "toe", "deg", 3 }, { "caster_deg", "caster", "deg", 3 },
		{ "kpi_deg", "KPI", "deg", 3 }, { "scrub_mm", "scrub radius", "mm", 2 },
	};
	int c = sel_corner(), y = p->y;
	const char *axle = ks_axle_names[ks_axle_of(c)];
	char label[32];
	put(y++, p->x, p->w, attr_of(C_HEAD, A_BOLD), "wheel %s (geometry)", ks_corner_names[c]);
	for (size_t i = 0; i < sizeof f / sizeof f[0]; i++) {
		double x = num_at(dash.rec.geo, "corners", ks_corner_names[c], f[i].key);
		if (isfinite(x))
			put_figure(y++, p, f[i].label, x, num_at(dash.rec.bgeo, "corners", ks_corner_names[c], f[i].key), f[i].unit,
				f[i].dec);
	}
	snprintf(label, sizeof label, "roll centre %s", axle);
	put_figure(y++, p, label, num_at(dash.rec.geo, "axles", axle, "roll_centre_height_mm"),
		num_at(dash.rec.bgeo, "axles", axle, "roll_centre_height_mm"), "mm", 2);
	/* the axle's anti-feature in braking: anti-dive at the front, anti-lift at the rear */
	snprintf(label, sizeof label, "%s %s", ks_axle_of(c) == KS_FRONT ? "anti-dive" : "anti-lift", axle);
	put_figure(y++, p, label, num_at(dash.rec.geo, "axles", axle, "anti_braking_pct"),
		num_at(dash.rec.bgeo, "axles", axle, "anti_braking_pct"), "%", 2);
	/* and in traction: anti-lift at the front, anti-squat at the rear (none
	 * on an axle that is not driven) */
	snprintf(label, sizeof label, "%s %s", ks_axle_of(c) == KS_FRONT ? "anti-lift" : "anti-squat", axle);
	if (isfinite(num_at(dash.rec.geo, "axles", axle, "anti_traction_pct")))
		put_figure(y++, p, label, num_at(dash.rec.geo, "axles", axle, "anti_traction_pct"),
			num_at(dash.rec.bgeo, "axles", axle, "anti_traction_pct"), "%", 2);
	else
		put(y++, p->x, p->w, 0, "%-17s %s", label, "not driven");
}

/* the roll-stiffness records: the roll stiffness of each axle (analyze AY)
 * and the wheel loads (the last corner's) */
static int have_axles(void)
{
	return dash.rec.ana && isfinite(num_at(dash.rec.ana, "axles", ks_axle_names[0], "roll_stiffness_Nm_per_deg"));
}

static int have_wheel_loads(void)
{
	return dash.rec.corn && isfinite(num_at(dash.rec.corn, "wheel_loads", ks_corner_names[0], NULL));
}

/* the wheel loads' column heads with a baseline: each corner's load
 * (static + change), then its change against the baseline ("d", as dK
 * and dtotal) */
#define WHEEL_BASE_HEAD "    load N d base      load N d base"

static int loads_rows(void)
{
	return 1 + (have_axles() ? 1 + KS_NAXLES : 0) +
		(have_wheel_loads() ? 1 + (dash.rec.cmp != NULL) + (KS_NCORNERS + 1) / 2 : 0);
}

/* an axle's roll stiffness (springs, bar and tyres) and its share, as analyze gives them */
static void axle_roll(const struct rec *ana, int a, double *k, double *share)
{
	*k = num_at(ana, "axles", ks_axle_names[a], "roll_stiffness_Nm_per_deg");
	*share = num_at(ana, "axles", ks_axle_names[a], "share_pct");
}

static void draw_loads(const struct panel *p)
{
	int y = p->y, base = dash.rec.cmp != NULL;
	char full[128], plain[128], b[4][32], d[2][32];
	put(y++, p->x, p->w, attr_of(C_HEAD, A_BOLD), "roll stiffness (N m/deg), wheel loads");
	if (have_axles()) {
		snprintf(full, sizeof full, "%-5s %7s %4s %6s %6s %5s", "axle", "total", "%", "bar", "dtotal", "d%");
		snprintf(plain, sizeof plain, "%-5s %7s %4s %6s", "axle", "total", "%", "bar");
		put_fit(y++, p, A_UNDERLINE, base ? full : plain, plain);
		for (int a = 0; a < KS_NAXLES; a++) {
			double k, sh, k0, sh0;
			char row[64], tail[40] = "";
			axle_roll(dash.rec.ana, a, &k, &sh);
			axle_roll(dash.rec.bana, a, &k0, &sh0);
			snprintf(row, sizeof row, "%-5s %7s %4s %6s", ks_axle_names[a], fmt(b[0], k, 1), fmt(b[1], sh, 1),
				fmt(b[2], num_at(dash.rec.ana, "axles", ks_axle_names[a], "bar_Nm_per_deg"), 1));
			if (base)
				snprintf(tail, sizeof tail, " %6s %5s", delta(d[0], k - k0, 1), delta(d[1], sh - sh0, 1));
			put_delta(y++, p, 0, row, tail);
		}
	}
	if (have_wheel_loads()) {
		/* each figure is the load of the last load case (the static load
		 * plus its change); with a baseline, the column after it is the
		 * change against the baseline's own solve of the same case */
		if (base && tui_columns(WHEEL_BASE_HEAD, (int)strlen(WHEEL_BASE_HEAD)) <= p->w) {
			put(y++, p->x, p->w, attr_of(C_HEAD, 0), "wheel load N = static + change");
			put(y++, p->x, p->w, A_UNDERLINE, "%s", WHEEL_BASE_HEAD);
		} else
			put(y++, p->x, p->w, A_UNDERLINE, "wheel load N = static + change");
		for (int i = 0; i < KS_NCORNERS; i += 2) {
			size_t nf = 0, np = 0;
			full[0] = plain[0] = 0;
			for (int j = i; j < i + 2 && j < KS_NCORNERS; j++) {
				double w = num_at(dash.rec.corn, "wheel_loads", ks_corner_names[j], NULL);
				double w0 = num_at(dash.rec.bcorn, "wheel_loads", ks_corner_names[j], NULL);
				const char *gap = j > i ? "  " : "";
				nf += (size_t)snprintf(full + nf, sizeof full - nf, "%s%-2s %7s %6s", gap, ks_corner_names[j],
					fmt(b[3], w, 1), delta(d[0], w - w0, 1));
				np += (size_t)snprintf(plain + np, sizeof plain - np, "%s%-2s %7s", gap, ks_corner_names[j],
					fmt(b[3], w, 1));
			}
			put_fit(y++, p, 0, base ? full : plain, plain);
		}
	}
}

/* the vehicle's plausibility warnings */
static int nwarnings(void)
{
	const struct rec *w = child(dash.rec.veh, "warnings");
	return w && w->type == REC_ARR ? w->n : 0;
}

static void draw_notes(const struct panel *p)
{
	const struct rec *w = child(dash.rec.veh, "warnings");
	int y = p->y;
	put(y++, p->x, p->w, attr_of(C_ERR, A_BOLD), "warnings (show vehicle)");
	for (const struct rec *m = w ? w->first : NULL; m && y < p->y + p->h; m = m->next) {
		const char *s = m->type == REC_STR ? m->str : "", *q;
		int row = 0, n, x;
		while (y < p->y + p->h && (x = tui_wrap_row(&s, &row, p->w - 2, &q, &n)) >= 0) {
			char seg[512];
			snprintf(seg, sizeof seg, "%s%.*s", row == 1 ? "- " : "  ", n, q);
			put(y++, p->x, p->w, attr_of(C_ERR, 0), "%s", seg);
		}
	}
}

/* ---- the panels there are, and where they go (tui_layout.c) ----------------- */

#define HARD_W 52       /* the hardpoints' columns; + 8 with the baseline's "moved" */
#define NARROW_W 38     /* the other panels' */

/* Which panels there are and how tall and wide each wants to be (a
 * hardpoint list taller than the room cut into parts), and where each
 * goes on the screen now */
static void layout(void)
{
	int room = tui_panel_room(LINES);
	tui_layout_clear(&panels);
	if (!room || !dash.rec.veh || dash.full) /* (zoomed: no panels, the output under the title) */
		return;
	tui_layout_add_list(&panels, P_HARD, npoints(), HARD_W + (dash.rec.cmp ? 8 : 0), room);
	tui_layout_add(&panels, P_CORNERS, 6, NARROW_W, 0, 0);
	if (dash.rec.corners)
		tui_layout_add(&panels, P_SCREWS, 5, NARROW_W, 0, 0);
	tui_layout_add(&panels, P_RESULT, 10, NARROW_W, 0, 0);
	if (have_geometry())
		tui_layout_add(&panels, P_GEOM, 9, NARROW_W, 0, 0);
	if (have_axles() || have_wheel_loads())
		tui_layout_add(&panels, P_LOADS, loads_rows(), NARROW_W, 0, 0);
	if (nwarnings())
		tui_layout_add(&panels, P_NOTES, 1 + 2 * nwarnings() + 1, NARROW_W, 0, 0);
	tui_layout_place(&panels, room, COLS, &dash.page);
}

static void draw_panel(const struct panel *p)
{
	clip_y = p->y + p->h;
	switch (p->kind) {
	case P_HARD: draw_hardpoints(p); break;
	case P_CORNERS: draw_corners(p); break;
	case P_SCREWS: draw_screws(p); break;
	case P_RESULT: draw_cornering(p); break;
	case P_GEOM: draw_geometry(p); break;
	case P_LOADS: draw_loads(p); break;
	default: draw_notes(p); break;
	}
	clip_y = 1 << 30;
}

/* the message line's rows: a long message takes up to MSG_ROWS, and the
 * output panel keeps at least one */
static int msg_rows(void)
{
	int most = tui_layout_log_rows(&panels, LINES) < MSG_ROWS ? tui_layout_log_rows(&panels, LINES) : MSG_ROWS;
	int need = tui_count_rows(dash.msg, COLS);
	if (most < 1)
		most = 1;
	return need < most ? need : most;
}

static int log_rows(void)
{
	return tui_layout_log_rows(&panels, LINES) - (msg_rows() - 1);
}

/* the output panel's view: the newest entry from its start, or the
 * bottom if it fits */
static void place_view(void)
{
	tui_log_place(log_rows());
}

static void draw_status(void)
{
	char t[512], pages[64] = "";
	if (dash.full)
		snprintf(pages, sizeof pages, "F3 panels back | ");
	else if (panels.pages > 1)
		snprintf(pages, sizeof pages, "F2 panels %d/%d | F3 output full | ", dash.page + 1, panels.pages);
	else
		snprintf(pages, sizeof pages, "F3 output full | ");
	snprintf(t, sizeof t, " %s%s%sselected %s | undo %lld redo %lld | %dx%d | %s%sTab completes | Ctrl-R searches | "
		"PgUp/PgDn scroll | Ctrl-C stops | %s leaves", /* (as many as fit: bar) */
		dash.progress[0] ? "[" : "", dash.progress, dash.progress[0] ? "] " : "",
		ks_target_names[dash.selected >= 0 && dash.selected < KS_NTARGETS ? dash.selected : 0],
		child(dash.rec.veh, "undo") ? child(dash.rec.veh, "undo")->ival : 0LL,
		child(dash.rec.veh, "redo") ? child(dash.rec.veh, "redo")->ival : 0LL, COLS, LINES, pages,
		dash.rec.cmp ? "baseline pinned | " : "", ks_commands[KC_QUIT].name);
	bar(LINES - 2, C_BAR, t);
}

/* the message line, wrapped; if it needs more than its rows, the last row
 * shows the message's end after "..." */
static void draw_message(void)
{
	int m = msg_rows(), y = LINES - 2 - m, attr = dash.msg_error ? attr_of(C_ERR, A_BOLD) : 0, row = 0, n, x;
	const char *s = dash.msg, *p;
	for (int r = 0; r < m; r++) {
		move(y + r, 0);
		clrtoeol();
	}
	for (int r = 0; r < m && (x = tui_wrap_row(&s, &row, COLS, &p, &n)) >= 0; r++) {
		if (r == m - 1 && *s && COLS - x > 8) {
			int room = COLS - x - 3, cols = tui_columns(p, (int)strlen(p)), k;
			const char *sp;
			while (cols > room) {
				cols -= tui_char_cols(p, &k);
				p += k;
			}
			/* start at a word if one starts soon */
			if (p > dash.msg && p[-1] != ' ' && (sp = strchr(p, ' ')) && sp - p < 16)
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
	int y = LINES - 1, pw = tui_columns(dash.prompt, (int)strlen(dash.prompt));
	if (y < 0)
		return;
	move(y, 0);
	clrtoeol();
	attron(A_BOLD);
	mvaddnstr(y, 0, dash.prompt, COLS);
	attroff(A_BOLD);
	if (pw < COLS && dash.line)
		mvaddnstr(y, pw, dash.line, dash.line_len);
	move(y, pw + dash.cols < COLS ? pw + dash.cols : COLS - 1);
}

static void draw_all(void)
{
	erase();
	layout();
	if (COLS < TUI_MIN_COLS || LINES < TUI_MIN_LINES) { /* one line: what the dashboard needs */
		panels.ph = 0;
		put(0, 0, COLS, 0, "too small: kinestat needs %dx%d", TUI_MIN_COLS, TUI_MIN_LINES);
		draw_cmdline();
		return;
	}
	draw_title();
	for (int i = 0; i < panels.n; i++)
		if (panels.p[i].page == dash.page)
			draw_panel(&panels.p[i]);
	if (log_rows() > 0)
		tui_log_draw(panels.ph + 2, log_rows(), attr_of(C_HEAD, 0), attr_of(C_ERR, A_BOLD));
	draw_message();
	draw_status();
	tui_layout_write(&panels, dash.page, LINES, COLS, panels.ph + 2, log_rows(), msg_rows());
	draw_cmdline();
}

/* ---- what repl.c calls -------------------------------------------------------- */

/* the room a chart in the terminal has: the output panel less the row of
 * the command's echo; where the panel is shorter than MIN_CHART_ROWS (and
 * than the whole screen's panel), the panel it has zoomed (F3), so that
 * the chart shows whole there: a chart of fewer rows shows no curve (at
 * 80x24 the panel under the panels has 4 rows, zoomed 19); after each
 * update and each resize */
static void chart_room(struct session *s)
{
	int here = log_rows() - 1, whole = LINES - 5 - (msg_rows() - 1) - 1;
	if (whole < 6)
		whole = 6;
	s->chart_cols = COLS;
	s->chart_rows = here >= MIN_CHART_ROWS || here >= whole ? here : whole;
}

void tui_update(struct session *s)
{
	if (!dash.active)
		return;
	dash.selected = s->selected;
	dash.full = s->output_full;
	dash_records_update(s, &dash.rec);
	/* the panels may take other rows now (a baseline's Δ columns came or
	 * went): the newest entry placed again in the output panel they leave */
	layout();
	place_view();
	draw_all();
	dash.session = s;
	chart_room(s);
	refresh();
}

/* F3: the output panel the whole screen, or the panels back (the
 * session's zoom, which the zoom command sets too) */
void tui_toggle_full(struct session *s)
{
	if (!dash.active || !s)
		return;
	s->output_full = dash.full = !dash.full;
	dash.session = s;
	layout();
	place_view();
	chart_room(s);
	clear();
	draw_all();
	refresh();
}

/* F2: the next page of panels */
void tui_next_page(void)
{
	if (!dash.active)
		return;
	dash.page = panels.pages > 1 ? (dash.page + 1) % panels.pages : 0;
	draw_all();
	refresh();
}

void tui_collect_output(void)
{
	char buf[8192];
	off_t off = 0, end;
	if (!dash.active || dash.cap < 0)
		return;
	fflush(stdout);
	fflush(stderr);
	end = lseek(dash.cap, 0, SEEK_CUR);
	while (off < end) {
		ssize_t n = pread(dash.cap, buf, sizeof buf, off);
		if (n <= 0)
			break;
		tui_log_text(buf, (size_t)n);
		off += n;
	}
	tui_log_end_partial();
	if (ftruncate(dash.cap, 0) == 0)
		lseek(dash.cap, 0, SEEK_SET);
	place_view();
}

void tui_echo(const char *prompt, const char *line)
{
	char buf[4400];
	if (!dash.active)
		return;
	tui_collect_output();
	snprintf(buf, sizeof buf, "%s%s", prompt, line);
	tui_log_entry();
	tui_log_line(buf, strlen(buf), 0);
	place_view();
	draw_all();
	refresh();
}

void tui_entry(void)
{
	if (!dash.active)
		return;
	tui_collect_output();
	tui_log_entry();
}

void tui_print(const char *text)
{
	if (!dash.active)
		return;
	tui_log_text(text, strlen(text));
	tui_log_end_partial();
	place_view();
	draw_all();
	refresh();
}

/* the message line says fmt's text (its first line, no trailing spaces);
 * log: it goes to the output panel too, as an error */
static void message(int error, int log, const char *fmt, va_list ap) __attribute__((format(printf, 3, 0)));
static void message(int error, int log, const char *fmt, va_list ap)
{
	char *nl;
	int rows = 0, at_end = 0;
	size_t n;
	if (dash.active) {
		if (log)         /* after what the command printed before it */
			tui_collect_output();
		rows = msg_rows();
		at_end = tui_log_at_end(log_rows());
	}
	vsnprintf(dash.msg, sizeof dash.msg, fmt, ap);
	if ((nl = strchr(dash.msg, '\n')))
		*nl = 0;
	for (n = strlen(dash.msg); n > 0 && dash.msg[n - 1] == ' ';)
		dash.msg[--n] = 0;
	dash.msg_error = error;
	if (!dash.active)
		return;
	if (log) {
		tui_log_line(dash.msg, strlen(dash.msg), 1);
		place_view();
		draw_all();
	} else if (msg_rows() != rows) {
		/* the output panel shrinks or grows: what showed its end still does */
		if (at_end)
			tui_log_to_end(log_rows());
		else
			tui_log_clamp(log_rows());
		draw_all();
	} else {
		draw_message();
		draw_cmdline();
	}
	refresh();
}

void tui_message(int error, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	message(error, 0, fmt, ap);
	va_end(ap);
}

void tui_error(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	message(1, 1, fmt, ap);
	va_end(ap);
}

/* the terminal's size differs from curses' (a resize curses has not seen:
 * during a long command, or a SIGWINCH that came while newterm was reading
 * the size, before its handler was there): curses takes the new size */
static int took_new_size(void)
{
	struct winsize ws;
	if (!dash.active || !dash.termout || ioctl(fileno(dash.termout), TIOCGWINSZ, &ws) || ws.ws_row == 0 || ws.ws_col == 0)
		return 0;
	if (ws.ws_row == LINES && ws.ws_col == COLS)
		return 0;
	resizeterm(ws.ws_row, ws.ws_col);
	return 1;
}

int tui_check_resize(void)
{
	if (!took_new_size())
		return 0;
	tui_resize();
	return 1;
}

void tui_progress(double fraction, const char *what)
{
	if (what && fraction >= 0)
		snprintf(dash.progress, sizeof dash.progress, "%s %3.0f%%", what, 100 * fraction);
	else if (what)
		snprintf(dash.progress, sizeof dash.progress, "%s", what);
	else
		dash.progress[0] = 0;
	if (!dash.active)
		return;
	draw_status();
	draw_cmdline();
	refresh();
}

/* char_cols for the command line, counted (tui_cmdline_work) */
static int measure(const char *s, int *len)
{
	dash.measured++;
	return tui_char_cols(s, len);
}

/* the start of the character that ends at byte i > 0 of s (a byte that
 * starts no whole character is one, as char_cols takes it), its columns
 * in *cols */
static int char_before(const char *s, int i, int *cols)
{
	int j = i - 1, k;
	while (j > 0 && i - j < MB_LEN_MAX && ((unsigned char)s[j] & 0xc0) == 0x80)
		j--;
	*cols = measure(s + j, &k);
	if (j + k == i)
		return j;
	*cols = measure(s + i - 1, &k);
	return i - 1;
}

/* The line as the screen shows it, scrolled horizontally so that the
 * cursor stays visible: from point back as many characters as fit before
 * the cursor, then on as many as fit after it.  Only what shows is looked
 * at and kept, never the whole line, so that each key of a pasted line of
 * any length costs the width of the screen, and the paste its length. */
void tui_cmdline(const char *prompt, const char *line, int point)
{
	int room, start = point < 0 ? 0 : point, end, cols = 0, w, k, n = 0;
	snprintf(dash.prompt, sizeof dash.prompt, "%s", prompt);
	room = COLS - tui_columns(dash.prompt, (int)strlen(dash.prompt)) - 1;
	if (room < 1)
		room = 1;
	point = start;
	while (start > 0 && n < room) { /* (n: zero-width characters take no column, but a place) */
		int b = char_before(line, start, &w);
		if (cols + w > room)
			break;
		cols += w;
		start = b;
		n++;
	}
	for (end = point, w = cols, n = 0; line[end] && n < room; end += k, n++) {
		int cw = measure(line + end, &k);
		if (w + cw > room)
			break;
		w += cw;
	}
	if ((size_t)(end - start) + 1 > dash.line_cap) {
		char *p = realloc(dash.line, (size_t)(end - start) + 1);
		if (!p)
			return;
		dash.line = p;
		dash.line_cap = (size_t)(end - start) + 1;
	}
	memcpy(dash.line, line + start, (size_t)(end - start));
	dash.line[end - start] = 0;
	dash.line_len = end - start;
	dash.cols = cols;
	if (!dash.active)
		return;
	draw_cmdline();
	refresh();
}

long tui_cmdline_work(void)
{
	return dash.measured;
}

void tui_scroll(int pages)
{
	int rows = log_rows();
	tui_log_scroll(pages * (rows > 2 ? rows - 1 : 1), rows);
	draw_all();
	refresh();
}

void tui_resize(void)
{
	if (!dash.active)
		return;
	layout();
	place_view();
	if (dash.session)
		chart_room(dash.session);
	clear();            /* repaint every cell */
	draw_all();
	refresh();
}

int tui_getkey(void)
{
	int c;
	if (!dash.active)
		return TUI_KEY_EOF;
	c = getch();
	if (c == KEY_RESIZE)
		return TUI_KEY_RESIZE;
	if (c == ERR) {     /* a timeout, a signal, or the terminal went away */
		struct pollfd p = { .fd = 0, .events = POLLIN };
		if (poll(&p, 1, 0) > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL)))
			return TUI_KEY_EOF;
		/* every timeout looks at the size too: a lost SIGWINCH costs a
		 * quarter of a second, not a dashboard drawn for the old size */
		return took_new_size() ? TUI_KEY_RESIZE : TUI_KEY_NONE;
	}
	if (c > 255)        /* keypad is off, but be safe */
		return TUI_KEY_NONE;
	return c;
}
