# kinestat - a plain Makefile.  `make check` and `make run` install what is
# missing (scripts/install-deps), build and test or start the workbench.
PREFIX  ?= /usr/local
DESTDIR ?=
BINDIR   = $(PREFIX)/bin
MANDIR   = $(PREFIX)/share/man/man1

CC      ?= cc
CFLAGS  ?= -O2 -g
# CPPFLAGS, LDFLAGS and LDLIBS are the user's too: honoured on every compile and link
WARN     = -std=c11 -Wall -Wextra -Wshadow -Wmissing-prototypes -Wstrict-prototypes
PKGS     = lua5.4 readline ncursesw lapacke nlopt
# recursive (=) so that pkg-config runs after the dependencies are installed
PKG_CFLAGS = $(shell pkg-config --cflags $(PKGS))
PKG_LIBS   = $(shell pkg-config --libs $(PKGS))
ALL_CPPFLAGS = -D_DEFAULT_SOURCE -D_XOPEN_SOURCE=700 -Isrc $(filter-out -D_XOPEN_SOURCE=600,$(PKG_CFLAGS)) $(CPPFLAGS)
# header dependencies: the compiler writes them (-MMD -MP) beside each object
ALL_CFLAGS = $(WARN) $(CFLAGS) $(SANFLAGS) -MMD -MP
LINK       = $(CC) $(CFLAGS) $(SANFLAGS) $(LDFLAGS)
LIBS       = $(PKG_LIBS) -lm $(LDLIBS)

# O: where the objects and programs go; empty, here; make asan and make
# ubsan build the same sources under build/asan/ and build/ubsan/ with
# SANFLAGS, leaving the objects here alone
O        =
SANFLAGS =

# the numeric core: knows nothing of Lua, curses or readline, never prints
CORE = status screw linalg suspension vehicle cornering optimize model record
# the command layer and the front ends
FRONT = sbuf file_replace render_json render_table commands args cmd_model cmd_analysis cmd_opt cmd_plot cmd_sweep rows plot \
        lua_vehicle lua_api vocab_lua repl tui main

CORE_OBJ  = $(CORE:%=$(O)src/%.o)
FRONT_OBJ = $(FRONT:%=$(O)src/%.o)
LIB       = $(O)src/libkinestat.a

.PHONY: all check test run bench install uninstall clean deps asan ubsan

all: kinestat man/kinestat.1

deps:
	@sh scripts/install-deps

$(LIB): $(CORE_OBJ)
	$(AR) rcs $@ $(CORE_OBJ)

$(O)kinestat: $(FRONT_OBJ) $(LIB)
	$(LINK) -o $@ $(FRONT_OBJ) $(LIB) $(LIBS)

$(O)src/%.o: src/%.c
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) $(ALL_CFLAGS) -c -o $@ $<

# the vehicle-file vocabulary, embedded in the binary
src/vocab_lua.c: lua/vehicle.lua
	@{ echo '/* generated from lua/vehicle.lua by make: do not edit */'; \
	   echo 'const char ks_vocab_lua[] ='; \
	   sed -e 's/\\/\\\\/g' -e 's/"/\\"/g' -e 's/^/"/' -e 's/$$/\\n"/' $<; \
	   echo ';'; } > $@

# the man page: its COMMANDS section comes from the command table
man/kinestat.1: man/kinestat.1.in kinestat
	./kinestat --help-roff > man/commands.roff.tmp
	sed -e '/^@COMMANDS@$$/{r man/commands.roff.tmp' -e 'd;}' man/kinestat.1.in > $@
	rm -f man/commands.roff.tmp

# ---- tests and benchmarks ------------------------------------------------
# every tests/unit*.c is a C test program linked with the core and the loader
UNIT_SRC = $(wildcard tests/unit*.c)
UNIT_BIN = $(UNIT_SRC:tests/%.c=$(O)tests/%)
# every tests/bench_*.c is a benchmark program (make bench runs tests/bench.sh)
BENCH_SRC = $(wildcard tests/bench_*.c)
BENCH_BIN = $(BENCH_SRC:.c=)
TEST_BIN = $(UNIT_BIN) $(BENCH_BIN)

