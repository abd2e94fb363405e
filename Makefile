# SPDX-License-Identifier: Apache-2.0
# emocosim: the two commands are `make run` and `make test`; both set up what they need.
#
#   make deps    install the missing Debian packages with apt-get (nothing when all are there)
#   make deps-test  the same for what only make test needs (slurm-wlm, munge)
#   make build   configure and build everything under build/
#   make test    build, then run the whole suite (CTest; ends with its summary line)
#   make run     build, then run the main job on the default scenario
#   make bench   build, then print the benchmark figures (and one processor model's build time)
#   make coverage  RTL and C++ coverage through the RTL, firmware and platform tests, into build/coverage/
#   make synth   synthesize the RTL with Yosys (Cyclone V and generic 6-LUT) into build/synth/resources.md
#   make clean   remove build/

BUILD_DIR ?= build
JOBS      ?= $(shell nproc)
CMAKE_BUILD_TYPE ?= Release

DEBIAN_PACKAGES := build-essential cmake pkg-config verilator libsystemc-dev libhwy-dev \
                   libboost-program-options-dev libgtest-dev libbenchmark-dev gtkwave \
                   libmpfr-dev libgmp-dev zlib1g-dev \
                   clang-14 libclang-rt-14-dev ccache
# format_check (make test) runs clang-format.
DEBIAN_PACKAGES += clang-format
# The tools write and read their JSON with nlohmann/json; the double-precision reference of the
# emotion equations is written with Eigen's arrays (docs/design.md §2, "The golden side").
DEBIAN_PACKAGES += nlohmann-json3-dev libeigen3-dev
# make report and make sweep draw their figures with gnuplot.
DEBIAN_PACKAGES += gnuplot-nox
# make coverage writes its HTML report with lcov's genhtml (and reads gcov's counts with lcov);
# its merge and summary script is Python.
DEBIAN_PACKAGES += lcov python3

# Yosys for make synth and the RTL's synthesis tests (docs/design.md §11): the WebAssembly build of
# the npm package @yowasp/yosys, pinned, installed into $(BUILD_DIR)/tools/yosys (not globally) and
# run by Debian's nodejs; npm installs it (npm comes with some nodejs builds, else from Debian).
DEBIAN_PACKAGES += nodejs
YOSYS_NPM_VERSION := 0.55.944
YOSYS_DIR    := $(BUILD_DIR)/tools/yosys
YOSYS_BUNDLE := $(YOSYS_DIR)/node_modules/@yowasp/yosys/gen/bundle.js

# Only make test needs these: the Slurm launcher's test starts a single-node Slurm of its own.
TEST_DEBIAN_PACKAGES := slurm-wlm munge

SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: all deps deps-test build test run bench waves clean regress

all: build

# $(call apt_install_missing,<step>,<packages>): apt-get only what is not installed yet.
define apt_install_missing
	@missing=""; \
	for p in $(2); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "$(1): installing$$missing"; \
	  $(SUDO) apt-get update -q && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -q --no-install-recommends $$missing; \
	else \
	  echo "$(1): all Debian packages present"; \
	fi
endef

deps:
	$(call apt_install_missing,deps,$(DEBIAN_PACKAGES))
	@command -v npm > /dev/null || { echo "deps: installing npm"; $(SUDO) apt-get update -q && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -q --no-install-recommends npm; }
	@if grep -qs '"version": "$(YOSYS_NPM_VERSION)"' $(YOSYS_DIR)/node_modules/@yowasp/yosys/package.json \
	    && [ -f $(YOSYS_BUNDLE) ]; then \
	  echo "deps: @yowasp/yosys $(YOSYS_NPM_VERSION) present"; \
	else \
	  echo "deps: installing @yowasp/yosys $(YOSYS_NPM_VERSION) into $(YOSYS_DIR)"; \
	  npm install --prefix $(YOSYS_DIR) --save-exact --no-audit --no-fund @yowasp/yosys@$(YOSYS_NPM_VERSION); \
	fi

deps-test: deps
	$(call apt_install_missing,deps-test,$(TEST_DEBIAN_PACKAGES))

$(BUILD_DIR)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(CMAKE_BUILD_TYPE)

build: deps $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j $(JOBS)

# The mutation checks (label mutation), the all-inputs exp check on the SIMD targets other than
# the one dispatched to and the full-size Stratix III / Ethernet cycle (label *-slow-regress) are
# make regress's. Also writes
# $(BUILD_DIR)/junit.xml (CTest's JUnit report, one testcase per test) for CI dashboards.
test: deps-test build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) -LE 'mutation|regress' --output-junit junit.xml

# The default scenario: one attention cycle of complex/relaxed/2.0 (2 M contributions, a 10 ms
# t_e budget) on the paper's Stratix IV over PCIe with 8 replicas.
RUN_ARGS ?= --scenario complex/relaxed/2.0 --platform stratix4-pcie --replicas 8
run: build
	$(BUILD_DIR)/emocosim run $(RUN_ARGS)

# A short default scenario dumped for GTKWave: two small attention cycles on Stratix IV / PCIe with
# two replicas; the views in waves/ group and name the signals (floats shown as reals).
WAVE_FILE ?= waves/emocosim.fst
WAVE_ARGS ?= --trace workload/traces/agent_complex_relaxed_2.0.bin --platform stratix4-pcie --replicas 2
waves: build
	$(BUILD_DIR)/emocosim run $(WAVE_ARGS) --no-progress --wave $(WAVE_FILE)
	@echo "open the dump with its views:"
	@echo "  gtkwave $(WAVE_FILE) waves/processor.gtkw"
	@echo "  gtkwave $(WAVE_FILE) waves/platform.gtkw"
	@if [ "$(VIEW)" = 1 ] && [ -n "$$DISPLAY" ]; then gtkwave $(WAVE_FILE) waves/processor.gtkw & fi

