# shatter -- build, run, test, benchmark.
#
#   make                 build every problem, optimised (-O3 -march=native -DNDEBUG)
#   make disruption      the asteroid disruption (case 4; CASES='1 2 3 4' for all four)
#   make sod             build, run and plot a problem (ARGS='key=value ...' passes overrides)
#   make build/sod       build one problem binary only; run it as build/sod key=value ...
#                        (its object, linked with the library: build/libshatter.a)
#   make test            the fast tier: unit, property and short problem tests (TESTS='Sod*': a subset)
#   make check           the whole suite: the fast tier, the long tests, the exercises (what CI runs)
#   make exercises       the lecture notes' exercises, run and checked; the answer sheet lecture-notes/answers.md
#   make debug           the same binaries with assertions and sanitizers, in build-debug/
#   make test-debug      the tests under the sanitizers
#   make movie-NAME      NAME's snapshots as an animated GIF, plots/NAME.gif (disruption, gypsum,
#                        nakamura, rings, cliff, sedov)
#   make gallery         every problem's default plot and the disruption's animation: docs/gallery.md
#   make bench           the validation report docs/validation.md: every check at several
#                        resolutions, work-precision, particle-updates per second (tests/bench.sh)
#   make times           every problem's build and run time, into the README's table
#   make qstar           Q*_RD against R_C1 for the four disruption targets, Q*_D of the basalt (long)
#   make stress          Courant sweep, perturbed lattices, the non-finite guard
#   make mutants         the mutation check: deliberate physics errors the tests must catch
#   make deps            install missing Debian packages (as root), or print the command
#
# Dependencies (Debian packages): libeigen3-dev libgsl-dev gnuplot-nox libgtest-dev g++ make time;
# for make check, bench and gallery also python3 python3-vtk9 (CHECK_PACKAGES)

# Build the binaries in parallel on every core (the tests themselves run one at a time).
MAKEFLAGS += -j$(shell nproc 2>/dev/null || echo 1)

CXX      ?= g++
# -fopenmp-simd: the `#pragma omp simd` loops of the gravity tree vectorise (no OpenMP
# runtime, no threads); -fno-math-errno: sqrt needs no errno, so it vectorises.
STD      := -std=c++20 -fopenmp-simd -fno-math-errno
WARN     := -Wall -Wextra -Wpedantic
INCLUDE  := -Isrc -isystem /usr/include/eigen3
OPT      := -O3 -march=native -DNDEBUG
DEBUG    := -O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer
LIBS     := -lgsl -lgslcblas -lm
TESTLIBS := -lgtest -lpthread
# each object's header dependencies, written by the compiler beside it (build/**/*.d)
DEPFLAGS  = -MMD -MP -MF $@.d

