#!/usr/bin/env bash
# Installs what is missing, builds, and runs glxgears through glstream on the embedded
# default graph (everything local: the app's stream goes to the render SPU). With no
# $DISPLAY, glstream starts a private Xvfb. It renders 600 frames and saves every 100th
# to out/demo/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/setup-debian.sh"
bash "$root/scripts/build.sh"
mkdir -p "$root/out/demo"
exec "$root/build/bin/glstream" run \
  --set render.save_frames="$root/out/demo/frame-%05d.png" \
  --set render.save_which="0,100,200,300,400,500" \
  --set render.exit_after_frames=600 \
  -- glxgears
