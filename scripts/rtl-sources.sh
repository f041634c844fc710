#!/usr/bin/env bash
# The sources of a top from its source list (rtl/<dir>/<top>.f: one path a
# line, relative to the list, `//` comments), one absolute path a line, in
# list order (packages first). For the tools that cannot read a .f
# themselves (Yosys); Verilator reads the list with -F.
# Usage: scripts/rtl-sources.sh <list.f>
set -euo pipefail
list=$1
[[ -f "$list" ]] || { echo "rtl-sources: $list: no such source list" >&2; exit 2; }
dir=$(cd "$(dirname "$list")" && pwd)
sed -e 's|//.*$||' -e 's/^[[:space:]]*//' -e 's/[[:space:]]*$//' "$list" | while read -r f; do
  [[ -z "$f" ]] && continue
  [[ -f "$dir/$f" ]] || { echo "rtl-sources: $list: $f: no such file" >&2; exit 2; }
  echo "$(cd "$(dirname "$dir/$f")" && pwd)/$(basename "$f")"
done