# every problems/NAME.cpp is a problem: `make NAME` builds, runs and plots it
PROBLEMS := $(sort $(basename $(notdir $(wildcard problems/*.cpp))))
TEST_SOURCES := $(wildcard tests/test_*.cpp)
# the engine (one file per dimension: src/run/engine_1d.cpp, ...), the parameters and files,
# compiled once into a library that every problem and the tests link
LIB_SOURCES  := $(wildcard src/*/*.cpp)
LIB       := build/libshatter.a
LIB_DEBUG := build-debug/libshatter.a
PACKAGES := libeigen3-dev libgsl-dev gnuplot-nox libgtest-dev g++ make time
# what `make check`, `make bench` and `make gallery` need besides: Python for the report and
# VTK's Python reader for the test of the ParaView output
CHECK_PACKAGES := python3 python3-vtk9

.PHONY: all deps test check exercises copy-problem gallery times debug test-debug bench stress fuzz mutants qstar clean $(PROBLEMS)
.DELETE_ON_ERROR:

all: $(addprefix build/,$(PROBLEMS))

# --- dependencies -------------------------------------------------------------
# build/.deps-ok: the packages a build needs; build/.check-deps-ok: also those of the checks
build/.deps-ok: PACKAGE_LIST = $(PACKAGES)
build/.check-deps-ok: PACKAGE_LIST = $(PACKAGES) $(CHECK_PACKAGES)
build/.deps-ok build/.check-deps-ok: Makefile
	@missing=""; \
	for p in $(PACKAGE_LIST); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "installing missing packages:$$missing"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing >/dev/null || exit 1; \
	  else \
	    echo "missing Debian packages:$$missing"; \
	    echo "run:  sudo apt-get install$$missing"; exit 1; \
	  fi; \
	fi
	@mkdir -p build && touch $@

deps: build/.check-deps-ok

# --- the precompiled library headers ----------------------------------------------
# src/core/external.hpp lists the headers of Eigen, the standard library and GSL that nearly
# every object includes; they are compiled once per build directory (the same flags as
# the objects) and given to every compile with -include: about 3 s and 90 MB less per
# object. Without it (or with a stale one, -Winvalid-pch says so) the code is the same.
# GCC collects its garbage more often while it writes them (PCH_GC): about half a second more
# each, and the library's stays under 500 MB, so that a first `make sod` needs no more
# (every compiler call's memory: docs/data/build.txt).
PCH_GC    := --param ggc-min-expand=20 --param ggc-min-heapsize=32768
PCH       := build/pch/external.hpp
PCH_DEBUG := build-debug/pch/external.hpp
$(PCH).gch: src/core/external.hpp | build/.deps-ok
	@mkdir -p $(@D)
	cp $< $(PCH)
	$(CXX) $(STD) $(WARN) $(OPT) $(INCLUDE) $(PCH_GC) -x c++-header $(PCH) -o $@

$(PCH_DEBUG).gch: src/core/external.hpp | build/.deps-ok
	@mkdir -p $(@D)
	cp $< $(PCH_DEBUG)
	$(CXX) $(STD) $(WARN) $(DEBUG) $(INCLUDE) $(PCH_GC) -x c++-header $(PCH_DEBUG) -o $@

# The tests' own: src/core/external.hpp and GoogleTest (tests/external.hpp).
TEST_PCH       := build/pch/tests.hpp
TEST_PCH_DEBUG := build-debug/pch/tests.hpp
$(TEST_PCH).gch: src/core/external.hpp tests/external.hpp | build/.deps-ok
	@mkdir -p $(@D)
	cat $^ > $(TEST_PCH)
	$(CXX) $(STD) $(WARN) $(OPT) $(INCLUDE) $(PCH_GC) -x c++-header $(TEST_PCH) -o $@

$(TEST_PCH_DEBUG).gch: src/core/external.hpp tests/external.hpp | build/.deps-ok
	@mkdir -p $(@D)
	cat $^ > $(TEST_PCH_DEBUG)
	$(CXX) $(STD) $(WARN) $(DEBUG) $(INCLUDE) $(PCH_GC) -x c++-header $(TEST_PCH_DEBUG) -o $@

# --- objects: one per source file, in build/obj/ (optimised) or build-debug/obj/ ---------
# build/obj/src/core/io.o from src/core/io.cpp, build/obj/problems/sod.o from problems/sod.cpp, ...
# (The packages are an order-only prerequisite: they must be there before the first
# compile, but an edit of this Makefile does not rebuild every object.)
# A problem's object is told its name, that of its file (src/run/problem_name.hpp), so that a
# copy, problems/lax.cpp, calls itself lax in its messages, result line and output/lax.
build/obj/problems/%.o build-debug/obj/problems/%.o: PROBLEM_FLAGS = -DPROBLEM_NAME='"$(notdir $*)"'
build/obj/%.o: %.cpp $(PCH).gch | build/.deps-ok
	@mkdir -p $(@D)
	$(CXX) $(STD) $(WARN) -Winvalid-pch $(OPT) $(INCLUDE) -include $(PCH) $(PROBLEM_FLAGS) $(DEPFLAGS) -c $< -o $@

build-debug/obj/%.o: %.cpp $(PCH_DEBUG).gch | build/.deps-ok
	@mkdir -p $(@D)
	$(CXX) $(STD) $(WARN) -Winvalid-pch $(DEBUG) $(INCLUDE) -include $(PCH_DEBUG) $(PROBLEM_FLAGS) $(DEPFLAGS) -c $< -o $@

# a file of tests/ (the tests, the search benchmark): with the tests' precompiled headers
# (this rule's stem is the shorter, so make takes it before the one above)
build/obj/tests/%.o: tests/%.cpp $(TEST_PCH).gch | build/.deps-ok
	@mkdir -p $(@D)
	$(CXX) $(STD) $(WARN) -Winvalid-pch $(OPT) $(INCLUDE) -include $(TEST_PCH) $(DEPFLAGS) -c $< -o $@

build-debug/obj/tests/%.o: tests/%.cpp $(TEST_PCH_DEBUG).gch | build/.deps-ok
	@mkdir -p $(@D)
	$(CXX) $(STD) $(WARN) -Winvalid-pch $(DEBUG) $(INCLUDE) -include $(TEST_PCH_DEBUG) $(DEPFLAGS) -c $< -o $@

.PRECIOUS: build/obj/%.o build-debug/obj/%.o build/obj/tests/%.o build-debug/obj/tests/%.o

# --- the library ----------------------------------------------------------------
$(LIB): $(patsubst src/%.cpp,build/obj/src/%.o,$(LIB_SOURCES))
	@rm -f $@
	ar rcs $@ $^

$(LIB_DEBUG): $(patsubst src/%.cpp,build-debug/obj/src/%.o,$(LIB_SOURCES))
	@rm -f $@
	ar rcs $@ $^

# --- problems -----------------------------------------------------------------
# A problem is its own object and the library: its scene is a run-time value, so every
# problem links the same engine (src/run/engine_1d.cpp, engine_2d.cpp, engine_3d.cpp).
build/%: build/obj/problems/%.o $(LIB)
	$(CXX) $(STD) $(OPT) $^ -o $@ $(LIBS)

build-debug/%: build-debug/obj/problems/%.o $(LIB_DEBUG)
	$(CXX) $(STD) $(DEBUG) $^ -o $@ $(LIBS)

# make NAME: run with its defaults (plus ARGS) into output/NAME, then plot plots/NAME.png
# (a problem without a plot script yet just runs). Every plot script is handed its input
# directory and its output file (dir, png), so a copied script writes the copy's plot.
$(filter-out rings cliff disruption,$(PROBLEMS)): %: build/%
	./build/$* out=output/$* $(ARGS)
	@if [ -f plots/$*.gp ]; then gnuplot -e "dir='output/$*'; png='plots/$*.png'" plots/$*.gp && echo "plot: plots/$*.png"; \
	else echo "no plots/$*.gp: output in output/$*"; fi

# make rings: with artificial stress and, for comparison, without
rings: build/rings
	./build/rings out=output/rings $(ARGS)
	./build/rings out=output/rings-no-stress stress_eps=0 $(ARGS)
	gnuplot -e "dir='output/rings'; dir_off='output/rings-no-stress'; png='plots/rings.png'" plots/rings.gp
	@echo "plot: plots/rings.png"

# make cliff: the column collapse at aspect ratios 0.5, 1, 2, 3 (CLIFF_A='...' to change)
CLIFF_A ?= 0.5 1 2 3
cliff: build/cliff
	@mkdir -p output/cliff && : > output/cliff/runout.dat
	@for a in $(CLIFF_A); do \
	  ./build/cliff a=$$a out=output/cliff/a$$a $(ARGS) | tail -1 | tee -a output/cliff/runout.dat || exit 1; \
	done
	gnuplot -e "dir='output/cliff'; cases='$(CLIFF_A)'; png='plots/cliff.png'" plots/cliff.gp
	@echo "plot: plots/cliff.png"

# make disruption: the asteroid disruption, case 4 (CASES='1 2 3 4' for the four targets),
# each into output/disruption/caseN; the result lines gathered in output/disruption/summary.dat
CASES ?= 4
disruption: build/disruption
	@mkdir -p output/disruption && : > output/disruption/summary.dat
	@for c in $(CASES); do \
	  ./build/disruption case=$$c out=output/disruption/case$$c $(ARGS) || exit 1; \
	  cat output/disruption/case$$c/result.txt >> output/disruption/summary.dat; \
	done
	@if [ -f output/disruption/case$(lastword $(CASES))/remnant.dat ]; then \
	  gnuplot -e "dir='output/disruption'; cases='$(CASES)'; png='plots/disruption.png'" plots/disruption.gp && echo "plot: plots/disruption.png"; \
	else echo "no remnant.dat (impact=off): no plot"; fi
	@echo "result lines: output/disruption/summary.dat"

# make movie-NAME: NAME run with its defaults (plus ARGS) and a snapshot at every frame's time
# (movie_run_NAME) into output/NAME-movie, each snapshot drawn as one frame of an animated GIF,
# plots/NAME.gif (plots/movie.gp: the cross-section coloured by density and by damage or speed)
MOVIES := disruption gypsum nakamura rings cliff sedov
MOVIE_DIR ?= plots
MOVIE_RUN ?= output
movie_run_disruption := dt_out=20
movie_view_disruption := scale=1e-3; unit='km'; zoom=3.2
movie_run_gypsum := dt_out=1e-6
movie_view_gypsum := scale=1e3; unit='mm'; zoom=1.4
movie_run_nakamura := dt_out=1e-6
movie_view_nakamura := scale=1e3; unit='mm'; zoom=1.4
movie_run_rings := dt_out=1e-5
movie_view_rings := scale=1e3; unit='mm'; zoom=1.3
movie_run_cliff := a=2 snapshots=40
movie_view_cliff := zoom=2.6
movie_run_sedov := dt_out=0.00125
movie_view_sedov := zoom=1.0
.PHONY: $(addprefix movie-,$(MOVIES))
$(addprefix movie-,$(MOVIES)): movie-%: build/%
	@rm -rf $(MOVIE_RUN)/$*-movie && mkdir -p $(MOVIE_RUN) $(MOVIE_DIR)
	./build/$* out=$(MOVIE_RUN)/$*-movie $(movie_run_$*) $(ARGS)
	gnuplot -e "dir='$(MOVIE_RUN)/$*-movie'; gif='$(MOVIE_DIR)/$*.gif'; title='$*'; $(movie_view_$*)" plots/movie.gp

# --- tests --------------------------------------------------------------------
# one object per test file: `make -j` builds them side by side, an edit rebuilds one
TEST_OBJECTS := $(patsubst tests/%.cpp,build/obj/tests/%.o,$(TEST_SOURCES) tests/main.cpp)
build/tests: $(TEST_OBJECTS) $(LIB)
	$(CXX) $(STD) $(OPT) $^ -o $@ $(LIBS) $(TESTLIBS)

build-debug/tests: $(patsubst build/%,build-debug/%,$(TEST_OBJECTS)) $(LIB_DEBUG)
	$(CXX) $(STD) $(DEBUG) $^ -o $@ $(LIBS) $(TESTLIBS)

# a GoogleTest filter from a list of patterns: $(call filter_list,A* B*) is A*:B*
empty :=
space := $(empty) $(empty)
filter_list = $(subst $(space),:,$(strip $(1)))

# Two tiers. `make test`, the fast tier a student runs after each change: every test but
# the long ones below (its time: docs/validation.md, Performance). `make check`, the whole
# suite (what .ci/run calls): the fast tier and the long tests, the convergence studies,
# the plate, the blast series, the rings, the cliff and the heaps.
# TESTS='Tillotson*' runs a subset (a GoogleTest filter) of either.
# A new test is in the fast tier unless it is named here; one that takes more than about
# ten seconds belongs here.
LONG_TESTS := $(call filter_list,Problems.PlatePeriod* Problems.SedovAtGammaOnePointFour* \
    Problems.SedovShockRadius* Problems.SedovThreeDimensional* Problems.RingsRebound* Problems.SodPlanarTube* \
    Problems.CliffWithInertial* Problems.GypsumSphere* Problems.GranularHeap* Problems.SedovEnergyWithIndividual* \
    Problems.TensionFirstCrack* Problems.SteepHeap* Problems.StrongPlanar* Problems.TinyDisruption* \
    Problems.DisruptionGradedTarget*)
# Both tiers run as two shards side by side (tests/run_tests.sh). The fast tier splits by
# GoogleTest's own sharding, every other test; the whole suite puts the longest tests,
# about half of its time (docs/validation.md: the suite's time), in the first shard and every other
# test, every new one included, in the second.
CHECK_FIRST_SHARD := $(call filter_list,Problems.PlatePeriod* Problems.SedovAtGammaOnePointFour* \
    Problems.SedovThreeDimensional* Problems.TensionFirstCrack*)
test: build/tests all
ifneq ($(TESTS),)
	./build/tests --bin=build --gtest_filter='$(TESTS)'
else
	@bash tests/run_tests.sh build '-$(LONG_TESTS)'
endif

# `make check` also checks that the includes of src/ only run down its layers (tests/layers.sh),
# copies a problem as a student would (tests/copy_problem.sh), makes a small movie
# (tests/movie.sh), reads the ParaView output back with VTK's reader (tests/vtk.sh) and runs the
# lecture notes' exercises (tests/exercises.sh), then the suite, whose summary line comes last.
check: build/tests all | build/.check-deps-ok
ifneq ($(TESTS),)
	./build/tests --bin=build --gtest_filter='$(TESTS)'
else
	@bash tests/layers.sh; layered=$$?; bash tests/copy_problem.sh; copied=$$?; \
	  bash tests/movie.sh; movie=$$?; bash tests/vtk.sh; vtk=$$?; bash tests/exercises.sh; exercised=$$?; \
	  bash tests/run_tests.sh build '$(CHECK_FIRST_SHARD)' '-$(CHECK_FIRST_SHARD)'; tested=$$?; \
	  [ $$layered -eq 0 ] && [ $$copied -eq 0 ] && [ $$movie -eq 0 ] && [ $$vtk -eq 0 ] && \
	  [ $$exercised -eq 0 ] && [ $$tested -eq 0 ]
endif

# the exercises of the lecture notes, run and checked; their answer sheet, lecture-notes/answers.md
# (tests/exercises.sh; NOTES='07 08' for some notes only)
exercises: build/tests all
	bash tests/exercises.sh $(NOTES)
	@if [ -z "$(NOTES)" ]; then cp output/exercises/answers.md lecture-notes/answers.md && \
	  echo "answer sheet: lecture-notes/answers.md"; fi

# a problem copied under a new name, built, run and plotted: every name is the copy's (part of check)
copy-problem: all
	bash tests/copy_problem.sh

# the quick start's and every problem's first build, rebuild after an edit and default run, timed:
# the README's table under "Quick start" (tests/times.sh; about 15 minutes)
times: build/.deps-ok
	bash tests/times.sh

debug: $(addprefix build-debug/,$(PROBLEMS)) build-debug/tests

test-debug: debug
	./build-debug/tests --bin=build-debug

# every problem's default plot and the disruption's animation, in docs/gallery.md (tests/gallery.sh;
# about 10 minutes)
gallery: all | build/.check-deps-ok
	bash tests/gallery.sh

# --- benchmark and stress (minutes; not part of the tests) --------------------
build/bench_search: build/obj/tests/bench_search.o $(LIB)
	$(CXX) $(STD) $(OPT) $^ -o $@ $(LIBS)

# the validation report, docs/validation.md, from every section of the benchmark (about 3 hours;
# `bash tests/bench.sh SECTION ...` runs some, and rewrites the report from the tables in docs/data/)
bench: all build/bench_search | build/.check-deps-ok
	bash tests/bench.sh

# the Q*_RD curves of the four disruption targets and Q*_D of the intact basalt, every projectile resolved
# (tests/qstar.sh; about an hour on two cores, restartable: docs/studies.md has its CPU time)
qstar: build/disruption
	bash tests/qstar.sh

stress: all
	bash tests/stress.sh
	bash tests/fuzz.sh $(FUZZ_CASES)

# the hostile-input fuzz alone (tests/fuzz.sh; FUZZ_CASES='N [SEED]', default 1200 cases, seed 1)
fuzz: all
	bash tests/fuzz.sh $(FUZZ_CASES)

# the mutation check: every deliberate physics error in tests/mutants.sh must fail the tests
# (each starts from this build and rebuilds what includes its file; MUTANTS='name ...' for a subset)
mutants: all build/tests
	LONG_TESTS='$(LONG_TESTS)' bash tests/mutants.sh $(MUTANTS)

clean:
	rm -rf build build-debug output

-include $(shell find build build-debug -name '*.d' 2>/dev/null)
