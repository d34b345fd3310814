#!/usr/bin/env bash
# Installs what is missing, builds, and runs the test suite with ctest.
#   scripts/test.sh              every test (a few minutes on 2 cores, most of it the build)
#   scripts/test.sh --quick      the quick subset (label "quick")
#   scripts/test.sh --sanitize   every test in an ASan+UBSan build (build-asan/)
# Extra arguments after the options go to ctest, e.g. scripts/test.sh -R print.
# A full run (no option, no ctest arguments) ends with scripts/fuzz.sh: a minute of
# libFuzzer over the wire decoder in a clang-14 ASan+UBSan build (build-fuzz/).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${GLS_BUILD_DIR:-$root/build}
ctest_args=()
cmake_args=()
fuzz=1
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) ctest_args+=(-L quick); fuzz=0; shift ;;
    --sanitize)
      build=${GLS_BUILD_DIR:-$root/build-asan}
      cmake_args+=(-DGLS_SANITIZE=ON -DGLS_BUILD_BENCH=OFF)
      fuzz=0
      shift ;;
    *) break ;;
  esac
done
bash "$root/scripts/setup-debian.sh"
GLS_BUILD_DIR="$build" bash "$root/scripts/build.sh" "${cmake_args[@]}"
cd "$build"
[ $# -eq 0 ] || fuzz=0
ctest --output-on-failure --timeout 300 -j"${GLS_TEST_JOBS:-2}" "${ctest_args[@]}" "$@"
if [ "$fuzz" -eq 1 ]; then
  bash "$root/scripts/fuzz.sh" "$build"
fi
