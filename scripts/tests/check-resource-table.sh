#!/usr/bin/env bash
# The resource-table renderer on made-up estimates with hand-computed rows:
# bold shipped windows, thousands separators, percentages of the XC7Z045,
# BRAM = RAMB36 + RAMB18/2, the one-pair and two-pair sums.
# Usage: check-resource-table.sh WORKDIR
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
w=${1:?usage: check-resource-table.sh WORKDIR}
rm -rf "$w"; mkdir -p "$w"
est() {  # core window lut ff ramb18 ramb36 dsp depth
  mkdir -p "$w/$1_w$2"
  printf '{"top": "elas_%s", "lut": %d, "ff": %d, "ramb18": %d, "ramb36": %d, "dsp": %d, "lut_pct": 0, "ff_pct": 0, "bram_pct": 0, "depth": %d, "lutram": 12, "srl": 34, "yosys_seconds": 56}\n' \
    "$1" "$3" "$4" "$5" "$6" "$7" "$8" > "$w/$1_w$2/elas_$1.json"
}
est support 7 12000 20000 1 10 250 7
est support 9 14164 23456 3 12 299 8
est dense 5 7957 9000 0 20 278 8
tclsh "$root/scripts/hw/render-resource-table.tcl" "$w" "$w/table.md" 128 support:7 support:9 dense:5 >/dev/null
want=(
  '| elas_support | 7x7 | 48 | 12,000 | 5.49 | 20,000 | 10.5 | 250 | 27.8 | 12 | 34 | 7 | 56 |'
  '| **elas_support** | **9x9** | **80** | **14,164** | **6.48** | **23,456** | **13.5** | **299** | **33.2** | **12** | **34** | **8** | **56** |'
  '| **elas_dense** | **5x5** | **24** | **7,957** | **3.64** | **9,000** | **20** | **278** | **30.9** | **12** | **34** | **8** | **56** |'
  'One pair at the shipped windows: 22,121 LUT (10.1 %), 577 DSP (64.1 %); two pairs (the dual build): 44,242 LUT (20.2 %), 1154 DSP (128.2 %), before the DMAs and interconnects.'
)
fails=0
for l in "${want[@]}"; do
  grep -qxF -- "$l" "$w/table.md" || { echo "check-resource-table: FAIL: missing line: $l"; fails=1; }
done
if tclsh "$root/scripts/hw/render-resource-table.tcl" "$w" "$w/t2.md" 128 dense:7 >/dev/null 2>&1; then
  echo "check-resource-table: FAIL: a missing estimate was not an error"; fails=1
fi
[[ $fails -eq 0 ]] && echo "check-resource-table: ok" || { cat "$w/table.md"; exit 1; }
