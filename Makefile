# rf: adaptive sampling of reflectance fields (Fuchs et al. 2007) as small tools over a session folder.
#   make          build every tool into bin/
#   make test     install what is missing, build, run the unit tests and the bats suites
#   make bench    benchmarks (time, memory and error side by side); never part of make test
#   make demo     an adaptive session on the virtual rig against a fixed pattern of the same count
#   make report   an HTML page of a session's plots and renders (SESSION=dir; default the demo's)
#   make view     the live relighting viewer for a session, in the browser (SESSION=dir, PORT=8000)
#   make install  binaries, man pages, schemas, pipelines and their data under PREFIX (/usr/local), DESTDIR honoured
#   make clean
SHELL := bash
.SHELLFLAGS := -euo pipefail -c
.DELETE_ON_ERROR:
.SUFFIXES:
.SECONDARY:

# The version: the release, and the commit it was built from (-dirty: with changes not committed), in --version and
# in every manifest's producer record. Only the two objects that print it are rebuilt when it changes.
BASE_VERSION := 0.1.0
GIT_REV := $(shell git -C '$(CURDIR)' rev-parse --short HEAD 2>/dev/null)
VERSION := $(BASE_VERSION)$(if $(GIT_REV),+g$(GIT_REV)$(shell git -C '$(CURDIR)' diff --quiet HEAD -- 2>/dev/null || echo -dirty))
$(shell mkdir -p build && { [ "$$(cat build/version 2>/dev/null)" = '$(VERSION)' ] || echo '$(VERSION)' > build/version; })
NPROC := $(shell nproc 2>/dev/null || echo 2)
# a plain `make` builds on every core; test, demo, report, view and bench build so too, then run one step at a time
ifeq ($(MAKECMDGOALS),)
MAKEFLAGS += -j$(NPROC)
endif
PKGS := OpenEXR eigen3 qhullcpp qhull_r nlohmann_json libjpeg libpng libgphoto2 pugixml libusb-1.0 libtiff-4 libola
CXX ?= g++
# what the code needs (kept when CXXFLAGS is given on the command line), then the user's flags; warnings are errors
# in CI (.ci/run sets WERROR=-Werror), not for a user building with another compiler
WERROR ?=
RF_CXXFLAGS := -std=c++17 -Wall -Wextra $(WERROR) -fopenmp -ffp-contract=off -fno-math-errno -MMD -MP
CXXFLAGS ?= -O2
# make SANITIZE=address,undefined: AddressSanitizer and UndefinedBehaviorSanitizer, every finding fatal
ifneq ($(SANITIZE),)
RF_CXXFLAGS += -fsanitize=$(SANITIZE) -fno-sanitize-recover=all -fno-omit-frame-pointer -g
endif
PKG_CFLAGS = $(patsubst -I%,-isystem %,$(shell pkg-config --cflags $(PKGS)))
CPPFLAGS += -Ilib $(PKG_CFLAGS)
build/lib/cli/tool.o build/lib/core/manifest.o: CPPFLAGS += -DRF_VERSION='"$(VERSION)"'
build/lib/cli/tool.o build/lib/core/manifest.o: build/version
LDLIBS += $(shell pkg-config --libs $(PKGS)) -fopenmp

