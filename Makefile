# elas-soc top-level entry points. See README.md.
BUILD     ?= build
JOBS      ?= $(shell nproc)
CMAKE_GEN ?= $(shell command -v ninja >/dev/null 2>&1 && echo "-G Ninja")
ALOE      := /usr/share/doc/opencv-doc/examples/data
DEMO_OUT  := out/demo
ELAS      := $(BUILD)/bin/elas-soc
DATASETS  ?= ../shared/datasets
EVAL_OUT  := out/eval

VIVADO      ?= vivado
VIVADO_OUT  ?= $(BUILD)/vivado
VIVADO_ARGS ?=

.PHONY: all deps configure build verilate test test-long sanitize sanitize-host demo eval synth-estimate check-primitives lint cross clean \
        vivado vivado-ooc hw-files test-hw resource-table

all: build

deps:
	@scripts/install-deps.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) $(CMAKE_GEN) -DCMAKE_BUILD_TYPE=Release

configure: $(BUILD)/CMakeCache.txt

# Host library, tools, benches, tests and the verilated models: one build.
build: configure
	cmake --build $(BUILD) -j $(JOBS)

verilate: build

# Every test but those labelled `long` (minutes each; `make test-long`).
test: deps verilate
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -LE long

test-long: deps verilate
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -L long

# ASan + UBSan (-fno-sanitize-recover: a finding fails its test) in its own
# build directory: the host library, the driver, the CLI, their tests and
# the verilated tests of SAN_VERIF (verif/ subdirectories; the default is
# every test binary, SAN_VERIF=common the rtl/common blocks alone).
# .ci/run runs `make sanitize SAN_VERIF=soc SAN_BUILD=build-sanitize-ci`
# after `make test`: everything but the verilated core tests, with the
# fake-UIO frame tests on small D = 64 cores (README.md, Testing).
# `make sanitize-host` is the quickest check: the host core library, the
# driver and elas_host_tests (no OpenCV tools, no verilated models).
SAN_BUILD ?= build-sanitize
SAN_VERIF ?= common;support;dense;soc
SAN_ENV = ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1
sanitize: deps
	cmake -S . -B $(SAN_BUILD) $(CMAKE_GEN) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DELAS_SANITIZE=ON \
	  -DELAS_VERIF_SUBDIRS="$(SAN_VERIF)"
	cmake --build $(SAN_BUILD) -j $(JOBS)
	cd $(SAN_BUILD) && $(SAN_ENV) \
	  ctest --output-on-failure -j $(JOBS) -LE long -E '^rtl\.'   # rtl.*: yosys/verilator runs, not our code

sanitize-host: deps
	cmake -S . -B build-sanitize-host $(CMAKE_GEN) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DELAS_SANITIZE=ON \
	  -DELAS_BUILD_TOOLS=OFF -DELAS_BUILD_VERIF=OFF
	cmake --build build-sanitize-host --target elas_host_tests -j $(JOBS)
	$(SAN_ENV) build-sanitize-host/bin/elas_host_tests

# Only the tool: the verilated models are not needed for the demo.
demo: deps configure
	cmake --build $(BUILD) -j $(JOBS) --target elas-soc
	@scripts/demo.sh $(ELAS) $(DEMO_OUT)

# Every development pair with the project's defaults: per-pair table, mean,
# CSV and JSON (docs/spec-decisions.md, "Dataset evaluation").
eval: deps configure
	cmake --build $(BUILD) -j $(JOBS) --target elas-soc
	@mkdir -p $(EVAL_OUT)
	$(ELAS) eval-set $(DATASETS) --manifest scripts/dev-pairs.txt \
	  --csv $(EVAL_OUT)/dev-pairs.csv --json $(EVAL_OUT)/dev-pairs.json

synth-estimate:
	@scripts/synth-estimate.sh $(BUILD)/synth

# SAT proofs: vendor-primitive branches (DSP48E1, LUT6) == simulated models
check-primitives:
	@scripts/check-primitives-equiv.sh

lint:
	@scripts/lint.sh

# The Vivado batch flow (docs/hardware.md): OOC synthesis of each core, the
# ZC706 block design, implementation, bitstream and XSA in $(VIVADO_OUT).
# Options go in VIVADO_ARGS, e.g. VIVADO_ARGS="-pairs 2 -num_disp 64".
vivado:
	@command -v $(VIVADO) >/dev/null 2>&1 || { \
	  echo "make vivado: '$(VIVADO)' not found on PATH. Install Vivado, source its settings64.sh" >&2; \
	  echo "  (or set VIVADO=/path/to/bin/vivado). Without Vivado, 'make test-hw' checks the flow" >&2; \
	  echo "  against a stub; docs/hardware.md says what that does not cover." >&2; exit 1; }
	mkdir -p $(VIVADO_OUT)
	cd $(VIVADO_OUT) && $(VIVADO) -mode batch -nojournal -log vivado.log \
	  -source $(CURDIR)/scripts/vivado/build.tcl -tclargs -out $(abspath $(VIVADO_OUT)) $(VIVADO_ARGS)

# Only the out-of-context synthesis of each core (utilisation, timing).
vivado-ooc:
	@$(MAKE) --no-print-directory vivado VIVADO_ARGS="-flow ooc $(VIVADO_ARGS)"

# Regenerates the committed address map, header, device-tree and kernel
# fragments (one pair, default parameters) from scripts/hw/elas_hw.tcl.
hw-files:
	tclsh scripts/hw/gen-hw.tcl --committed

# The checks of the hardware scripts alone (a subset of make test).
test-hw: deps configure
	cmake --build $(BUILD) -j $(JOBS) --target elas_hw_map_tests
	cd $(BUILD) && ctest -L hw --output-on-failure -j $(JOBS)

# Yosys estimates over the census windows into docs/hardware-resources.md
# (ten Yosys runs, serially: about 1.5 hours of one core here; not part of
# make test; RESOURCE_TABLE_ONLY="core window [D lanes]" runs one row).
resource-table:
	@scripts/hw/resource-table.sh $(BUILD)/resource-table

# The OpenCV-free core, the driver, elas-board and their tests for the
# Zynq's Cortex-A9, every test run under qemu-arm (the fake-UIO frame with
# a small synthesis of the cores, D = 64).
cross:
	@scripts/install-deps.sh --cross
	cmake -S . -B build-arm $(CMAKE_GEN) -DCMAKE_TOOLCHAIN_FILE=cmake/toolchain-armhf.cmake -DCMAKE_BUILD_TYPE=Release
	cmake --build build-arm -j $(JOBS)
	cd build-arm && ctest --output-on-failure -j $(JOBS)

clean:
	rm -rf $(BUILD) $(SAN_BUILD) build-sanitize-ci build-sanitize-host build-arm out
