#!/usr/bin/env bash
# perf record of one command, stopped (SIGINT) once its output matches STOP_AFTER if that is
# set: the desktop app runs until closed, so its start-up is recorded up to the line
# "first frame after N ms" (HANDCODE_STARTUP_TIMING=1). Used by cpu_by_library.sh and
# llvm_call_sites.sh. Usage: perf_until.sh OUT.data PERF-RECORD-OPTIONS... -- COMMAND...
set -uo pipefail
out=$1
shift
opts=()
while [ "$1" != "--" ]; do
    opts+=("$1")
    shift
done
shift
if [ -z "${STOP_AFTER:-}" ]; then
    perf record -q "${opts[@]}" -o "$out" -- "$@" >/dev/null 2>&1
    exit 0
fi
log=$(mktemp)
trap 'rm -f "$log"' EXIT
perf record -q "${opts[@]}" -o "$out" -- "$@" >"$log" 2>&1 &
perf=$!
for _ in $(seq 600); do
    grep -q -- "$STOP_AFTER" "$log" && break
    sleep 0.05
done
pkill -INT -P "$perf" 2>/dev/null # the command, perf's child; perf then writes its file
wait "$perf" 2>/dev/null
exit 0
