#!/usr/bin/env bash
# `make demo`: the main job on the default pair. Middlebury Aloe from
# Debian's opencv-doc at half size (disparities up to ~106 fit D = 128);
# without opencv-doc, the synthetic scene of `elas-soc synth`.
set -euo pipefail
elas=${1:-build/bin/elas-soc}
out=${2:-out/demo}
data=/usr/share/doc/opencv-doc/examples/data
mkdir -p "$out"

if [[ -f $data/aloeL.jpg && -f $data/aloeR.jpg && -f $data/aloeGT.png ]]; then
  echo "demo: Middlebury Aloe (opencv-doc), half size, D = 128"
  "$elas" match "$data/aloeL.jpg" "$data/aloeR.jpg" --scale 0.5 --disparities 128 \
    --gt "$data/aloeGT.png" --gt-scale 1 \
    -o "$out/disparity.png" --color "$out/disparity_color.png" --report "$out/report.json"
else
  echo "demo: opencv-doc's Aloe pair not found; using the synthetic scene"
  "$elas" synth --out "$out/synth" --width 640 --height 480
  "$elas" match "$out/synth/left.png" "$out/synth/right.png" --disparities 128 \
    --gt "$out/synth/gt.png" \
    -o "$out/disparity.png" --color "$out/disparity_color.png" --report "$out/report.json"
fi
echo "demo: results in $out/ (disparity.png: KITTI 16-bit, disparity_color.png, report.json)"
