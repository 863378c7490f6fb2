# kinestat - a plain Makefile.  `make check` and `make run` install what is
# missing (scripts/install-deps), build and test or start the workbench.
# Everything it makes goes under build/ (O): the program build/kinestat,
# the objects beside their sources' places (build/src/core/screw.o), the
# libraries, the unit tests and benchmarks (build/tests/), the generated
# vocabulary and man pages; the tree itself only holds sources.
PREFIX  ?= /usr/local
DESTDIR ?=
BINDIR   = $(PREFIX)/bin
MANDIR   = $(PREFIX)/share/man
# the vehicles, scripts and lessons, found by name from any directory (src/cmd/datadir.h)
DATADIR  = $(PREFIX)/share/kinestat

# $(call changed,STAMP,TEXT): FORCE when the file STAMP does not hold TEXT
# (read, never written, while the Makefile is read), else nothing: a
# stamp's rule with it as its prerequisite writes TEXT only when it changed
changed = $(if $(filter-out x$(subst $(space),_,$(strip $(shell cat $1 2>/dev/null))),x$(subst $(space),_,$(strip $2))),FORCE)
space := $(subst ,, )

# O: where everything is built; make asan, make ubsan and make fuzz build
# the same sources under build/asan/, build/ubsan/ and build/fuzz/ with
# SANFLAGS
O       ?= build/
SANFLAGS =

CC      ?= cc
CFLAGS  ?= -O2 -g
# CPPFLAGS, LDFLAGS and LDLIBS are the user's too: honoured on every compile and link
WARN     = -std=c11 -Wall -Wextra -Wshadow -Wmissing-prototypes -Wstrict-prototypes
# the libraries, each asked of pkg-config by itself (one that is missing
# is named, and leaves the others' flags alone); recursive (=), so that
# pkg-config runs after the dependencies are installed
PKGS       = lua5.4 readline ncursesw lapacke nlopt json-c
PKG_CFLAGS = $(foreach p,$(PKGS),$(shell pkg-config --cflags $p 2>/dev/null))
# the layers, each a folder: the core, the command layer, the front ends
# (tests/cli/layers.sh holds them to it)
LAYER_DIRS   = src/core src/cmd src/front
ALL_CPPFLAGS = -D_DEFAULT_SOURCE -D_XOPEN_SOURCE=700 $(LAYER_DIRS:%=-I%) \
               $(filter-out -D_XOPEN_SOURCE=600,$(PKG_CFLAGS)) $(CPPFLAGS)
# Linked at a fixed address (not position-independent), unless PIE=1: a
# position-independent program has its pointers in static data relocated
# at every start, each page of them a page fault, a tenth of a corner 3.0
# run (man/guide/speed.md).  Either way with full RELRO (-z now): every
# library function bound at start and the table of their addresses (the
# GOT) read-only after, so that it cannot be overwritten at its known
# address.  The user's CFLAGS and LDFLAGS come after, and win.
PIE        ?= 0
PIE_CFLAGS  = $(if $(filter 1,$(PIE)),-fPIE,-fno-pie)
PIE_LDFLAGS = $(if $(filter 1,$(PIE)),-pie,-no-pie) -Wl,-z,relro,-z,now
# header dependencies: the compiler writes them (-MMD -MP) beside each object
ALL_CFLAGS = $(WARN) $(PIE_CFLAGS) $(CFLAGS) $(SANFLAGS) -MMD -MP
LINK       = $(CC) $(PIE_CFLAGS) $(CFLAGS) $(SANFLAGS) $(PIE_LDFLAGS) $(LDFLAGS)
# Linked statically, so that a process starts as fast as a C program that
# does nothing (man/guide/speed.md): Lua, readline, ncurses and json-c from
# their .a files, and the reference LAPACK/BLAS (liblapack-dev,
# libblas-dev: their own directories, since the liblapack.a alternative
# may be OpenBLAS's), without the Fortran run-time library: the one routine
# of it that they call is in src/core/linalg.c.  Only the C library and
# libm are loaded at start; NLopt (no .a in Debian) is opened by name when
# an optimisation first runs (src/core/nlopt_loader.c), its name the
# SONAME of the libnlopt.so the compiler finds.
MULTIARCH   = $(shell $(CC) -print-multiarch)
LAPACK_LIBS = /usr/lib/$(MULTIARCH)/liblapacke.a /usr/lib/$(MULTIARCH)/lapack/liblapack.a \
              /usr/lib/$(MULTIARCH)/blas/libblas.a
