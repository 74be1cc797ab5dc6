#include "cli_common.h"

#include <cstdio>

namespace hc::cli {

int usageError(const char* command, const std::string& message, const char* usage) {
    std::fprintf(stderr, "handcode-cli %s: %s\n\n%s", command, message.c_str(), usage);
    return kExitBadInput;
}

int reportError(const char* command, const Error& error, int status) {
    std::fprintf(stderr, "handcode-cli %s: %s\n", command, error.describe().c_str());
    return status;
}

Result<AslResolver> openResolver(const Args&) {
    // The SQLite library replaces this once db/ provides a resolver (issue 4).
    return builtinAslResolver();
}

} // namespace hc::cli
