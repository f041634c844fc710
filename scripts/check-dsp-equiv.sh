#!/usr/bin/env bash
# Proves that rtl/common/dsp_add48.sv's DSP48E1 instance (the SYNTHESIS
# branch, with Yosys's own simulation model of DSP48E1) and its behavioural
# model (what Verilator simulates) are cycle-equivalent, for InReg 0 and 1:
# a SAT proof over 6 clock cycles from equal (zero) state with free inputs
# every cycle (Yosys defines SYNTHESIS by default: -nosynthesis reads the
# behavioural model). Both are pipelines of at most 2 registers, so their state is
# a function of the last 2 inputs and 6 cycles cover every behaviour.
# Usage: scripts/check-dsp-equiv.sh   (exit 0 = equivalent)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cells=${YOSYS_DATDIR:-/usr/share/yosys}/xilinx/cells_sim.v
[[ -f "$cells" ]] || { echo "check-dsp-equiv: $cells not found"; exit 1; }
for inreg in 0 1; do
  log=$(mktemp)
  if yosys -q -l "$log" -p "
      read_verilog -sv -nosynthesis $root/rtl/common/dsp_add48.sv;
      hierarchy -check -top dsp_add48 -chparam InReg $inreg; proc; opt_clean; rename dsp_add48 gold;
      design -stash gold_design;
      read_verilog -sv -D SYNTHESIS $root/rtl/common/dsp_add48.sv;
      read_verilog -D NO_ICE40_DEFAULT_ASSIGNMENTS $cells;
      hierarchy -check -top dsp_add48 -chparam InReg $inreg;
      proc; flatten; opt_clean; select -assert-none t:DSP48E1; rename dsp_add48 gate;
      design -copy-from gold_design -as gold gold;
      miter -equiv -flatten -make_assert gold gate miter;
      hierarchy -top miter; flatten; opt -fast;
      sat -verify -prove-asserts -set-init-zero -seq 6 -show-inputs miter" >/dev/null 2>&1; then
    echo "check-dsp-equiv: InReg=$inreg: DSP48E1 instance == behavioural model (6 cycles)"
    rm -f "$log"
  else
    echo "check-dsp-equiv: InReg=$inreg: NOT equivalent or check failed, log: $log"; exit 1
  fi
done
