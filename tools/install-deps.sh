#!/usr/bin/env bash
# Installs the Debian 12 packages Handcode builds and tests with (only those missing).
set -euo pipefail

PACKAGES=(
  cmake ninja-build g++ pkg-config
  qt6-base-dev qt6-3d-dev qt6-qpa-plugins
  qt6-3d-defaultgeometryloader-plugin qt6-3d-gltfsceneio-plugin
  libglm-dev libsqlite3-dev sqlite3 liblua5.4-dev libarchive-dev lua-check libtinygltf-dev
  libgtest-dev libbenchmark-dev
  xvfb xauth libgl1-mesa-dri fonts-dejavu-core xdotool
  clang libclang-rt-14-dev
  dpkg-dev desktop-file-utils appstream
  nodejs # tests/interop: the glTF validator and three.js, fetched from npm at test time
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
command -v npm >/dev/null || missing+=(npm) # unless Node.js brought its own npm
if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi
