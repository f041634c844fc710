#!/usr/bin/env bash
# A PetaLinux project for the ZC706 from the Vivado flow's output
# (docs/hardware.md, "PetaLinux"). Run in a shell where PetaLinux's
# settings.sh has been sourced.
#
# Usage: scripts/petalinux/setup-project.sh --hw DIR --project DIR --udmabuf DIR
#                                           [--board-tool FILE] [--build]
#   --hw DIR          output directory of `make vivado` (DIR/elas_zc706.xsa,
#                     DIR/petalinux/system-user.dtsi, DIR/petalinux/elas-kernel.cfg)
#   --project DIR     the PetaLinux project to create (must not exist)
#   --udmabuf DIR     a directory with u-dma-buf.c, the source of the
#                     u-dma-buf kernel module (ikwzm's u-dma-buf project;
#                     not part of this repository)
#   --board-tool FILE the board tool binary, installed as /usr/bin/elas-board
#   --build           also run petalinux-build and petalinux-package --boot
#
# What it does: petalinux-create (zynq template), petalinux-config
# --get-hw-description, CONFIG_SUBSYSTEM_REMOVE_PL_DTB=y (the fragment owns
# every PL node), the generated system-user.dtsi and kernel fragment, a
# u-dma-buf module recipe (autoloaded), optionally the board tool.
set -euo pipefail

die()   { echo "setup-project: $*" >&2; exit 2; }
fail()  { echo "setup-project: $*" >&2; exit 1; }
step()  { echo "setup-project: $*"; }

hw= project= udmabuf= tool= build=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --hw)         hw=${2:-}; shift 2 || die "--hw needs a directory" ;;
    --project)    project=${2:-}; shift 2 || die "--project needs a directory" ;;
    --udmabuf)    udmabuf=${2:-}; shift 2 || die "--udmabuf needs a directory" ;;
    --board-tool) tool=${2:-}; shift 2 || die "--board-tool needs a file" ;;
    --build)      build=1; shift ;;
    -h|--help)    sed -n '2,22p' "$0"; exit 0 ;;
    *)            die "unknown argument '$1' (see --help)" ;;
  esac
done
[[ -n "$hw" ]]      || die "--hw DIR is required (the output directory of make vivado)"
[[ -n "$project" ]] || die "--project DIR is required"
[[ -n "$udmabuf" ]] || die "--udmabuf DIR is required (a directory holding u-dma-buf.c)"
hw=$(cd "$hw" 2>/dev/null && pwd) || die "--hw: no directory '$hw'"
xsa=$(ls "$hw"/*.xsa 2>/dev/null || true)
[[ $(echo "$xsa" | grep -c .) -eq 1 ]] || die "--hw: expected exactly one .xsa in $hw, found: ${xsa:-none}"
dtsi=$hw/petalinux/system-user.dtsi
kcfg=$hw/petalinux/elas-kernel.cfg
[[ -f "$dtsi" ]] || die "--hw: $dtsi missing (written by the Vivado flow)"
[[ -f "$kcfg" ]] || die "--hw: $kcfg missing (written by the Vivado flow)"
[[ -f "$udmabuf/u-dma-buf.c" ]] || die "--udmabuf: $udmabuf/u-dma-buf.c missing"
[[ -z "$tool" || -f "$tool" ]] || die "--board-tool: $tool is not a file"
[[ ! -e "$project" ]] || die "--project: $project exists already"
for t in petalinux-create petalinux-config petalinux-build petalinux-package; do
  command -v "$t" >/dev/null 2>&1 || fail "$t not found: source the settings.sh of a PetaLinux installation first"
done

# Bitbake override syntax: ':' since PetaLinux 2022.1 (Yocto honister), '_' before.
ver=${PETALINUX_VER:-2023.2}
if [[ "${ver%%.*}" -ge 2022 ]]; then ov=":"; else ov="_"; fi

parent=$(dirname "$project")
name=$(basename "$project")
mkdir -p "$parent"
parent=$(cd "$parent" && pwd)
project=$parent/$name
step "creating $project (PetaLinux $ver)"
(cd "$parent" && petalinux-create -t project --template zynq --name "$name")
cd "$project"
step "hardware description $xsa"
petalinux-config --get-hw-description="$hw" --silentconfig

# No PL nodes from the device-tree generator: system-user.dtsi defines them
# (as generic-uio, so the kernel's xilinx_dma driver does not claim the DMAs).
cfg=project-spec/configs/config
[[ -f "$cfg" ]] || fail "$cfg missing after petalinux-config"
sed -i -e '/CONFIG_SUBSYSTEM_REMOVE_PL_DTB[ =]/d' -e '/CONFIG_SUBSYSTEM_FPGA_MANAGER[ =]/d' "$cfg"
printf 'CONFIG_SUBSYSTEM_REMOVE_PL_DTB=y\n# CONFIG_SUBSYSTEM_FPGA_MANAGER is not set\n' >> "$cfg"
petalinux-config --silentconfig

dt=project-spec/meta-user/recipes-bsp/device-tree/files
[[ -d "$dt" ]] || fail "$dt missing in the project template"
cp "$dtsi" "$dt/system-user.dtsi"
step "device tree: $dt/system-user.dtsi"

kdir=project-spec/meta-user/recipes-kernel/linux
mkdir -p "$kdir/linux-xlnx"
cp "$kcfg" "$kdir/linux-xlnx/elas-kernel.cfg"
bbappend=$kdir/linux-xlnx_%.bbappend
if [[ ! -f "$bbappend" ]]; then
  printf 'FILESEXTRAPATHS%sprepend := "${THISDIR}/${PN}:"\n' "$ov" > "$bbappend"
fi
echo 'SRC_URI += "file://elas-kernel.cfg"' >> "$bbappend"
step "kernel: $kdir/linux-xlnx/elas-kernel.cfg (UIO, CMA)"

petalinux-create -t modules --name u-dma-buf --enable
mod=project-spec/meta-user/recipes-modules/u-dma-buf
[[ -d "$mod/files" ]] || fail "$mod/files missing after petalinux-create -t modules"
cp "$udmabuf/u-dma-buf.c" "$mod/files/u-dma-buf.c"
echo 'KERNEL_MODULE_AUTOLOAD += "u-dma-buf"' >> "$mod/u-dma-buf.bb"
step "u-dma-buf module: $mod (autoloaded)"

if [[ -n "$tool" ]]; then
  petalinux-create -t apps --template install --name elas-board --enable
  app=project-spec/meta-user/recipes-apps/elas-board
  [[ -d "$app/files" ]] || fail "$app/files missing after petalinux-create -t apps"
  rm -f "$app/files/elas-board"
  cp "$tool" "$app/files/elas-board"
  # a binary built outside bitbake: do not insist on bitbake's LDFLAGS
  printf 'INSANE_SKIP%s${PN} += "ldflags already-stripped"\n' "$ov" >> "$app/elas-board.bb"
  step "board tool: $app (/usr/bin/elas-board)"
fi

if [[ $build -eq 1 ]]; then
  step "petalinux-build (takes an hour or more the first time)"
  petalinux-build
  petalinux-package --boot --fsbl images/linux/zynq_fsbl.elf --fpga images/linux/system.bit --u-boot --force
  step "done: copy images/linux/{BOOT.BIN,image.ub,boot.scr} to the SD card's FAT partition"
else
  step "done: cd $project && petalinux-build && petalinux-package --boot --fsbl images/linux/zynq_fsbl.elf --fpga images/linux/system.bit --u-boot --force"
fi
