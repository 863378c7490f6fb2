/* tui.h - the full-screen dashboard (ncurses).  It draws what command
 * records say (show hardpoints, show corners, show vehicle, the last
 * cornering record) and computes nothing itself.  While it runs, standard
 * output and standard error go to a scratch file that the output panel
 * reads, so anything a command or a Lua script prints lands on screen
 * without tearing it.  The line editor is not here: repl.c feeds the
 * command line to tui_cmdline(). */
#ifndef KS_TUI_H
#define KS_TUI_H

struct session;

enum { TUI_KEY_NONE = -1, TUI_KEY_RESIZE = -2, TUI_KEY_EOF = -3 };

/* Take over the terminal; 0 on success, -1 (nothing changed) if there is
 * no usable terminal.  Installs the fatal-signal handlers and an atexit
 * hook that restore the terminal first. */
int  tui_start(void);
/* Give the terminal back as it was (idempotent; safe from atexit). */
void tui_end(void);

/* The next key: a byte for the line editor, TUI_KEY_RESIZE, or
 * TUI_KEY_NONE when a signal or the poll timeout interrupted the wait. */
int  tui_getkey(void);
/* The terminal changed size: lay out and redraw everything. */
void tui_resize(void);

/* Fetch the records of the live model and redraw the panels. */
void tui_update(struct session *s);
/* Move what was printed since the last call into the output panel. */
void tui_collect_output(void);
/* Start a new entry in the output panel: the prompt and the line typed. */
void tui_echo(const char *prompt, const char *line);
/* What follows starts a new entry of the output panel (the view shows it
 * from its first row, as a command's output). */
void tui_entry(void);
/* Lines of text for the output panel (completion lists).  The panel wraps
 * lines wider than the screen. */
void tui_print(const char *text);
/* The message line (error: shown as an error); its first line only.  A
 * long message takes up to three rows, and shows its end if even these
 * are too few. */
void tui_message(int error, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* An error: on the message line as tui_message(1, ...) says it, and kept in
 * the output panel (after what was printed before it), in the error colour,
 * where the next command's message does not take it away. */
void tui_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* Progress of a long command in the status bar (what NULL: clear). */
void tui_progress(double fraction, const char *what);
/* Draw the command line: prompt, text, cursor at byte offset point (within
 * the line).  Only the part that shows is read: a key costs the screen's
 * width whatever the line's length. */
void tui_cmdline(const char *prompt, const char *line, int point);
/* The characters of command lines measured so far (for the tests: a pasted
 * line's count grows with its length, not with its square). */
long tui_cmdline_work(void);
/* Scroll the output panel by pages of screen rows (< 0 up, > 0 down). */
void tui_scroll(int pages);
/* F3: the output panel the whole screen, or the panels back (s's
 * output_full, which the zoom command sets) */
void tui_toggle_full(struct session *s);
/* the next page of panels (F2), when they take more than one */
void tui_next_page(void);
/* during a long command, redraw at the new size if the terminal was
 * resized (the progress hook calls it, so the screen is never left
 * garbled until the command ends); 1 if it was */
int  tui_check_resize(void);

#endif
