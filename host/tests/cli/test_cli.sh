#!/usr/bin/env bash
# End-to-end checks of the elas-soc command line: bad input gets exit 2, a
# message naming the file or option, and no output file; a synthetic pair
# round-trips through synth -> match -> eval with an accurate result.
set -u
elas=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0; passes=0

# expect_fail NAME PATTERN -- CMD...: exit status 2, stderr matching PATTERN,
# and no $work/out.png left behind.
expect_fail() {
  local name=$1 pattern=$2; shift 3
  rm -f "$work/out.png"
  local err rc
  err=$("$@" 2>&1 >/dev/null); rc=$?
  if [[ $rc -ne 2 ]]; then echo "FAIL $name: exit $rc, expected 2 ($err)"; fails=$((fails+1)); return; fi
  if ! grep -qiE -- "$pattern" <<<"$err"; then echo "FAIL $name: message '$err' lacks /$pattern/"; fails=$((fails+1)); return; fi
  if [[ -e $work/out.png ]]; then echo "FAIL $name: output file written"; fails=$((fails+1)); return; fi
  passes=$((passes+1))
}

"$elas" synth --out "$work/syn" --width 160 --height 120 --seed 3 >/dev/null || { echo "FAIL synth"; exit 1; }
"$elas" synth --out "$work/big" --width 200 --height 120 --seed 3 >/dev/null
"$elas" match "$work/big/left.png" "$work/big/right.png" -o "$work/big/d.png" --disparities 32 --dump "$work/big/dump" >/dev/null
L=$work/syn/left.png; R=$work/syn/right.png
printf 'not an image' > "$work/junk.png"

expect_fail missing-left "nope.png.*no such file" -- "$elas" match "$work/nope.png" "$R" -o "$work/out.png"
expect_fail corrupt-right "junk.png.*not a readable image" -- "$elas" match "$L" "$work/junk.png" -o "$work/out.png"
expect_fail size-mismatch "160x120.*200x120" -- "$elas" match "$L" "$work/big/right.png" -o "$work/out.png"
expect_fail even-window "support window.*odd" -- "$elas" match "$L" "$R" -o "$work/out.png" --support-window 8
expect_fail dense-window "dense window" -- "$elas" match "$L" "$R" -o "$work/out.png" --dense-window 11
expect_fail d-range "disparities" -- "$elas" match "$L" "$R" -o "$work/out.png" --disparities 8
expect_fail d-range-high "disparities" -- "$elas" match "$L" "$R" -o "$work/out.png" --disparities 300
expect_fail scale-zero "scale" -- "$elas" match "$L" "$R" -o "$work/out.png" --scale 0
expect_fail too-small "smaller than the largest window" -- "$elas" match "$L" "$R" -o "$work/out.png" --scale 0.04
expect_fail gt-size "ground truth is 200x120" -- "$elas" match "$L" "$R" -o "$work/out.png" --gt "$work/big/gt.png"
expect_fail prior-size "prior.png.*expected 160x120" -- "$elas" match "$L" "$R" -o "$work/out.png" --prior "$work/big/dump/prior.png"
expect_fail pen-count "--pen takes 8" -- "$elas" match "$L" "$R" -o "$work/out.png" --pen 1,2,3
expect_fail m2-excl "M2_EXCL" -- "$elas" match "$L" "$R" -o "$work/out.png" --m2-excl 3
expect_fail support-lr-thresh "SUPPORT_LR_THRESH" -- "$elas" match "$L" "$R" -o "$work/out.png" --support-lr-thresh 256
expect_fail unknown-option "unknown|extras|not expected" -- "$elas" match "$L" "$R" -o "$work/out.png" --frobnicate
expect_fail eval-missing "nope.png.*no such file" -- "$elas" eval "$work/nope.png" "$work/syn/gt.png"

# Round trip: the synthetic scene is easy; a broken pipeline or evaluator
# would miss these bounds by far.
if "$elas" match "$L" "$R" -o "$work/d.png" --disparities 32 --dump "$work/dump" --report "$work/r.json" \
     --gt "$work/syn/gt.png" >/dev/null; then
  for f in support.png consistent.png records.txt grid.txt prior.png dense_raw.png disparity.png; do
    [[ -s $work/dump/$f ]] || { echo "FAIL dump: $f missing"; fails=$((fails+1)); }
  done
  cmp -s "$work/d.png" "$work/dump/disparity.png" || { echo "FAIL dump: disparity.png differs from -o"; fails=$((fails+1)); }
  grep -q '"stages_ms"' "$work/r.json" && grep -q '"error_interpolated_pct"' "$work/r.json" \
    || { echo "FAIL report fields"; fails=$((fails+1)); }
  json=$("$elas" eval "$work/d.png" "$work/syn/gt.png" --json)
  dens=$(sed -n 's/.*"density_pct": \([0-9.]*\).*/\1/p' <<<"$json")
  err=$(sed -n 's/.*"error_interpolated_pct": \([0-9.]*\).*/\1/p' <<<"$json")
  if awk -v d="$dens" -v e="$err" 'BEGIN{exit !(d > 50 && e < 5)}'; then passes=$((passes+1))
  else echo "FAIL round trip: density $dens %, error $err %"; fails=$((fails+1)); fi
  # A prior read back from the dump gives the same disparities.
  if "$elas" match "$L" "$R" -o "$work/d2.png" --disparities 32 --prior "$work/dump/prior.png" >/dev/null &&
     cmp -s "$work/d.png" "$work/d2.png"; then passes=$((passes+1))
  else echo "FAIL --prior round trip"; fails=$((fails+1)); fi
else
  echo "FAIL match on the synthetic pair"; fails=$((fails+1))
fi

# The support left-right check switches reach the model: threshold 255
# removes nothing (SPEC §4: |dRs - d1| < D), the default threshold 1 does.
for v in off:--no-support-lr t255:--support-lr-thresh=255 t1:--support-lr-thresh=1; do
  "$elas" match "$L" "$R" -o "$work/lr.png" --disparities 32 --dump "$work/lr-${v%%:*}" "${v#*:}" >/dev/null ||
    { echo "FAIL match ${v#*:}"; fails=$((fails+1)); }
done
if cmp -s "$work/lr-off/support.png" "$work/lr-t255/support.png" &&
   ! cmp -s "$work/lr-off/support.png" "$work/lr-t1/support.png" &&
   [[ $(wc -l <"$work/lr-t1/records.txt") -lt $(wc -l <"$work/lr-off/records.txt") ]]; then passes=$((passes+1))
else echo "FAIL support LR switches"; fails=$((fails+1)); fi

echo "$passes passed, $fails failed"
[[ $fails -eq 0 ]]
