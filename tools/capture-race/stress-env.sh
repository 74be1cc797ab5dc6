# Sourced by tools/capture-stress.sh and tools/test-stress.sh: a temporary folder ($tmp,
# removed on exit) holding a fresh library and settings, and, with WIDEN=1, $preload set to
# tools/capture-race/widen.c built as a shared object (it widens Qt 3D 6.4's capture race;
# docs/rendering.md, "The capture race").
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export XDG_DATA_HOME=$tmp/data XDG_CONFIG_HOME=$tmp/config XDG_RUNTIME_DIR=$tmp
preload=
if [ "${WIDEN:-0}" = 1 ]; then
    cc -O2 -shared -fPIC -o "$tmp/widen.so" "$(dirname "${BASH_SOURCE[0]}")/widen.c" -ldl || exit 1
    preload=$tmp/widen.so
fi
