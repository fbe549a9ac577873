#!/usr/bin/env bash
# Builds if needed and runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
export SUMO_HOME=/usr/share/sumo
# ccache, where installed, keeps rebuilds of other checkouts and build trees short.
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
[ -f build/CMakeCache.txt ] || cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
