# Thin wrapper over CMake for the common targets.
BUILD ?= build
PREFIX ?= /usr/local
JOBS ?= 2
CMAKE_FLAGS ?=

.PHONY: all configure build test bench paper install docs clean deps asan tsan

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
	$(BUILD)/bench/bench_fit
	/usr/bin/python3 bench/bench_scipy.py
	bench/bench_sweep.sh $(BUILD) build-mpi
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

# ThreadSanitizer build of the library's reentrancy test (pthreads). Not the
# OpenMP sweep test: libgomp is not instrumented, so TSan cannot see its
# barriers and reports false races.
tsan:
	cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_FLAGS="-fsanitize=thread -fno-omit-frame-pointer"
	cmake --build build-tsan -j$(JOBS) --target test_threads
	cd build-tsan && TSAN_OPTIONS=halt_on_error=1 ctest --output-on-failure -R test_threads

clean:
	rm -rf $(BUILD) build-asan build-tsan
