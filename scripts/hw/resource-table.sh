#!/usr/bin/env bash
# `make resource-table`: Yosys estimates of both cores over the census
# windows, in the style of Table I of Rahnama et al. (RA-L 2018): support
# window 7/9/11/13 and dense window 3/5/7 at D = 128 (MaxWidth 2048,
# MaxHeight 2047, the other parameters at their defaults), and the builds
# that fit the XC7Z045 at other NumDisp / elas_dense LutLanes (the dual
# build at D = 128, one pair at D = 256), each through
# scripts/synth-estimate.sh (its wrapper top, synth_xilinx, stat, depth);
# rendered by render-resource-table.tcl.
# Writes <outdir>/<core>_w<W>/<core>.json and the table
# docs/hardware-resources.md. Each support run takes 10-20 minutes and GBs of
# Yosys: it runs serially under nice, and is not part of `make test`.
# Usage: scripts/hw/resource-table.sh [outdir]   (default build/resource-table)
#        RESOURCE_TABLE_ONLY="dense 5 128 96" scripts/hw/resource-table.sh ...
#          (one row, then the table: rows without an estimate in outdir
#          keep their line of the previous table, commit column included)
#        scripts/hw/resource-table.sh --table-only [outdir]   (re-render only)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
table_only=0
if [[ "${1:-}" == --table-only ]]; then table_only=1; shift; fi
out=${1:-$root/build/resource-table}
mkdir -p "$out"
D=128
# core window [D lanes]: the window sweep at D, then the builds at another
# NumDisp or elas_dense LutLanes (the dual build, one pair at D = 256)
configs=("support 7" "support 9" "support 11" "support 13" "dense 3" "dense 5" "dense 7"
         "dense 5 128 96" "support 9 256 0" "dense 5 256 192")
only=${RESOURCE_TABLE_ONLY:-}   # e.g. "dense 5 128 96": run just that row

if [[ $table_only -eq 0 ]]; then
  for c in "${configs[@]}"; do
    [[ -n "$only" && "$c" != "$only" ]] && continue
    read -r core w d lanes <<<"$c"
    param=$([[ $core == support ]] && echo SupportWindow || echo DenseWindow)
    sub=${core}_w$w set="-set $param $w -set NumDisp ${d:-$D}"
    if [[ -n "${d:-}" ]]; then
      sub=${core}_w${w}_d${d}_l$lanes
      [[ $core == dense ]] && set="$set -set LutLanes $lanes"
    fi
    SYNTH_CHPARAM="$set" nice -n 19 "$root/scripts/synth-estimate.sh" "$out/$sub" "elas_$core"
  done
fi

args=()
for c in "${configs[@]}"; do args+=("$(tr ' ' : <<<"$c")"); done
tclsh "$root/scripts/hw/render-resource-table.tcl" "$out" "$root/docs/hardware-resources.md" "$D" "${args[@]}"
