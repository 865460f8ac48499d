# imbbop: the two Quick start commands (make run, make test) and a few helpers.
# Every target installs what is missing (scripts/setup.sh) and builds in Release first.

BUILD      ?= build
BUILD_ASAN ?= build-asan
BUILD_FUZZ ?= build-fuzz
FUZZ_SECONDS ?= 60
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_ARGS ?=

.PHONY: all setup configure build run test test-sanitize fuzz bench python python-install format clean

all: build

setup:
	@bash scripts/setup.sh

$(BUILD)/CMakeCache.txt: | setup
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_ARGS)

configure: setup $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# the main job: the paper's breakaway study and its Table 1 reproduced (tables, out/report.md,
# out/figure2.png, out/table1.png)
run: build
	./$(BUILD)/imbbop reproduce --out out --table1

# the fuzz targets' smoke run first (skipped without clang), so ctest's summary closes the output
test: build
	@JOBS=$(JOBS) bash fuzz/run.sh --smoke $(BUILD_FUZZ) 3
	ctest --test-dir $(BUILD) -j $(JOBS) --output-on-failure

# the tests under AddressSanitizer and UndefinedBehaviorSanitizer
test-sanitize: setup
	cmake -S . -B $(BUILD_ASAN) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DIMBBOP_SANITIZE=ON $(CMAKE_ARGS)
	cmake --build $(BUILD_ASAN) -j $(JOBS)
	ctest --test-dir $(BUILD_ASAN) -j $(JOBS) --output-on-failure

# the libFuzzer targets (clang; skipped without it), FUZZ_SECONDS seconds each (fuzz/run.sh)
fuzz: setup
	@JOBS=$(JOBS) bash fuzz/run.sh $(BUILD_FUZZ) $(FUZZ_SECONDS)

bench: build
	./$(BUILD)/bench/imbbop_bench

# the Python module, ready in $(BUILD)/python: PYTHONPATH=$(BUILD)/python /usr/bin/python3
python: configure
	cmake --build $(BUILD) -j $(JOBS) --target _imbbop

# the Python package installed for Debian's python3 (pip's --user scheme; README "Python")
python-install: setup
	/usr/bin/python3 -m pip install --no-build-isolation --user --break-system-packages .

format:
	find include src tools tests bench python/src -name '*.h' -o -name '*.cc' | xargs clang-format -i

clean:
	rm -rf $(BUILD) $(BUILD_ASAN) $(BUILD_FUZZ) build-pip python/imbbop.egg-info
