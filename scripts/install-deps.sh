#!/usr/bin/env bash
# Installs the Debian 12 packages elas-soc needs, only those missing.
# Idempotent; non-interactive. Usage: scripts/install-deps.sh [--cross]
set -euo pipefail

# tcl and device-tree-compiler: the checks of the Vivado/PetaLinux scripts
# (tclsh runs them against a stub, dtc compiles the device-tree fragment).
packages=(verilator yosys g++ make cmake ninja-build catch2 libfmt-dev libopencv-dev
          libcli11-dev nlohmann-json3-dev opencv-doc tcl device-tree-compiler)
if [[ "${1:-}" == "--cross" ]]; then
  packages+=(g++-arm-linux-gnueabihf qemu-user)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "deps: installing ${missing[*]}"
if [[ $(id -u) -ne 0 ]]; then
  if command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
    SUDO=sudo
  else
    echo "deps: not root. Run as root:" >&2
    echo "  sudo apt-get update && sudo apt-get install -y --no-install-recommends ${missing[*]}" >&2
    exit 1
  fi
else
  SUDO=
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
# --no-install-recommends: otherwise OpenCV pulls in a Java runtime.
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
