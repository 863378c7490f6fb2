# kinestat - a plain Makefile.  `make check` and `make run` install what is
# missing (scripts/install-deps), build and test or start the workbench.
PREFIX  ?= /usr/local
DESTDIR ?=
BINDIR   = $(PREFIX)/bin
MANDIR   = $(PREFIX)/share/man/man1

CC      ?= cc
CFLAGS  ?= -O2 -g
WARN     = -std=c11 -Wall -Wextra -Wshadow -Wmissing-prototypes -Wstrict-prototypes
PKGS     = lua5.4 readline ncursesw lapacke nlopt json-c
# recursive (=) so that pkg-config runs after the dependencies are installed
PKG_CFLAGS = $(shell pkg-config --cflags $(PKGS))
ALL_CFLAGS = $(WARN) $(CFLAGS) -D_DEFAULT_SOURCE -D_XOPEN_SOURCE=700 -Isrc $(filter-out -D_XOPEN_SOURCE=600,$(PKG_CFLAGS))
# Linked statically, so that a process starts as fast as a C program that
# does nothing (README, Speed): Lua, readline and ncurses from their .a
# files, and the reference LAPACK/BLAS (liblapack-dev, libblas-dev: their
# own directories, since the liblapack.a alternative may be OpenBLAS's)
# with the Fortran runtime they call.  Only NLopt (no .a in Debian) and
# the C library are shared; json-c comes from its .a file too.
MULTIARCH   = $(shell $(CC) -print-multiarch)
LAPACK_LIBS = /usr/lib/$(MULTIARCH)/liblapacke.a /usr/lib/$(MULTIARCH)/lapack/liblapack.a \
              /usr/lib/$(MULTIARCH)/blas/libblas.a \
              $(shell $(CC) -print-file-name=libgfortran.a) $(shell $(CC) -print-file-name=libquadmath.a)
LIBS       = -Wl,-Bstatic $(shell pkg-config --libs lua5.4 readline ncursesw json-c) -Wl,-Bdynamic \
             $(LAPACK_LIBS) $(shell pkg-config --libs nlopt) -static-libgcc -lm -ldl

# the numeric core: knows nothing of Lua, curses or readline, never prints
CORE = status names screw linalg suspension suspension_path antiroll compliance vehicle vehicle_springs cornering \
       roll_stiffness wheel_loads roll_report optimize model record quantities geometry travel steering
# the command layer: session, grammar, commands, records, renderers, charts,
# the vehicle-file loader and the Chrono importer; no curses, no readline,
# calls only the core
LAYER = sbuf file_replace render_json render_table session grammar vocab commands cmd_model cmd_analysis cmd_opt \
        cmd_plot cmd_sweep chart range plot lua_vehicle vocab_lua chrono_json chrono
# the front ends, on top
FRONT = output lua_api repl tui main

CORE_OBJ  = $(CORE:%=src/%.o)
LAYER_OBJ = $(LAYER:%=src/%.o)
FRONT_OBJ = $(FRONT:%=src/%.o)
LIB       = src/libkinestat.a
CMDLIB    = src/libkscmd.a

.PHONY: all check test run bench install uninstall clean deps

all: kinestat man/kinestat.1

deps:
	@sh scripts/install-deps

$(LIB): $(CORE_OBJ)
	$(AR) rcs $@ $(CORE_OBJ)

$(CMDLIB): $(LAYER_OBJ)
	$(AR) rcs $@ $(LAYER_OBJ)

