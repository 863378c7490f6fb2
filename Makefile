# kinestat - a plain Makefile.  `make check` and `make run` install what is
# missing (scripts/install-deps), build and test or start the workbench.
PREFIX  ?= /usr/local
DESTDIR ?=
BINDIR   = $(PREFIX)/bin
MANDIR   = $(PREFIX)/share/man/man1
# the vehicles, scripts and lessons, found by name from any directory (src/datadir.h)
DATADIR  = $(PREFIX)/share/kinestat

CC      ?= cc
CFLAGS  ?= -O2 -g
# CPPFLAGS, LDFLAGS and LDLIBS are the user's too: honoured on every compile and link
WARN     = -std=c11 -Wall -Wextra -Wshadow -Wmissing-prototypes -Wstrict-prototypes
PKGS     = lua5.4 readline ncursesw lapacke nlopt json-c
# recursive (=) so that pkg-config runs after the dependencies are installed
PKG_CFLAGS = $(shell pkg-config --cflags $(PKGS))
ALL_CPPFLAGS = -D_DEFAULT_SOURCE -D_XOPEN_SOURCE=700 -Isrc $(filter-out -D_XOPEN_SOURCE=600,$(PKG_CFLAGS)) $(CPPFLAGS)
# Linked at a fixed address (not position-independent), unless PIE=1: a
# position-independent program has its pointers in static data relocated
# at every start, each page of them a page fault, a tenth of a corner 3.0
# run (README, Speed).  Either way with full RELRO (-z now): every library
# function bound at start and the table of their addresses (the GOT)
# read-only after, so that it cannot be overwritten at its known address.
# The user's CFLAGS and LDFLAGS come after, and win.
PIE        ?= 0
PIE_CFLAGS  = $(if $(filter 1,$(PIE)),-fPIE,-fno-pie)
PIE_LDFLAGS = $(if $(filter 1,$(PIE)),-pie,-no-pie) -Wl,-z,relro,-z,now
# header dependencies: the compiler writes them (-MMD -MP) beside each object
ALL_CFLAGS = $(WARN) $(PIE_CFLAGS) $(CFLAGS) $(SANFLAGS) -MMD -MP
LINK       = $(CC) $(PIE_CFLAGS) $(CFLAGS) $(SANFLAGS) $(PIE_LDFLAGS) $(LDFLAGS)
# Linked statically, so that a process starts as fast as a C program that
# does nothing (README, Speed): Lua, readline, ncurses and json-c from their
# .a files, and the reference LAPACK/BLAS (liblapack-dev, libblas-dev: their
# own directories, since the liblapack.a alternative may be OpenBLAS's),
# without the Fortran run-time library: the one routine of it that they
# call is in src/linalg.c.  Only the C library and libm are loaded at
# start; NLopt (no .a in Debian) is opened by name when an optimisation
# first runs (src/nlopt_loader.c), its name the SONAME of the libnlopt.so
# the compiler finds.
MULTIARCH   = $(shell $(CC) -print-multiarch)
LAPACK_LIBS = /usr/lib/$(MULTIARCH)/liblapacke.a /usr/lib/$(MULTIARCH)/lapack/liblapack.a \
              /usr/lib/$(MULTIARCH)/blas/libblas.a
LIBS       = -Wl,-Bstatic $(shell pkg-config --libs lua5.4 readline ncursesw json-c) -Wl,-Bdynamic \
             $(LAPACK_LIBS) -static-libgcc -pthread -lm -ldl $(LDLIBS)
NLOPT_SONAME = $(or $(shell objdump -p "$$($(CC) -print-file-name=libnlopt.so)" 2>/dev/null | \
                 sed -n 's/^ *SONAME *//p'),libnlopt.so.0)
$(O)src/nlopt_loader.o: ALL_CPPFLAGS += -DKS_NLOPT_SONAME='"$(NLOPT_SONAME)"'
# the unit tests that compare with NLopt run directly link it
TEST_LIBS  = $(LIBS) $(shell pkg-config --libs nlopt)

# O: where the objects and programs go; empty, here; make asan and make
# ubsan build the same sources under build/asan/ and build/ubsan/ with
# SANFLAGS, leaving the objects here alone
O        =
SANFLAGS =

# the numeric core: knows nothing of Lua, curses or readline, never prints
CORE = status names screw linalg suspension suspension_path antiroll compliance vehicle vehicle_springs cornering \
       roll_stiffness wheel_loads roll_report nlopt_loader optimize model record quantities geometry travel steering \
       study parallel plausible
