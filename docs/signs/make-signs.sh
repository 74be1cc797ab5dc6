#!/bin/sh
# Renders the letters M, N and B of db/seed/fingerspelling.tsv from the front and from the
# side (the thumb's side), cropped to the hand: docs/signs/<letter>-<view>-SUFFIX.png, 280 x 320
# px. Run from the repository root after building handcode-cli, with the seed file whose
# letters are to be drawn; it needs Xvfb (the renderer needs OpenGL) and ImageMagick's convert:
#   sh docs/signs/make-signs.sh after
set -e
suffix=${1:-after}
CLI=${CLI:-build/app/cli/handcode-cli}
CONVERT=${CONVERT:-convert}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for letter in M N B; do
    code=$(awk -F '\t' -v n="$letter" '$1 == n { print $3 }' db/seed/fingerspelling.tsv)
    lower=$(echo "$letter" | tr 'A-Z' 'a-z')
    for view in front side; do
        xvfb-run -a -s "-screen 0 1280x1024x24" "$CLI" render "$code" --size 480 --view "$view" \
            -o "$tmp/$lower-$view.png"
        "$CONVERT" "$tmp/$lower-$view.png" -crop 280x320+100+20 +repage \
            "docs/signs/$lower-$view-$suffix.png"
    done
done
