#!/usr/bin/env bash
# The Debian package as a user gets it: built by cpack from a build folder, its contents, its
# desktop entry and AppStream metadata validated, installed with apt-get, its programs run from
# /usr/bin (the lessons found under /usr/share, every library and plugin they load coming from
# a package the .deb depends on), then removed. It installs into /usr, so it runs as root, and
# leaves alone a machine where handcode is already installed.
#   tests/packaging/deb_test.sh build
set -euo pipefail
build=$(cd "${1:?usage: deb_test.sh BUILD_DIR}" && pwd)
id=io.github.handcode.Handcode

# Run by the test itself under xvfb-run: starts the installed app, waits for its window and the
# first frames (Qt 3D loads its plugins then), and ends it.
if [ "${2:-}" = --start-app ]; then
  work=$3
  env LD_DEBUG=files LD_DEBUG_OUTPUT="$work/ld-app" /usr/bin/handcode --db "$work/lib.sqlite" \
    >"$work/app.out" 2>"$work/app.err" &
  pid=$!
  if command -v xdotool >/dev/null; then
    timeout 60 xdotool search --sync --onlyvisible --name '^Handcode$' >/dev/null ||
      { echo "the window did not appear"; cat "$work/app.err"; kill "$pid"; exit 1; }
  fi
  sleep 3
  kill -0 "$pid" 2>/dev/null || { echo "the app ended on its own"; cat "$work/app.err"; exit 1; }
  kill "$pid"
  wait "$pid" 2>/dev/null || true
  [ ! -s "$work/app.err" ] || { echo "the app wrote to stderr:"; cat "$work/app.err"; exit 1; }
  exit 0
fi

[ "$(id -u)" -eq 0 ] || { echo "not root: the package installs into /usr"; exit 77; }
if dpkg-query -W -f='${Status}' handcode 2>/dev/null | grep -q "ok installed"; then
  echo "handcode is installed on this machine: the test does not replace it"
  exit 77
fi
for tool in cpack dpkg-shlibdeps desktop-file-validate appstreamcli; do
  command -v "$tool" >/dev/null || { echo "$tool is missing (tools/install-deps.sh)"; exit 1; }
done

work=$(mktemp -d)
chmod 755 "$work" # apt's download user reads the .deb from here
installed=0
cleanup() {
  ((installed)) && apt-get remove -y -qq handcode >/dev/null 2>&1
  rm -rf "$work"
}
trap cleanup EXIT
export XDG_DATA_HOME=$work/data XDG_CONFIG_HOME=$work/config # the programs' library and settings
fail() { echo "FAIL: $*"; exit 1; }

