#!/usr/bin/env bash
# Runs one gtest filter of app_tests RUNS times, each alone in its own process, with glibc
# filling freed memory (MALLOC_PERTURB_=165, as ctest does for the Qt 3D suites), and counts
# the failed runs. The log of each failed run is kept in KEEP_DIR (default: a temporary
# folder, printed at the end). Usage:
#   xvfb-run -a -s "-screen 0 1280x1024x24" tools/test-stress.sh [BUILD_DIR] FILTER [RUNS]
# It also counts the runs in which a capture request went unanswered and was asked again
# (app/view/capture.h) and those with Qt 3D's "outside framebuffer" warning. More logging:
# QT_LOGGING_RULES="handcode.render*.debug=true" tools/test-stress.sh ...
# WIDEN=1 preloads tools/capture-race/widen.c, which widens Qt 3D 6.4's capture race (a
# frame graph with more than one leaf below a capture node then fails on almost every run;
# docs/rendering.md, "The capture race").
set -uo pipefail
build=${1:-build}
filter=${2:?usage: test-stress.sh BUILD_DIR FILTER [RUNS]}
runs=${3:-40}
bin="$build/tests/app_tests"
keep=${KEEP_DIR:-$(mktemp -d)}
mkdir -p "$keep"
. "$(dirname "$0")/capture-race/stress-env.sh" # $tmp, a fresh library, $preload (WIDEN=1)
export QT_LOGGING_RULES=${QT_LOGGING_RULES:-handcode.render.capture.debug=true}
failed=0
warned=0
asked=0
for i in $(seq "$runs"); do
    LD_PRELOAD=$preload MALLOC_PERTURB_=165 timeout 120 "$bin" --gtest_filter="$filter" >"$tmp/log" 2>&1
    rc=$?
    grep -q "outside framebuffer" "$tmp/log" && warned=$((warned + 1))
    grep -q "asked again" "$tmp/log" && asked=$((asked + 1))
    if [ "$rc" -ne 0 ]; then
        failed=$((failed + 1))
        cp "$tmp/log" "$keep/run-$i.log"
        echo "run $i: exit $rc: $(grep -v '^\[\|asked again' "$tmp/log" | tail -1)"
    fi
done
echo "$filter${preload:+ (race widened)}: $runs runs, $failed failed, $asked asked a capture again,"
echo "  $warned with 'outside framebuffer' (logs of failed runs: $keep)"
