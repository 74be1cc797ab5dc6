#!/bin/sh
# Builds the developer preview tool by hand (not part of the CMake build):
#   tools/meshpreview/build.sh [output]   -> default build-meshpreview/meshpreview
# Needs qt6-base-dev and libglm-dev. Compiles the few core sources the hand mesh needs.
set -e
root=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:-$root/build-meshpreview/meshpreview}
mkdir -p "$(dirname "$out")"
core=$root/core
g++ -std=c++20 -O2 -Wall -Wextra -fPIC -DGLM_ENABLE_EXPERIMENTAL -I"$core" \
    $(pkg-config --cflags Qt6Gui) \
    "$root/tools/meshpreview/meshpreview.cpp" \
    "$core/dof.cpp" "$core/profile.cpp" "$core/skeleton.cpp" "$core/kinematics.cpp" \
    "$core/handmesh.cpp" "$core/skinning.cpp" "$core"/mesh_*.cpp \
    $(pkg-config --libs Qt6Gui) -o "$out"
echo "$out"
