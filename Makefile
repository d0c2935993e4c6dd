# The two commands: `make run` (main job) and `make test` (every test).
# Both install missing Debian packages first (scripts/install-deps, apt only).
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all deps configure build test run bench clean

all: build

deps:
	scripts/install-deps

configure: deps
	cmake -S . -B $(BUILD_DIR) $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS)

run: build
	$(BUILD_DIR)/bin/scarab run --out out/run
	$(BUILD_DIR)/bin/scarab plot out/run

bench: build
	$(BUILD_DIR)/bin/bench_controller
	$(BUILD_DIR)/bin/bench_trial

clean:
	rm -rf $(BUILD_DIR)
