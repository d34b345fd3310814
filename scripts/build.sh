#!/usr/bin/env bash
# Configures and builds glstream into build/ (or $GLS_BUILD_DIR). Extra arguments go to
# cmake, e.g. scripts/build.sh -DGLS_SANITIZE=ON.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${GLS_BUILD_DIR:-$root/build}
jobs=${GLS_JOBS:-$(nproc)}
cmake -S "$root" -B "$build" -G Ninja "$@" >/dev/null
ninja -C "$build" -j"$jobs"
