#!/usr/bin/env bash
# Installs what is missing, builds, and runs the test suite with ctest.
#   scripts/test.sh            every test (under a minute on 2 cores, after the build)
#   scripts/test.sh --quick    the quick subset (label "quick")
# Extra arguments after the options go to ctest, e.g. scripts/test.sh -R print.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${GLS_BUILD_DIR:-$root/build}
label=()
if [ "${1:-}" = "--quick" ]; then
  label=(-L quick)
  shift
fi
bash "$root/scripts/setup-debian.sh"
bash "$root/scripts/build.sh"
cd "$build"
ctest --output-on-failure --timeout 300 -j"${GLS_TEST_JOBS:-2}" "${label[@]}" "$@"
