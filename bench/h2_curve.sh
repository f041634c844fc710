#!/usr/bin/env bash
# Accuracy against the number of triangulated points (H2 rule), on the
# development pairs (evaluated as SPEC §12: --no-column-fill), on Aloe at
# half size (opencv-doc; rows filled, as make demo) and on the 1242x375
# synthetic scene (seed 3). One line per setting:
#   bench/h2_curve.sh build/bin/elas-soc ../shared/datasets "--subsample 8" "--max-points 8000" ...
# Extra options for every run: ELAS_CURVE_OPTS (e.g. "--min-support 12 --grid 8").
set -euo pipefail
elas=$1 data=$2; shift 2
settings=("$@")
aloe=/usr/share/doc/opencv-doc/examples/data
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pairs=(
  "tsukuba 16 middlebury2001_tsukuba/im3.png middlebury2001_tsukuba/im4.png middlebury2001_tsukuba/disp3.pgm 16"
  "venus 32 middlebury2001_venus/im2.png middlebury2001_venus/im6.png middlebury2001_venus/disp2.pgm 8"
  "cones 64 middlebury2003_cones/im2.png middlebury2003_cones/im6.png middlebury2003_cones/disp2.png 4"
)
# run ARGS...: "interp est density used"
run() {
  "$elas" match "$@" -o "$work/out.png" --threads 2 ${ELAS_CURVE_OPTS:-} | awk '
    /^support points/ { gsub(/[(),]/, " "); used = $5 }
    /^density/ { dens = $2; est = $6; interp = $10 }
    END { printf "%s %s %s %s", interp, est, dens, used }'
}
printf '%-22s' "H2 setting"
"$elas" synth --out "$work/synth" --width 1242 --height 375 --seed 3 >/dev/null
for p in "${pairs[@]}" "aloe-half" "synth1242"; do set -- $p; printf ' | %-27s' "$1 interp/est/dens (pts)"; done
printf '\n'
for setting in "${settings[@]}"; do
  printf '%-22s' "$setting"
  for p in "${pairs[@]}"; do
    set -- $p
    read -r i e d u <<<"$(run "$data/$3" "$data/$4" --disparities "$2" --gt "$data/$5" --gt-scale "$6" --no-column-fill $setting)"
    printf ' | %5s %5s %5s (%6s)' "$i" "$e" "$d" "$u"
  done
  read -r i e d u <<<"$(run "$aloe/aloeL.jpg" "$aloe/aloeR.jpg" --scale 0.5 --disparities 128 --gt "$aloe/aloeGT.png" --gt-scale 1 $setting)"
  printf ' | %5s %5s %5s (%6s)' "$i" "$e" "$d" "$u"
  read -r i e d u <<<"$(run "$work/synth/left.png" "$work/synth/right.png" --disparities 128 --gt "$work/synth/gt.png" $setting)"
  printf ' | %5s %5s %5s (%6s)\n' "$i" "$e" "$d" "$u"
done