LIBS       = -Wl,-Bstatic $(foreach p,lua5.4 readline ncursesw json-c,$(shell pkg-config --libs $p 2>/dev/null)) \
             -Wl,-Bdynamic $(LAPACK_LIBS) -static-libgcc -pthread -lm -ldl $(LDLIBS)
NLOPT_SONAME = $(or $(shell objdump -p "$$($(CC) -print-file-name=libnlopt.so)" 2>/dev/null | \
                 sed -n 's/^ *SONAME *//p'),libnlopt.so.0)
$(O)src/core/nlopt_loader.o: ALL_CPPFLAGS += -DKS_NLOPT_SONAME='"$(NLOPT_SONAME)"'
# the unit tests that compare with NLopt run directly link it
TEST_LIBS  = $(LIBS) $(shell pkg-config --libs nlopt 2>/dev/null)

# the numeric core: knows nothing of Lua, curses or readline, never prints
CORE = status names screw linalg suspension suspension_path rocker ulink antiroll compliance vehicle vehicle_springs cornering load_case \
       link_forces \
       roll_stiffness wheel_loads roll_report nlopt_loader clock optimize model_history model_edit quantities \
       geometry anti ride travel steering study assemble parallel plausible synth synth_grad
# the command layer: session, grammar, commands, records, renderers, charts,
# the vehicle-file loader, the Chrono importer, what-if and teaching, the
# installed data; no curses, no readline, calls only the core
CMD = record sbuf file_replace rows_write render_json render_table session grammar vocab commands warnings \
      cmd_model set_words cmd_analysis cmd_loadcase cmd_opt cmd_plot cmd_sweep chart_record ay_sweep sweep_harness range plot \
      lua_sandbox lua_vehicle lua_design chrono_json chrono cmd_import cmd_rollstiff cmd_geometry study_cmd \
      study_rows mc_stats cmd_sens cmd_mc cmd_mc_summary cmd_doe cmd_whatif lua_scan save_patch cmd_teach \
      datadir dash_records cmd_forces plot_screw cmd_synth plot_opt cmd_report report_pdf
# the front ends, on top
FRONT = output lua_api repl tui tui_layout tui_log tui_text main

CORE_OBJ  = $(CORE:%=$(O)src/core/%.o)
CMD_OBJ   = $(CMD:%=$(O)src/cmd/%.o) $(O)src/cmd/vocab_bytecode.o
FRONT_OBJ = $(FRONT:%=$(O)src/front/%.o)
LIB       = $(O)libkinestat.a
CMDLIB    = $(O)libkscmd.a
KS        = $(O)kinestat
MAN_PAGES = $(O)man/kinestat.1 $(O)man/kinestat-vehicle.5 $(O)man/kinestat-lua.7

.PHONY: all check test run bench install uninstall clean deps asan ubsan FORCE

all: $(KS) $(MAN_PAGES)

deps:
	@sh scripts/install-deps

# every library kinestat builds on, by its name when it is missing (a
# missing one would otherwise show as a header the compiler cannot find);
# before any compile (an order-only prerequisite: it rebuilds nothing)
.PHONY: pkgs
pkgs:
	@for p in $(PKGS); do pkg-config --exists $$p || { \
	  echo "$$p is missing: run make deps (scripts/install-deps installs what kinestat needs)" >&2; \
	  missing=1; }; done; [ -z "$$missing" ]

# each library anew: ar would keep the object of a file since removed from
# its list (its symbols beside the new files')
$(LIB): $(CORE_OBJ)
	rm -f $@ && $(AR) rcs $@ $(CORE_OBJ)

$(CMDLIB): $(CMD_OBJ)
	rm -f $@ && $(AR) rcs $@ $(CMD_OBJ)

$(KS): $(FRONT_OBJ) $(CMDLIB) $(LIB)
	$(LINK) -o $@ $(FRONT_OBJ) $(CMDLIB) $(LIB) $(LIBS)

$(O)src/%.o: src/%.c | pkgs
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) $(ALL_CFLAGS) -c -o $@ $<

# the vehicle-file vocabulary, embedded in the binary as Lua bytecode
# (luac5.4, of the package that gives liblua5.4.a): loading it costs a
# tenth of parsing it, at every start.  Without its debug information (-s:
# 8 KB of bytecode, not 12: 4 page faults fewer): a vehicle file's messages
# name the file's own lines, which the file's chunk keeps
LUAC ?= luac5.4
$(O)src/cmd/vocab_bytecode.c: lua/vehicle.lua
	@mkdir -p $(@D)
	$(LUAC) -s -o $(@D)/vocab.luac $<
	@{ echo '/* generated from lua/vehicle.lua by make (luac): do not edit */'; \
	   echo 'const unsigned char ks_vocab_luac[] = {'; \
	   od -An -v -tx1 $(@D)/vocab.luac | sed -e 's/ *\([0-9a-f][0-9a-f]\)/0x\1,/g'; \
	   echo '};'; \
	   echo 'const unsigned long ks_vocab_luac_size = sizeof ks_vocab_luac;'; } > $@
	@rm -f $(@D)/vocab.luac
