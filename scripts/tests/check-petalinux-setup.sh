#!/usr/bin/env bash
# scripts/petalinux/setup-project.sh against stub petalinux-* commands
# (scripts/tests/petalinux-stub): the files land where PetaLinux reads them,
# with the generated content, the commands run in order with the right
# arguments, and bad input ends with a message and status 2 (a missing
# PetaLinux with status 1).
# Usage: check-petalinux-setup.sh WORKDIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
work=${1:?usage: check-petalinux-setup.sh WORKDIR}
rm -rf "$work"; mkdir -p "$work"
fails=0
check() { if eval "$2"; then echo "check-petalinux: ok   $1"; else echo "check-petalinux: FAIL $1"; fails=$((fails + 1)); fi; }

# what `make vivado` leaves: the XSA and the generated fragments
hw=$work/vivado
tclsh "$root/scripts/hw/gen-hw.tcl" -pairs 2 -out "$hw" >/dev/null
echo xsa > "$hw/elas_zc706.xsa"
mkdir -p "$work/udmabuf"; echo "/* u-dma-buf source */" > "$work/udmabuf/u-dma-buf.c"
echo "binary" > "$work/elas-board"
export PETALINUX_STUB_LOG=$work/commands.log PETALINUX_VER=2023.2
stubpath=$here/petalinux-stub:$PATH
setup=$root/scripts/petalinux/setup-project.sh

PATH=$stubpath "$setup" --hw "$hw" --project "$work/plnx/elas" --udmabuf "$work/udmabuf" \
  --board-tool "$work/elas-board" --build > "$work/setup.log" 2>&1 || { cat "$work/setup.log"; echo "check-petalinux: FAIL setup-project exited $?"; exit 1; }
p=$work/plnx/elas
mu=$p/project-spec/meta-user
check "system-user.dtsi is the generated fragment" "cmp -s '$hw/petalinux/system-user.dtsi' '$mu/recipes-bsp/device-tree/files/system-user.dtsi'"
check "PL nodes removed from the generated device tree" \
  "[[ \$(grep -c '^CONFIG_SUBSYSTEM_REMOVE_PL_DTB=y\$' '$p/project-spec/configs/config') -eq 1 ]] && ! grep -q 'REMOVE_PL_DTB is not set' '$p/project-spec/configs/config'"
check "kernel fragment copied and in SRC_URI" \
  "cmp -s '$hw/petalinux/elas-kernel.cfg' '$mu/recipes-kernel/linux/linux-xlnx/elas-kernel.cfg' && grep -q 'SRC_URI += \"file://elas-kernel.cfg\"' '$mu/recipes-kernel/linux/linux-xlnx_%.bbappend' && grep -q 'FILESEXTRAPATHS:prepend' '$mu/recipes-kernel/linux/linux-xlnx_%.bbappend'"
check "kernel fragment enables UIO and CMA" "grep -q '^CONFIG_UIO_PDRV_GENIRQ=y' '$hw/petalinux/elas-kernel.cfg' && grep -q '^CONFIG_DMA_CMA=y' '$hw/petalinux/elas-kernel.cfg'"
check "u-dma-buf module from the given source, autoloaded, enabled" \
  "cmp -s '$work/udmabuf/u-dma-buf.c' '$mu/recipes-modules/u-dma-buf/files/u-dma-buf.c' && grep -q 'KERNEL_MODULE_AUTOLOAD += \"u-dma-buf\"' '$mu/recipes-modules/u-dma-buf/u-dma-buf.bb' && grep -q 'modules u-dma-buf enabled' '$p/.petalinux-stub-enabled'"
check "board tool installed by an app recipe" \
  "cmp -s '$work/elas-board' '$mu/recipes-apps/elas-board/files/elas-board' && grep -q 'INSANE_SKIP:\${PN}' '$mu/recipes-apps/elas-board/elas-board.bb'"
order=$(cut -d' ' -f1-3 "$PETALINUX_STUB_LOG" | tr '\n' ';')
want="petalinux-create -t project;petalinux-config --get-hw-description=$hw --silentconfig;petalinux-config --silentconfig;petalinux-create -t modules;petalinux-create -t apps;petalinux-build ;petalinux-package --boot --fsbl;"
check "commands in order (create, hw description, config, module, app, build, package)" "[[ '$order' == '$want' ]]"
check "BOOT.BIN packed with the FSBL, the bitstream and U-Boot" "grep -q -- '--fpga images/linux/system.bit --u-boot' '$PETALINUX_STUB_LOG' && [[ -f '$p/images/linux/BOOT.BIN' ]]"

# bad input: a message naming the argument, status 2, nothing created
bad() {  # name expected-status expected-message args...
  local name=$1 st=$2 msg=$3; shift 3
  local out rc=0
  out=$(PATH=$stubpath "$setup" "$@" 2>&1) || rc=$?
  if [[ $rc -eq $st ]] && grep -qF -- "$msg" <<<"$out"; then
    echo "check-petalinux: ok   $name (status $rc: $out)"
  else
    echo "check-petalinux: FAIL $name: status $rc, expected $st with '$msg': $out"; fails=$((fails + 1))
  fi
}
bad "missing --udmabuf" 2 "--udmabuf DIR is required" --hw "$hw" --project "$work/p2"
bad "no u-dma-buf.c" 2 "u-dma-buf.c missing" --hw "$hw" --project "$work/p2" --udmabuf "$work"
bad "existing project" 2 "exists already" --hw "$hw" --project "$p" --udmabuf "$work/udmabuf"
bad "no XSA" 2 "exactly one .xsa" --hw "$work/udmabuf" --project "$work/p2" --udmabuf "$work/udmabuf"
bad "unknown argument" 2 "unknown argument '--bulid'" --bulid
check "nothing created by bad input" "[[ ! -e '$work/p2' ]]"
nopl=$(PATH=/usr/bin:/bin "$setup" --hw "$hw" --project "$work/p3" --udmabuf "$work/udmabuf" 2>&1) && rc=0 || rc=$?
check "no PetaLinux on PATH: status 1 and a hint" '[[ $rc -eq 1 ]] && grep -q "source the settings.sh" <<<"$nopl"'
[[ $fails -eq 0 ]] && echo "check-petalinux: all checks hold" || echo "check-petalinux: $fails check(s) FAILED"
exit $((fails > 0))
