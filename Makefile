# kinestat - a plain Makefile.  `make check` and `make run` install what is
# missing (scripts/install-deps), build and test or start the workbench.
PREFIX  ?= /usr/local
DESTDIR ?=
BINDIR   = $(PREFIX)/bin
MANDIR   = $(PREFIX)/share/man/man1

CC      ?= cc
CFLAGS  ?= -O2 -g
WARN     = -std=c11 -Wall -Wextra -Wshadow -Wmissing-prototypes -Wstrict-prototypes
PKGS     = lua5.4 readline ncursesw lapacke nlopt
# recursive (=) so that pkg-config runs after the dependencies are installed
PKG_CFLAGS = $(shell pkg-config --cflags $(PKGS))
ALL_CFLAGS = $(WARN) $(CFLAGS) -D_DEFAULT_SOURCE -D_XOPEN_SOURCE=700 -Isrc $(filter-out -D_XOPEN_SOURCE=600,$(PKG_CFLAGS))
# Linked statically, so that a process starts as fast as a C program that
# does nothing (README, Speed): Lua, readline and ncurses from their .a
# files, and the reference LAPACK/BLAS (liblapack-dev, libblas-dev: their
# own directories, since the liblapack.a alternative may be OpenBLAS's)
# with the Fortran runtime they call.  Only NLopt (no .a in Debian) and
# the C library are shared.
MULTIARCH   = $(shell $(CC) -print-multiarch)
LAPACK_LIBS = /usr/lib/$(MULTIARCH)/liblapacke.a /usr/lib/$(MULTIARCH)/lapack/liblapack.a \
              /usr/lib/$(MULTIARCH)/blas/libblas.a \
              $(shell $(CC) -print-file-name=libgfortran.a) $(shell $(CC) -print-file-name=libquadmath.a)
LIBS       = -Wl,-Bstatic $(shell pkg-config --libs lua5.4 readline ncursesw) -Wl,-Bdynamic \
             $(LAPACK_LIBS) $(shell pkg-config --libs nlopt) -static-libgcc -lm -ldl

# the numeric core: knows nothing of Lua, curses or readline, never prints
CORE = status screw linalg suspension vehicle cornering optimize model record
# the command layer and the front ends
FRONT = sbuf file_replace render_json render_table commands args cmd_model cmd_analysis cmd_opt cmd_plot cmd_sweep rows plot \
        lua_vehicle lua_api vocab_lua repl tui main

CORE_OBJ  = $(CORE:%=src/%.o)
FRONT_OBJ = $(FRONT:%=src/%.o)
LIB       = src/libkinestat.a

.PHONY: all check test run bench install uninstall clean deps

all: kinestat man/kinestat.1

deps:
	@sh scripts/install-deps

$(LIB): $(CORE_OBJ)
	$(AR) rcs $@ $(CORE_OBJ)

kinestat: $(FRONT_OBJ) $(LIB)
	$(CC) $(CFLAGS) -o $@ $(FRONT_OBJ) $(LIB) $(LIBS)

src/%.o: src/%.c
	$(CC) $(ALL_CFLAGS) -c -o $@ $<

# the vehicle-file vocabulary, embedded in the binary as Lua bytecode with
# its debug information (luac5.4, of the package that gives liblua5.4.a):
# loading it costs a tenth of parsing it, at every start
LUAC ?= luac5.4
src/vocab_lua.c: lua/vehicle.lua
	$(LUAC) -o src/vocab_lua.luac $<
	@{ echo '/* generated from lua/vehicle.lua by make (luac): do not edit */'; \
	   echo 'const unsigned char ks_vocab_luac[] = {'; \
	   od -An -v -tx1 src/vocab_lua.luac | sed -e 's/ *\([0-9a-f][0-9a-f]\)/0x\1,/g'; \
	   echo '};'; \
	   echo 'const unsigned long ks_vocab_luac_size = sizeof ks_vocab_luac;'; } > $@
	@rm -f src/vocab_lua.luac

# the man page: its COMMANDS section comes from the command table
man/kinestat.1: man/kinestat.1.in kinestat
	./kinestat --help-roff > man/commands.roff.tmp
	sed -e '/^@COMMANDS@$$/{r man/commands.roff.tmp' -e 'd;}' man/kinestat.1.in > $@
	rm -f man/commands.roff.tmp

# explicit header dependencies
src/status.o: src/status.h
src/screw.o: src/screw.h
src/linalg.o: src/linalg.h
src/suspension.o: src/suspension.h src/screw.h src/status.h src/linalg.h
src/vehicle.o: src/vehicle.h src/suspension.h src/screw.h src/status.h src/linalg.h
src/cornering.o: src/cornering.h src/vehicle.h src/suspension.h src/screw.h src/status.h src/linalg.h
src/optimize.o: src/optimize.h src/cornering.h src/vehicle.h src/suspension.h src/screw.h src/status.h
src/model.o: src/model.h src/vehicle.h src/suspension.h src/screw.h src/status.h
src/record.o: src/record.h
src/sbuf.o: src/sbuf.h
src/render_json.o src/render_table.o: src/record.h src/sbuf.h
COMMANDS_H = src/commands.h src/cornering.h src/model.h src/record.h src/vehicle.h src/suspension.h src/screw.h src/status.h
src/commands.o: $(COMMANDS_H) src/sbuf.h
src/args.o: $(COMMANDS_H)
src/cmd_model.o: $(COMMANDS_H) src/lua_vehicle.h src/file_replace.h
src/cmd_analysis.o: $(COMMANDS_H)
src/cmd_opt.o: $(COMMANDS_H) src/optimize.h
src/lua_vehicle.o: src/lua_vehicle.h src/vehicle.h src/suspension.h src/screw.h src/status.h src/optimize.h src/cornering.h
src/lua_api.o src/repl.o src/main.o src/tui.o: src/frontend.h $(COMMANDS_H) src/lua_vehicle.h
src/repl.o: src/lineedit.h src/tui.h
src/tui.o: src/term.h src/tui.h