kinestat: $(FRONT_OBJ) $(CMDLIB) $(LIB)
	$(CC) $(CFLAGS) -o $@ $(FRONT_OBJ) $(CMDLIB) $(LIB) $(LIBS)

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
src/suspension.o: src/suspension.h src/screw.h src/status.h src/linalg.h src/antiroll.h src/compliance.h src/vehicle.h
src/antiroll.o: src/antiroll.h src/suspension.h src/screw.h src/status.h
src/compliance.o: src/compliance.h src/antiroll.h src/vehicle.h src/suspension.h src/screw.h src/status.h src/linalg.h
src/vehicle.o src/vehicle_springs.o: src/vehicle.h src/antiroll.h src/suspension.h src/screw.h src/status.h src/linalg.h
src/roll_stiffness.o src/wheel_loads.o src/roll_report.o: src/roll_report.h src/roll_stiffness.h src/wheel_loads.h src/cornering.h src/vehicle.h src/suspension.h src/screw.h src/status.h
src/suspension.o src/suspension_path.o: src/suspension.h src/screw.h src/status.h src/linalg.h
src/vehicle.o: src/vehicle.h src/suspension.h src/screw.h src/status.h src/linalg.h
src/cornering.o: src/cornering.h src/vehicle.h src/suspension.h src/screw.h src/status.h src/linalg.h
src/optimize.o: src/optimize.h src/cornering.h src/vehicle.h src/suspension.h src/screw.h src/status.h
src/model.o: src/model.h src/vehicle.h src/suspension.h src/screw.h src/status.h
src/chrono.o: src/chrono.h src/chrono_json.h src/vehicle.h src/suspension.h src/screw.h src/status.h
src/chrono_json.o: src/chrono_json.h src/suspension.h src/screw.h src/status.h
src/record.o: src/record.h
src/geometry.o: src/geometry.h src/vehicle.h src/suspension.h src/screw.h src/status.h src/linalg.h
src/travel.o: src/travel.h src/geometry.h src/vehicle.h src/suspension.h src/screw.h src/status.h
src/steering.o: src/steering.h src/geometry.h src/vehicle.h src/suspension.h src/screw.h src/status.h
src/sbuf.o: src/sbuf.h
src/render_json.o src/render_table.o: src/record.h src/sbuf.h
COMMANDS_H = src/commands.h src/cornering.h src/model.h src/record.h src/vehicle.h src/suspension.h src/screw.h src/status.h
src/commands.o: $(COMMANDS_H) src/sbuf.h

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

tests/unit%: tests/unit%.c tests/check.h $(CMDLIB) $(LIB)
	$(CC) $(ALL_CFLAGS) -Itests -o $@ $< $(CMDLIB) $(LIB) $(LIBS)

# unit_layout: the core with one corner type more (tests/layout_row.h)
tests/out/suspension_row.o: src/suspension.c src/suspension.h src/screw.h src/linalg.h tests/layout_row.h
	@mkdir -p tests/out
	$(CC) $(ALL_CFLAGS) -DKS_TEST_LAYOUT='"../tests/layout_row.h"' -c -o $@ src/suspension.c
tests/unit_layout: tests/unit_layout.c tests/check.h tests/out/suspension_row.o $(CMDLIB) $(LIB)
	$(CC) $(ALL_CFLAGS) -Itests -o $@ $< tests/out/suspension_row.o $(CMDLIB) $(LIB) $(LIBS)

tests/bench_%: tests/bench_%.c tests/bench.h $(CMDLIB) $(LIB)
	$(CC) $(ALL_CFLAGS) -Itests -o $@ $< $(CMDLIB) $(LIB) $(LIBS)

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
	rm -f kinestat src/*.o $(LIB) $(CMDLIB) src/vocab_lua.c src/vocab_lua.luac man/kinestat.1 $(TEST_BIN) tests/out/nop
	rm -rf tests/out

# ---- charts (issue 6) ------------------------------------------------------
src/plot.o: src/plot.h src/record.h src/status.h src/sbuf.h src/file_replace.h
src/file_replace.o: src/file_replace.h src/status.h
src/cmd_plot.o: $(COMMANDS_H) src/plot.h
src/cmd_sweep.o src/chart.o src/range.o: $(COMMANDS_H) src/chart.h src/range.h
# the README's charts, drawn from the live computation by gnuplot
.PHONY: charts
charts: kinestat
	@mkdir -p man/figures
	./kinestat -v vehicles/zhou2020.lua \
	  -e 'plot gradient 0 7 to man/figures/gradient.png size 800x500' \
	  -e 'plot geometry to man/figures/geometry.png size 1000x750' \
	  -e 'export gradient 0 7 man/figures/gradient.csv' \
	  -e 'export geometry man/figures/geometry.csv' > /dev/null
