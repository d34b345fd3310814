#!/usr/bin/env bash
# Installs every Debian 12 package glstream needs to build, test and benchmark.
# Run as root (CI runs as root); elsewhere it uses sudo.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config python3 git
  khronos-api libgl-dev libegl-dev libx11-dev libosmesa6-dev
  libgl1-mesa-dri libegl-mesa0 libglx-mesa0 mesa-utils glmark2-x11
  libffi-dev libzmq3-dev cppzmq-dev libtomlplusplus-dev libcli11-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev libpng-dev
  xvfb xauth x11-utils
  clang-14 libclang-rt-14-dev
  llvm-14  # llvm-symbolizer: the fuzz session's sanitizer reports name functions and lines
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "setup: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
