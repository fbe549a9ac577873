#!/usr/bin/env bash
# Installs the Debian 12 packages SHM-Traffic needs and builds it (Release) into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
PACKAGES=(build-essential cmake sumo sumo-tools libeigen3-dev libopencv-dev libyaml-cpp-dev catch2
          libcli11-dev nlohmann-json3-dev python3-matplotlib libopenmpi-dev openmpi-bin
          pybind11-dev python3-dev python3-numpy python3-torch python3-cloudpickle python3-typing-extensions
          libproj-dev gdal-bin libsqlite3-dev)
missing=()
for p in "${PACKAGES[@]}"; do dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
export SUMO_HOME=/usr/share/sumo
# ccache, where installed, keeps rebuilds of other checkouts and build trees short.
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
cmake --build build -j"$(nproc)"
