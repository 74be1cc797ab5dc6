#!/usr/bin/env bash
# The desktop app says nothing on stderr: not for --version, not for a start and a quit
# (Ctrl+Q, typed by a real X client) with XDG_RUNTIME_DIR unset, the case Qt complains about.
# Qt's log reaches stderr only with --verbose. Run under Xvfb:
#   xvfb-run -a -s "-screen 0 1280x1024x24" tests/app/quiet_start.sh build/app/desktop/handcode
set -euo pipefail
app=${1:?usage: quiet_start.sh path/to/handcode}
command -v xdotool >/dev/null || { echo "xdotool is not installed"; exit 77; }
[ -n "${DISPLAY:-}" ] || { echo "no DISPLAY (run under xvfb-run -a)"; exit 77; }

work=$(mktemp -d)
pid=""
cleanup() { [ -n "$pid" ] && kill "$pid" 2>/dev/null; wait 2>/dev/null; rm -rf "$work"; }
trap cleanup EXIT
export XDG_CONFIG_HOME=$work/config XDG_DATA_HOME=$work/data
unset XDG_RUNTIME_DIR

"$app" --version >"$work/version.out" 2>"$work/version.err"
grep -q '^handcode ' "$work/version.out" || { echo "--version printed:"; cat "$work/version.out"; exit 1; }
[ ! -s "$work/version.err" ] || { echo "--version wrote to stderr:"; cat "$work/version.err"; exit 1; }

"$app" --db "$work/lib.sqlite" >"$work/app.out" 2>"$work/app.err" &
pid=$!
win=""
for _ in $(seq 1 150); do
  win=$(xdotool search --onlyvisible --name '^Handcode$' 2>/dev/null | head -1 || true)
  [ -n "$win" ] && break
  sleep 0.2
done
[ -n "$win" ] || { echo "the window did not appear"; cat "$work/app.err"; exit 1; }
sleep 3 # the first frames, the library, the lessons
xdotool windowactivate --sync "$win" 2>/dev/null || xdotool windowfocus --sync "$win"
xdotool key --window "$win" ctrl+q
for _ in $(seq 1 100); do
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
if kill -0 "$pid" 2>/dev/null; then echo "the app did not quit on Ctrl+Q"; exit 1; fi
wait "$pid" || { echo "the app quit with status $?"; cat "$work/app.err"; exit 1; }
pid=""
[ ! -s "$work/app.err" ] || { echo "a start and quit wrote to stderr:"; cat "$work/app.err"; exit 1; }
echo "quiet start: nothing on stderr for --version, nor for a start and a quit"