# The randomized suites (every test whose streams take EMOCOSIM_SEED) over SEEDS seeds, in
# parallel: a suite x seed table, build/regress/junit.xml with each testcase's seed, and the
# command that replays each failure.
SEEDS ?= 4
# Then what make test leaves out (ctest -L 'regress|mutation'): the all-inputs exp check on the
# other SIMD targets, the full-size Stratix III / Ethernet cycle, and the mutation checks, each
# failing when a mutant survives its tests.
regress: build
	$(BUILD_DIR)/emoregress --seeds $(SEEDS) --build $(BUILD_DIR) $(REGRESS_ARGS)
	cd $(BUILD_DIR) && ctest --output-on-failure -L 'regress|mutation'

bench: build
	@for b in $(BUILD_DIR)/bench/bench_*; do echo "== $$b"; $$b || exit 1; done
	@echo "== bench/model_build_time.sh"; bench/model_build_time.sh $(BUILD_DIR) 1 8 16

clean:
	rm -rf $(BUILD_DIR)

# Full-size traces of all 27 scenarios (cycle 0 of each, not committed), then the scheduler's
# slot utilization on them for 1..8 replicas (emosched, the host's tool).
TRACE_SEED ?= 1
TRACE_DIR  ?= workload/traces/generated
.PHONY: traces fuzz
traces: build
	@mkdir -p $(TRACE_DIR)
	@for s in $$($(BUILD_DIR)/emotrace scenarios | awk '$$1 ~ /\//{print $$1}'); do \
	  f=$(TRACE_DIR)/$$(echo $$s | tr / _); \
	  $(BUILD_DIR)/emotrace generate --scenario $$s --seed $(TRACE_SEED) --out $$f.bin > $$f.log \
	    || { cat $$f.log; exit 1; }; \
	  tail -1 $$f.log; \
	done
	$(BUILD_DIR)/emosched utilization --trace $(TRACE_DIR)/*.bin --replicas 1..8

# The trace readers' libFuzzer target, built with clang in build-fuzz/ and run for FUZZ_SECONDS
# from the committed corpus (new inputs go to build-fuzz/corpus).
FUZZ_SECONDS ?= 60
fuzz: deps
	cmake -S workload/trace/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo
	cmake --build build-fuzz -j $(JOBS)
	mkdir -p build-fuzz/corpus
	build-fuzz/fuzz_trace_readers -max_total_time=$(FUZZ_SECONDS) build-fuzz/corpus workload/trace/fuzz/corpus

# The paper's platform comparison (27 scenarios x single/dual/quad core, the co-simulated Stratix
# III / Ethernet and Stratix IV / PCIe, this machine's multicore processor) and the replica sweep
# (every device x link preset, R = 1..8, 10, 12, 14, 16, every point a full-size cycle), measured
# here; each prints its run time. QUICK=1 is the short variant: eighth-size
# cycles, fewer points. Outputs in build/report, build/sweep.
# REPORT_ARGS / SWEEP_ARGS pass more options, e.g. SWEEP_ARGS="--launcher slurm --slurm-partition P"
# to run the points as a Slurm job array on a cluster whose nodes share this folder.
REPORT_DIR ?= $(BUILD_DIR)/report
SWEEP_DIR  ?= $(BUILD_DIR)/sweep
QUICK_FLAG  = $(if $(filter 1,$(QUICK)),--quick,)
.PHONY: report sweep
report: build
	$(BUILD_DIR)/emoreport --out $(REPORT_DIR) $(QUICK_FLAG) --command "make report$(if $(QUICK_FLAG), QUICK=1,)" $(REPORT_ARGS)
sweep: build
	$(BUILD_DIR)/emosweep --out $(SWEEP_DIR) $(QUICK_FLAG) --command "make sweep$(if $(QUICK_FLAG), QUICK=1,)" $(SWEEP_ARGS)

# RTL coverage (line, branch, toggle, the cover properties in hdl/) of the Verilated models and gcov
# line coverage of firmware/ and cosim/, through the RTL tests and the firmware, link-stream and
# platform tests, built in a separate build (instrumented) and reported in build/coverage/html;
# prints a summary. COVERAGE_REPLICAS: the processor models it builds.
COVERAGE_REPLICAS ?= 1;2;8
.PHONY: coverage
coverage: deps
	JOBS=$(JOBS) EMO_PROCESSOR_REPLICAS="$(COVERAGE_REPLICAS)" tests/coverage.sh $(BUILD_DIR)/coverage-build $(BUILD_DIR)/coverage

# Synthesis with Yosys (docs/design.md §11): the four units, one operator and the processor at 8
# replicas, each for Cyclone V (synth_intel_alm) and as generic 6-input LUTs; writes the netlists,
# the logs and resources.md (resources beside the paper's Table 6, logic depth per register stage)
# into SYNTH_DIR and prints resources.md. Not part of make test (docs/results.md has its time).
SYNTH_DIR ?= $(BUILD_DIR)/synth
# The operator twice: flattened for its resources, with its hierarchy kept for its depth
# (docs/design.md §11, "Targets and what is counted").
SYNTH_TOPS ?= fp_addsub fp_mul fp_div fp_exp emo_operator emo_operator:hier emo_processor:Replicas=8:hier
.PHONY: synth
synth: deps
	EMO_YOSYS_DIR=$(abspath $(YOSYS_DIR)) synth/synth.sh $(SYNTH_DIR) $(SYNTH_TOPS)
	synth/report.py $(SYNTH_DIR) $(subst :Replicas=,_r,$(subst :hier,_hier,$(SYNTH_TOPS)))
