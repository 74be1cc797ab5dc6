#!/usr/bin/env bash
# CPU time of one command by shared library, averaged over RUNS runs (perf record at 999 Hz,
# so one sample is ~1 ms of one thread). Run it under a display with OpenGL, e.g.
#   xvfb-run -a -s "-screen 0 1280x1024x24" bench/startup/cpu_by_library.sh 4 \
#       build/app/cli/handcode-cli render 0S0 -o /tmp/x.png --size 600x600
# Under llvmpipe: libLLVM is shader compilation, "[JIT]" the compiled shaders drawing,
# libQt6ShaderTools Qt's shader baking (docs/rendering.md, "Start-up"). The desktop app up to
# its first frame: STOP_AFTER="first frame" HANDCODE_STARTUP_TIMING=1 ... cpu_by_library.sh 4 \
#     build/app/desktop/handcode (perf_until.sh)
set -euo pipefail
runs=$1
shift
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for i in $(seq "$runs"); do
    "$(dirname "$0")/perf_until.sh" "$tmp/$i.data" -F 999 -- "$@"
    perf report -i "$tmp/$i.data" --sort dso --stdio -F sample,dso 2>/dev/null |
        grep -v '^#' | grep -v '^$' >>"$tmp/all"
done
awk -v runs="$runs" '{ n[$2] += $1; t += $1 }
    END { printf "total %d ms per run\n", t / runs
          for (d in n) if (n[d] / runs >= 5) printf "%6d ms  %s\n", n[d] / runs, d }' "$tmp/all" |
    sort -k1,1 -rn
