# The user's entry point. `make figures` and `make test` work from a fresh clone on Debian 12
# (as root): each installs what is missing (`make setup`), configures CMake and builds first.
#
#   make setup     install missing Debian packages (idempotent; apt-get only when needed)
#   make build     configure (Release, -O3, -ffp-contract=off) and build into build/
#   make test      build, then run every GoogleTest suite through ctest
#   make bench     build, then run the engine benchmark (1 and 2 threads in one run)
#   make figures   every figure of the paper (PRESET=quick by default; see README)
#   make audit     check the whole store and event log under results/ (docs/store.md)

BUILD_DIR  ?= build
BUILD_TYPE ?= Release
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
PRESET     ?= quick

.PHONY: all setup configure build test bench figures audit clean format

all: build

setup:
	@bash scripts/setup-debian.sh

$(BUILD_DIR)/CMakeCache.txt: | setup
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE)

configure: $(BUILD_DIR)/CMakeCache.txt

build: setup configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

bench: build
	$(BUILD_DIR)/bin/bench_engine --threads 2 --scaling --repeat 5

figures: build
	@echo "make figures: the figure DAG (issue 5) is not built yet; PRESET=$(PRESET) has nothing to run." >&2
	@exit 1

audit: build
	$(BUILD_DIR)/bin/audit --all --root results

format:
	clang-format -i $$(git ls-files '*.h' '*.cpp')

clean:
	rm -rf $(BUILD_DIR)
