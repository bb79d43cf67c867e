# Thin wrapper over CMake for the common targets.
BUILD ?= build
PREFIX ?= /usr/local
JOBS ?= 2
CMAKE_FLAGS ?=

.PHONY: all configure build test bench paper install docs clean deps asan

all: build

deps:
	./scripts/install-deps.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo $(CMAKE_FLAGS)

configure: $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j$(JOBS)

# The test command of the README and CI.
test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

bench: build
	$(BUILD)/bench/bench_run
	$(BUILD)/bench/bench_circular
	/usr/bin/python3 bench/bench_scipy.py
	bench/bench_paper.sh $(BUILD) 5

# The main job: reproduce the seed paper's study.
paper: build
	$(BUILD)/viscodea paper -d viscodea-paper

install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

# API reference (Doxygen, warnings are errors): $(BUILD)/docs/api/html/index.html
docs: configure
	cmake --build $(BUILD) --target docs

# AddressSanitizer + UndefinedBehaviorSanitizer build and test run.
asan:
	cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug \
	  -DCMAKE_C_FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all"
	cmake --build build-asan -j$(JOBS)
	cd build-asan && ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 ctest --output-on-failure -j$(JOBS)

clean:
	rm -rf $(BUILD) build-asan
