#!/usr/bin/env bash
# Where llvmpipe compiles shaders (LLVM) during one run of a command: its LLVM samples
# (perf, 499 Hz, DWARF call graphs) grouped by the nearest named frames of Qt, Qt 3D or
# Handcode above them. Run it under a display with OpenGL, e.g.
#   xvfb-run -a -s "-screen 0 1280x1024x24" bench/startup/llvm_call_sites.sh \
#       build/app/cli/handcode-cli render 0S0 -o /tmp/x.png --size 600x600
# A site inside QRhiGles2 (no exported name) is shown by its offset in libQt6Gui; the label
# texture's mipmaps were found that way (docs/rendering.md, "Start-up"). STOP_AFTER: as in
# cpu_by_library.sh (perf_until.sh), for the desktop app.
set -euo pipefail
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$(dirname "$0")/perf_until.sh" "$tmp/cg.data" -F 499 --call-graph dwarf,32768 -- "$@"
perf script -i "$tmp/cg.data" -F ip,sym,dso 2>/dev/null >"$tmp/cg.txt"
python3 - "$tmp/cg.txt" <<'PY'
import collections, re, sys
sites = collections.Counter()
total = 0
for sample in open(sys.argv[1]).read().split("\n\n"):
    frames = [l.strip() for l in sample.strip().split("\n") if l.strip()]
    if not frames or "libLLVM" not in frames[0]:
        continue
    total += 1
    chain = []
    for f in frames:
        m = re.match(r"(\S+)\s+(.*)\s+\((.*)\)$", f)
        if not m:
            continue
        ip, sym, dso = m.group(1), m.group(2), m.group(3).rsplit("/", 1)[-1]
        if "libLLVM" in dso or "swrast" in dso or "libGLX" in dso:
            continue
        if sym == "[unknown]":
            if "libQt6Gui" not in dso:
                continue
            sym = "libQt6Gui+0x" + ip
        chain.append(sym[:70])
        if len(chain) == 3:
            break
    sites[" <- ".join(chain)] += 1
print(f"LLVM: {total * 2} ms in all (one sample ~2 ms)")
for site, n in sites.most_common(12):
    print(f"{n * 2:6d} ms  {site}")
PY
