#!/usr/bin/env bash
# A real X client drives the desktop app: xdotool types hotkeys into the window, and the app
# (HANDCODE_POSE_FILE) writes its compact code after every pose change. Checks the hand moves
# with lower case and comes back with the capitals. Run under Xvfb:
#   xvfb-run -a -s "-screen 0 1280x1024x24" tests/app/xdotool_hotkeys.sh build/app/desktop/handcode
# SCREENSHOT_DIR=dir also saves the window, neutral and mid-authoring (docs/screenshots/).
set -euo pipefail
app=${1:?usage: xdotool_hotkeys.sh path/to/handcode}
. "$(dirname "$0")/x_client.sh"
export HANDCODE_POSE_FILE=$work/pose.txt
"$app" --db "$work/lib.sqlite" >"$work/app.log" 2>&1 &
pid=$!

# Waits until the pose file holds $1 (the compact code; "" for neutral).
expect_code() {
  for _ in $(seq 1 100); do
    if [ -f "$HANDCODE_POSE_FILE" ] && [ "$(cat "$HANDCODE_POSE_FILE")" = "$1" ]; then return 0; fi
    sleep 0.1
  done
  echo "expected code '$1', the app wrote '$(cat "$HANDCODE_POSE_FILE" 2>/dev/null)'"; return 1
}
shot() {
  [ -n "${SCREENSHOT_DIR:-}" ] || return 0
  sleep 1.5 # let the view render the last pose
  import -window "$win" "$SCREENSHOT_DIR/$1.png"
}

find_window
sleep 3 # the hand mesh is built on start

# Focus the 3D view: click in the middle of the window's view area.
xdotool windowactivate --sync "$win" 2>/dev/null || xdotool windowfocus --sync "$win"
eval "$(xdotool getwindowgeometry --shell "$win")"
xdotool mousemove --window "$win" $((WIDTH / 2 - 60)) $((HEIGHT / 2)) click 1
shot neutral

xdotool key --delay 30 e e e f f f f f f f g g i i j j j j j j j k k
expect_code "e3f7g2i2j7k2"
shot authoring
xdotool key --delay 30 E E E F F F F F F F G G I I J J J J J J J K K
expect_code ""
echo "xdotool hotkeys: the hand moved and came back"
