#!/usr/bin/env bash
# Prints the SHA-256 of every SPEC §13 dump (support, consistent, records,
# grid, prior, dense_raw, disparity) of a fixed set of runs: the three
# development pairs with the prior and grid-only, and a synthetic scene.
# Usage: v2_outputs.sh ELAS DATASETS [match options...]
#
# host/tests/cli/v2_outputs.sha256 is this script's output for the v2
# pipeline, produced by the code before the v2.1 changes (commit 33a8416,
# whose defaults were MIN_SUPPORT 20, G 20 and which had no support LR
# check):
#   mkdir /tmp/v2 && git archive 33a8416 | tar -x -C /tmp/v2 && cmake -S /tmp/v2 -B /tmp/v2/build -G Ninja \
#     -DELAS_BUILD_VERIF=OFF -DELAS_BUILD_TESTS=OFF && cmake --build /tmp/v2/build --target elas-soc
#   host/tests/cli/v2_outputs.sh /tmp/v2/build/bin/elas-soc ../shared/datasets --min-support 20 --grid 20
# test_v2_compat.sh runs today's tool with the switches that SPEC v2.1 says
# give exactly v2 and compares.
set -euo pipefail
elas=$1
data=$2
shift 2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# dump NAME LEFT RIGHT D [options]
dump() {
  local name=$1 l=$2 r=$3 d=$4; shift 4
  "$elas" match "$l" "$r" -o "$work/$name.png" --disparities "$d" --threads 2 --dump "$work/$name" "$@" >/dev/null
  (cd "$work" && sha256sum "$name"/support.png "$name"/consistent.png "$name"/records.txt "$name"/grid.txt \
    "$name"/prior.png "$name"/dense_raw.png "$name"/disparity.png)
}

tsu=$data/middlebury2001_tsukuba ven=$data/middlebury2001_venus con=$data/middlebury2003_cones
dump tsukuba "$tsu/im3.png" "$tsu/im4.png" 16 "$@"
dump tsukuba-grid "$tsu/im3.png" "$tsu/im4.png" 16 --grid-only "$@"
dump venus "$ven/im2.png" "$ven/im6.png" 32 "$@"
dump venus-grid "$ven/im2.png" "$ven/im6.png" 32 --grid-only "$@"
dump cones "$con/im2.png" "$con/im6.png" 64 "$@"
dump cones-grid "$con/im2.png" "$con/im6.png" 64 --grid-only "$@"
"$elas" synth --out "$work/scene" --width 320 --height 240 --seed 5 >/dev/null
dump synth "$work/scene/left.png" "$work/scene/right.png" 64 "$@"
