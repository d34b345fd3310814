#!/usr/bin/env bash
# Installs what is missing, builds, and runs the test suite with ctest.
#   scripts/test.sh              every test (a few minutes on 2 cores, most of it the build)
#   scripts/test.sh --quick      the quick subset (label "quick")
#   scripts/test.sh --sanitize   every test in an ASan+UBSan build (build-asan/)
# Extra arguments after the options go to ctest, e.g. scripts/test.sh -R print.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${GLS_BUILD_DIR:-$root/build}
ctest_args=()
cmake_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) ctest_args+=(-L quick); shift ;;
    --sanitize)
      build=${GLS_BUILD_DIR:-$root/build-asan}
      cmake_args+=(-DGLS_SANITIZE=ON -DGLS_BUILD_BENCH=OFF)
      shift ;;
    *) break ;;
  esac
done
bash "$root/scripts/setup-debian.sh"
GLS_BUILD_DIR="$build" bash "$root/scripts/build.sh" "${cmake_args[@]}"
cd "$build"
ctest --output-on-failure --timeout 300 -j"${GLS_TEST_JOBS:-2}" "${ctest_args[@]}" "$@"
