#!/usr/bin/env bash
# elas-board end to end: a PGM pair and a KITTI-layout sequence on the
# reference backend (the progress line, the CSV, the report), bad input
# (exit 2, the file named, no output), a board without the devices (exit
# 3 naming the missing device and what was found). Where the build has the
# simulated SoC: sim == ref pixel for pixel, unpipelined, pipelined on two
# host threads and on two pairs; and, given elas-soc, elas-board's output
# equals elas-soc match's.
# Usage: test_board_cli.sh ELAS_BOARD [EMULATOR (;-separated)] [ELAS_SOC]
set -u
board=$1
emu=${2:-}
emu=${emu//;/ }
soc=${3:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0; passes=0
fail() { echo "FAIL $*"; fails=$((fails+1)); }
ok() { passes=$((passes+1)); }
# shellcheck disable=SC2086
eb() { $emu "$board" "$@"; }

# Two PGMs: a random texture and its copy shifted by 6 pixels, 80x50.
python3 - "$work" <<'PY'
import random, sys, os
w, h, d = 80, 50, 6
random.seed(5)
left = [[random.randrange(256) for _ in range(w)] for _ in range(h)]
right = [[left[y][min(w - 1, x + d)] for x in range(w)] for y in range(h)]
def pgm(path, img):
    with open(path, "wb") as f:
        f.write(b"P5\n# elas-board test\n%d %d\n255\n" % (w, h))
        f.write(bytes(v for row in img for v in row))
pgm(os.path.join(sys.argv[1], "l.pgm"), left)
pgm(os.path.join(sys.argv[1], "r.pgm"), right)
for k in range(3):
    for cam, img in (("image_2", left), ("image_3", right)):
        os.makedirs(os.path.join(sys.argv[1], "seq", cam), exist_ok=True)
        pgm(os.path.join(sys.argv[1], "seq", cam, "%06d.pgm" % k), img)
PY
# Decoded 16-bit PNG samples, to compare two tools' outputs pixel by pixel.
pixels() {
  python3 - "$1" <<'PY'
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n"
pos, idat, w = 8, b"", 0
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    if kind == b"IHDR":
        w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
        assert depth == 16 and ctype == 0, "not 16-bit grey"
    elif kind == b"IDAT":
        idat += body
    pos += 12 + n
raw, bpp, stride = zlib.decompress(idat), 2, 2 * w
out, prev = bytearray(), bytearray(stride)
for y in range(h):
    f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for i in range(stride):
        a = line[i - bpp] if i >= bpp else 0
        b, c = prev[i], prev[i - bpp] if i >= bpp else 0
        p = a + b - c
        pred = [0, a, b, (a + b) // 2, a if abs(p - a) <= abs(p - b) and abs(p - a) <= abs(p - c) else (b if abs(p - b) <= abs(p - c) else c)][f]
        line[i] = (line[i] + pred) & 0xFF
    out += line
    prev = line
print(w, h, out.hex())
PY
}
same_pixels() { [[ "$(pixels "$1")" == "$(pixels "$2")" ]]; }

# ---- one pair, reference backend
if eb "$work/l.pgm" "$work/r.pgm" -o "$work/ref.png" --backend ref --disparities 128 --disp-num 32 \
     --report "$work/ref.json" > "$work/ref.log" 2>&1 && [[ -s $work/ref.png ]]; then
  python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['frames']==1 and j['per_frame'][0]['dense_valid']>1000" \
    "$work/ref.json" && ok || fail "ref report"
else
  fail "ref run: $(tail -3 "$work/ref.log")"
fi

# ---- a KITTI-layout sequence: progress line, CSV, report
if eb "$work/seq" -o "$work/seq-out" --backend ref --disparities 128 --disp-num 32 --report "$work/seq.json" \
     > "$work/seq.log" 2> "$work/seq.err"; then
  [[ $(ls "$work/seq-out"/*.png | wc -l) -eq 3 ]] || fail "sequence: $(ls "$work/seq-out")"
  [[ $(wc -l < "$work/seq-out/times.csv") -eq 4 ]] && head -1 "$work/seq-out/times.csv" | grep -q '^frame,name,width' \
    || fail "sequence CSV: $(cat "$work/seq-out/times.csv")"
  grep -q 'frame 3/3 (000002)' "$work/seq.err" || fail "no progress line: $(cat "$work/seq.err")"
  same_pixels "$work/ref.png" "$work/seq-out/000001.png" || fail "sequence frame differs from the single run"
  ok
else
  fail "sequence run: $(tail -3 "$work/seq.err")"
fi

# ---- the same option names as elas-soc match
help=$(eb --help)
has_opt() { grep -qE -- "(^|[ ,])$1([ =:]|\$)" <<<"$help"; }
for opt in --disparities --disp-num --support-window --dense-window --max-points --grid --grid-only --min-candidates \
           --ratio --no-support-lr --support-lr-thresh --plane-radius --pen --no-lr --no-subpixel --median \
           --grid-diffusion --report --backend --pairs --host-threads; do
  has_opt "$opt" || fail "--help lacks $opt"
done
ok
# Every option of elas-soc match but those of its OpenCV edge (resampling,
# evaluation, host post-processing, colour map, prior and dump files) and
# --model-zc706 (elas-board always reports the model).
if [[ -n $soc ]]; then
  edge_only=" --help --version --scale --no-column-fill --speckle --gap-fill --color --gt --gt-scale --prior --dump --model-zc706 "
  missing=""
  for opt in $("$soc" match --help | grep -oE -- '--[a-z0-9][a-z0-9-]*' | sort -u); do
    [[ $edge_only == *" $opt "* ]] || has_opt "$opt" || missing+=" $opt"
  done
  [[ -z $missing ]] && ok || fail "elas-board lacks elas-soc match's$missing"
fi

# ---- bad input: exit 2, the file named, nothing written
printf 'P5\n80 50\n255\nshort' > "$work/bad.pgm"
err=$(eb "$work/bad.pgm" "$work/r.pgm" -o "$work/bad.png" --backend ref 2>&1 >/dev/null); rc=$?
[[ $rc -eq 2 && $err == *"bad.pgm: not a binary PGM"* && ! -e $work/bad.png ]] && ok || fail "bad PGM: exit $rc, '$err'"
mkdir -p "$work/seq2/image_2" "$work/seq2/image_3"; cp "$work/l.pgm" "$work/seq2/image_2/000000.pgm"
err=$(eb "$work/seq2" -o "$work/o2" --backend ref 2>&1 >/dev/null); rc=$?
[[ $rc -eq 2 && $err == *"image_3/000000.pgm: missing"* ]] && ok || fail "missing right image: exit $rc, '$err'"
err=$(eb "$work/l.pgm" "$work/r.pgm" -o "$work/x.png" --backend ref --pen 1,2 2>&1 >/dev/null); rc=$?
[[ $rc -eq 2 && $err == *"--pen takes 8"* ]] && ok || fail "--pen: exit $rc, '$err'"

# ---- a board without the devices: exit 3, the device and what was found named
mkdir -p "$work/fake/sys/class/uio/uio0"; echo axi_gpio > "$work/fake/sys/class/uio/uio0/name"
printf 'root = %s\n' "$work/fake" > "$work/board.conf"
err=$(eb "$work/l.pgm" "$work/r.pgm" -o "$work/u.png" --backend uio --uio-config "$work/board.conf" 2>&1 >/dev/null); rc=$?
[[ $rc -eq 3 && $err == *"elas_support0: no UIO device of this name"* && $err == *"found: axi_gpio (uio0)"* && ! -e $work/u.png ]] \
  && ok || fail "no devices: exit $rc, '$err'"
err=$(eb --probe --backend uio --uio-config "$work/board.conf" 2>&1 >/dev/null); rc=$?
[[ $rc -eq 3 && $err == *"elas_support0: no UIO device of this name"* ]] && ok || fail "--probe without devices: exit $rc, '$err'"
err=$(eb -o "$work/u.png" 2>&1 >/dev/null); rc=$?
[[ $rc -eq 2 && $err == *"LEFT and -o,--output are required"* ]] && ok || fail "no LEFT: exit $rc, '$err'"
printf 'root = %s\n' "$work/nothing" > "$work/board2.conf"
err=$(eb "$work/l.pgm" "$work/r.pgm" -o "$work/u.png" --backend uio --uio-config "$work/board2.conf" 2>&1 >/dev/null); rc=$?
[[ $rc -eq 3 && $err == *"CONFIG_UIO_PDRV_GENIRQ"* ]] && ok || fail "no UIO: exit $rc, '$err'"
printf 'uio elas_support0\n' > "$work/board3.conf"
err=$(eb "$work/l.pgm" "$work/r.pgm" -o "$work/u.png" --backend uio --uio-config "$work/board3.conf" 2>&1 >/dev/null); rc=$?
[[ $rc -eq 2 && $err == *"board3.conf:1: expected 'key = value'"* ]] && ok || fail "bad config: exit $rc, '$err'"

# ---- the simulated SoC, where this build has it
if grep -q 'sim = the simulated SoC' <<<"$help"; then
  out=$(eb --probe --backend sim 2>&1); rc=$?
  [[ $rc -eq 0 && $out == *"elas_support0"*"ID 0x454C5355"* && $out == *"two buffer sets for 2048x2047 fit"* ]] \
    && ok || fail "--probe on the simulated SoC: exit $rc, '$out'"
  for shape in "--no-pipeline" "--host-threads 2" "--pairs 2 --host-threads 2"; do
    # shellcheck disable=SC2086
    if eb "$work/seq" -o "$work/sim-out" --backend sim --disparities 128 --disp-num 32 --quiet $shape \
         --report "$work/sim.json" > "$work/sim.log" 2>&1; then
      for k in 000000 000001 000002; do
        same_pixels "$work/seq-out/$k.png" "$work/sim-out/$k.png" || fail "sim ($shape) frame $k differs from ref"
      done
      python3 - "$work/sim.json" <<'PY' && ok || fail "sim report ($shape)"
import json, sys
j = json.load(open(sys.argv[1]))
m = j["hardware"]["model_zc706"]
assert len(m["schedules"]) == 4 and all(s["fps"] > 0 for s in m["schedules"])
assert all(f["support_cycles"] > 80 * 50 and f["dense_cycles"] > 80 * 50 for f in j["per_frame"])
PY
    else
      fail "sim ($shape): $(tail -3 "$work/sim.log")"
    fi
  done
  if [[ -n $soc ]]; then
    "$soc" match "$work/l.pgm" "$work/r.pgm" -o "$work/soc.png" --disparities 128 --disp-num 32 > /dev/null 2>&1 \
      || fail "elas-soc match failed"
    same_pixels "$work/soc.png" "$work/ref.png" && ok || fail "elas-board ref differs from elas-soc match"
    eb "$work/l.pgm" "$work/r.pgm" -o "$work/simone.png" --backend sim --disparities 128 --disp-num 32 > /dev/null 2>&1
    same_pixels "$work/soc.png" "$work/simone.png" && ok || fail "elas-board sim differs from elas-soc match"
  fi
fi

echo "$passes passed, $fails failed"
[[ $fails -eq 0 ]]