$(O)src/cmd/vocab_bytecode.o: $(O)src/cmd/vocab_bytecode.c | pkgs
	$(CC) $(ALL_CPPFLAGS) $(ALL_CFLAGS) -c -o $@ $<

# the man page: its COMMANDS section comes from the command table, its
# FILES from DATADIR (made again when that changes: the stamp's rule runs
# when make builds, never while the Makefile is read)
$(O)man/kinestat.1: man/kinestat.1.in $(KS) $(O)datadir.flags
	@mkdir -p $(@D)
	$(KS) --help-roff > $(@D)/commands.roff.tmp
	sed -e '/^@COMMANDS@$$/{r $(@D)/commands.roff.tmp' -e 'd;}' -e 's|@DATADIR@|$(DATADIR)|g' \
	  -e 's|@NLOPT_SONAME@|$(NLOPT_SONAME)|g' man/kinestat.1.in > $@
	rm -f $(@D)/commands.roff.tmp
# the vehicle file's page (5) and the Lua API's (7): the installed data's
# folder in their FILES
MAN_DATADIR = sed -e 's|@DATADIR@|$(DATADIR)|g' $< > $@
$(O)man/%.5: man/%.5.in $(O)datadir.flags
	@mkdir -p $(@D)
	$(MAN_DATADIR)
$(O)man/%.7: man/%.7.in $(O)datadir.flags
	@mkdir -p $(@D)
	$(MAN_DATADIR)
$(O)datadir.flags: $(call changed,$(O)datadir.flags,$(DATADIR))
	@mkdir -p $(@D)
	@echo '$(strip $(DATADIR))' > $@

# ---- tests and benchmarks ------------------------------------------------
# every tests/unit*.c is a C test program linked with the command layer and
# the core (not with the front ends), built as build/tests/unit*
UNIT_SRC = $(wildcard tests/unit*.c)
UNIT_BIN = $(UNIT_SRC:tests/%.c=$(O)tests/%)
# every tests/bench_*.c is a benchmark program (make bench runs tests/bench.sh)
BENCH_SRC = $(wildcard tests/bench_*.c)
BENCH_BIN = $(BENCH_SRC:tests/%.c=$(O)tests/%)
TEST_BIN  = $(UNIT_BIN) $(BENCH_BIN)
.PHONY: tests
tests: $(UNIT_BIN)

# (an object among a test's prerequisites, its variant of a core file, is
# linked before the libraries, and so in place of theirs)
$(O)tests/unit%: tests/unit%.c $(CMDLIB) $(LIB)
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) -Itests $(ALL_CFLAGS) $(PIE_LDFLAGS) $(LDFLAGS) -o $@ $< $(filter %.o,$^) $(CMDLIB) $(LIB) $(TEST_LIBS)

# unit_layout: the core with one corner type more (tests/layout_row.h)
$(O)tests/variants/suspension_row.o: src/core/suspension.c | pkgs
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) -Itests $(ALL_CFLAGS) -DKS_TEST_LAYOUT='"layout_row.h"' -c -o $@ src/core/suspension.c
$(O)tests/unit_layout: $(O)tests/variants/suspension_row.o

# unit_tui_layout: the dashboard's layout engine, which needs no terminal
$(O)tests/unit_tui_layout: $(O)src/front/tui_layout.o

# unit_nlopt_missing: the core and the layer with a loader that looks for
# NLopt under another name, as on a machine without it
$(O)tests/variants/nlopt_missing.o: src/core/nlopt_loader.c | pkgs
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) $(ALL_CFLAGS) -DKS_NLOPT_SONAME='"libnlopt-missing.so.0"' -c -o $@ src/core/nlopt_loader.c
$(O)tests/unit_nlopt_missing: $(O)tests/variants/nlopt_missing.o

$(O)tests/bench_%: tests/bench_%.c $(CMDLIB) $(LIB)
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) -Itests $(ALL_CFLAGS) $(PIE_LDFLAGS) $(LDFLAGS) -o $@ $< $(CMDLIB) $(LIB) $(LIBS)

# a C program that does nothing, started as kinestat is (tests/bench.sh)
$(O)tests/nop: tests/nop.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -o $@ tests/nop.c

