#!/usr/bin/env bash
# ctest rtl.param_checks: the elaboration-time parameter checks of the tops
# (generate-scope $error) stop both tools. Each bad parameter goes through
# verilator --lint-only (the -G override of the core) and through Yosys
# (read_verilog -sv -D SYNTHESIS, the synthesis path, then hierarchy -check
# with -chparam on the Vivado wrapper, as scripts/synth-estimate.sh builds
# it); each must fail and name the rule. The defaults must pass both.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
waivers=$root/rtl/lint_waivers.vlt
fail=0

# top  parameter  bad value  message fragment
CASES=(
  "elas_support SupportWindow 4    SupportWindow must be odd"
  "elas_support SupportWindow 15   SupportWindow must be odd"
  "elas_support MaxWidth      1000 MaxWidth must be a power of two"
  "elas_support MaxWidth      8192 MaxWidth must be a power of two"
  "elas_support NumDisp       8    NumDisp must be 16..256"
  "elas_support NumDisp       272  NumDisp must be 16..256"
  "elas_support InconWin      0    InconWin must be"
  "elas_dense   DenseWindow   11   DenseWindow must be odd"
  "elas_dense   DenseWindow   4    DenseWindow must be odd"
  "elas_dense   MaxWidth      3000 MaxWidth must be a power of two"
  "elas_dense   NumDisp       272  NumDisp must be 16..256"
  "elas_dense   MaxPlaneRadius 8   MaxPlaneRadius must be 0..7"
  "elas_dense   LutLanes      129  LutLanes must be 0..NumDisp"
)

verilator_run() {  # top, [param value]
  local top=$1 list=$root/rtl/${1#elas_}/$1.f
  verilator --lint-only -Wall "$waivers" -I"$root/rtl/common" -F "$list" --top-module "$top" ${2:+-G$2=$3} 2>&1
}
yosys_run() {  # top, [param value]
  local top=$1 srcs
  srcs=$("$root/scripts/rtl-sources.sh" "$root/rtl/${1#elas_}/$1.f")
  yosys -q -p "read_verilog -lib +/xilinx/cells_sim.v;
    read_verilog -defer -sv -D SYNTHESIS -I $root/rtl/common $(echo $srcs) $root/rtl/wrap/${top}_wrap.v;
    hierarchy -check -top ${top}_wrap ${2:+-chparam $2 $3}" 2>&1
}
expect_fail() {  # tool, top, param, value, message
  local tool=$1 top=$2 param=$3 value=$4 msg=$5 out
  if out=$("${tool}_run" "$top" "$param" "$value"); then
    echo "param checks: $tool accepted $top $param=$value"; fail=1
  elif ! grep -qF "$top: $msg" <<<"$out"; then
    echo "param checks: $tool rejected $top $param=$value without the message '$msg':"
    echo "$out" | grep -i error | head -3; fail=1
  else
    echo "param checks: $tool stops $top $param=$value ($msg)"
  fi
}
for top in elas_support elas_dense; do
  for tool in verilator yosys; do
    if out=$("${tool}_run" "$top"); then
      echo "param checks: $tool elaborates $top at its defaults"
    else
      echo "param checks: $tool rejects $top at its defaults:"; echo "$out" | grep -i error | head -3; fail=1
    fi
  done
done
for c in "${CASES[@]}"; do
  read -r top param value msg <<<"$c"
  expect_fail verilator "$top" "$param" "$value" "$msg"
  expect_fail yosys "$top" "$param" "$value" "$msg"
done
exit $fail
