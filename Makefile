# elas-soc top-level entry points. See README.md.
BUILD     ?= build
JOBS      ?= $(shell nproc)
CMAKE_GEN ?= $(shell command -v ninja >/dev/null 2>&1 && echo "-G Ninja")
ALOE      := /usr/share/doc/opencv-doc/examples/data
DEMO_OUT  := out/demo
ELAS      := $(BUILD)/bin/elas-soc

.PHONY: all deps configure build verilate test test-long demo synth-estimate check-primitives lint cross clean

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

# Only the tool: the verilated models are not needed for the demo.
demo: deps configure
	cmake --build $(BUILD) -j $(JOBS) --target elas-soc
	@scripts/demo.sh $(ELAS) $(DEMO_OUT)

synth-estimate:
	@scripts/synth-estimate.sh $(BUILD)/synth

# SAT proofs: vendor-primitive branches (DSP48E1, LUT6) == simulated models
check-primitives:
	@scripts/check-primitives-equiv.sh

lint:
	@scripts/lint.sh

# The OpenCV-free core (reference model, geometry) and its tests for the
# Zynq's Cortex-A9, run under qemu-arm.
cross:
	@scripts/install-deps.sh --cross
	cmake -S . -B build-arm $(CMAKE_GEN) -DCMAKE_TOOLCHAIN_FILE=cmake/toolchain-armhf.cmake -DCMAKE_BUILD_TYPE=Release
	cmake --build build-arm -j $(JOBS)
	cd build-arm && ctest --output-on-failure -j $(JOBS)

clean:
	rm -rf $(BUILD) build-arm out