# The library's rooms, lowest first: a room includes only rooms before it (rooms joined by | are side by side and
# include neither the other: the virtual rig and the real devices). cli (CLI11, the tool frame) is for tools only.
# tests/layers.bats checks every #include against this line.
LAYERS := core image sphere mesh light field hdr refine sim|device calib capture cli
LIB_SRCS := $(filter-out %_test.cpp,$(wildcard lib/*/*.cpp))
TEST_SRCS := $(wildcard lib/*/*_test.cpp)
TOOLS := $(notdir $(wildcard tools/*))
BINS := $(addprefix bin/,$(TOOLS))
LIB := build/librf.a

all: $(BINS)

build/%.o: %.cpp
	@mkdir -p $(@D)
	$(CXX) $(CPPFLAGS) $(RF_CXXFLAGS) $(CXXFLAGS) -c $< -o $@

$(LIB): $(LIB_SRCS:%.cpp=build/%.o)
	@mkdir -p $(@D)
	rm -f $@ && ar rcs $@ $^

bin/%: build/tools/%/main.o $(LIB)
	@mkdir -p $(@D)
	$(CXX) $(RF_CXXFLAGS) $(CXXFLAGS) $^ -o $@ $(LDLIBS)

build/lib/core/core_test.o build/lib/device/fixture_test.o: CPPFLAGS += -DRF_SOURCE_DIR='"$(CURDIR)"'
build/unit-tests: $(TEST_SRCS:%.cpp=build/%.o) $(LIB)
	$(CXX) $(RF_CXXFLAGS) $(CXXFLAGS) $^ -o $@ $(LDLIBS) -lgtest -lgtest_main -pthread

build/make-test-exr: build/tests/tools/make_test_exr.o $(LIB)
	$(CXX) $(RF_CXXFLAGS) $(CXXFLAGS) $^ -o $@ $(LDLIBS)

build/exr-rel: build/tests/tools/exr_rel.o $(LIB)
	$(CXX) $(RF_CXXFLAGS) $(CXXFLAGS) $^ -o $@ $(LDLIBS)

build/png-diff: build/tests/tools/png_diff.o $(LIB)
	$(CXX) $(RF_CXXFLAGS) $(CXXFLAGS) $^ -o $@ $(LDLIBS)

build/bench-geometry: build/tests/bench/bench_geometry.o $(LIB)
	$(CXX) $(RF_CXXFLAGS) $(CXXFLAGS) $^ -o $@ $(LDLIBS)

build/bench-hdr: build/tests/bench/bench_hdr.o $(LIB)
	$(CXX) $(RF_CXXFLAGS) $(CXXFLAGS) $^ -o $@ $(LDLIBS)

build/bench-exr-read: build/tests/bench/bench_exr_read.o
	$(CXX) $(RF_CXXFLAGS) $(CXXFLAGS) $^ -o $@ $(LDLIBS)

build/bench-analysis-store: build/tests/bench/bench_analysis_store.o $(LIB)
	$(CXX) $(RF_CXXFLAGS) $(CXXFLAGS) $^ -o $@ $(LDLIBS)

build/bench-analysis-touch: build/tests/bench/bench_analysis_touch.o $(LIB)
	$(CXX) $(RF_CXXFLAGS) $(CXXFLAGS) $^ -o $@ $(LDLIBS)

deps:
	scripts/install-deps

# test and demo first make sure the machine has what they need, then build in a sub-make.
test: deps
	$(MAKE) --no-print-directory -j$(NPROC) test-build
	$(MAKE) --no-print-directory test-run

test-build: all build/unit-tests build/make-test-exr build/png-diff build/exr-rel
test-run: test-build
	build/unit-tests --gtest_brief=1
	bats --formatter tap tests tools | tee build/bats.tap | grep -v '^ok ' || true
	@tests/bats-summary build/bats.tap

# make lint: the code's layout (.clang-format, Debian's clang-format 14) and cppcheck's warning, performance and
# portability checks over the library and the tools (tests aside: cppcheck does not expand GoogleTest's macros); CI
# runs it before make test. make format applies the layout.
FORMAT_SRCS := $(wildcard lib/*/*.cpp lib/*/*.hpp tools/*/*.cpp tests/*/*.cpp)
lint:
	scripts/install-deps lint
	@clang-format --dry-run --Werror $(FORMAT_SRCS) && echo "lint: $(words $(FORMAT_SRCS)) files follow .clang-format"
	@cppcheck --quiet --enable=warning,performance,portability --std=c++17 --language=c++ --error-exitcode=1 \
	  --inline-suppr -j$(NPROC) -I lib $(LIB_SRCS) $(wildcard tools/*/*.cpp) && echo "lint: cppcheck found nothing"
format:
	clang-format -i $(FORMAT_SRCS)

# make sanitize: the unit tests and every bats suite once more with AddressSanitizer and UndefinedBehaviorSanitizer,
# on a copy of the tree in build/san (its own bin/ and build/, so the normal build stays as it is); without -Werror,
# since GCC 12 warns about its own <regex> under the sanitizers (maybe-uninitialized). umockdev preloads its library
# before ASan's (verify_asan_link_order=0); tests/sanitize/lsan.supp names the leaks of libraries, not ours.
sanitize: deps
	rm -rf build/san && mkdir -p build/san
	tar -c --exclude=./build --exclude=./bin --exclude=./.git --exclude=./demo-session . | tar -x -C build/san
	ASAN_OPTIONS=detect_leaks=1:verify_asan_link_order=0 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitize/lsan.supp \
	  UBSAN_OPTIONS=print_stacktrace=1 \
	  $(MAKE) --no-print-directory -j$$(nproc) -C build/san SANITIZE=address,undefined CXXFLAGS=-O1 WERROR= test-run

# make fuzz [FUZZ_SECONDS=300]: libFuzzer (clang, with AddressSanitizer and UBSan) on the parsers of user files, from
# the small corpus in tests/fuzz/corpus; new inputs it finds go to build/fuzz/corpus, a crash to build/fuzz/crash-*
FUZZ_SECONDS ?= 300
FUZZ_FLAGS := -std=c++17 -O1 -g -fno-sanitize-recover=all -ffp-contract=off
FUZZ_OBJS := $(patsubst %.cpp,build/fuzz/%.o,$(filter-out lib/cli/tool.cpp,$(LIB_SRCS)))
build/fuzz/%.o: %.cpp
	@mkdir -p $(@D)
	clang++ $(FUZZ_FLAGS) -fsanitize=fuzzer-no-link,address,undefined $(CPPFLAGS) -c $< -o $@
build/fuzz/librf.a: $(FUZZ_OBJS)
	rm -f $@ && ar rcs $@ $^
build/fuzz/fuzz-parsers: tests/fuzz/fuzz_parsers.cpp build/fuzz/librf.a
	clang++ $(FUZZ_FLAGS) -fsanitize=fuzzer,address,undefined $(CPPFLAGS) $^ -o $@ $(filter-out -fopenmp,$(LDLIBS))
fuzz: deps
	scripts/install-deps fuzz
	$(MAKE) --no-print-directory build/fuzz/fuzz-parsers
	mkdir -p build/fuzz/corpus
	cd build/fuzz && RF_SCHEMA_DIR=$(CURDIR)/schemas ./fuzz-parsers -max_total_time=$(FUZZ_SECONDS) -timeout=10 \
	  -rss_limit_mb=2048 -print_final_stats=1 corpus $(CURDIR)/tests/fuzz/corpus

bench: deps
	scripts/install-deps bench
	$(MAKE) --no-print-directory bench-run

# every table also into build/bench/results.txt (docs/results.md holds the run quoted there)
RESULTS := build/bench/results.txt
bench-run: all build/bench-geometry build/bench-exr-read build/bench-analysis-store build/bench-analysis-touch build/png-diff build/bench-hdr build/exr-rel
	@mkdir -p build/bench && echo "# make bench, $$(date -u +%FT%TZ), rf $$(cat build/version), $$(nproc) cores" > $(RESULTS)
	build/bench-geometry tests/data/envmaps/studio.exr $(BENCH_MODE) | tee -a $(RESULTS)
	tests/bench/bench-field.sh | tee -a $(RESULTS)
	tests/bench/bench-adaptive.sh | tee -a $(RESULTS)
	tests/bench/bench-viewer.sh | tee -a $(RESULTS)
	tests/bench/bench-hdr.sh | tee -a $(RESULTS)
	tests/bench/bench-rig.sh | tee -a $(RESULTS)
	tests/bench/bench-loo.sh | tee -a $(RESULTS)
	tests/bench/bench-replay.sh | tee -a $(RESULTS)

# the parts alone
bench-geometry: deps
	$(MAKE) --no-print-directory all build/bench-geometry
	build/bench-geometry tests/data/envmaps/studio.exr $(BENCH_MODE)
bench-field: deps
	$(MAKE) --no-print-directory all build/bench-exr-read
	tests/bench/bench-field.sh
bench-adaptive: deps
	$(MAKE) --no-print-directory all
	tests/bench/bench-adaptive.sh
# after bench-adaptive (its references and fixed fields): sessions refined for the light they are relit in
bench-light-aware: deps
	$(MAKE) --no-print-directory all
	tests/bench/bench-light-aware.sh
# bench-adaptive with sessions refined for the very 24 lights it evaluates in (its 3 maps at its 8 turns, LIGHT_AWARE=1
# REFINE_MAPS): environment light with the lights known; the fixed rows are bench-adaptive's own (SPEED=0)
BENCH_ENVMAPS := $(foreach m,city studio sunset,$(CURDIR)/tests/data/envmaps/$(m).exr)
bench-known-lights: deps
	$(MAKE) --no-print-directory all
	SPEED=0 LIGHT_AWARE=1 REFINE_MAPS="$(BENCH_ENVMAPS)" \
	  REFINE_ROTATE_DEG="0 45 90 135 180 225 270 315" tests/bench/bench-adaptive.sh
# after bench-adaptive (its references, fixed fields and sessions): other patterns of the same n beside the charges
bench-patterns: deps
	$(MAKE) --no-print-directory all
	tests/bench/bench-patterns.sh
bench-hdr: deps
	scripts/install-deps bench
	$(MAKE) --no-print-directory all build/bench-hdr build/exr-rel
	tests/bench/bench-hdr.sh
bench-rig: deps
	$(MAKE) --no-print-directory all
	tests/bench/bench-rig.sh
bench-loo: deps
	scripts/install-deps bench
	$(MAKE) --no-print-directory all
	tests/bench/bench-loo.sh
bench-replay: deps
	scripts/install-deps bench
	$(MAKE) --no-print-directory all
	tests/bench/bench-replay.sh
bench-viewer: deps
	scripts/install-deps bench
	$(MAKE) --no-print-directory all build/png-diff
	tests/bench/bench-viewer.sh

# make bench-quick: the same without the 10,000-direction pattern (about 5 minutes on its own)
bench-quick: deps
	$(MAKE) --no-print-directory bench-run BENCH_MODE=quick

# make demo [SESSION=dir] [CAMERA=...]: the demo's session (default demo-session); report and view read it too
SESSION ?= demo-session
demo: deps
	$(MAKE) --no-print-directory -j$(NPROC) all
	$(MAKE) --no-print-directory -f pipelines/demo.mk SESSION=$(SESSION) $(if $(CAMERA),CAMERA=$(CAMERA)) summary

# make report [SESSION=dir]: one HTML page with the plots and renders of a session (default: the demo's)
report: deps
	$(MAKE) --no-print-directory -j$(NPROC) all
	$(MAKE) --no-print-directory -f pipelines/report.mk SESSION=$(SESSION)

# make view [SESSION=dir] [PORT=8000]: the live relighting viewer in the browser, served on 127.0.0.1
view: deps
	$(MAKE) --no-print-directory -j$(NPROC) all
	$(MAKE) --no-print-directory -f pipelines/view.mk SESSION=$(SESSION) $(if $(PORT),PORT=$(PORT))

# man pages: one per tool from its --help and --version (help2man), and rf(7) for the session folder and pipelines
MANS := $(addprefix build/man/,$(addsuffix .1,$(TOOLS)))
build/man/%.1: bin/% build/version
	@mkdir -p $(@D)
	help2man --no-info --no-discard-stderr --version-string='$(VERSION)' --source=rf \
	  --name="$$($< --help | head -1 | sed 's/\.$$//')" -o $@.tmp $< && mv $@.tmp $@
man: $(MANS)

# make install [PREFIX=/usr/local] [DESTDIR=]: the tools in PREFIX/bin; their data in PREFIX/share/rf laid out as in
# the source tree (schemas/, pipelines/, the viewer's page, the default maps and rig in tests/data/), with bin a link
# to PREFIX/bin, so a tool finds its schemas and the pipelines their tools wherever PREFIX is.
PREFIX ?= /usr/local
DATADIR := $(PREFIX)/share/rf
INSTALL_DATA := $(wildcard schemas/*.json) $(filter-out %~,$(wildcard pipelines/* pipelines/plots/*)) \
  $(wildcard tools/view-export/web/*) $(wildcard tests/data/envmaps/*) tests/data/rig.json $(wildcard tests/data/fixtures/*)
install: all man
	install -d '$(DESTDIR)$(PREFIX)/bin' '$(DESTDIR)$(PREFIX)/share/man/man1' '$(DESTDIR)$(PREFIX)/share/man/man7'
	install -m 755 $(BINS) '$(DESTDIR)$(PREFIX)/bin/'
	install -m 644 $(MANS) '$(DESTDIR)$(PREFIX)/share/man/man1/'
	install -m 644 pipelines/rf.7 '$(DESTDIR)$(PREFIX)/share/man/man7/'
	for f in $(filter-out pipelines/plots pipelines/rf.7,$(INSTALL_DATA)); do \
	  install -D -m $$([ -x "$$f" ] && echo 755 || echo 644) "$$f" '$(DESTDIR)$(DATADIR)/'"$$f"; done
	ln -sfn ../../bin '$(DESTDIR)$(DATADIR)/bin'

print-layers:
	@echo '$(LAYERS)'

clean:
	rm -rf bin build

.PHONY: all deps lint format test test-build test-run man install print-layers sanitize fuzz bench bench-run bench-quick bench-geometry bench-field bench-adaptive bench-known-lights bench-light-aware bench-patterns bench-viewer bench-hdr bench-rig bench-loo bench-replay demo report view clean
-include $(shell find build -name '*.d' 2>/dev/null)
