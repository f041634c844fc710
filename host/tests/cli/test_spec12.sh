#!/usr/bin/env bash
# SPEC §12 reproduction on the development pairs in ../shared/datasets, at
# the v2.1 defaults and, with the switches that give exactly v2
# (--no-support-lr --min-support 20 --grid 20), at v2.
# Grid-only results are fully determined by the spec: they must equal the
# independent model's figures to the printed precision. With the prior they
# depend on the Delaunay's tie-breaks: the two error figures must land
# within 0.01 points of SPEC's (measured: at most 0.01 apart), the density
# within SPEC's printed precision (one decimal: 0.05; measured at most 0.04).
# Evaluation as the independent model did it: rows without any estimate are
# not filled (--no-column-fill), d = 0 is no estimate (KITTI PNG). The
# project's stages beyond SPEC §9 (sub-pixel offset, median) are switched off:
# with them off the output is SPEC's bit for bit (`make eval` reports the
# figures with the project's defaults).
set -u
elas=$1
data=$2
if [[ ! -d $data ]]; then
  echo "no datasets at $data"
  [[ ${CI:-} == true ]] && exit 1   # CI relies on this test: missing data fails
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0; passes=0

# run NAME D LEFT RIGHT GT GTSCALE [options]: prints "density est interp"
run() {
  local name=$1 d=$2 l=$3 r=$4 gt=$5 s=$6; shift 6
  "$elas" match "$data/$l" "$data/$r" -o "$work/$name.png" --disparities "$d" --gt "$data/$gt" \
    --gt-scale "$s" --no-column-fill --no-subpixel --median 0 --threads 2 "$@" |
    sed -n 's/^density \([0-9.]*\) %  error (estimated) \([0-9.]*\) %  error (interpolated) \([0-9.]*\) %.*/\1 \2 \3/p'
}

# check NAME GOT EXPECTED TOLERANCE
check() {
  if awk -v g="$2" -v e="$3" -v t="$4" 'BEGIN { d = g - e; if (d < 0) d = -d; exit !(g != "" && d <= t + 1e-9) }'; then
    passes=$((passes + 1))
  else
    echo "FAIL $1: got '$2', SPEC §12 says $3 (tolerance $4)"; fails=$((fails + 1))
  fi
}

v2=(--no-support-lr --min-support 20 --grid 20)

# NAME D LEFT RIGHT GT GTSCALE, then per version: grid-only interp / est / density
# (v2: interp only, as SPEC §12 prints it), with prior interp / est / density.
pairs=(
  "tsukuba 16 middlebury2001_tsukuba/im3.png middlebury2001_tsukuba/im4.png middlebury2001_tsukuba/disp3.pgm 16
   3.38 2.62 60.3 2.56 1.78 76.5 5.14 2.99 2.18 76.7"
  "venus 32 middlebury2001_venus/im2.png middlebury2001_venus/im6.png middlebury2001_venus/disp2.pgm 8
   2.46 1.26 61.7 2.12 0.83 80.3 3.80 2.62 0.95 80.1"
  "cones 64 middlebury2003_cones/im2.png middlebury2003_cones/im6.png middlebury2003_cones/disp2.png 4
   8.12 3.50 65.5 8.12 2.95 74.8 9.47 8.29 2.65 74.5"
)
for p in "${pairs[@]}"; do
  set -- $p
  name=$1 d=$2 l=$3 r=$4 gt=$5 s=$6
  gi=$7 ge=$8 gd=$9 pi=${10} pe=${11} pd=${12} v2gi=${13} v2pi=${14} v2pe=${15} v2pd=${16}

  # v2.1 (the defaults)
  read -r xd xe xi <<<"$(run "$name-grid" "$d" "$l" "$r" "$gt" "$s" --grid-only)"
  check "$name grid-only interpolated error" "$xi" "$gi" 0.005
  check "$name grid-only error over estimates" "$xe" "$ge" 0.005
  check "$name grid-only density" "$xd" "$gd" 0.05
  echo "$name v2.1: grid-only $xi % / $xe % / $xd % (SPEC: $gi / $ge / $gd)"
  read -r xd xe xi <<<"$(run "$name" "$d" "$l" "$r" "$gt" "$s")"
  echo "$name v2.1: with prior $xi % / $xe % / $xd % (SPEC: $pi / $pe / $pd)"
  check "$name interpolated error" "$xi" "$pi" 0.01
  check "$name error over estimates" "$xe" "$pe" 0.01
  check "$name density" "$xd" "$pd" 0.05

  # v2
  read -r _ _ xi <<<"$(run "$name-grid-v2" "$d" "$l" "$r" "$gt" "$s" --grid-only "${v2[@]}")"
  check "$name v2 grid-only interpolated error" "$xi" "$v2gi" 0.005
  read -r xd xe xi2 <<<"$(run "$name-v2" "$d" "$l" "$r" "$gt" "$s" "${v2[@]}")"
  echo "$name v2:   grid-only $xi %; with prior $xi2 % / $xe % / $xd % (SPEC: $v2gi; $v2pi / $v2pe / $v2pd)"
  check "$name v2 interpolated error" "$xi2" "$v2pi" 0.01
  check "$name v2 error over estimates" "$xe" "$v2pe" 0.01
  check "$name v2 density" "$xd" "$v2pd" 0.05
done

echo "$passes passed, $fails failed"
[[ $fails -eq 0 ]]
