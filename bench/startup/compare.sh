#!/usr/bin/env bash
# Start-up ratios against the minimal Qt 3D capture program (bench/startup/
# qt3d_capture_baseline.cpp), on one already running Xvfb display so its own start-up is not
# counted. Usage: bench/startup/compare.sh [BUILD_DIR] [RUNS]
#   handcode-cli render of one pose / baseline: whole-process wall time (mean of RUNS)
#   desktop app first frame / baseline first frame: the "first frame after N ms" each prints
# Needs Xvfb; the build dir must have handcode-cli, handcode and qt3d_capture_baseline.
set -euo pipefail
build=${1:-build}
runs=${2:-5}
display=:55
tmp=$(mktemp -d)
Xvfb $display -screen 0 1280x1024x24 >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; rm -rf "$tmp"' EXIT
export DISPLAY=$display XDG_RUNTIME_DIR=$tmp
sleep 1

baseline="$build/bench/startup/qt3d_capture_baseline"
cli="$build/app/cli/handcode-cli"
app="$build/app/desktop/handcode"

now() { date +%s%N; }
mean_ms() { # command... : mean wall time over $runs runs, in ms
    local total=0 t0 t1
    for _ in $(seq "$runs"); do
        t0=$(now)
        "$@" >/dev/null 2>&1
        t1=$(now)
        total=$((total + (t1 - t0) / 1000000))
    done
    echo $((total / runs))
}
first_frame_ms() { # command... : mean of the "first frame after N ms" it prints
    local total=0 ms pid
    for _ in $(seq "$runs"); do
        "$@" >"$tmp/out" 2>&1 &
        pid=$!
        for _ in $(seq 600); do
            ms=$(sed -n 's/.*first frame after \([0-9]*\) ms.*/\1/p' "$tmp/out" | head -1)
            [ -n "$ms" ] && break
            sleep 0.05
        done
        kill "$pid" 2>/dev/null || true
        wait "$pid" 2>/dev/null || true
        total=$((total + ${ms:-0}))
    done
    echo $((total / runs))
}

base_wall=$(mean_ms "$baseline" "$tmp/base.png" 600x600)
cli_wall=$(mean_ms "$cli" render 0S0 -o "$tmp/cli.png" --size 600x600 --view front)
base_first=$(first_frame_ms "$baseline" "$tmp/base2.png" 600x600)
app_first=$(HANDCODE_STARTUP_TIMING=1 XDG_DATA_HOME=$tmp/data first_frame_ms "$app")
echo "baseline process ${base_wall} ms, first frame ${base_first} ms"
echo "handcode-cli render ${cli_wall} ms: ratio $(awk "BEGIN{printf \"%.2f\", $cli_wall/$base_wall}") (target <= 1.3)"
echo "handcode first frame ${app_first} ms: ratio $(awk "BEGIN{printf \"%.2f\", $app_first/$base_first}") (target <= 1.3)"