# a build is redone when its flags change: the stamp is written anew (when
# make builds, never while the Makefile is read) only when what it holds
# differs from the flags now, so that a build with the same flags, and
# make -n, find everything up to date
FLAGS_NOW = PIE=$(PIE) $(CPPFLAGS) $(CFLAGS) $(SANFLAGS) $(LDFLAGS) $(LDLIBS)
$(CORE_OBJ) $(CMD_OBJ) $(FRONT_OBJ) $(TEST_BIN) $(KS) $(O)tests/variants/suspension_row.o \
  $(O)tests/variants/nlopt_missing.o: $(O)flags
$(O)flags: $(call changed,$(O)flags,$(FLAGS_NOW))
	@mkdir -p $(@D)
	@echo '$(strip $(FLAGS_NOW))' > $@

-include $(CORE_OBJ:.o=.d) $(CMD_OBJ:.o=.d) $(FRONT_OBJ:.o=.d) $(UNIT_BIN:=.d) $(BENCH_BIN:=.d) \
	$(O)tests/variants/suspension_row.d $(O)tests/variants/nlopt_missing.d

# make check: the normal build and every test, then the sanitizer pass; the
# builds on every core unless make was given -j; the fuzz targets build on
# the core the tests leave idle, and run last
JOBS = $(if $(findstring -j,$(MAKEFLAGS)),,-j$(shell nproc 2>/dev/null || echo 1))
check: deps
	@$(MAKE) --no-print-directory $(JOBS) all tests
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

test: all tests
	@sh tests/run

run: deps
	@$(MAKE) --no-print-directory all
	$(KS) vehicles/zhou2020.lua

bench: deps
	@$(MAKE) --no-print-directory all $(BENCH_BIN) $(O)tests/nop
	@sh tests/bench.sh

install: all
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(MANDIR)/man5 $(DESTDIR)$(MANDIR)/man7
	install -m 755 $(KS) $(DESTDIR)$(BINDIR)/kinestat
	install -m 644 $(O)man/kinestat.1 $(DESTDIR)$(MANDIR)/man1/kinestat.1
	install -m 644 $(O)man/kinestat-vehicle.5 $(DESTDIR)$(MANDIR)/man5/kinestat-vehicle.5
	install -m 644 $(O)man/kinestat-lua.7 $(DESTDIR)$(MANDIR)/man7/kinestat-lua.7
	install -d $(DESTDIR)$(DATADIR)/vehicles $(DESTDIR)$(DATADIR)/scripts/lessons
	install -m 644 vehicles/*.lua $(DESTDIR)$(DATADIR)/vehicles
	install -m 644 scripts/*.lua $(DESTDIR)$(DATADIR)/scripts
	install -m 644 scripts/lessons/*.lua $(DESTDIR)$(DATADIR)/scripts/lessons

uninstall:
	rm -f $(DESTDIR)$(BINDIR)/kinestat $(DESTDIR)$(MANDIR)/man1/kinestat.1 \
	  $(DESTDIR)$(MANDIR)/man5/kinestat-vehicle.5 $(DESTDIR)$(MANDIR)/man7/kinestat-lua.7
	rm -rf $(DESTDIR)$(DATADIR)

clean:
	rm -rf build

# ---- fuzzing ---------------------------------------------------------------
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
# the guide's charts, drawn from the live computation by gnuplot
.PHONY: charts
charts: $(KS)
	@mkdir -p man/figures
	$(KS) -v vehicles/zhou2020.lua \
	  -e 'plot gradient 0 7 to man/figures/gradient.png size 800x500' \
	  -e 'plot geometry to man/figures/geometry.png size 1000x750' \
	  -e 'export gradient 0 7 man/figures/gradient.csv' \
	  -e 'export geometry man/figures/geometry.csv' \
	  -e 'plot travel front -80 80 2 to man/figures/travel.png size 800x700' \
	  -e 'export travel front -80 80 2 man/figures/travel.csv' \
	  -e 'plot steer -60 60 2 to man/figures/steer.png size 800x600' \
	  -e 'export steer -60 60 2 man/figures/steer.csv' \
	  -e 'plot pitch -6 4 0.5 model=linkage ay=3 to man/figures/pitch.png size 800x600' \
	  -e 'export pitch -6 4 0.5 model=linkage ay=3 man/figures/pitch.csv' \
	  -e 'plot gg 5 5 0.5 model=linkage to man/figures/gg.png size 800x600' \
	  -e 'export gg 5 5 0.5 model=linkage man/figures/gg.csv' \
	  -e 'plot screw FL to man/figures/screw.png size 900x700' -e 'export screw FL man/figures/screw.csv' > /dev/null
