#!/usr/bin/env bash
# Exports made by handcode-cli, read by third parties (tests/interop/README.md): the Khronos
# glTF validator (no error, no warning; a skin; an animation for motion) and three.js's
# GLTFLoader and BVHLoader, whose joint rotations and positions at chosen frames must match
# what handcode_export_expect computes from core's forward kinematics.
#
#   check_exports.sh HANDCODE_CLI HANDCODE_EXPORT_EXPECT OUT_DIR
#
# The npm packages are installed on first use into a cache outside the clone,
# ${XDG_CACHE_HOME:-~/.cache}/handcode-tests/npm; that needs Node.js 20 and the npm registry.
set -euo pipefail
cli=$1 expect=$2 out=$3
here=$(cd "$(dirname "$0")" && pwd)
npm_dir=${XDG_CACHE_HOME:-$HOME/.cache}/handcode-tests/npm
packages=(gltf-validator@2.0.0-dev.3.10 three@0.188.0)

rm -rf "$out" && mkdir -p "$out"
db=$out/library.sqlite
failed=0

# Bad input: exit 2, I/O: exit 1, each with a "handcode-cli export: ..." message.
expect_error() { # STATUS MESSAGE-PART ARGS...
  local status=$1 part=$2; shift 2
  local err got=0
  err=$("$cli" export --db "$db" "$@" 2>&1 >/dev/null) || got=$?
  if [ "$got" != "$status" ] || [[ "$err" != *"handcode-cli export: "*"$part"* ]]; then
    echo "FAIL export $*: exit $got, expected $status with '$part'; stderr: $err" >&2
    failed=1
  fi
}
expect_error 2 "unknown format 'obj'" --format obj a -o "$out/x.obj"
expect_error 2 "-o FILE is required" --format glb a
expect_error 2 "exactly one of SOURCE" --format glb a --spell HI -o "$out/x.glb"
expect_error 2 "column 2: unexpected '#'" --format glb 'a#' -o "$out/x.glb"
expect_error 2 "line 2, column 5: unexpected '#'" --format glb $'0:a\n10:b#' -o "$out/x.glb"
expect_error 2 "column 3" --format glb --spell 'HI!' -o "$out/x.glb"
expect_error 2 "BVH file holds one motion" --format bvh --category number -o "$out/x.bvh"
expect_error 2 "unknown category 'verbs'" --format glb --category verbs -o "$out/x.glb"
expect_error 2 "--lps only applies to --spell" --format glb a --lps 3 -o "$out/x.glb"
expect_error 2 "--fps expects a number" --format glb a --fps 0 -o "$out/x.glb"
expect_error 2 "more than 54000 frames" --format bvh $'# fps=30\n0: 1000000:a' --fps 1000 -o "$out/x.bvh"
expect_error 1 "cannot open '$out/no/x.glb'" --format glb a -o "$out/no/x.glb"
expect_error 1 "cannot write '$out/no/x.gltf'" --format gltf a -o "$out/no/x.gltf"
[ ! -e "$out/x.glb" ] && [ ! -e "$out/x.bvh" ] ||
  { echo "FAIL a refused export wrote a file" >&2; failed=1; }

for tool in node npm; do
  command -v "$tool" >/dev/null ||
    { echo "check_exports: '$tool' is not installed (Node.js 20 with npm is needed)" >&2; exit 1; }
done
mkdir -p "$npm_dir"
[ -f "$npm_dir/package.json" ] || echo '{"private": true}' >"$npm_dir/package.json"
installed() { # name@version
  local name=${1%@*} version=${1##*@}
  node -e "process.exit(require('$npm_dir/node_modules/$name/package.json').version === '$version' ? 0 : 1)" \
    2>/dev/null
}
missing=()
for p in "${packages[@]}"; do installed "$p" || missing+=("$p"); done
if ((${#missing[@]})); then
  echo "check_exports: installing ${missing[*]} into $npm_dir"
  (cd "$npm_dir" && npm install --no-audit --no-fund --no-save "${packages[@]}" >npm.log 2>&1) || {
    echo "check_exports: cannot install ${missing[*]} from the npm registry" \
         "($(npm config get registry)); is it reachable? See $npm_dir/npm.log" >&2
    exit 1
  }
fi

check() { node "$here/check_readers.mjs" "$npm_dir" "$@" || failed=1; }

# export NAME FORMAT EXPECT-ARGS -- EXPORT-ARGS: one export and its expected values.
export_one() {
  local name=$1 format=$2; shift 2
  local expect_args=() ; while [ "$1" != -- ]; do expect_args+=("$1"); shift; done; shift
  "$cli" export --format "$format" --db "$db" -o "$out/$name.$format" "$@"
  "$expect" --db "$db" -o "$out/$name.json" "${expect_args[@]}"
}

victory=a4b3c3DhLm4n9o6pq5r9s6T
"$cli" spell HELLO --db "$db" >"$out/hello.txt"
"$cli" spell --lps 4 HYPERLINKS --db "$db" >"$out/hyperlinks.txt"
printf '# fps=24 interpolation=linear\n0:a 12:g9h5u2 24:g9H5v3w 36:\n' >"$out/linear.txt"
printf '# fps=12 interpolation=stepped\n0:a 6:g9h5 9:x3Y2z 15:\n' >"$out/stepped.txt"
printf '# fps=30 interpolation=smooth\n0:Ah2PT3 10:e5f9g9u3 25:Ah2PT3v2w 40:\n' >"$out/smooth.txt"

export_one pose gltf --code "$victory" -- "$victory"
export_one entry glb --entry "Infant CPR Compression" -- "Infant CPR Compression"
export_one spelled glb --text "$out/hello.txt" -- --spell HELLO
export_one left glb --text "$out/hyperlinks.txt" --left -- --spell HYPERLINKS --lps 4 --left
export_one linear gltf --text "$out/linear.txt" -- "$(cat "$out/linear.txt")"
export_one stepped glb --text "$out/stepped.txt" -- "$(cat "$out/stepped.txt")"
export_one smooth glb --text "$out/smooth.txt" --fps 60 -- "$(cat "$out/smooth.txt")" --fps 60
export_one numbers glb --category number -- --category number
export_one still glb --code "0: 10:" -- "0: 10:"
export_one wave bvh --entry "Wave Hello" -- "Wave Hello"
export_one hello bvh --text "$out/hello.txt" -- --spell HELLO
export_one hellol bvh --text "$out/hello.txt" --left -- --spell HELLO --left

numbers=$("$cli" library list --category number --db "$db" | wc -l)
check validate "$out/pose.gltf" --animations 0
for f in entry spelled left stepped smooth still; do check validate "$out/$f.glb" --animations 1; done
check validate "$out/linear.gltf" --animations 1
check validate "$out/numbers.glb" --animations "$numbers"
for f in pose linear; do check gltf "$out/$f.json" "$out/$f.gltf"; done
for f in entry spelled left stepped smooth numbers; do check gltf "$out/$f.json" "$out/$f.glb"; done
for f in wave hello hellol; do check bvh "$out/$f.json" "$out/$f.bvh"; done
exit $failed
