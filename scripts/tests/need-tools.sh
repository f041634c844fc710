#!/usr/bin/env bash
# Runs a test command if the tools it needs are on PATH. A missing tool is a
# FAILURE under CI=true (nothing CI relies on may skip) and a skip (exit 77,
# ctest SKIP_RETURN_CODE) elsewhere, with the reason either way.
# Usage: need-tools.sh TOOL... -- COMMAND ARGS...
set -euo pipefail
tools=()
while [[ $# -gt 0 && "$1" != "--" ]]; do tools+=("$1"); shift; done
[[ $# -gt 1 ]] || { echo "need-tools: usage: need-tools.sh TOOL... -- COMMAND..." >&2; exit 2; }
shift
for t in "${tools[@]}"; do
  if ! command -v "$t" >/dev/null 2>&1; then
    if [[ "${CI:-}" == true ]]; then
      echo "need-tools: FAIL: '$t' not found (scripts/install-deps.sh installs it)"
      exit 1
    fi
    echo "need-tools: SKIP: '$t' not found (scripts/install-deps.sh installs it)"
    exit 77
  fi
done
exec "$@"
