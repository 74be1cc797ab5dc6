#!/usr/bin/env bash
# Start-up ratios against the minimal Qt 3D capture program (bench/startup/
# qt3d_capture_baseline.cpp), all in one run on one Xvfb display started first, so that its
# own start-up is not counted. Usage: bench/startup/compare.sh [BUILD_DIR] [RUNS]
#   handcode-cli render of one 600x600 pose / baseline capturing one 600x600 frame:
#     whole-process wall time (mean of RUNS)
#   desktop app first frame / baseline first frame in a window the size of the app's 3D view:
#     the "first frame after N ms" (from the start of main) each prints
# The programs take turns within every round, so a change in the machine's load hits all of
# them alike; one warm-up round (not counted) creates the library and fills the file cache.
# Needs Xvfb and /usr/bin/time (GNU time); the build dir must have handcode-cli, handcode and qt3d_capture_baseline.
set -euo pipefail
build=${1:-build}
runs=${2:-5}
tmp=$(mktemp -d)
# -displayfd: the server takes a free display number, so concurrent runs do not collide.
Xvfb -displayfd 3 -screen 0 1280x1024x24 3>"$tmp/display" >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; rm -rf "$tmp"' EXIT
for _ in $(seq 100); do
    [ -s "$tmp/display" ] && break
    sleep 0.05
done
export DISPLAY=:$(cat "$tmp/display") XDG_RUNTIME_DIR=$tmp XDG_DATA_HOME=$tmp/data \
    XDG_CONFIG_HOME=$tmp/config

baseline="$build/bench/startup/qt3d_capture_baseline"
cli="$build/app/cli/handcode-cli"
app="$build/app/desktop/handcode"

now() { date +%s%N; }
wall_ms() { # command... : wall time of one run, in ms (its CPU time, in ms, in $tmp/cpu)
    local t0 t1
    t0=$(now)
    /usr/bin/time -f "%U %S" -o "$tmp/time" "$@" >/dev/null 2>&1
    t1=$(now)
    awk '{printf "%d", ($1 + $2) * 1000}' "$tmp/time" >"$tmp/cpu"
    echo $(((t1 - t0) / 1000000))
}
first_frame_ms() { # command... : the "first frame after N ms" it prints (it is then stopped)
    local ms="" pid
    "$@" >"$tmp/out" 2>&1 &
    pid=$!
    for _ in $(seq 600); do
        ms=$(sed -n 's/.*first frame after \([0-9]*\) ms.*/\1/p' "$tmp/out" | head -1)
        [ -n "$ms" ] && break
        sleep 0.05
    done
    sleep 0.1 # the app prints its view size just after
    kill "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
    echo "${ms:-0}"
}

echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
# Warm-up round; it also tells the size of the app's 3D view.
wall_ms "$baseline" "$tmp/base.png" 600x600 >/dev/null
wall_ms "$cli" render 0S0 -o "$tmp/cli.png" --size 600x600 --view front >/dev/null
HANDCODE_STARTUP_TIMING=1 first_frame_ms "$app" >/dev/null
view=$(sed -n 's/.*3D view \([0-9]*x[0-9]*\).*/\1/p' "$tmp/out" | head -1)
view=${view:-600x600}

base_wall=0 cli_wall=0 base_cpu=0 cli_cpu=0 base_first=0 app_first=0
for i in $(seq "$runs"); do
    b=$(wall_ms "$baseline" "$tmp/base.png" 600x600)
    bc=$(cat "$tmp/cpu")
    c=$(wall_ms "$cli" render 0S0 -o "$tmp/cli.png" --size 600x600 --view front)
    cc=$(cat "$tmp/cpu")
    bf=$(first_frame_ms "$baseline" "$tmp/base2.png" "$view")
    af=$(HANDCODE_STARTUP_TIMING=1 first_frame_ms "$app")
    echo "round $i: baseline ${b} ms (cpu ${bc}), cli ${c} ms (cpu ${cc});" \
        "baseline first frame ${bf} ms, app ${af} ms"
    base_wall=$((base_wall + b)) cli_wall=$((cli_wall + c))
    base_cpu=$((base_cpu + bc)) cli_cpu=$((cli_cpu + cc))
    base_first=$((base_first + bf)) app_first=$((app_first + af))
done
ratio() { awk "BEGIN{printf \"%.2f\", $1/$2}"; }
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "baseline 600x600: process $((base_wall / runs)) ms"
echo "handcode-cli render 600x600: $((cli_wall / runs)) ms: ratio $(ratio $cli_wall $base_wall) (target <= 1.3)"
echo "  CPU time (user + sys, all threads): baseline $((base_cpu / runs)) ms, cli $((cli_cpu / runs)) ms: ratio $(ratio $cli_cpu $base_cpu)"
echo "baseline ${view} (the app's 3D view): first frame $((base_first / runs)) ms"
echo "handcode first frame $((app_first / runs)) ms: ratio $(ratio $app_first $base_first) (target <= 1.3)"