# the command layer: session, grammar, commands, records, renderers, charts,
# the vehicle-file loader and the Chrono importer; no curses, no readline,
# calls only the core
LAYER = sbuf file_replace render_json render_table session grammar vocab commands cmd_model cmd_analysis cmd_opt \
        cmd_plot cmd_sweep chart range plot lua_vehicle vocab_lua chrono_json chrono
# issue 12: import chrono
LAYER += cmd_import
# issue 11: compliance
LAYER += cmd_rollstiff
# issue 10: geometry, travel, steer
LAYER += cmd_geometry
# issue 13: sens, mc, doe
LAYER += cmd_study
# issue 14: baseline and compare, save keeping comments, teaching, installed data
LAYER += cmd_whatif lua_scan save_patch cmd_teach datadir
# the front ends, on top
FRONT = output lua_api repl tui main

CORE_OBJ  = $(CORE:%=$(O)src/%.o)
LAYER_OBJ = $(LAYER:%=$(O)src/%.o)
FRONT_OBJ = $(FRONT:%=$(O)src/%.o)
LIB       = $(O)src/libkinestat.a
CMDLIB    = $(O)src/libkscmd.a

.PHONY: all check test run bench install uninstall clean deps asan ubsan

all: kinestat man/kinestat.1

deps:
	@sh scripts/install-deps

$(LIB): $(CORE_OBJ)
	$(AR) rcs $@ $(CORE_OBJ)

$(CMDLIB): $(LAYER_OBJ)
	$(AR) rcs $@ $(LAYER_OBJ)

$(O)kinestat: $(FRONT_OBJ) $(CMDLIB) $(LIB)
	$(LINK) -o $@ $(FRONT_OBJ) $(CMDLIB) $(LIB) $(LIBS)

$(O)src/%.o: src/%.c
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) $(ALL_CFLAGS) -c -o $@ $<

# the vehicle-file vocabulary, embedded in the binary as Lua bytecode
# (luac5.4, of the package that gives liblua5.4.a): loading it costs a
# tenth of parsing it, at every start.  Without its debug information (-s:
# 8 KB of bytecode, not 12: 4 page faults fewer): a vehicle file's messages name
# the file's own lines, which the file's chunk keeps
LUAC ?= luac5.4
src/vocab_lua.c: lua/vehicle.lua
	$(LUAC) -s -o src/vocab_lua.luac $<
	@{ echo '/* generated from lua/vehicle.lua by make (luac): do not edit */'; \
	   echo 'const unsigned char ks_vocab_luac[] = {'; \
	   od -An -v -tx1 src/vocab_lua.luac | sed -e 's/ *\([0-9a-f][0-9a-f]\)/0x\1,/g'; \
	   echo '};'; \
	   echo 'const unsigned long ks_vocab_luac_size = sizeof ks_vocab_luac;'; } > $@
	@rm -f src/vocab_lua.luac

# the man page: its COMMANDS section comes from the command table
man/kinestat.1: man/kinestat.1.in kinestat src/datadir.flags
	./kinestat --help-roff > man/commands.roff.tmp
	sed -e '/^@COMMANDS@$$/{r man/commands.roff.tmp' -e 'd;}' -e 's|@DATADIR@|$(DATADIR)|g' \
	  -e 's|@NLOPT_SONAME@|$(NLOPT_SONAME)|g' man/kinestat.1.in > $@
	rm -f man/commands.roff.tmp

# ---- tests and benchmarks ------------------------------------------------
# every tests/unit*.c is a C test program linked with the command layer and
# the core (not with the front ends)
UNIT_SRC = $(wildcard tests/unit*.c)
UNIT_BIN = $(UNIT_SRC:tests/%.c=$(O)tests/%)
# every tests/bench_*.c is a benchmark program (make bench runs tests/bench.sh)
BENCH_SRC = $(wildcard tests/bench_*.c)
BENCH_BIN = $(BENCH_SRC:.c=)
TEST_BIN = $(UNIT_BIN) $(BENCH_BIN)

# (an object among a test's prerequisites, its variant of a core file, is
# linked before the libraries, and so in place of theirs)
$(O)tests/unit%: tests/unit%.c $(CMDLIB) $(LIB)
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) -Itests $(ALL_CFLAGS) $(PIE_LDFLAGS) $(LDFLAGS) -o $@ $< $(filter %.o,$^) $(CMDLIB) $(LIB) $(TEST_LIBS)