echo "== cpack -G DEB"
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/out" >"$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log"; fail "cpack"; }
cat "$work/cpack.log"
! grep -qi warning "$work/cpack.log" || fail "cpack warned"
debs=("$work"/out/handcode_*.deb)
[[ ${#debs[@]} -eq 1 && -f ${debs[0]} ]] || fail "not one handcode_*.deb: ${debs[*]}"
deb=${debs[0]}
chmod 644 "$deb"

echo "== dpkg-deb --field $(basename "$deb")"
dpkg-deb --field "$deb" Package Version Architecture Section Depends
version=$(dpkg-deb --field "$deb" Version)
depends=$(dpkg-deb --field "$deb" Depends)
for need in qt6-3d-gltfsceneio-plugin libgl1-mesa-dri libqt6gui6 libqt63drender6 liblua5.4-0 \
  libsqlite3-0; do
  [[ ", $depends," == *", $need"[\ ,]* ]] || fail "Depends lacks $need"
done

echo "== contents"
dpkg-deb --contents "$deb" | awk '{print $6}' >"$work/contents"
while read -r path; do
  case $path in
  ./usr/ | ./usr/bin/ | ./usr/share/ | ./usr/share/doc/) ;;
  ./usr/bin/handcode | ./usr/bin/handcode-cli) ;;
  ./usr/share/applications/* | ./usr/share/metainfo/* | ./usr/share/icons/* | \
    ./usr/share/handcode/* | ./usr/share/doc/handcode/*) ;;
  *) fail "unexpected file in the package: $path" ;;
  esac
done <"$work/contents"
lessons=$(grep -c '^\./usr/share/handcode/lessons/[^/]*\.lua$' "$work/contents" || true)
grep -q '^\./usr/share/handcode/lessons/shared/teach_quiz\.lua$' "$work/contents" ||
  fail "the lessons' shared modules are not in the package"
echo "$(wc -l <"$work/contents") entries, $lessons lessons," \
  "programs: $(grep '^\./usr/bin/.' "$work/contents" | tr '\n' ' ')"
[ "$lessons" -gt 0 ] || fail "no lessons in the package"

echo "== desktop-file-validate, appstreamcli validate (the files as packaged)"
dpkg-deb -x "$deb" "$work/root"
desktop="$work/root/usr/share/applications/$id.desktop"
metainfo="$work/root/usr/share/metainfo/$id.metainfo.xml"
out=$(desktop-file-validate "$desktop" 2>&1) || fail "desktop-file-validate: $out"
[ -z "$out" ] || fail "desktop-file-validate: $out"
echo "desktop-file-validate $id.desktop: no errors, warnings or hints"
# --no-net: the screenshots' URLs are not fetched. The one pedantic note, an upper-case letter
# in the id, is the reverse-DNS convention of the id and is shown only with --pedantic.
for mode in validate validate-tree; do
  target=$metainfo
  [ $mode = validate ] || target=$work/root
  out=$(appstreamcli $mode --no-net "$target" 2>&1) || { echo "$out"; fail "appstreamcli $mode"; }
  echo "appstreamcli $mode: ${out//$'\n'/ }"
  ! grep -qE '^ *[EWI]: ' <<<"$out" || fail "appstreamcli $mode reported issues"
done
released=$(grep -o '<release version="[^"]*"' "$metainfo" | head -1 | cut -d'"' -f2)
[ "$released" = "$version" ] ||
  fail "the metainfo's newest release is $released, the package's version $version"

echo "== apt-get install $(basename "$deb")"
installed=1
DEBIAN_FRONTEND=noninteractive apt-get install -y -q -o Dpkg::Use-Pty=0 \
  -o DPkg::Lock::Timeout=300 "$deb" || fail "apt-get install"
dpkg-query -W -f='${Package} ${Version} ${Status}\n' handcode

echo "== the installed programs"
/usr/bin/handcode-cli --version | tee "$work/cli.version"
[ "$(cat "$work/cli.version")" = "handcode-cli $version" ] || fail "handcode-cli --version"
QT_QPA_PLATFORM=offscreen /usr/bin/handcode --version | tee "$work/app.version"
[ "$(cat "$work/app.version")" = "handcode $version" ] || fail "handcode --version"
/usr/bin/handcode-cli lesson list | tee "$work/lessons"
[ "$(wc -l <"$work/lessons")" -eq "$lessons" ] ||
  fail "lesson list: not the $lessons shipped lessons"
! cut -f3 "$work/lessons" | grep -v '^/usr/share/handcode/lessons/' ||
  fail "lesson list: lessons found outside /usr/share/handcode/lessons"
# A shipped lesson that requires a shipped module runs from the installed tree.
/usr/bin/handcode-cli lesson run /usr/share/handcode/lessons/03_alphabet_j_to_r.lua --seed 1 \
  --db "$work/library.sqlite" >"$work/lesson03" || fail "lesson run of an installed lesson"

echo "== what the programs load comes from the package's dependencies"
ldd /usr/bin/handcode /usr/bin/handcode-cli | awk '$2 == "=>" && $3 ~ /^\// {print $3}' \
  >"$work/loaded"
if command -v xvfb-run >/dev/null; then
  xvfb-run -a -s "-screen 0 1280x1024x24" env LD_DEBUG=files LD_DEBUG_OUTPUT="$work/ld-cli" \
    /usr/bin/handcode-cli render a4b3c3DhLm4n9o6pq5r9s6T -o "$work/victory.png" ||
    fail "handcode-cli render"
  [ "$(head -c 8 "$work/victory.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] ||
    fail "render wrote no PNG"
  echo "handcode-cli render: $(stat -c %s "$work/victory.png") bytes of PNG"
  xvfb-run -a -s "-screen 0 1280x1024x24" "$0" "$build" --start-app "$work" ||
    fail "the installed app did not start and run"
  echo "handcode: started, showed its window, nothing on stderr"
  # The dynamic loader names every object it starts, plugins and drivers included.
  cat "$work"/ld-cli.* "$work"/ld-app.* | awk '$2 == "calling" && $3 == "init:" {print $4}' \
    >>"$work/loaded"
else
  echo "no xvfb-run: the libraries the programs link only, not the plugins Qt loads"
fi
sort -u -o "$work/loaded" "$work/loaded"
# A package ships a library under /lib or /usr/lib, while the loader may name it by the other.
while read -r f; do
  r=$(readlink -f "$f")
  printf '%s\n' "$f" "$r" "${r#/usr}"
done <"$work/loaded" | sort -u >"$work/candidates"
xargs -d '\n' dpkg-query -S <"$work/candidates" 2>/dev/null | grep -v '^diversion' \
  >"$work/owners" || true
apt-cache depends --recurse --installed --no-recommends --no-suggests --no-conflicts \
  --no-breaks --no-replaces --no-enhances handcode | grep -v '^ ' | tr -d '<>' | sort -u \
  >"$work/closure"
# Qt's xcb plugin opens libXcursor (which needs libXrender) for themed cursors when it is there,
# and draws its own cursors when it is not (libqt6gui6 does not depend on it either).
optional='/libXcursor\.so\.1$|/libXrender\.so\.1$'
missing=0
while read -r f; do
  r=$(readlink -f "$f")
  pkg=$(awk -F': ' -v a="$f" -v b="$r" -v c="${r#/usr}" '$2 == a || $2 == b || $2 == c {
          sub(/[:,].*/, "", $1); print $1; exit }' "$work/owners")
  if [ -z "$pkg" ]; then
    echo "not from a package: $f"
    missing=1
  elif ! grep -qx "$pkg" "$work/closure"; then
    if [[ $f =~ $optional ]]; then
      echo "optional, from $pkg (not a dependency): $f"
    else
      echo "from $pkg, which handcode does not depend on: $f"
      missing=1
    fi
  fi
done <"$work/loaded"
((missing == 0)) || fail "the programs load files outside the package's dependencies"
echo "$(wc -l <"$work/loaded") files loaded, from $(cut -d: -f1 "$work/owners" | sort -u | wc -l)" \
  "packages, in the dependencies of handcode ($(wc -l <"$work/closure") packages)"

echo "== apt-get remove handcode"
DEBIAN_FRONTEND=noninteractive apt-get remove -y -q -o Dpkg::Use-Pty=0 \
  -o DPkg::Lock::Timeout=300 handcode || fail "apt-get remove"
installed=0
! dpkg-query -W -f='${Status}' handcode 2>/dev/null | grep -q "ok installed" ||
  fail "handcode is still installed"
[[ ! -e /usr/bin/handcode-cli && ! -e /usr/share/handcode ]] || fail "files left in /usr"
echo "deb test: built, validated, installed, run and removed"
