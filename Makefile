# Thin wrapper over CMake for the common targets.
BUILD ?= build
PREFIX ?= /usr/local
JOBS ?= 2
CMAKE_FLAGS ?=

.PHONY: all configure build test bench paper install docs output-doc format-check clean deps asan tsan valgrind fuzz fuzz-ci fuzz-build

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
	$(BUILD)/bench/bench_cli $(BUILD)/viscodea examples
	$(BUILD)/bench/bench_stiffness
	$(BUILD)/bench/bench_response examples
	/usr/bin/python3 bench/bench_scipy.py
	bench/bench_sweep.sh $(BUILD) build-mpi
	bench/bench_paper.sh $(BUILD) 5

# The main job: reproduce the seed paper's study.
paper: build
	$(BUILD)/viscodea paper -d viscodea-paper

install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

# docs/output.md from the library's result schema (tools/output_md.c); the
# test docs_output fails while the committed file is not current.
output-doc: configure
	cmake --build $(BUILD) --target output_doc

# The C sources against .clang-format (clang-format 14): the lines it would
# change, per file; fails while any would. Not part of CI yet: the tree is
# reformatted once, when no other branch is open.
format-check:
	./scripts/format-check.sh

# API reference (Doxygen, warnings are errors): $(BUILD)/docs/api/html/index.html
docs: configure
	cmake --build $(BUILD) --target docs

# AddressSanitizer + UndefinedBehaviorSanitizer build and the whole test
# suite on it, the CLI tests included (the binary they spawn is
# instrumented). Every sanitizer report goes to a file in
# build-asan/sanitizer-logs, so that one from a process whose exit status a
# test does not look at still fails the target; exitcode=99 makes the
# others visible as a wrong exit status too.
# The Python tests that load the instrumented libviscodea.so into an
# uninstrumented python3 (the binding, the circular-model cross-check, output independence) run
# with the ASan runtime preloaded and
# without leak detection (the interpreter's own allocations at exit are not
# ours; the C tests cover the library's leaks). `install` builds programs
# against the installed library with plain flags, which cannot load an ASan
# library: it runs in `make test` only.
ASAN_LOGS = $(CURDIR)/build-asan/sanitizer-logs
ASAN_ENV = ASAN_OPTIONS=detect_leaks=1:exitcode=99:strict_string_checks=1:detect_stack_use_after_return=1:log_path=$(ASAN_LOGS)/asan \
  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:exitcode=99:log_path=$(ASAN_LOGS)/ubsan
ASAN_PY_ENV = LD_PRELOAD=$$(gcc -print-file-name=libasan.so) \
  ASAN_OPTIONS=detect_leaks=0:exitcode=99:log_path=$(ASAN_LOGS)/asan-python \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:exitcode=99:log_path=$(ASAN_LOGS)/ubsan-python
asan:
	cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug \
	  -DCMAKE_C_FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all"
	cmake --build build-asan -j$(JOBS)
	rm -rf $(ASAN_LOGS) && mkdir -p $(ASAN_LOGS)
	cd build-asan && $(ASAN_ENV) ctest --output-on-failure -j$(JOBS) -E '^(python_binding|circular_shooting|cli_output_independence|install)$$'
	cd build-asan && $(ASAN_PY_ENV) ctest --output-on-failure -R '^(python_binding|circular_shooting|cli_output_independence)$$'
	@if [ -n "$$(ls -A $(ASAN_LOGS))" ]; then \
	  echo "sanitizer reports:"; cat $(ASAN_LOGS)/*; exit 1; \
	else echo "asan: no sanitizer report"; fi

# valgrind memcheck over the CLI on the examples and every failure class:
# zero errors, zero definite or indirect leaks (scripts/valgrind.sh).
valgrind: build
	./scripts/valgrind.sh $(BUILD)

# libFuzzer harnesses (tests/fuzz/), built with clang + ASan + UBSan in
# build-fuzz. `make fuzz` runs each for FUZZ_SECONDS (default 10 minutes);
# `make fuzz-ci` runs 200000 inputs each with a fixed seed (deterministic,
# about a minute each; at most 120 s). See docs/robustness.md.
FUZZ_SECONDS ?= 600
FUZZ_CC ?= clang
fuzz-build:
	CC=$(FUZZ_CC) cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Debug -DVISCODEA_FUZZ=ON \
	  -DCMAKE_C_FLAGS="-O1 -g -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all"
	cmake --build build-fuzz -j$(JOBS) --target fuzz_targets

fuzz: fuzz-build
	./scripts/fuzz.sh build-fuzz $(FUZZ_SECONDS)

fuzz-ci: fuzz-build
	FUZZ_FLAGS=-seed=1 FUZZ_RUNS=200000 FUZZ_FRESH=1 ./scripts/fuzz.sh build-fuzz 120

# ThreadSanitizer build of the library's reentrancy test and of the fit on
# several threads (pthreads). Not the OpenMP sweep test: libgomp is not
# instrumented, so TSan cannot see its barriers and reports false races.
tsan:
	cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_FLAGS="-fsanitize=thread -fno-omit-frame-pointer"
	cmake --build build-tsan -j$(JOBS) --target test_threads test_fit_jobs
	cd build-tsan && TSAN_OPTIONS=halt_on_error=1 ctest --output-on-failure -R '^(test_threads|test_fit_jobs)$$'

clean:
	rm -rf $(BUILD) build-asan build-tsan build-fuzz