# unit_layout: the core with one corner type more (tests/layout_row.h)
$(O)tests/out/suspension_row.o: src/suspension.c
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) $(ALL_CFLAGS) -DKS_TEST_LAYOUT='"../tests/layout_row.h"' -c -o $@ src/suspension.c
$(O)tests/unit_layout: $(O)tests/out/suspension_row.o

# unit_nlopt_missing: the core and the layer with a loader that looks for
# NLopt under another name, as on a machine without it
$(O)tests/out/nlopt_missing.o: src/nlopt_loader.c
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) $(ALL_CFLAGS) -DKS_NLOPT_SONAME='"libnlopt-missing.so.0"' -c -o $@ src/nlopt_loader.c
$(O)tests/unit_nlopt_missing: $(O)tests/out/nlopt_missing.o

tests/bench_%: tests/bench_%.c $(CMDLIB) $(LIB)
	$(CC) $(ALL_CPPFLAGS) -Itests $(ALL_CFLAGS) $(PIE_LDFLAGS) $(LDFLAGS) -o $@ $< $(CMDLIB) $(LIB) $(LIBS)

ifneq ($(O),)
# an out-of-tree build is redone when its flags change
$(CORE_OBJ) $(LAYER_OBJ) $(FRONT_OBJ) $(UNIT_BIN) $(O)kinestat: $(O)flags
$(O)flags: FORCE
	@mkdir -p $(@D)
	@echo 'PIE=$(PIE) $(CPPFLAGS) $(CFLAGS) $(SANFLAGS) $(LDFLAGS) $(LDLIBS)' | cmp -s - $@ || \
	  echo 'PIE=$(PIE) $(CPPFLAGS) $(CFLAGS) $(SANFLAGS) $(LDFLAGS) $(LDLIBS)' > $@
else
# the build in the tree is redone when PIE changes (the stamp is brought up
# to date as the Makefile is read)
PIE_STAMP := $(shell { echo '$(PIE)' | cmp -s - src/pie.flags || echo '$(PIE)' > src/pie.flags; } 2>/dev/null)
$(CORE_OBJ) $(LAYER_OBJ) $(FRONT_OBJ) tests/out/suspension_row.o tests/out/nlopt_missing.o: src/pie.flags
endif
.PHONY: FORCE

-include $(CORE_OBJ:.o=.d) $(LAYER_OBJ:.o=.d) $(FRONT_OBJ:.o=.d) $(UNIT_BIN:=.d) $(BENCH_BIN:=.d) \
	$(O)tests/out/suspension_row.d $(O)tests/out/nlopt_missing.d

# make check: the normal build and every test, then the sanitizer pass; the
# builds on every core unless make was given -j; the fuzz targets (issue
# 15) build on the core the tests leave idle, and run last
JOBS = $(if $(findstring -j,$(MAKEFLAGS)),,-j$(shell nproc 2>/dev/null || echo 1))
check: deps
	@$(MAKE) --no-print-directory $(JOBS) all $(UNIT_BIN)
	@mkdir -p build/fuzz; \
	  { $(MAKE) --no-print-directory JOBS=-j1 fuzz-build > build/fuzz/build.log 2>&1; echo $$? > build/fuzz/build.rc; } & \
	  sh tests/run; rc=$$?; wait; [ $$rc = 0 ]
	@$(MAKE) --no-print-directory asan
	@[ "$$(cat build/fuzz/build.rc)" = 0 ] || { cat build/fuzz/build.log; exit 1; }
	@$(MAKE) --no-print-directory fuzz-check

# make asan / make ubsan: the unit, Lua and CLI tests against a build with
# AddressSanitizer (and LeakSanitizer) plus UBSan, or UBSan alone, in
# build/asan/ or build/ubsan/ (tests/sanitize says which tests and how)
# (the runtimes linked statically: GCC's shared libubsan beside libasan
# ignores log_path and writes its reports to stderr, GCC bug 94328); a
# double converted to an integer that cannot hold it is checked too, which
# GCC's -fsanitize=undefined leaves out
SAN_asan  = -fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer \
            -fno-sanitize-recover=undefined,float-cast-overflow -static-libasan -static-libubsan
SAN_ubsan = -fsanitize=undefined,float-cast-overflow -fno-omit-frame-pointer \
            -fno-sanitize-recover=undefined,float-cast-overflow
