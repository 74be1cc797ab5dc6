#!/usr/bin/env bash
# Renders the skin close-ups of docs/skinning.md ("Pictures"): S, U and D from the front, the
# fist from the side and the fingers of the neutral hand from the back, cropped.
# Usage: tools/skin-pictures.sh BUILD_DIR SUFFIX
# (e.g. `tools/skin-pictures.sh build after` writes docs/skin/s-after.png ...). Needs an
# OpenGL display: run under xvfb-run -a -s "-screen 0 1280x1024x24", and ImageMagick's convert.
set -euo pipefail
build=${1:-build}
suffix=${2:-after}
root=$(cd "$(dirname "$0")/.." && pwd)
cli="$build/app/cli/handcode-cli"
out="$root/docs/skin"
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
shot() { # name code view crop(WxH+X+Y of the 600x600 render)
    "$cli" render "$2" -o "$tmp/$1.png" --size 600x600 --view "$3"
    convert "$tmp/$1.png" -crop "$4" +repage "$out/$1-$suffix.png"
}
shot s 0S0 front 400x500+100+10
shot u 0U0 front 400x500+100+10
shot d 0D0 front 400x500+100+10
shot fist e9f9g9i9j9k9m9n9o9q9r9s9 side 400x500+100+10
# D's web from the side, where the blend folded it and the untangling leaves a crease.
shot d-side 0D0 side 260x300+215+130
shot rings "" back 320x260+140+15
# The folds of a D whose thumb's metacarpal is pressed flat across the palm (not the shipped
# D; the hardest fold the untangling meets; flipped triangles in red; software rasteriser,
# needs -DHANDCODE_TOOLS=ON).
if [ -x "$build/tools/meshpreview" ]; then
    "$build/tools/meshpreview" --code a5BcD4i4j7k5m8n8o2p2q4r7s5 --flips --view side \
        --size 600x600 -o "$tmp/flips.png" >/dev/null
    convert "$tmp/flips.png" -crop 300x400+150+120 +repage "$out/d-flips-$suffix.png"
    # The same as a view in motion draws it: the correctives without the untangling.
    "$build/tools/meshpreview" --code a5BcD4i4j7k5m8n8o2p2q4r7s5 --flips --view side \
        --skin corrected --size 600x600 -o "$tmp/motion.png" >/dev/null
    convert "$tmp/motion.png" -crop 300x400+150+120 +repage "$out/d-flips-motion-$suffix.png"
fi
echo "wrote $out/{s,u,d,fist,d-side,rings,d-flips,d-flips-motion}-$suffix.png"
