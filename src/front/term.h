/* term.h - the one curses header (htop's ProvideCurses.h): every file that
 * draws on the terminal includes this and never <curses.h> directly. */
#ifndef KS_TERM_H
#define KS_TERM_H

#ifndef NCURSES_WIDECHAR
#define NCURSES_WIDECHAR 1
#endif
#if defined(HAVE_NCURSESW_CURSES_H)
#include <ncursesw/curses.h>
#else
#include <curses.h>
#endif

#endif