asan ubsan: deps
	@$(MAKE) --no-print-directory $(JOBS) O=build/$@/ SANFLAGS="$(SAN_$@)" build/$@/kinestat $(UNIT_SRC:tests/%.c=build/$@/tests/%)
	@CC="$(CC)" SANFLAGS="$(SAN_$@)" sh tests/sanitize $@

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
	install -d $(DESTDIR)$(DATADIR)/vehicles $(DESTDIR)$(DATADIR)/scripts/lessons
	install -m 644 vehicles/*.lua $(DESTDIR)$(DATADIR)/vehicles
	install -m 644 scripts/*.lua $(DESTDIR)$(DATADIR)/scripts
	install -m 644 scripts/lessons/*.lua $(DESTDIR)$(DATADIR)/scripts/lessons

uninstall:
	rm -f $(DESTDIR)$(BINDIR)/kinestat $(DESTDIR)$(MANDIR)/kinestat.1
	rm -rf $(DESTDIR)$(DATADIR)

# the installed data's place is said in the man page (the program finds it
# beside itself, src/datadir.h): the page is made again when PREFIX changes
# (the stamp is brought up to date as the Makefile is read)
DATADIR_STAMP := $(shell { echo '$(DATADIR)' | cmp -s - src/datadir.flags || echo '$(DATADIR)' > src/datadir.flags; })

clean:
	rm -f kinestat src/*.o src/*.d src/datadir.flags src/pie.flags $(LIB) $(CMDLIB) src/vocab_lua.c src/vocab_lua.luac man/kinestat.1 \
	  $(TEST_BIN) $(TEST_BIN:=.d) tests/out/nop
	rm -rf tests/out build

# ---- fuzzing (issue 15) ------------------------------------------------------
# The fuzz targets of tests/fuzz (libFuzzer, so clang): the vehicle loader
# and the command line, built with the core and the command layer in
# build/fuzz/ under AddressSanitizer and UBSan.  make fuzz runs each for
# FUZZ_SECONDS (60) on its corpus, merges what adds coverage into
# tests/fuzz/corpus/TARGET and keeps a crash, leak or hang in
# tests/fuzz/crashes/TARGET; make fuzz-check (part of make check) runs each
# kept crash input once and each target on its corpus and then on a fixed
# number of new inputs from a fixed seed, FUZZ_CHECK_RUNS (empty: each
# target's own count) and FUZZ_SEED, the same inputs on any machine
# (tests/fuzz/run says how)
FUZZ_CC            ?= clang
FUZZ_SECONDS       ?= 60
FUZZ_CHECK_RUNS    ?=
FUZZ_SEED          ?= 1
FUZZ_TARGETS        = vehicle cmdline
SAN_fuzz = -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
.PHONY: fuzz fuzz-check fuzz-build
fuzz-build: deps
	@$(MAKE) --no-print-directory $(JOBS) O=build/fuzz/ CC="$(FUZZ_CC)" SANFLAGS="$(SAN_fuzz)" \
	  $(FUZZ_TARGETS:%=build/fuzz/fuzz_%)
fuzz: fuzz-build
	@FUZZ_SECONDS=$(FUZZ_SECONDS) sh tests/fuzz/run fuzz $(FUZZ_TARGETS)
fuzz-check: fuzz-build
	@FUZZ_RUNS=$(FUZZ_CHECK_RUNS) FUZZ_SEED=$(FUZZ_SEED) sh tests/fuzz/run check $(FUZZ_TARGETS)
# a target links libFuzzer's main (-fsanitize=fuzzer) with the layer and the core
build/fuzz/fuzz_%: tests/fuzz/fuzz_%.c $(CMDLIB) $(LIB)
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) $(ALL_CFLAGS) -fsanitize=fuzzer $(PIE_LDFLAGS) $(LDFLAGS) -o $@ $< $(CMDLIB) $(LIB) $(LIBS)
-include $(FUZZ_TARGETS:%=build/fuzz/fuzz_%.d)

# ---- charts ----------------------------------------------------------------
# the README's charts, drawn from the live computation by gnuplot
.PHONY: charts
charts: kinestat
	@mkdir -p man/figures
	./kinestat -v vehicles/zhou2020.lua \
	  -e 'plot gradient 0 7 to man/figures/gradient.png size 800x500' \
	  -e 'plot geometry to man/figures/geometry.png size 1000x750' \
	  -e 'export gradient 0 7 man/figures/gradient.csv' \
	  -e 'export geometry man/figures/geometry.csv' \
	  -e 'plot travel front -80 80 2 to man/figures/travel.png size 800x700' \
	  -e 'export travel front -80 80 2 man/figures/travel.csv' \
	  -e 'plot steer -60 60 2 to man/figures/steer.png size 800x600' \
	  -e 'export steer -60 60 2 man/figures/steer.csv' > /dev/null
