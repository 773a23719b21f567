#!/usr/bin/env bash
# Installs every Debian 12 package Triact needs to build, run and test.
# Idempotent: when everything is installed it prints nothing and exits 0.
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config git
  # core libraries
  libopencv-dev libopencv-contrib-dev libeigen3-dev nlohmann-json3-dev libcli11-dev libnanoflann-dev libpugixml-dev
  # GUI
  qtbase5-dev libqt5opengl5-dev libvtk9-dev libvtk9-qt-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev xvfb xauth libgl1-mesa-dri
  # real stereo pairs with ground truth (Middlebury Aloe) for the stereo test
  opencv-doc
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO="sudo"
fi
echo "install-deps: installing ${#missing[@]} package(s): ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq >/dev/null
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done" >&2
