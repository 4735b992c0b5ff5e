#!/usr/bin/env bash
# Configures and builds heavesim (Release) in build/ after installing missing dependencies.
#   BUILD_DIR=... CMAKE_ARGS="..." scripts/build.sh [extra cmake --build args]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$here/build}"
"$here/scripts/install-deps.sh"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release ${CMAKE_ARGS:-} >&2
fi
cmake --build "$build" -j "$(nproc)" "$@" >&2
