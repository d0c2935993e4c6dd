# The two commands: `make run` (main job) and `make test` (every test).
# Both install missing Debian packages first (scripts/install-deps, apt only).
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all deps configure build test run paper bench sanitize fuzz clean install-python

all: build

deps:
	scripts/install-deps

configure: deps
	cmake -S . -B $(BUILD_DIR) $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS)

# The Python package scarab into /usr/bin/python3's site directory
# (/usr/local/lib/python3.11/dist-packages on Debian 12); elsewhere with
# CMAKE_FLAGS="-DSCARAB_PYTHON_INSTALL_DIR=$(python3 -m site --user-site)".
install-python: build
	cmake --install $(BUILD_DIR) --component python

run: build
	$(BUILD_DIR)/bin/scarab run --out out/run
	$(BUILD_DIR)/bin/scarab plot out/run

# Every experiment of the paper on fresh seeds, its claims judged, a report:
# out/paper/claims.json and out/paper/report/index.html.
PAPER_TRIALS ?= 20
PAPER_FIRST_SEED ?= 1001
paper: build
	$(BUILD_DIR)/bin/scarab paper --out out/paper --trials $(PAPER_TRIALS) --first-seed $(PAPER_FIRST_SEED)

bench: build
	$(BUILD_DIR)/bin/bench_controller
	$(BUILD_DIR)/bin/bench_trial
	$(BUILD_DIR)/bin/bench_bus

# Every test again, built with AddressSanitizer and UndefinedBehaviorSanitizer.
SANITIZE_DIR ?= build-sanitize
sanitize: deps
	cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSCARAB_SANITIZE=ON
	cmake --build $(SANITIZE_DIR) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir $(SANITIZE_DIR) --output-on-failure -j $(JOBS)

# libFuzzer (clang) on the Protocol 2.0 parser and the bus emulator, from
# the e-Manual's packets in fuzz/corpus, for FUZZ_SECONDS.
FUZZ_DIR ?= build-fuzz
FUZZ_SECONDS ?= 60
fuzz: deps
	cmake -S . -B $(FUZZ_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DSCARAB_FUZZ=ON
	cmake --build $(FUZZ_DIR) -j $(JOBS) --target fuzz_protocol2
	mkdir -p $(FUZZ_DIR)/corpus
	$(FUZZ_DIR)/bin/fuzz_protocol2 -max_total_time=$(FUZZ_SECONDS) $(FUZZ_DIR)/corpus fuzz/corpus

clean:
	rm -rf $(BUILD_DIR) $(SANITIZE_DIR) $(FUZZ_DIR)
