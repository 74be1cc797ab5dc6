#!/usr/bin/env bash
# Compares `handcode-cli library import` of N entries (default 100,000), timed as a whole
# process into a new library file, with the sqlite3 shell's `.import` of the same rows, once
# into a plain table and once into a table like the library's (unique case-insensitive name,
# FTS5 index over name, tags and notes). Target: within 2x of sqlite3.
#
# usage: bench/db/import_compare.sh [path/to/handcode-cli] [N]
set -euo pipefail

cli=${1:-build/app/cli/handcode-cli}
n=${2:-100000}
command -v sqlite3 >/dev/null || { echo "sqlite3 shell not found (apt-get install sqlite3)" >&2; exit 1; }
[ -x "$cli" ] || { echo "no handcode-cli at '$cli'" >&2; exit 1; }
cli=$(cd "$(dirname "$cli")" && pwd)/$(basename "$cli")

dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

# Deterministic library export text: name, category, code, notes, tags.
awk -v n="$n" 'BEGIN {
    srand(42)
    nw = split("flat flattened bent curved open closed spread hook claw pinch grip grasp wave " \
               "point thumb index middle ring little palm fist circle tap twist roll pitch " \
               "lift press hold release knuckle tip fan cup bowl pen tool scalpel ball letter " \
               "number sign hello thanks please sorry friend family school teacher", w, " ")
    nc = split("fingerspelling number handshape manipulative gesture custom", cat, " ")
    print "# handcode-library 1 profile=paper"
    print "# name\tcategory\tcode\tnotes\ttags"
    for (i = 0; i < n; i++) {
        code = ""
        for (c = 0; c < 26; c++) {
            if (rand() < 0.33) {
                letter = substr("abcdefghijklmnopqrstuvwxyz", c + 1, 1)
                if (rand() < 0.25) letter = toupper(letter)
                k = int(rand() * 9) + 1
                code = code letter (k > 1 ? k : "")
            }
        }
        notes = w[int(rand() * nw) + 1]
        for (k = 1; k < 8; k++) notes = notes " " w[int(rand() * nw) + 1]
        printf "%s %s %d\t%s\t%s\t%s\t%s,%s\n", w[int(rand() * nw) + 1], w[int(rand() * nw) + 1],
               i, cat[int(rand() * nc) + 1], code, notes, w[int(rand() * nw) + 1],
               w[int(rand() * nw) + 1]
    }
}' > "$dir/big.tsv"
echo "generated $n entries ($(wc -c < "$dir/big.tsv") bytes)"

# "WALL CPU": seconds of wall time and of user + system CPU time a command takes. CPU time is
# the steadier figure on a busy machine.
measure() {
    local TIMEFORMAT='%R %U %S' out
    out=$( { time "$@" > /dev/null 2> "$dir/stderr"; } 2>&1 ) || { cat "$dir/stderr" >&2; exit 1; }
    awk -v t="$out" 'BEGIN { split(t, a, " "); printf "%.3f %.3f\n", a[1], a[2] + a[3] }'
}

# The library's indexes, built the fastest way the shell allows: rows first, then the FTS5
# index with one INSERT ... SELECT (a per-row trigger during .import is about 5x slower).
similar_schema="
PRAGMA journal_mode = WAL;
CREATE TABLE t(name TEXT NOT NULL UNIQUE COLLATE NOCASE, category TEXT, code TEXT,
               notes TEXT, tags TEXT);
CREATE VIRTUAL TABLE t_fts USING fts5(name, tags, notes, content = 't', content_rowid = 'rowid',
    tokenize = 'unicode61 remove_diacritics 2', detail = column, prefix = '1 2 3');"
similar_index="INSERT INTO t_fts(rowid, name, tags, notes) SELECT rowid, name, tags, notes FROM t"

cd "$dir"
read -r w_cli c_cli < <(measure "$cli" library import big.tsv --db new.sqlite)
read -r w_plain c_plain < <(measure sqlite3 plain.db \
    'CREATE TABLE t(name TEXT, category TEXT, code TEXT, notes TEXT, tags TEXT)' \
    '.mode tabs' '.import --skip 2 big.tsv t')
read -r w_similar c_similar < <(measure sqlite3 similar.db "$similar_schema" '.mode tabs' \
    '.import --skip 2 big.tsv t' "$similar_index")

rows_cli=$(sqlite3 new.sqlite 'SELECT count(*) FROM entry')
rows_plain=$(sqlite3 plain.db 'SELECT count(*) FROM t')
rows_similar=$(sqlite3 similar.db 'SELECT count(*) FROM t')
printf '%-46s %8s %8s %9s\n' "" "wall s" "cpu s" "rows"
printf '%-46s %8s %8s %9s\n' "handcode-cli library import (new library)" "$w_cli" "$c_cli" "$rows_cli"
printf '%-46s %8s %8s %9s\n' "sqlite3 .import, plain table" "$w_plain" "$c_plain" "$rows_plain"
printf '%-46s %8s %8s %9s\n' "sqlite3 .import + FTS5, like the library" "$w_similar" "$c_similar" \
    "$rows_similar"
awk -v wc="$w_cli" -v cc="$c_cli" -v wp="$w_plain" -v cp="$c_plain" -v ws="$w_similar" \
    -v cs="$c_similar" 'BEGIN {
    printf "ratio vs plain table:  wall %.2fx  cpu %.2fx\n", wc / wp, cc / cp
    printf "ratio vs library-like: wall %.2fx  cpu %.2fx   (target <= 2x)\n", wc / ws, cc / cs }'
