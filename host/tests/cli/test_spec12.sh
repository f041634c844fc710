#!/usr/bin/env bash
# SPEC §12 reproduction on the development pairs in ../shared/datasets.
# Grid-only results are fully determined by the spec: they must equal the
# independent model's figures to the printed precision. With the prior they
# depend on the Delaunay's tie-breaks, so they must land close.
# Evaluation as the independent model did it: rows without any estimate are
# not filled (--no-column-fill), d = 0 is no estimate (KITTI PNG). The
# project's stages beyond SPEC §9 (sub-pixel offset, median) are switched off:
# with them off the output is SPEC's bit for bit (`make eval` reports the
# figures with the project's defaults).
set -u
elas=$1
data=$2
[[ -d $data ]] || { echo "no datasets at $data: skipped"; exit 77; }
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

pairs=(
  "tsukuba 16 middlebury2001_tsukuba/im3.png middlebury2001_tsukuba/im4.png middlebury2001_tsukuba/disp3.pgm 16 5.14 2.99 2.18 76.7"
  "venus 32 middlebury2001_venus/im2.png middlebury2001_venus/im6.png middlebury2001_venus/disp2.pgm 8 3.80 2.62 0.95 80.1"
  "cones 64 middlebury2003_cones/im2.png middlebury2003_cones/im6.png middlebury2003_cones/disp2.png 4 9.47 8.29 2.65 74.5"
)
for p in "${pairs[@]}"; do
  set -- $p
  name=$1 d=$2 l=$3 r=$4 gt=$5 s=$6 grid_interp=$7 interp=$8 est=$9 dens=${10}
  read -r _ _ gi <<<"$(run "$name-grid" "$d" "$l" "$r" "$gt" "$s" --grid-only)"
  check "$name grid-only interpolated error" "$gi" "$grid_interp" 0.005
  read -r pd pe pi <<<"$(run "$name" "$d" "$l" "$r" "$gt" "$s")"
  echo "$name: grid-only $gi %; with prior $pi % / $pe % / $pd % (SPEC: $interp / $est / $dens)"
  check "$name interpolated error" "$pi" "$interp" 0.3
  check "$name error over estimates" "$pe" "$est" 0.3
  check "$name density" "$pd" "$dens" 1.0
done

echo "$passes passed, $fails failed"
[[ $fails -eq 0 ]]
