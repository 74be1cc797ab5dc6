# Sourced by the tests in which a real X client (xdotool) drives the desktop app: skips (77)
# without xdotool or a display, gives a work folder removed on exit with the app's process,
# and finds the app's window.
command -v xdotool >/dev/null || { echo "xdotool is not installed"; exit 77; }
[ -n "${DISPLAY:-}" ] || { echo "no DISPLAY (run under xvfb-run -a)"; exit 77; }

work=$(mktemp -d)
pid=""
cleanup() { [ -n "$pid" ] && kill "$pid" 2>/dev/null; wait 2>/dev/null; rm -rf "$work"; }
trap cleanup EXIT
export XDG_CONFIG_HOME=$work/config XDG_DATA_HOME=$work/data

# Sets $win to the app's visible main window (waits up to 30 s); fails with the app's log.
find_window() {
  win=""
  for _ in $(seq 1 150); do
    win=$(xdotool search --onlyvisible --name '^Handcode$' 2>/dev/null | head -1 || true)
    [ -n "$win" ] && return 0
    sleep 0.2
  done
  echo "the window did not appear"; cat "$work"/app.* 2>/dev/null; exit 1
}
