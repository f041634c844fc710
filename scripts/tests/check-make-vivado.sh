#!/usr/bin/env bash
# Without Vivado, `make vivado` must stop at once with a message saying so
# (and what to do), not half-way through.
# Usage: check-make-vivado.sh REPO
set -uo pipefail
out=$(make -C "$1" --no-print-directory vivado VIVADO=elas-no-such-vivado VIVADO_OUT="$(mktemp -d)/v" 2>&1)
rc=$?
if [[ $rc -ne 0 ]] && grep -q "make vivado: 'elas-no-such-vivado' not found on PATH" <<<"$out" && grep -q "settings64.sh" <<<"$out"; then
  echo "check-make-vivado: ok (status $rc): $(head -1 <<<"$out")"
  exit 0
fi
echo "check-make-vivado: FAIL (status $rc):"
echo "$out"
exit 1
