#!/usr/bin/env bash
# The resource-table renderer on made-up estimates with hand-computed rows:
# bold shipped windows, thousands separators, percentages of the XC7Z045,
# BRAM = RAMB36 + RAMB18/2, the one-pair and two-pair sums, the rows of the
# builds at other D / LutLanes and which builds fit (<= 900 DSP; the dual
# build also <= 25 % LUT), the commit column, and a row re-measured alone:
# the other rows are kept from the previous table as they were and still
# count in the sums.
# Usage: check-resource-table.sh WORKDIR
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
w=${1:?usage: check-resource-table.sh WORKDIR}
rm -rf "$w"; mkdir -p "$w"
est() {  # core dir-suffix lut ff ramb18 ramb36 dsp depth
  mkdir -p "$w/$1_w$2"
  printf '{"top": "elas_%s", "lut": %d, "ff": %d, "ramb18": %d, "ramb36": %d, "dsp": %d, "lut_pct": 6.48, "ff_pct": 5.4, "bram_pct": 2.2e0, "depth": %d, "lutram": 12, "srl": 34, "yosys_seconds": 56, "commit": "abc1234"}\n' \
    "$1" "$3" "$4" "$5" "$6" "$7" "$8" > "$w/$1_w$2/elas_$1.json"
}
est support 7 12000 20000 1 10 250 7
est support 9 14164 23456 3 12 299 8
est dense 5 7957 9000 0 20 278 8
est dense 5_d128_l96 9500 9100 0 20 140 8
est support 9_d256_l0 30000 40000 4 12 597 9
est dense 5_d256_l192 12000 15000 0 24 300 8
tclsh "$root/scripts/hw/render-resource-table.tcl" "$w" "$w/table.md" 128 support:7 support:9 dense:5 \
  dense:5:128:96 support:9:256:0 dense:5:256:192 >/dev/null
want=(
  '| elas_support | 7x7 | 48 | 12,000 | 5.49 | 20,000 | 10.5 | 250 | 27.8 | 12 | 34 | 7 | 56 | abc1234 |'
  '| **elas_support** | **9x9** | **80** | **14,164** | **6.48** | **23,456** | **13.5** | **299** | **33.2** | **12** | **34** | **8** | **56** | **abc1234** |'
  '| **elas_dense** | **5x5** | **24** | **7,957** | **3.64** | **9,000** | **20** | **278** | **30.9** | **12** | **34** | **8** | **56** | **abc1234** |'
  'One pair at the shipped windows: 22,121 LUT (10.1 %), 577 DSP (64.1 %); two such pairs: 44,242 LUT (20.2 %), 1154 DSP (128.2 %), before the DMAs and interconnects.'
  '| elas_dense | 5x5 | 128 | 96 | 9,500 | 4.35 | 9,100 | 20 | 140 | 15.6 | 8 | 56 | abc1234 |'
  '| elas_support | 9x9 | 256 | 0 | 30,000 | 13.72 | 40,000 | 14 | 597 | 66.3 | 9 | 56 | abc1234 |'
  '| one pair, D = 128, LutLanes 0 (the defaults) | 22,121 | 10.1 | 577 | 64.1 | yes |'
  '| two pairs (the dual build), D = 128, LutLanes 96 | 47,328 | 21.7 | 878 | 97.6 | yes |'
  '| one pair, D = 256, LutLanes 192 | 42,000 | 19.2 | 897 | 99.7 | yes |'
)
fails=0
for l in "${want[@]}"; do
  grep -qxF -- "$l" "$w/table.md" || { echo "check-resource-table: FAIL: missing line: $l"; fails=1; }
done
if tclsh "$root/scripts/hw/render-resource-table.tcl" "$w" "$w/t2.md" 128 dense:7 >/dev/null 2>&1; then
  echo "check-resource-table: FAIL: a missing estimate was not an error"; fails=1
fi
# over 900 DSP, or a dual build over 25 % LUT: "no"
est dense 5_d256_l192 12000 15000 0 24 304 8
est dense 5_d128_l96 13000 9100 0 20 140 8
tclsh "$root/scripts/hw/render-resource-table.tcl" "$w" "$w/t3.md" 128 support:9 dense:5 \
  dense:5:128:96 support:9:256:0 dense:5:256:192 >/dev/null
for l in '| two pairs (the dual build), D = 128, LutLanes 96 | 54,328 | 24.9 | 878 | 97.6 | yes |' \
         '| one pair, D = 256, LutLanes 192 | 42,000 | 19.2 | 901 | 100.1 | no |'; do
  grep -qxF -- "$l" "$w/t3.md" || { echo "check-resource-table: FAIL: missing line: $l"; fails=1; }
done
est dense 5_d128_l96 13400 9100 0 20 140 8
tclsh "$root/scripts/hw/render-resource-table.tcl" "$w" "$w/t4.md" 128 support:9 dense:5 dense:5:128:96 >/dev/null
l='| two pairs (the dual build), D = 128, LutLanes 96 | 55,128 | 25.2 | 878 | 97.6 | no |'
grep -qxF -- "$l" "$w/t4.md" || { echo "check-resource-table: FAIL: missing line: $l"; fails=1; }
# One row re-measured: support 9 only; every other row is carried over from
# the previous table verbatim (its commit with it) and counts in the sums.
cp "$w/table.md" "$w/t5.md"
rm -r "$w/support_w7" "$w/dense_w5" "$w/dense_w5_d128_l96"
est support 9 15000 23456 3 12 300 8
sed -i 's/"abc1234"/"def5678+"/' "$w/support_w9/elas_support.json"
tclsh "$root/scripts/hw/render-resource-table.tcl" "$w" "$w/t5.md" 128 support:7 support:9 dense:5 \
  dense:5:128:96 support:9:256:0 dense:5:256:192 >/dev/null
for l in '| elas_support | 7x7 | 48 | 12,000 | 5.49 | 20,000 | 10.5 | 250 | 27.8 | 12 | 34 | 7 | 56 | abc1234 |' \
         '| **elas_support** | **9x9** | **80** | **15,000** | **6.86** | **23,456** | **13.5** | **300** | **33.3** | **12** | **34** | **8** | **56** | **def5678+** |' \
         '| **elas_dense** | **5x5** | **24** | **7,957** | **3.64** | **9,000** | **20** | **278** | **30.9** | **12** | **34** | **8** | **56** | **abc1234** |' \
         '| elas_dense | 5x5 | 128 | 96 | 9,500 | 4.35 | 9,100 | 20 | 140 | 15.6 | 8 | 56 | abc1234 |' \
         '| one pair, D = 128, LutLanes 0 (the defaults) | 22,957 | 10.5 | 578 | 64.2 | yes |' \
         '| two pairs (the dual build), D = 128, LutLanes 96 | 49,000 | 22.4 | 880 | 97.8 | yes |'; do
  grep -qxF -- "$l" "$w/t5.md" || { echo "check-resource-table: FAIL (row re-measured alone): missing line: $l"; fails=1; }
done
[[ $fails -eq 0 ]] && echo "check-resource-table: ok" || { cat "$w/table.md"; exit 1; }
