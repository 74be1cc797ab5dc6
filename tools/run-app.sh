#!/usr/bin/env bash
# Installs what is missing, builds, and starts the desktop app with its built-in library.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install-deps.sh"
"$root/tools/build.sh"
build=${HANDCODE_BUILD_DIR:-$root/build}
if [ -x "$build/app/desktop/handcode" ]; then
  if [ -z "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
    echo "run-app: no display; starting under Xvfb (set DISPLAY to use your screen)"
    exec xvfb-run -a -s "-screen 0 1280x1024x24" "$build/app/desktop/handcode" "$@"
  fi
  exec "$build/app/desktop/handcode" "$@"
fi
# Until the desktop app is built: the command-line tool on the paper's examples.
cli="$build/app/cli/handcode-cli"
"$cli" compact SsssssrrssrrrrrrRrrqqQqqqqToNNnnnooooonnnnnnpnnmmccmmcDDdbbaabaahL
"$cli" vector a4b3c3DhLm4n9o6pq5r9s6T
"$cli" pose a3b5c3hq4r9s4t3
