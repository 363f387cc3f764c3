# The two commands of the README, and a few more. Each installs missing Debian
# packages first (scripts/install-deps is idempotent and quick when all is there),
# configures once, and rebuilds only what changed.
#
#   make demo    run the main job on the simulated world
#   make test    build and pass the tests (ctest; LABEL=fem runs one area)
#   make bench   build and run every benchmark; prints BENCH <name> <value> <unit>
#   make format-check   the C++ lines changed since BASE formatted as .clang-format says
#   make install PREFIX=/opt/femservo   binaries to PREFIX/bin, configs and meshes to PREFIX/share/femservo
PRESET ?= dev
BUILD  := build/$(PRESET)
JOBS   ?= $(shell nproc)
LABEL  ?=
CTEST_ARGS ?=
BASE   ?=
PREFIX ?= /usr/local

.PHONY: all deps configure build test demo bench fuzz-ci format-check install clean

all: build

deps:
	@scripts/install-deps
	@scripts/lcm-loopback

$(BUILD)/build.ninja: | deps
	cmake --preset $(PRESET)

configure: $(BUILD)/build.ninja

build: deps configure
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) $(if $(LABEL),-L $(LABEL)) $(CTEST_ARGS)

install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

demo: build
	scripts/demo $(BUILD)

bench: PRESET := release
bench: deps
	cmake --preset release
	cmake --build build/release -j $(JOBS)
	bench/run_all build/release

# The fuzz targets' fixed-corpus runs (issue 9): clang, ASan + UBSan, a fixed
# seed and run count per target (fuzz/CMakeLists.txt); CI runs this after `make test`.
fuzz-ci: deps
	cmake --preset fuzz
	cmake --build build/fuzz --target femservo_fuzzers -j $(JOBS)
	ctest --test-dir build/fuzz -R '^fuzz\.' --output-on-failure

# Only the lines changed since BASE (default: the merge-base with origin/main,
# else HEAD~1), so untouched code never fails it; CI runs it first.
# `git clang-format BASE` fixes what it reports.
format-check:
	scripts/check-format $(BASE)

clean:
	rm -rf build
