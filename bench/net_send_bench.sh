#!/bin/sh
# App -> send -> server against raw ZeroMQ, in one run (docs/performance.md §Network):
#   1. glstream_bench_net ipc MiB: raw ZeroMQ bulk and ping-pong, and glstream's
#      connection, on the transport glstream run uses for local servers;
#   2. net_upload natively: Mesa's own cost for the same uploads and glFinish;
#   3. net_upload through configs/send.toml: the real send SPU, server and render SPU
#      with send.shared_memory=auto (arrays through shared memory, the default);
#   4. the same with send.shared_memory=off: arrays through the socket,
#      large ones sent from the app's memory (zero-copy);
#   5. the same with send.zero_copy_bytes=0 too: every array copied into the message
#      (the send SPU before zero-copy sends), for the ratios in the same run.
# usage: bench/net_send_bench.sh BUILD_DIR [MiB]   (starts a private Xvfb without $DISPLAY)
set -eu
build=$(cd "$1" && pwd)
mib=${2:-256}
here=$(cd "$(dirname "$0")/.." && pwd)
if [ -z "${DISPLAY:-}" ]; then exec "$here/tests/harness/with-xvfb" "$0" "$@"; fi
echo "== raw ZeroMQ vs glstream connection"
"$build/bin/glstream_bench_net" ipc "$mib"
echo "== net_upload natively"
"$build/bench/net_upload" --mib "$mib"
echo "== net_upload through configs/send.toml (shared memory)"
"$build/bin/glstream" run "$here/configs/send.toml" --set send.statistics=false --set send.shared_memory=auto \
  -- "$build/bench/net_upload" --mib "$mib"
echo "== net_upload through configs/send.toml, socket zero-copy (send.shared_memory=off)"
"$build/bin/glstream" run "$here/configs/send.toml" --set send.statistics=false --set send.shared_memory=off \
  -- "$build/bench/net_upload" --mib "$mib"
echo "== net_upload through configs/send.toml, arrays copied (send.shared_memory=off send.zero_copy_bytes=0)"
"$build/bin/glstream" run "$here/configs/send.toml" --set send.statistics=false --set send.shared_memory=off \
  --set send.zero_copy_bytes=0 -- "$build/bench/net_upload" --mib "$mib"
