#!/bin/sh
# Renders the letters G, H, P, Q, M, N and B of db/seed/fingerspelling.tsv from the front and
# from the side (the thumb's side), each framed as `render` frames it (the hand and the start of
# its forearm): docs/signs/<letter>-<view>-SUFFIX.png, 320 x 320 px. Run from the repository
# root after building handcode-cli, with the build whose hand is to be drawn; it needs Xvfb (the
# renderer needs OpenGL):
#   sh docs/signs/make-signs.sh after
#   CLI=/path/to/other/handcode-cli sh docs/signs/make-signs.sh before
set -e
suffix=${1:-after}
CLI=${CLI:-build/app/cli/handcode-cli}
for letter in G H P Q M N B; do
    code=$(awk -F '\t' -v n="$letter" '$1 == n { print $3 }' db/seed/fingerspelling.tsv)
    lower=$(echo "$letter" | tr 'A-Z' 'a-z')
    for view in front side; do
        xvfb-run -a -s "-screen 0 1280x1024x24" "$CLI" render "$code" --size 320 --view "$view" \
            -o "docs/signs/$lower-$view-$suffix.png"
    done
done
