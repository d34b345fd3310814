#!/usr/bin/env bash
# record-mix.sh [BUILD_DIR] [OUT_DIR]
#
# Records the wire streams glstream_bench_wire reads (docs/performance.md "Wire
# protocol"), each under its own private Xvfb (tests/harness/with-xvfb), through
# configs/record.toml (loopback's `record` option, rendering into render):
#   OUT_DIR/glxgears.glst   glxgears, 300 frames, 300x300
#   OUT_DIR/glmark2.glst    glmark2 build, texture and shading scenes, 1 s each, 300x300
# BUILD_DIR defaults to build/, OUT_DIR to out/bench/. Every run is bounded by timeout.
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
out=${2:-$here/out/bench}
glstream=$build/bin/glstream
[ -x "$glstream" ] || { echo "record-mix.sh: $glstream not found (build first, or pass BUILD_DIR)" >&2; exit 2; }
mkdir -p "$out"
export vblank_mode=0

record() {  # record NAME COMMAND...
  local name=$1; shift
  rm -f "$out/$name.glst"
  timeout 300 "$here/tests/harness/with-xvfb" "$glstream" run "$here/configs/record.toml" \
    --set "loopback.record=\"$out/$name.glst\"" "$@"
  echo "record-mix.sh: $out/$name.glst: $(stat -c %s "$out/$name.glst") bytes"
}

record glxgears --set render.exit_after_frames=300 -- glxgears -geometry 300x300
if command -v glmark2 > /dev/null; then
  record glmark2 -- glmark2 -s 300x300 -b build:duration=1 -b texture:duration=1 -b shading:duration=1
else
  echo "record-mix.sh: glmark2 is not installed (scripts/setup-debian.sh); skipped" >&2
fi
