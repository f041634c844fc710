#!/usr/bin/env bash
# `elas-soc match --backend sim` (the frame through the driver, the AXI DMA
# models and the verilated cores) writes byte for byte what `--backend ref`
# writes: the disparity PNG and the dumps the hardware streams carry
# (records, grid masks, prior, disparity); its report has the hardware
# section; hardware mismatches exit 3 naming the register.
set -u
elas=$1
data=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0; passes=0
fail() { echo "FAIL $*"; fails=$((fails+1)); }

# D = 128 on both sides, so that the grid dump has the hardware's two words per cell.
same() {  # name left right extra-args...
  local name=$1 l=$2 r=$3; shift 3
  for b in ref sim; do
    if ! "$elas" match "$l" "$r" -o "$work/$name-$b.png" --disparities 128 --dump "$work/$name-$b" \
         --report "$work/$name-$b.json" --backend $b "$@" > "$work/$name-$b.log" 2>&1; then
      fail "$name: backend $b failed: $(tail -3 "$work/$name-$b.log")"; return
    fi
  done
  cmp -s "$work/$name-ref.png" "$work/$name-sim.png" || { fail "$name: disparity PNGs differ"; return; }
  for f in records.txt grid.txt prior.png disparity.png; do
    cmp -s "$work/$name-ref/$f" "$work/$name-sim/$f" || { fail "$name: $f differs"; return; }
  done
  passes=$((passes+1))
}

if [[ ! -d $data/middlebury2001_tsukuba ]]; then
  echo "no datasets at $data"
  [[ ${CI:-} == true ]] && exit 1   # CI relies on this test: missing data fails
  exit 77
fi
T=$data/middlebury2001_tsukuba
same tsukuba "$T/im3.png" "$T/im4.png" --disp-num 16
"$elas" synth --out "$work/syn" --width 97 --height 61 --seed 5 >/dev/null
same synth-odd "$work/syn/left.png" "$work/syn/right.png" --disp-num 48 --ratio 0 --plane-radius 2

# The report: per core counters, DMA channels, the ZC706 model.
"$elas" match "$work/syn/left.png" "$work/syn/right.png" -o "$work/m.png" --backend sim \
  --model-zc706 --report "$work/m.json" > "$work/m.log" 2>&1 || fail "model-zc706 run: $(tail -2 "$work/m.log")"
python3 - "$work/m.json" <<'PY' && passes=$((passes+1)) || fail "report lacks the hardware figures"
import json, sys
h = json.load(open(sys.argv[1]))["hardware"]
assert h["support"]["cycles"] > 97 * 61 and h["dense"]["cycles"] > 97 * 61
assert h["support"]["points"] > 0 and h["dense"]["frames"] == 1
chans = {c["channel"]: c for c in h["sim"]["dma"]}
assert chans["elas_dma_support0 MM2S"]["bytes"] == 4 * 97 * 61
assert chans["elas_dma_dense0 S2MM"]["bytes"] == 2 * 97 * 61
assert len(h["model_zc706"]["schedules"]) == 4 and all(s["fps"] > 0 for s in h["model_zc706"]["schedules"])
PY
grep -q "pipelined, 1 pair, 2 ARM cores" "$work/m.log" || fail "model table not printed"

# The hardware refuses what it cannot do: exit 3, the register named, no output.
rm -f "$work/x.png"
err=$("$elas" match "$work/syn/left.png" "$work/syn/right.png" -o "$work/x.png" --backend sim --disparities 256 2>&1 >/dev/null); rc=$?
if [[ $rc -ne 3 ]] || ! grep -q "NUM_DISP is 128" <<<"$err" || [[ -e $work/x.png ]]; then
  fail "D 256 on a D 128 core: exit $rc, '$err'"
else passes=$((passes+1)); fi
err=$("$elas" match "$work/syn/left.png" "$work/syn/right.png" -o "$work/x.png" --backend sim --incon-win 3 2>&1 >/dev/null); rc=$?
if [[ $rc -ne 2 ]] || ! grep -q "INCON_WIN 4" <<<"$err"; then fail "--incon-win 3: exit $rc, '$err'"; else passes=$((passes+1)); fi

echo "$passes passed, $fails failed"
[[ $fails -eq 0 ]]
