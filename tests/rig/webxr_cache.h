#pragma once
// Where the tests keep the WebXR generic hand (npm @webxr-input-profiles/assets, MIT): a cache
// outside the clone, never committed. tests/rig fetches it (test_rig.h, webxrHand); the app's
// screenshot test only looks for it.

#include <cstdlib>
#include <filesystem>

namespace hc::rig::test {

/// ${XDG_CACHE_HOME:-$HOME/.cache}/handcode-tests/webxr: the package is unpacked here.
inline std::filesystem::path webxrCache() {
    const char* xdg = std::getenv("XDG_CACHE_HOME");
    const char* home = std::getenv("HOME");
    const std::filesystem::path base = xdg && *xdg
                                           ? std::filesystem::path(xdg)
                                           : std::filesystem::path(home ? home : "/tmp") / ".cache";
    return base / "handcode-tests" / "webxr";
}

/// The hand's file in the cache (it may not be there yet).
inline std::filesystem::path webxrHandFile(bool left) {
    return webxrCache() / "package" / "dist" / "profiles" / "generic-hand" /
           (left ? "left.glb" : "right.glb");
}

} // namespace hc::rig::test
