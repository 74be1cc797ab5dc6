#include "paths.h"

#include <cstdlib>
#include <filesystem>

namespace hc {

Result<std::string> userDataFolder() {
    namespace fs = std::filesystem;
    const char* xdg = std::getenv("XDG_DATA_HOME");
    if (xdg && *xdg && fs::path(xdg).is_absolute())
        return (fs::path(xdg) / "handcode").string();
    const char* home = std::getenv("HOME");
    if (!home || !*home)
        return Error{"cannot find the user's data folder: neither XDG_DATA_HOME nor HOME is set"};
    return (fs::path(home) / ".local" / "share" / "handcode").string();
}

} // namespace hc
