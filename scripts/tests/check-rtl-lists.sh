#!/usr/bin/env bash
# ctest rtl.source_lists: the source lists rtl/<dir>/elas_<dir>.f are whole
# and true. Every entry exists (and none twice in a list), packages come
# first, every .sv under rtl/ is in at least one list (or is named in
# BLOCK_TEST_ONLY below: a block tested alone that no top uses yet), and
# every wrapper rtl/wrap/<top>_wrap.v has its core's list.
# Usage: check-rtl-lists.sh [rtl dir]        (default: the repository's)
#        check-rtl-lists.sh --self-test      (the check catches a stray
#        file and a missing entry in a copy of rtl/)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)

# Files under rtl/ that are in no top's list on purpose (relative to rtl/).
BLOCK_TEST_ONLY=()

if [[ "${1:-}" == --self-test ]]; then
  tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
  cp -r "$root/rtl" "$tmp/rtl"
  "$0" "$tmp/rtl" >/dev/null || { echo "self-test: the copy of rtl/ fails already"; exit 1; }
  echo "module stray_block; endmodule" > "$tmp/rtl/common/stray_block.sv"
  if "$0" "$tmp/rtl" >/dev/null 2>&1; then echo "self-test: an unlisted file was not caught"; exit 1; fi
  rm "$tmp/rtl/common/stray_block.sv"
  echo "../common/no_such_block.sv" >> "$tmp/rtl/dense/elas_dense.f"
  if "$0" "$tmp/rtl" >/dev/null 2>&1; then echo "self-test: a missing entry was not caught"; exit 1; fi
  echo "self-test: ok (stray file and missing entry caught)"
  exit 0
fi

rtl=$(cd "${1:-$root/rtl}" && pwd)
fail=0
listed=$(mktemp); trap 'rm -f "$listed"' EXIT
lists=("$rtl"/*/elas_*.f)
[[ -f "${lists[0]}" ]] || { echo "source lists: none under $rtl"; exit 1; }
for list in "${lists[@]}"; do
  name=${list#$rtl/}
  if ! srcs=$("$root/scripts/rtl-sources.sh" "$list"); then
    echo "source lists: $name has an entry that does not exist"; fail=1; continue
  fi
  dups=$(sort <<<"$srcs" | uniq -d)
  [[ -z "$dups" ]] || { echo "source lists: $name names twice: $dups"; fail=1; }
  if grep -n '' <<<"$srcs" | awk -F: '/_pkg\.sv$/ { if (seen) bad = 1 } !/_pkg\.sv$/ { seen = 1 } END { exit !bad }'; then
    echo "source lists: $name: a package after a module (packages first)"; fail=1
  fi
  top=$(basename "$list" .f)
  [[ "$(tail -1 <<<"$srcs")" == */$top.sv ]] || { echo "source lists: $name does not end with $top.sv"; fail=1; }
  echo "$srcs" >> "$listed"
  echo "source lists: $name: $(wc -l <<<"$srcs") files ok"
done
while read -r f; do
  rel=${f#$rtl/}
  grep -qxF "$f" "$listed" && continue
  for b in "${BLOCK_TEST_ONLY[@]}"; do [[ "$rel" == "$b" ]] && continue 2; done
  echo "source lists: rtl/$rel is in no list (add it to its top's .f or to BLOCK_TEST_ONLY)"; fail=1
done < <(find "$rtl" -name '*.sv' | sort)
for w in "$rtl"/wrap/*_wrap.v; do
  [[ -f "$w" ]] || continue
  core=$(basename "$w" _wrap.v)
  [[ -f "$rtl/${core#elas_}/$core.f" ]] || { echo "source lists: wrapper rtl/wrap/$(basename "$w") has no list rtl/${core#elas_}/$core.f"; fail=1; }
done
[[ $fail -eq 0 ]] && echo "source lists: every rtl/ source is listed"
exit $fail
