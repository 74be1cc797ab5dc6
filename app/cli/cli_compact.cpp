// Placeholder until this subcommand lands.
#include "args.h"
#include "commands.h"

#include <cstdio>

namespace hc::cli {

int runCompact(int, char** argv) {
    std::fprintf(stderr, "handcode-cli %s: not available in this build yet\n", argv[1]);
    return kExitFailure;
}

int runVector(int, char** argv) {
    std::fprintf(stderr, "handcode-cli %s: not available in this build yet\n", argv[1]);
    return kExitFailure;
}

} // namespace hc::cli
