#!/usr/bin/env bash
# `make lint` (and the ctest rtl.lint): verilator --lint-only -Wall with the
# waivers of rtl/lint_waivers.vlt on every accelerator top through its source
# list (rtl/<core>/elas_<core>.f), on its Verilog-2001 wrapper for Vivado
# (rtl/wrap, the core's list plus the wrapper) and on every reusable block
# of rtl/common at its default parameters.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
waivers=$root/rtl/lint_waivers.vlt
inc=-I$root/rtl/common   # the include directory (elas_assert.svh)
pkgs=$(ls "$root"/rtl/*/*_pkg.sv)
fail=0
run() {  # top, verilator source arguments
  local top=$1; shift
  if verilator --lint-only -Wall "$waivers" "$inc" --top-module "$top" "$@"; then
    echo "lint: $top ok"
  else
    echo "lint: $top FAILED"; fail=1
  fi
}
for f in "$root"/rtl/common/*.sv; do
  m=$(basename "$f" .sv)
  [[ "$m" == *_pkg ]] && continue
  run "$m" -y "$root/rtl/common" $pkgs "$f"
done
for list in "$root"/rtl/*/elas_*.f; do
  top=$(basename "$list" .f)
  run "$top" -F "$list"
  wrap=$root/rtl/wrap/${top}_wrap.v
  [[ -f "$wrap" ]] && run "${top}_wrap" -F "$list" "$wrap"
done
exit $fail
