# The user's entry point. `make figures` and `make test` work from a fresh clone on Debian 12
# (as root): each installs what is missing (`make setup`), configures CMake and builds first.
#
#   make setup      install missing Debian packages (idempotent; apt-get only when needed)
#   make build      configure (Release, -O3, -ffp-contract=off) and build into build/
#   make test       build, then run every GoogleTest suite through ctest
#   make bench      build, then the engine against LAMMPS on the same packings, 1 and 2 threads
#                   (scripts/bench.sh: the host's CPU, the ratios and the goals of issue 42)
#
# The figure DAG of a preset (docs/dag.md); PRESET=quick by default, smoke and paper alike:
#   make -j2 figures  every figure of the paper and the report, running only what is stale
#   make report       results/<preset>/report.md: our numbers beside the paper's
#   make cost         runs per stage, particle-steps, CPU hours at this build's speed, and the
#                     wall clock on CORES cores (CORES=64: the longest chain, the work per core)
#   make explain      why each stale target is stale
#   make audit        audit every figure and the report of the preset back to params and code
#   make audit-all    audit the whole store and event log
#   make gallery      make figures, then copy the figures, their data tables, the report's
#                     tables and the report into GALLERY (figures/gallery for quick, else
#                     figures/gallery-$(PRESET)): what
#                     a session commits. `ctest -R Galleries` checks every committed gallery
#                     renders again from its own tables to the same bytes (docs/figures.md)
#   make gc           remove artifacts no preset's plan references (make gc DRY_RUN=1: list)
#   make first-stages the generate runs of the preset (PRESET=paper: what this machine can do)
#   make submit       the figures as one Slurm batch job of CORES tasks
#                     (scripts/slurm/figures.sbatch; SBATCH_ARGS="--time=..."; README, "On a cluster")
#
# NO_BUILD=1 skips the build before a DAG goal; BUILD_DIR may be absolute (tests/dag runs
# `make -C <project> ... BUILD_DIR=<cmake binary dir> NO_BUILD=1`). PRESET, PARAMS, RESULTS,
# FIGDIR, BUILD_DIR, BIN, STAGE_THREADS, CORES and THROUGHPUT must be plain ([A-Za-z0-9_./-]) for
# the DAG goals.
#
# Every stage command of the DAG goes through $(LAUNCH) and runs with --threads $(STAGE_THREADS);
# `make -jN` runs N stages at once. Inside a Slurm allocation (salloc, sbatch):
#   make -j64 figures PRESET=paper LAUNCH="srun --exclusive -n1 -c1"
# runs each stage as a job step on a CPU of the allocation (README, "On a cluster").

BUILD_DIR     ?= build
BUILD_TYPE    ?= Release
JOBS          ?= $(shell nproc 2>/dev/null || echo 2)
PRESET        ?= quick
PARAMS        ?= params/$(PRESET).yaml
RESULTS       ?= results
FIGDIR        ?= figures/$(PRESET)
GALLERY       ?= $(if $(filter quick,$(PRESET)),figures/gallery,figures/gallery-$(PRESET))
LAUNCH        ?=
STAGE_THREADS ?= 1
CORES         ?= $(JOBS)
THROUGHPUT    ?=
SBATCH_ARGS   ?=
DRY_RUN       ?=
NO_BUILD      ?=
BIN           ?= $(BUILD_DIR)/bin

# NO_BUILD=1: the DAG goals do not build first (the tests run make inside ctest, on a build that
# is done and must not change under them). BUILD_DIR (and BIN) may be absolute:
#   make -C <project> figures BUILD_DIR=<cmake binary dir> NO_BUILD=1 ...
MAYBE_BUILD    = $(if $(NO_BUILD),:,$(MAKE) --no-print-directory quiet-build)

# The values below reach shell commands and make rules, so the DAG goals refuse any that is not
# plain ([A-Za-z0-9_./-]; a preset name without '/'), before anything expands them: a value such
# as PRESET='x; rm -rf results' or '$$(shell ...)' is an error naming the variable, and nothing
# runs. (plan checks the paths again and every value of the params file: dag.mk holds only plain
# paths, keys and numbers.)
fj_name_chars := a b c d e f g h i j k l m n o p q r s t u v w x y z \
                 A B C D E F G H I J K L M N O P Q R S T U V W X Y Z 0 1 2 3 4 5 6 7 8 9 _ . -
fj_strip = $(if $(2),$(call fj_strip,$(subst $(firstword $(2)),,$(1)),$(wordlist 2,$(words $(2)),$(2))),$(1))
# The raw text of a variable the user set (never expanded), or the expansion of a default.
fj_text = $(if $(filter file default,$(origin $(1))),$($(1)),$(value $(1)))
fj_is_plain = $(and $(filter 1,$(words $(2))),$(if $(call fj_strip,$(2),$(1)),,yes))
fj_require = $(if $(call fj_is_plain,$(2),$(call fj_text,$(1))),,$(error $(1)='$(call fj_text,$(1))' \
  is refused: only [$(3)] may reach make rules and shell commands))
