#!/usr/bin/env bash
# `make lint`: verilator --lint-only -Wall on every accelerator top, on its
# Verilog-2001 wrapper for Vivado (rtl/wrap) and on every reusable block of
# rtl/common at its default parameters.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
pkgs=$(ls "$root"/rtl/*/*_pkg.sv)
fail=0
lint() {  # top, directories searched for modules
  local top=$1; shift
  local dirs=()
  for d in "$@"; do dirs+=(-y "$d"); done
  local file
  file=$(find "$root"/rtl -name "$top.sv" -o -name "$top.v" | head -1)
  if verilator --lint-only -Wall --top-module "$top" "${dirs[@]}" $pkgs "$file"; then
    echo "lint: $top ok"
  else
    echo "lint: $top FAILED"; fail=1
  fi
}
for f in "$root"/rtl/common/*.sv; do
  m=$(basename "$f" .sv)
  [[ "$m" == *_pkg ]] && continue
  lint "$m" "$root/rtl/common"
done
for d in "$root"/rtl/*/; do
  name=$(basename "$d")
  [[ "$name" == common ]] && continue
  [[ -f "$d/elas_$name.sv" ]] && lint "elas_$name" "$root/rtl/common" "$d"
done
for f in "$root"/rtl/wrap/*_wrap.v; do
  [[ -f "$f" ]] || continue
  m=$(basename "$f" .v)
  core=${m%_wrap}
  lint "$m" "$root/rtl/common" "$root/rtl/${core#elas_}"
done
exit $fail
