#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite:
#  1. the full build (app, CLI, libraries, developer tools) and every ctest suite (the Qt 3D ones under Xvfb);
#  2. the core, db and scripting tests again with AddressSanitizer + UndefinedBehaviorSanitizer (clang),
#     with every libFuzzer target (tests/fuzz/) replaying its corpus and fuzzing for
#     HANDCODE_FUZZ_SECONDS (15 s) each.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install-deps.sh"

build=${HANDCODE_BUILD_DIR:-$root/build}
# The developer tools too, so that they keep building warning-free.
HANDCODE_BUILD_DIR=$build "$root/tools/build.sh" -DHANDCODE_TOOLS=ON
# Suites without a display first: core, db, scripting (the Lua sandbox), the fuzz replays, and
# the Debian package built, installed, run and removed (tests/packaging/deb_test.sh).
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" --timeout 300 -LE "app|cli"
# Then the suites that drive Qt 3D on the one Xvfb display, with glibc filling freed memory
# (tests/CMakeLists.txt), so a use of freed memory crashes instead of passing by luck. No
# retry: the Qt 3D failures that needed one came from two frame-graph leaves taking one capture
# request, fixed in app/view/handview.cpp (docs/rendering.md, "The capture race").
xvfb-run -a -s "-screen 0 1280x1024x24" \
  ctest --test-dir "$build" --output-on-failure -j "$(nproc)" --timeout 300 -L "app|cli"

asan=${HANDCODE_ASAN_DIR:-$root/build-asan}
# The skin correctives are the plain build's (fitting them under the sanitizers takes minutes;
# core/mesh/CMakeLists.txt, HANDCODE_PREBUILT_CORRECTIVES).
CC=clang CXX=clang++ cmake -S "$root" -B "$asan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DHANDCODE_APP=OFF -DHANDCODE_BENCH=OFF -DHANDCODE_SANITIZE=ON -DHANDCODE_FUZZ=ON \
  -DHANDCODE_PREBUILT_CORRECTIVES="$build/core/mesh/generated/default_correctives.inc" >/dev/null
cmake --build "$asan" -j "$(nproc)"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir "$asan" --output-on-failure -j "$(nproc)" --timeout 300 -L "core|mesh_fit|db|scripting|fuzz"
