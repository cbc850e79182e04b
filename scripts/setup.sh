#!/usr/bin/env bash
# Installs hbm's build and test dependencies from Debian 12 packages.
# Usage: scripts/setup.sh [--with-chromium] [--with-paraview]
#   --with-chromium: Debian's chromium, for the headless check of hbm post's HTML report
#                    (scripts/run_tests.sh asks for it; the build and hbm itself do not need it)
#   --with-paraview: ParaView, for the states.xdmf check (ctest -L paraview)
set -euo pipefail
pkgs=(g++ cmake ninja-build pkg-config libeigen3-dev libhdf5-dev hdf5-tools libomp-dev libgtest-dev libgmock-dev
      libcli11-dev nlohmann-json3-dev libfmt-dev librsvg2-dev fonts-dejavu-core python3-h5py python3-numpy)
for a in "$@"; do
  case "$a" in
    --with-chromium) pkgs+=(chromium) ;;
    --with-paraview) pkgs+=(paraview) ;;
    *) echo "setup.sh: unknown option '$a' (--with-chromium, --with-paraview)" >&2; exit 1 ;;
  esac
done
missing=()
for p in "${pkgs[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if ((${#missing[@]})); then
  sudo_cmd=""; [[ $(id -u) -ne 0 ]] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}"
fi
