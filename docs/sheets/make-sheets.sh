#!/bin/sh
# Regenerates the contact sheets of the shipped alphabet (from the front, and every letter from
# the side) and taught numbers (0-20) at 256 px a cell, from the seed files. Run from the repository root after building handcode-cli; it
# needs Xvfb (the renderer needs OpenGL):  sh docs/sheets/make-sheets.sh
set -e
CLI=${CLI:-build/app/cli/handcode-cli}
sheet() { xvfb-run -a -s "-screen 0 1280x1024x24" "$CLI" sheet --size 256 "$@"; }
sheet --input db/seed/fingerspelling.tsv --title "Manual alphabet (taught)" --columns 7 \
    -o docs/sheets/alphabet.png
sheet --input db/seed/fingerspelling.tsv --title "Manual alphabet from the side (taught)" \
    --columns 7 --view side -o docs/sheets/alphabet-side.png
numbers=$(mktemp)
trap 'rm -f "$numbers"' EXIT
cat db/seed/numbers.tsv db/seed/numbers_more.tsv >"$numbers"
sheet --input "$numbers" --title "Numbers 0-20 (taught)" --columns 7 -o docs/sheets/numbers.png
