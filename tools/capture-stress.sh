#!/usr/bin/env bash
# Runs `handcode-cli sheet` of the numbers (21 entries, most of them motions: about 35
# pictures) RUNS times in a row, and counts the runs that failed and the runs in which a
# capture request went unanswered and was asked again (app/view/capture.h). Usage:
#   xvfb-run -a -s "-screen 0 1280x1024x24" tools/capture-stress.sh [BUILD_DIR] [RUNS]
# Each run gets a fresh library in a temporary XDG_DATA_HOME. WIDEN=1 preloads
# tools/capture-race/widen.c, as tools/test-stress.sh does.
set -uo pipefail
build=${1:-build}
runs=${2:-20}
cli="$build/app/cli/handcode-cli"
. "$(dirname "$0")/capture-race/stress-env.sh" # $tmp, a fresh library, $preload (WIDEN=1)
failed=0
asked=0
for i in $(seq "$runs"); do
    LD_PRELOAD=$preload QT_LOGGING_RULES="handcode.render.capture.debug=true" timeout 120 "$cli" --verbose sheet \
        --category number -o "$tmp/sheet.png" --columns 7 --size 96x96 >/dev/null 2>"$tmp/err"
    rc=$?
    again=$(grep -c "asked again" "$tmp/err")
    [ "$again" -gt 0 ] && asked=$((asked + 1))
    if [ "$rc" -ne 0 ]; then
        failed=$((failed + 1))
        echo "run $i: exit $rc: $(grep -v 'asked again' "$tmp/err" | tail -1)"
    fi
done
echo "$runs runs${preload:+ (race widened)}: $failed failed, $asked asked a capture again"
