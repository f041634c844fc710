#!/usr/bin/env bash
# The accuracy table of the dense stages and host options (docs/rtl-dense.md,
# CHANGELOG.md): `elas-soc eval-set` over the development pairs once per
# option set, one Markdown row each: the mean over the pairs of the KITTI
# interpolated error, the error over estimates, density, MAE, bad-1, bad-2,
# and the interpolated error per pair.
# Usage: scripts/eval-options.sh [elas-soc] [dataset dir] [manifest]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
elas=${1:-$root/build/bin/elas-soc}
data=${2:-$root/../shared/datasets}
manifest=${3:-$root/scripts/dev-pairs.txt}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

sets=(
  "SPEC §9 only (all off)|--no-subpixel --median 0"
  "sub-pixel|--median 0"
  "median|--no-subpixel"
  "sub-pixel + median (defaults)|"
  "sub-pixel + speckle 100,1|--median 0 --speckle 100,1"
  "defaults + speckle 100,1|--speckle 100,1"
  "defaults + gap fill 3|--gap-fill 3"
  "defaults + speckle 100,1 + gap fill 3|--speckle 100,1 --gap-fill 3"
  "defaults + KITTI background fill|--gap-fill full"
)
pairs=$(grep -vE '^\s*(#|$)' "$manifest" | awk '{print $1}' | paste -sd' ')
echo "| options | interp. % | over est. % | density % | MAE px | bad-1 % | bad-2 % | interp. % per pair ($pairs) |"
echo "|---|---|---|---|---|---|---|---|"
for s in "${sets[@]}"; do
  name=${s%%|*}; opts=${s#*|}
  # shellcheck disable=SC2086
  "$elas" eval-set "$data" --manifest "$manifest" --csv "$work/r.csv" $opts >/dev/null 2>&1 ||
    { echo "eval-options: '$name' failed" >&2; exit 1; }
  awk -F, -v name="$name" '
    NR > 1 && $1 != "mean" { per = per (per ? " / " : "") sprintf("%.2f", $5) }
    $1 == "mean" { m = sprintf("| %s | %.2f | %.2f | %.2f | %.3f | %.2f | %.2f |", name, $5, $6, $7, $8, $9, $10) }
    END { print m " " per " |" }' "$work/r.csv"
done
