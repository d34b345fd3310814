#!/usr/bin/env bash
# apitrace-compare.sh [BUILD_DIR] [OUT_DIR] [FRAMES]
#
# The same glxgears run (FRAMES frames, default 300, 300x300) recorded by glstream
# (configs/record.toml) and traced by apitrace (`apitrace trace`, then `apitrace trim` to
# the same frames), each under its own private Xvfb; prints file sizes and bytes per call
# for docs/performance.md "Wire protocol". apitrace compresses with snappy; its
# uncompressed size is that of the same trace repacked with zlib, then gunzipped. Ours
# is shown raw and compressed with zstd and lz4 (command-line tools, default levels).
#
# Needs Debian's apitrace, for this benchmark only (not in scripts/setup-debian.sh; CI
# does not run it): apt-get install -y apitrace.
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
out=${2:-$here/out/bench}
frames=${3:-300}
glstream=$build/bin/glstream
bench=$build/bin/glstream_bench_wire
for tool in "$glstream" "$bench"; do
  [ -x "$tool" ] || { echo "apitrace-compare.sh: $tool not found (build first, or pass BUILD_DIR)" >&2; exit 2; }
done
command -v apitrace > /dev/null || { echo "apitrace-compare.sh: apitrace is not installed (apt-get install -y apitrace)" >&2; exit 2; }
mkdir -p "$out"
export vblank_mode=0
xvfb=$here/tests/harness/with-xvfb

# glstream: the app stops itself after $frames frames.
ours=$out/glxgears-$frames.glst
rm -f "$ours"
timeout 300 "$xvfb" "$glstream" run "$here/configs/record.toml" --set "loopback.record=\"$ours\"" \
  --set render.exit_after_frames="$frames" -- glxgears -geometry 300x300 > /dev/null

# apitrace: glxgears runs until the trace holds enough frames (it reports every 5 s,
# ~hundreds of frames per second here); apitrace flushes its trace when the app is
# stopped with SIGTERM. Then the first $frames frames are cut out.
raw_trace=$out/glxgears-full.trace
trace=$out/glxgears-$frames.trace
rm -f "$raw_trace" "$trace"
timeout -s TERM 8 "$xvfb" apitrace trace -o "$raw_trace" glxgears -geometry 300x300 > /dev/null 2>&1 || true
[ -s "$raw_trace" ] || { echo "apitrace-compare.sh: apitrace wrote no trace" >&2; exit 1; }
apitrace trim --frames="0-$((frames - 1))" -o "$trace" "$raw_trace" > /dev/null
trace_calls=$(apitrace dump --color=never "$trace" | grep -cE '^[0-9]+ ')
trace_swaps=$(apitrace dump --color=never "$trace" | grep -cE '^[0-9]+ glXSwapBuffers')
trace_bytes=$(stat -c %s "$trace")
apitrace repack --zlib "$trace" "$out/glxgears-$frames.zlib.trace" > /dev/null
trace_raw=$(gzip -dc < "$out/glxgears-$frames.zlib.trace" | wc -c)

our_calls=$("$bench" --calls 1000 --rounds 1 "$ours" | sed -nE 's/^.*\.glst: ([0-9]+) calls in.*/\1/p')
our_bytes=$(stat -c %s "$ours")
our_zstd=$(zstd -q -c "$ours" | wc -c)
our_lz4=$(lz4 -q -c "$ours" | wc -c)
our_wire=$("$bench" --calls 1000 --rounds 1 "$ours" | sed -nE 's/^re-packed .* ([0-9]+) wire bytes \(([0-9.]+) per call\).*/\1 \2/p')

per() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }
echo "| glxgears, $frames frames | calls | bytes | bytes per call |"
echo "|---|---|---|---|"
echo "| apitrace trace (snappy, as written) | $trace_calls ($trace_swaps swaps) | $trace_bytes | $(per "$trace_bytes" "$trace_calls") |"
echo "| apitrace trace uncompressed | $trace_calls | $trace_raw | $(per "$trace_raw" "$trace_calls") |"
echo "| glstream .glst (one frame per call, raw) | $our_calls | $our_bytes | $(per "$our_bytes" "$our_calls") |"
echo "| glstream .glst, zstd | $our_calls | $our_zstd | $(per "$our_zstd" "$our_calls") |"
echo "| glstream .glst, lz4 | $our_calls | $our_lz4 | $(per "$our_lz4" "$our_calls") |"
echo "| glstream wire, re-packed as send batches it (sinks) | – | ${our_wire% *} | ${our_wire#* } |"
