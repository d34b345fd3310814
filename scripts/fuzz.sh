#!/usr/bin/env bash
# The fuzz session of a full `scripts/test.sh` run: a small clang-14 ASan+UBSan build
# (build-fuzz/, or $GLS_FUZZ_BUILD_DIR) of only the fuzz target, then ctest's
# wire.fuzz_unpacker: $GLS_FUZZ_SECONDS (60) seconds of libFuzzer over the decoder,
# seeded from every packable command and from streams that the launcher of GCC_BUILD_DIR
# records from the test apps (docs/wire-protocol.md §8). The seed tools are GCC_BUILD_DIR's
# too (brought up to date here), so this build needs no packer.
#   scripts/fuzz.sh [GCC_BUILD_DIR]     (default build/; it must be built)
# Exits non-zero on any crash, leak, sanitizer report or timeout, naming the saved input.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
record_build=$(cd "${1:-$root/build}" && pwd)
build=${GLS_FUZZ_BUILD_DIR:-$root/build-fuzz}
if [ ! -x "$record_build/bin/glstream" ]; then
  echo "fuzz.sh: $record_build/bin/glstream is missing: build $record_build first (scripts/build.sh)" >&2
  exit 2
fi
ninja -C "$record_build" -j"${GLS_JOBS:-$(nproc)}" glstream_wire_make_seeds glstream_wire_file_seeds
CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$build" -G Ninja -DGLS_BUILD_FUZZERS=ON -DGLS_SANITIZE=ON \
  -DGLS_BUILD_BENCH=OFF -DGLS_PROGRAMS= -DGLS_SPUS=passthrough -DGLS_TEST_PARTS=wire \
  -DGLS_FUZZ_RECORD_BUILD="$record_build" -DGLS_FUZZ_SECONDS="${GLS_FUZZ_SECONDS:-60}" >/dev/null
ninja -C "$build" -j"${GLS_JOBS:-$(nproc)}" fuzz_unpacker
cd "$build"
ctest -L fuzz --output-on-failure -V  # -V: libFuzzer's final stats (exec/s, coverage) in the log
