#!/usr/bin/env bash
# `make synth-estimate`: Yosys 0.23 `synth_xilinx -family xc7 -flatten` of each
# accelerator top at its synthesis defaults; prints the counts and writes
# <outdir>/<top>.json with {"lut", "ff", "ramb18", "ramb36", "dsp", "lut_pct",
# "ff_pct", "bram_pct", "depth"} against the XC7Z045 (218,600 LUT, 437,200
# FF, 545 RAMB36, 900 DSP). depth = LUT/CARRY4/MUXF levels of the longest
# register-to-register path (TOOLCHAIN.md: ltp after deleting flops, RAMs,
# DSPs). bram_pct counts a RAMB18 as half a RAMB36.
# Each core is synthesized through its Verilog-2001 wrapper for Vivado
# (rtl/wrap/<top>_wrap.v, flattened away: the same netlist), so the
# wrappers cannot rot; the results keep the core's name. The core's sources
# are its source list rtl/<dir>/<top>.f (scripts/rtl-sources.sh), the same
# list Verilator and scripts/lint.sh read.
# SYNTH_CHPARAM="-set Name Value ..." overrides parameters of the synthesized
# top (scripts/hw/resource-table.sh uses it for its window sweep).
# The JSON also names the commit measured ("commit": short hash, with a "+"
# when rtl/ or this script differ from it), so a table of estimates made at
# different times says which RTL each row is.
# Usage: scripts/synth-estimate.sh [outdir] [top...]   (default: all tops)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/build/synth}
shift || true
mkdir -p "$out"
commit=$(git -C "$root" rev-parse --short=7 HEAD 2>/dev/null || echo unknown)
if [[ $commit != unknown && -n $(git -C "$root" status --porcelain -- rtl scripts/synth-estimate.sh) ]]; then
  commit="$commit+"
fi

# top  directory of its source list rtl/<dir>/<top>.f  [chparam overrides]
TOPS=(
  "elas_support support"
  "elas_dense dense"
)

want=("$@")
selected() {
  [[ ${#want[@]} -eq 0 ]] && return 0
  local t
  for t in "${want[@]}"; do [[ "$t" == "$1" ]] && return 0; done
  return 1
}

for entry in "${TOPS[@]}"; do
  read -r top dir params <<<"$entry"
  selected "$top" || continue
  srcs=$("$root"/scripts/rtl-sources.sh "$root/rtl/$dir/$top.f")
  synth_top=$top wrap=
  if [[ -f "$root/rtl/wrap/${top}_wrap.v" ]]; then
    synth_top=${top}_wrap wrap="read_verilog $root/rtl/wrap/${top}_wrap.v;"
  fi
  params="${params:-} ${SYNTH_CHPARAM:-}"
  params=${params## }
  log="$out/$top.log"
  echo "synth-estimate: $top via $synth_top ${params:+($params) }(log: $log) ..."
  start=$(date +%s)
  yosys -q -l "$log" -p "
    read_verilog -sv -D SYNTHESIS -I $root/rtl/common $(echo $srcs);
    $wrap
    ${params:+chparam $params $synth_top;}
    synth_xilinx -family xc7 -top $synth_top -flatten -noiopad -noclkbuf;
    tee -o $out/$top.stat stat -tech xilinx;
    delete t:FD* t:RAMB* t:SRL* t:RAM* t:DSP48E1;
    tee -o $out/$top.ltp ltp -noff" >/dev/null
  secs=$(( $(date +%s) - start ))
  python3 - "$out" "$top" "$secs" "$commit" <<'PY'
import json, re, sys
out, top, secs, commit = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
stat = open(f"{out}/{top}.stat").read()
cells = {m.group(1): int(m.group(2)) for m in re.finditer(r"^\s+(\S+)\s+(\d+)\s*$", stat, re.M)}
lut = sum(v for k, v in cells.items() if re.fullmatch(r"LUT[1-6]", k))
ff = sum(v for k, v in cells.items() if re.fullmatch(r"FD[A-Z]*", k))
ramb18 = sum(v for k, v in cells.items() if k.startswith("RAMB18"))
ramb36 = sum(v for k, v in cells.items() if k.startswith("RAMB36"))
dsp = sum(v for k, v in cells.items() if k.startswith("DSP48"))
lutram = sum(v for k, v in cells.items() if k.startswith("RAM") and not k.startswith("RAMB"))
srl = sum(v for k, v in cells.items() if k.startswith("SRL"))
m = re.findall(r"length=(\d+)", open(f"{out}/{top}.ltp").read())
depth = int(m[-1]) if m else -1
res = {"top": top, "lut": lut, "ff": ff, "ramb18": ramb18, "ramb36": ramb36, "dsp": dsp,
       "lut_pct": round(100.0 * lut / 218600, 2), "ff_pct": round(100.0 * ff / 437200, 2),
       "bram_pct": round(100.0 * (ramb36 + ramb18 / 2) / 545, 2), "depth": depth,
       "lutram": lutram, "srl": srl, "yosys_seconds": secs, "commit": commit}
json.dump(res, open(f"{out}/{top}.json", "w"), indent=2)
print(json.dumps(res))
PY
done
