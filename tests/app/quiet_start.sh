#!/usr/bin/env bash
# The desktop app says nothing on stderr: not for --version, not for a start and a quit
# (Ctrl+Q, typed by a real X client) with XDG_RUNTIME_DIR unset, the case Qt complains about.
# Qt's log reaches stderr only with --verbose. Run under Xvfb:
#   xvfb-run -a -s "-screen 0 1280x1024x24" tests/app/quiet_start.sh build/app/desktop/handcode
set -euo pipefail
app=${1:?usage: quiet_start.sh path/to/handcode}
. "$(dirname "$0")/x_client.sh"
unset XDG_RUNTIME_DIR

"$app" --version >"$work/version.out" 2>"$work/version.err"
grep -q '^handcode ' "$work/version.out" || { echo "--version printed:"; cat "$work/version.out"; exit 1; }
[ ! -s "$work/version.err" ] || { echo "--version wrote to stderr:"; cat "$work/version.err"; exit 1; }

# Starts the app with "$@", waits for its window, quits it with Ctrl+Q typed as a user would
# (XTEST, to the focused window) and checks it said nothing on stderr ($1 of the message).
start_and_quit() {
  local what=$1
  shift
  "$app" --db "$work/lib.sqlite" "$@" >"$work/app.out" 2>"$work/app.err" &
  pid=$!
  find_window
  sleep 3 # the first frames, the library, the lessons
  xdotool windowactivate --sync "$win" 2>/dev/null || xdotool windowfocus --sync "$win" 2>/dev/null || true
  eval "$(xdotool getwindowgeometry --shell "$win")"
  xdotool mousemove --window "$win" $((WIDTH / 2)) $((HEIGHT / 2)) click 1
  xdotool key ctrl+q
  for _ in $(seq 1 100); do
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  if kill -0 "$pid" 2>/dev/null; then echo "$what: the app did not quit on Ctrl+Q"; exit 1; fi
  wait "$pid" || { echo "$what: the app quit with status $?"; cat "$work/app.err"; exit 1; }
  pid=""
  [ ! -s "$work/app.err" ] || { echo "$what wrote to stderr:"; cat "$work/app.err"; exit 1; }
}

start_and_quit "a start and a quit"
# --student NAME --lesson FILE: student mode at once, the lesson started (nothing to report).
start_and_quit "--student --lesson" --student Tess \
  --lesson "$(dirname "$0")/../../lessons/02_alphabet_a_to_i.lua"
# the student was added to the library file
command -v sqlite3 >/dev/null && { sqlite3 "$work/lib.sqlite" "SELECT name FROM student" | grep -qx Tess ||
  { echo "no student Tess in the library"; exit 1; }; }
# --lesson alone is refused, with a message
if "$app" --lesson x.lua >/dev/null 2>"$work/lesson.err"; then echo "--lesson without --student ran"; exit 1; fi
grep -q -- "--lesson needs --student" "$work/lesson.err" || { cat "$work/lesson.err"; exit 1; }
echo "quiet start: nothing on stderr for --version, a start and a quit, nor --student --lesson"
