#!/usr/bin/env bash
# Instructions per host stage (H1..H4, one thread, steady state) from
# callgrind: the noise-free figure on a loaded machine.
#   bench/host_callgrind.sh build/bin/elas-bench-model --synth 1242x375 --seed 3 [--max-points N ...]
#   bench/host_callgrind.sh build/bin/elas-bench-model --scale 0.5          (Aloe half)
# Runs `elas-bench-model --host-only --repeat 2 --callgrind ARGS` under
# valgrind (about a minute) and prints one line per stage and the total.
set -euo pipefail
bench=$1; shift
command -v valgrind >/dev/null || { echo "host_callgrind.sh: valgrind not installed (apt-get install valgrind)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
valgrind --tool=callgrind --callgrind-out-file="$work/cg" "$bench" --host-only --repeat 2 --callgrind "$@" \
  >"$work/log" 2>&1 || { cat "$work/log" >&2; exit 1; }
grep -E "^points used" "$work/log"
total=0
for f in "$work"/cg.*; do
  stage=$(sed -n 's/^desc: Trigger: Client Request: //p' "$f")
  [[ -n $stage ]] || continue
  ir=$(sed -n 's/^totals: *\([0-9]*\).*/\1/p' "$f")
  printf '%-20s %12d Ir\n' "$stage" "$ir"
  total=$((total + ir))
done
printf '%-20s %12d Ir\n' "H1..H4" "$total"
