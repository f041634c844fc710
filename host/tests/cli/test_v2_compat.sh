#!/usr/bin/env bash
# SPEC v2.1: SUPPORT_LR_EN = 0, MIN_SUPPORT = 20 and G = 20 give exactly v2;
# with the dense stages beyond SPEC §9 off too (SUBPIXEL_EN = 0, MEDIAN = 0,
# docs/spec-decisions.md), every dump of today's tool must equal, byte for
# byte, what the v2 tool wrote (v2_outputs.sha256, regenerated as
# v2_outputs.sh says).
set -u
elas=$1
data=$2
here=$(dirname "$0")
if [[ ! -d $data ]]; then
  echo "no datasets at $data"
  [[ ${CI:-} == true ]] && exit 1   # CI relies on this test: missing data fails
  exit 77
fi
got=$("$here/v2_outputs.sh" "$elas" "$data" --no-support-lr --min-support 20 --grid 20 --no-subpixel --median 0) || { echo "FAIL: runs"; exit 1; }
if diff <(grep -v '^#' "$here/v2_outputs.sha256") <(echo "$got"); then
  echo "$(wc -l <<<"$got") dumps equal the v2 tool's"
else
  echo "FAIL: outputs differ from v2 (lines above: < v2, > today)"; exit 1
fi
