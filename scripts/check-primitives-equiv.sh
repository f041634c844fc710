#!/usr/bin/env bash
# Proves that the vendor-primitive branches of the RTL (`ifdef SYNTHESIS:
# what Yosys and Vivado build) equal the behavioural models that Verilator
# simulates, using Yosys's own simulation models of DSP48E1 and LUT6:
#   rtl/common/dsp_alu48.sv, add and XOR, InReg 0 and 1: SAT proof over 6 clock cycles from
#     equal (zero) state with free inputs every cycle; both are pipelines of
#     at most 2 registers, so their state is a function of the last 2 inputs
#     and 6 cycles cover every behaviour;
#   rtl/common/xor_full_adder.sv (combinational): SAT proof for all inputs;
#   rtl/common/simd_add.sv, DSP slices in synthesis, one whole-vector
#     addition with the carries cut at the slice tops in simulation: 13
#     fields of 9 bits (the dense costs' packing: 5 fields and 3 unused bits
#     per slice, a partial last slice) and 17 of 3 bits with InReg (16
#     fields, no unused bit), SAT over latency + 2 cycles (slices are
#     independent in both branches; 128 x 9 bits at once did not finish in
#     20 minutes);
#   rtl/common/popcount_array.sv, LUT6 pairs (or DSP XOR) and SIMD DSP
#     stages in synthesis, per-lane word operations in simulation: 3 lanes
#     of 80 and of 24 bits (every field packing case: fields straddle DSP
#     slices), SAT over latency + 2 cycles;
#   rtl/common/popcount_split.sv, the two popcount_array structures side by
#     side with the LUT lanes' delay in synthesis, the two behavioural
#     models in simulation: 3 lanes of 24 bits, one in LUTs, and 2 lanes both in LUTs, SAT
#     over latency + 2 cycles.
# Yosys defines SYNTHESIS by default: -nosynthesis reads the behavioural one.
# Usage: scripts/check-primitives-equiv.sh [--quick | --wide]   (exit 0 = all equivalent)
#   --quick: every proof but the 80-bit popcount_array one (ctest
#   rtl.primitives_equiv, about 2 min of CPU); --wide: that one alone (the
#   support core's census width; ctest rtl.primitives_equiv_80bit, about
#   6 min of CPU, started first so that it overlaps the other tests); no
#   option: all (`make check-primitives`).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cells=${YOSYS_DATDIR:-/usr/share/yosys}/xilinx/cells_sim.v
[[ -f "$cells" ]] || { echo "check-primitives-equiv: $cells not found"; exit 1; }
mode=${1:-all}
case $mode in all|--quick|--wide) ;; *) echo "check-primitives-equiv: unknown option '$mode' (--quick or --wide)"; exit 2 ;; esac

check() {  # module, files, steps, [chparam args], label
  local top=$1 file=$2 steps=$3 params=$4 label=$5
  local log
  log=$(mktemp)
  if yosys -q -l "$log" -p "
      read_verilog -sv -nosynthesis $file;
      hierarchy -check -top $top $params; proc; flatten; opt_clean; rename $top gold;
      design -stash gold_design;
      read_verilog -sv -D SYNTHESIS $file;
      read_verilog -D NO_ICE40_DEFAULT_ASSIGNMENTS $cells;
      hierarchy -check -top $top $params;
      proc; flatten; opt_clean; select -assert-none t:DSP48E1 t:LUT6; rename $top gate;
      design -copy-from gold_design -as gold gold;
      miter -equiv -flatten -make_assert gold gate miter;
      hierarchy -top miter; flatten; opt -fast;
      sat -verify -prove-asserts -set-init-zero -seq $steps -show-inputs miter" >/dev/null 2>&1; then
    echo "check-primitives-equiv: $label: vendor primitive == behavioural model"
    rm -f "$log"
  else
    echo "check-primitives-equiv: $label: NOT equivalent or check failed, log: $log"
    exit 1
  fi
}

c=$root/rtl/common
pa="$c/elas_latency_pkg.sv $c/dsp_alu48.sv $c/simd_add.sv $c/xor_full_adder.sv $c/popcount_array.sv"
if [[ $mode != --quick ]]; then
  check popcount_array "$pa" 8 "-chparam Lanes 3 -chparam Width 80 -chparam UserWidth 1" "popcount_array 3 x 80 bits (8 cycles)"
fi
[[ $mode == --wide ]] && exit 0
check dsp_alu48 "$root/rtl/common/dsp_alu48.sv" 6 "-chparam InReg 0" "dsp_alu48 InReg=0 (6 cycles)"
check dsp_alu48 "$root/rtl/common/dsp_alu48.sv" 6 "-chparam InReg 1" "dsp_alu48 InReg=1 (6 cycles)"
check dsp_alu48 "$root/rtl/common/dsp_alu48.sv" 6 "-chparam InReg 0 -chparam Xor 1" "dsp_alu48 XOR InReg=0 (6 cycles)"
check dsp_alu48 "$root/rtl/common/dsp_alu48.sv" 6 "-chparam InReg 1 -chparam Xor 1" "dsp_alu48 XOR InReg=1 (6 cycles)"
check xor_full_adder "$root/rtl/common/xor_full_adder.sv" 1 "" "xor_full_adder (all 64 inputs)"
sa="$c/dsp_alu48.sv $c/simd_add.sv"
check simd_add "$sa" 3 "-chparam Fields 13 -chparam Width 9 -chparam InReg 0" "simd_add 13 x 9 bits (3 cycles)"
check simd_add "$sa" 4 "-chparam Fields 17 -chparam Width 3 -chparam InReg 1" "simd_add InReg=1 17 x 3 bits (4 cycles)"
check popcount_array "$pa" 6 "-chparam Lanes 3 -chparam Width 24 -chparam UserWidth 1" "popcount_array 3 x 24 bits (6 cycles)"
check popcount_array "$pa" 8 "-chparam Lanes 3 -chparam Width 24 -chparam UserWidth 1 -chparam DspXor 1" "popcount_array DspXor 3 x 24 bits (8 cycles)"
ps="$pa $c/popcount_split.sv"
check popcount_split "$ps" 8 "-chparam Lanes 3 -chparam Width 24 -chparam LutLanes 1" "popcount_split 3 x 24 bits, 1 LUT lane (8 cycles)"
check popcount_split "$ps" 8 "-chparam Lanes 2 -chparam Width 24 -chparam LutLanes 2" "popcount_split 2 x 24 bits, all LUT lanes (8 cycles)"