DAG_GOALS := figures report audit first-stages gallery
PLAN_GOALS := $(DAG_GOALS) cost explain gc audit-all submit
ifneq ($(filter $(PLAN_GOALS),$(MAKECMDGOALS)),)
$(call fj_require,PRESET,$(fj_name_chars),A-Za-z0-9_.-)
$(foreach v,PARAMS RESULTS FIGDIR GALLERY BUILD_DIR BIN STAGE_THREADS CORES,$(call fj_require,$(v),$(fj_name_chars) /,A-Za-z0-9_./-))
$(if $(call fj_text,THROUGHPUT),$(call fj_require,THROUGHPUT,$(fj_name_chars) +,A-Za-z0-9_.+-))
$(if $(wildcard $(PARAMS)),,$(error PRESET=$(PRESET): there is no params file $(PARAMS); the presets \
  are: $(sort $(basename $(notdir $(wildcard params/*.yaml))))))
endif

DAG           := $(RESULTS)/$(PRESET)/dag.mk
PLAN          := $(BIN)/plan --params $(PARAMS) --preset $(PRESET) --root $(RESULTS) --figures $(FIGDIR)

.PHONY: all setup configure build quiet-build plan-ready test bench figures report cost explain audit \
        audit-all gc first-stages gallery submit clean format FORCE

all: build

# The DAG goals read the rules plan writes; plan runs on every such make (it is cheap and
# rewrites dag.mk and the manifests only when their text changes). cost, explain and gc ask plan
# directly and write nothing: `make explain` still sees a manifest that a params change changed.
ifneq ($(filter $(DAG_GOALS),$(MAKECMDGOALS)),)
include $(DAG)
endif

$(DAG): FORCE
	@+$(MAYBE_BUILD)
	@$(PLAN) --write

plan-ready:
	@+$(MAYBE_BUILD)

setup:
	@bash scripts/setup-debian.sh

$(BUILD_DIR)/CMakeCache.txt: | setup
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE)

configure: $(BUILD_DIR)/CMakeCache.txt

build: setup configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

# The same, printing the compiler's output only when something fails.
quiet-build: setup configure
	@cmake --build $(BUILD_DIR) -j $(JOBS) > $(BUILD_DIR)/last-build.log 2>&1 || \
	  { cat $(BUILD_DIR)/last-build.log; exit 1; }

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

bench: build
	scripts/bench.sh $(BIN)

figures: $(DAG_FIGURES) $(DAG_REPORT)
	@echo "figures of preset $(PRESET) in $(FIGDIR)/, report in $(DAG_REPORT)"

report: $(DAG_REPORT)
	@echo "$(DAG_REPORT)"

cost: plan-ready
	@$(PLAN) --cost --cores $(CORES) $(if $(THROUGHPUT),--throughput $(THROUGHPUT))

explain: plan-ready
	@$(PLAN) --explain

audit:
	@rc=0; for f in $(DAG_FIGURES) $(DAG_REPORT); do \
	  if [ -f "$$f" ]; then $(BIN)/audit "$$f" --root $(RESULTS) >/dev/null 2>&1 && echo "audit ok: $$f" || \
	    { $(BIN)/audit "$$f" --root $(RESULTS); rc=1; }; \
	  else echo "audit: $$f is not rendered (make figures)"; rc=1; fi; done; exit $$rc

audit-all: build
	$(BIN)/audit --all --root $(RESULTS)

# The plans of the other presets of params/ are kept; params/$(PRESET).yaml is not another
# preset but this one, whose plan is PARAMS (a changed copy, say).
gc: plan-ready
	@$(PLAN) --gc $(if $(DRY_RUN),--dry-run) $(addprefix --keep-presets ,$(filter-out $(PARAMS) params/$(PRESET).yaml,$(wildcard params/*.yaml)))

# The gallery is replaced whole, through a temporary beside it: never half old, half new.
gallery: figures
	@rm -rf $(GALLERY).tmp && mkdir -p $(GALLERY).tmp/data
	@for f in $(DAG_FIGURES); do n=$$(basename $$f .png); \
	  cp $$f $(GALLERY).tmp/ && cp -r $(FIGDIR)/data/$$n $(GALLERY).tmp/data/ || exit 1; done
	@cp -r $(FIGDIR)/data/report $(GALLERY).tmp/data/ && cp $(DAG_REPORT) $(GALLERY).tmp/report.md
	@rm -rf $(GALLERY) && mv $(GALLERY).tmp $(GALLERY)
	@echo "gallery of preset $(PRESET) in $(GALLERY)/ (commit it; ctest -R Galleries checks it)"

first-stages: $(filter $(RESULTS)/store/generate/%,$(DAG_ARTIFACTS))

# One batch job of CORES tasks that runs `make figures` inside its allocation, each stage a job
# step (scripts/slurm/figures.sbatch). SBATCH_ARGS are the site's own: --time, --account, ...
submit:
	sbatch --ntasks=$(CORES) --cpus-per-task=$(STAGE_THREADS) $(SBATCH_ARGS) \
	  scripts/slurm/figures.sbatch $(PRESET) PARAMS=$(PARAMS) RESULTS=$(RESULTS) FIGDIR=$(FIGDIR) \
	  BUILD_DIR=$(BUILD_DIR) $(if $(NO_BUILD),NO_BUILD=1)

format:
	clang-format -i $$(git ls-files '*.h' '*.cpp')

clean:
	rm -rf $(BUILD_DIR)