# ---- tests and benchmarks ------------------------------------------------
# every tests/unit*.c is a C test program linked with the core and the loader
UNIT_SRC = $(wildcard tests/unit*.c)
UNIT_BIN = $(UNIT_SRC:.c=)
# every tests/bench_*.c is a benchmark program (make bench runs tests/bench.sh)
BENCH_SRC = $(wildcard tests/bench_*.c)
BENCH_BIN = $(BENCH_SRC:.c=)
TEST_BIN = $(UNIT_BIN) $(BENCH_BIN)

tests/unit%: tests/unit%.c tests/check.h $(LIB) src/lua_vehicle.o src/vocab_lua.o src/args.o
	$(CC) $(ALL_CFLAGS) -Itests -o $@ $< src/lua_vehicle.o src/vocab_lua.o src/args.o $(LIB) $(LIBS)

# unit_layout: the core with one corner type more (tests/layout_row.h)
tests/out/suspension_row.o: src/suspension.c src/suspension.h src/screw.h src/linalg.h tests/layout_row.h
	@mkdir -p tests/out
	$(CC) $(ALL_CFLAGS) -DKS_TEST_LAYOUT='"../tests/layout_row.h"' -c -o $@ src/suspension.c
tests/unit_layout: tests/unit_layout.c tests/check.h tests/out/suspension_row.o $(LIB) src/lua_vehicle.o src/vocab_lua.o
	$(CC) $(ALL_CFLAGS) -Itests -o $@ $< tests/out/suspension_row.o src/lua_vehicle.o src/vocab_lua.o $(LIB) $(LIBS)

# unit_opt includes the opt command (src/cmd_opt.c) itself
tests/unit_opt: src/cmd_opt.c src/optimize.h $(COMMANDS_H)

tests/bench_%: tests/bench_%.c tests/bench.h $(LIB) src/lua_vehicle.o src/vocab_lua.o
	$(CC) $(ALL_CFLAGS) -Itests -o $@ $< src/lua_vehicle.o src/vocab_lua.o $(LIB) $(LIBS)

check: deps
	@$(MAKE) --no-print-directory all $(UNIT_BIN)
	@sh tests/run

test: all $(UNIT_BIN)
	@sh tests/run

run: deps
	@$(MAKE) --no-print-directory all
	./kinestat vehicles/zhou2020.lua

bench: deps
	@$(MAKE) --no-print-directory all $(BENCH_BIN) tests/out/nop
	@sh tests/bench.sh

# a C program that does nothing, started as kinestat is (tests/bench.sh)
tests/out/nop: tests/nop.c
	@mkdir -p tests/out
	$(CC) $(CFLAGS) -o $@ tests/nop.c

install: all
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(MANDIR)
	install -m 755 kinestat $(DESTDIR)$(BINDIR)/kinestat
	install -m 644 man/kinestat.1 $(DESTDIR)$(MANDIR)/kinestat.1

uninstall:
	rm -f $(DESTDIR)$(BINDIR)/kinestat $(DESTDIR)$(MANDIR)/kinestat.1

clean:
	rm -f kinestat src/*.o $(LIB) src/vocab_lua.c src/vocab_lua.luac man/kinestat.1 $(TEST_BIN) tests/out/nop
	rm -rf tests/out

# ---- charts (issue 6) ------------------------------------------------------
src/plot.o: src/plot.h src/record.h src/status.h src/sbuf.h src/file_replace.h
src/file_replace.o: src/file_replace.h src/status.h
src/cmd_plot.o: $(COMMANDS_H) src/plot.h src/rows.h
src/cmd_sweep.o src/rows.o: $(COMMANDS_H) src/rows.h
# the README's charts, drawn from the live computation by gnuplot
.PHONY: charts
charts: kinestat
	@mkdir -p man/figures
	./kinestat -v vehicles/zhou2020.lua \
	  -e 'plot gradient 0 7 to man/figures/gradient.png size 800x500' \
	  -e 'plot geometry to man/figures/geometry.png size 1000x750' \
	  -e 'export gradient 0 7 man/figures/gradient.csv' \
	  -e 'export geometry man/figures/geometry.csv' > /dev/null
# the plot benchmark drives the commands, so it links the command layer too
PLOT_BENCH_OBJ = $(filter-out src/main.o src/repl.o src/tui.o src/lua_api.o,$(FRONT_OBJ))
tests/bench_plot: tests/bench_plot.c tests/bench.h $(PLOT_BENCH_OBJ) $(LIB)
	$(CC) $(ALL_CFLAGS) -Itests -o $@ $< $(PLOT_BENCH_OBJ) $(LIB) $(LIBS)