# (unit_opt includes the opt command, src/cmd_opt.c, itself: its .d says so)
UNIT_OBJ = $(O)src/lua_vehicle.o $(O)src/vocab_lua.o $(O)src/args.o
$(O)tests/unit%: tests/unit%.c $(LIB) $(UNIT_OBJ)
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) -Itests $(ALL_CFLAGS) $(LDFLAGS) -o $@ $< $(UNIT_OBJ) $(LIB) $(LIBS)

tests/bench_%: tests/bench_%.c $(LIB) src/lua_vehicle.o src/vocab_lua.o
	$(CC) $(ALL_CPPFLAGS) -Itests $(ALL_CFLAGS) $(LDFLAGS) -o $@ $< src/lua_vehicle.o src/vocab_lua.o $(LIB) $(LIBS)

ifneq ($(O),)
# an out-of-tree build is redone when its flags change
$(CORE_OBJ) $(FRONT_OBJ) $(UNIT_BIN) $(O)kinestat: $(O)flags
$(O)flags: FORCE
	@mkdir -p $(@D)
	@echo '$(CPPFLAGS) $(CFLAGS) $(SANFLAGS) $(LDFLAGS) $(LDLIBS)' | cmp -s - $@ || \
	  echo '$(CPPFLAGS) $(CFLAGS) $(SANFLAGS) $(LDFLAGS) $(LDLIBS)' > $@
endif
.PHONY: FORCE

-include $(CORE_OBJ:.o=.d) $(FRONT_OBJ:.o=.d) $(UNIT_BIN:=.d) $(BENCH_BIN:=.d)

# make check: the normal build and every test, then the sanitizer pass; the
# builds on every core unless make was given -j
JOBS = $(if $(findstring -j,$(MAKEFLAGS)),,-j$(shell nproc 2>/dev/null || echo 1))
check: deps
	@$(MAKE) --no-print-directory $(JOBS) all $(UNIT_BIN)
	@sh tests/run
	@$(MAKE) --no-print-directory asan

# make asan / make ubsan: the unit, Lua and CLI tests against a build with
# AddressSanitizer (and LeakSanitizer) plus UBSan, or UBSan alone, in
# build/asan/ or build/ubsan/ (tests/sanitize says which tests and how)
# (the runtimes linked statically: GCC's shared libubsan beside libasan
# ignores log_path and writes its reports to stderr, GCC bug 94328)
SAN_asan  = -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined \
            -static-libasan -static-libubsan
SAN_ubsan = -fsanitize=undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
asan ubsan: deps
	@$(MAKE) --no-print-directory $(JOBS) O=build/$@/ SANFLAGS="$(SAN_$@)" build/$@/kinestat $(UNIT_SRC:tests/%.c=build/$@/tests/%)
	@CC="$(CC)" SANFLAGS="$(SAN_$@)" sh tests/sanitize $@

test: all $(UNIT_BIN)
	@sh tests/run

run: deps
	@$(MAKE) --no-print-directory all
	./kinestat vehicles/zhou2020.lua

bench: deps
	@$(MAKE) --no-print-directory all $(BENCH_BIN)
	@sh tests/bench.sh

install: all
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(MANDIR)
	install -m 755 kinestat $(DESTDIR)$(BINDIR)/kinestat
	install -m 644 man/kinestat.1 $(DESTDIR)$(MANDIR)/kinestat.1

uninstall:
	rm -f $(DESTDIR)$(BINDIR)/kinestat $(DESTDIR)$(MANDIR)/kinestat.1

clean:
	rm -f kinestat src/*.o src/*.d $(LIB) src/vocab_lua.c man/kinestat.1 $(TEST_BIN) $(TEST_BIN:=.d)
	rm -rf tests/out build

# ---- charts (issue 6) ------------------------------------------------------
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
tests/bench_plot: tests/bench_plot.c $(PLOT_BENCH_OBJ) $(LIB)
	$(CC) $(ALL_CPPFLAGS) -Itests $(ALL_CFLAGS) $(LDFLAGS) -o $@ $< $(PLOT_BENCH_OBJ) $(LIB) $(LIBS)
