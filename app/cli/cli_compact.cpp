// `compact` and `vector` (docs/spec.md §4.2): the code algebra on the command line.
#include "commands.h"

#include "code.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace hc::cli {

const char kCompactUsage[] =
    "usage: handcode-cli compact [--strict] [CODE...]\n"
    "\n"
    "Prints the compact code of each CODE, one per line. With no CODE, reads stdin and\n"
    "prints one line per input line (an empty line for a line in error). Codes may be raw\n"
    "keystrokes, compact, unsorted or mixed, with ASL references such as 0B0.\n"
    "\n"
    "options:\n"
    "  --strict   white space inside a code is an error (as in files), not ignored\n"
    "  --help     show this help\n"
    "\n"
    "Exit status: 0 ok, 2 when any code is bad (reported on stderr with its position).\n";

const char kVectorUsage[] = "usage: handcode-cli vector [--strict] CODE\n"
                            "\n"
                            "Prints the 26 signed step counts of CODE as [v0,v1,...,v25] (a..z).\n"
                            "\n"
                            "options:\n"
                            "  --strict   white space inside the code is an error, not ignored\n"
                            "  --help     show this help\n";

namespace {

// Reads stdin line by line into one reused buffer and writes through a large output
// buffer, so a file of millions of codes streams in constant memory.
int compactStdin(const ParseOptions& base) {
    constexpr std::size_t kFlushAt = 1 << 16;
    static char inBuffer[1 << 16];
    std::setvbuf(stdin, inBuffer, _IOFBF, sizeof inBuffer);
    std::string out;
    out.reserve(kFlushAt + 512);
    char* line = nullptr;
    std::size_t capacity = 0;
    long long lineNumber = 0;
    bool anyBad = false, writeFailed = false;
    ParseOptions options = base;
    // Line by line from the stream, not text::splitLines over the whole input: a pipe of any
    // length is compacted in constant memory (and a final '\n' ends the last line, not one more).
    for (;;) {
        const auto length = getline(&line, &capacity, stdin);
        if (length < 0)
            break;
        ++lineNumber;
        std::size_t n = static_cast<std::size_t>(length);
        if (n > 0 && line[n - 1] == '\n')
            --n;
        if (n > 0 && line[n - 1] == '\r')
            --n;
        options.line = lineNumber < 0x7fffffff ? static_cast<int>(lineNumber) : 0x7fffffff;
        if (auto v = parseCode(std::string_view(line, n), options)) {
            appendCompact(out, *v);
        } else {
            anyBad = true;
            std::fprintf(stderr, "handcode-cli compact: %s\n", v.error().describe().c_str());
        }
        out += '\n';
        if (out.size() >= kFlushAt) {
            writeFailed |= std::fwrite(out.data(), 1, out.size(), stdout) != out.size();
            out.clear();
            if (writeFailed)
                break;
        }
    }
    std::free(line);
    const bool readFailed = std::ferror(stdin) != 0;
    if (!writeFailed)
        writeFailed = std::fwrite(out.data(), 1, out.size(), stdout) != out.size();
    writeFailed |= std::fflush(stdout) != 0;
    if (readFailed || writeFailed) {
        std::fprintf(stderr, "handcode-cli compact: cannot %s\n",
                     readFailed ? "read stdin" : "write stdout");
        return kExitFailure;
    }
    return anyBad ? kExitBadInput : kExitOk;
}

ParseOptions optionsOf(const Args& args) {
    ParseOptions options;
    options.ignoreWhitespace = !args.has("strict");
    return options;
}

} // namespace

int runCompact(const Invocation& inv) {
    const Args& args = inv.args;
    const ParseOptions options = optionsOf(args);
    if (args.positional.empty())
        return compactStdin(options);
    bool anyBad = false;
    std::string out;
    for (std::size_t i = 0; i < args.positional.size(); ++i) {
        if (auto v = parseCode(args.positional[i], options)) {
            appendCompact(out, *v);
        } else {
            anyBad = true;
            std::fprintf(stderr, "handcode-cli compact: argument %zu, %s\n", i + 1,
                         v.error().describe().c_str());
        }
        out += '\n';
    }
    const bool written =
        std::fwrite(out.data(), 1, out.size(), stdout) == out.size() && std::fflush(stdout) == 0;
    if (!written) {
        std::fprintf(stderr, "handcode-cli compact: cannot write stdout\n");
        return kExitFailure;
    }
    return anyBad ? kExitBadInput : kExitOk;
}

int runVector(const Invocation& inv) {
    const Args& args = inv.args;
    ParseOptions options = optionsOf(args);
    options.line = 1; // one code: report it as line 1 like every other code error
    const auto v = parseCode(args.positional[0], options);
    if (!v)
        return inv.fail(v.error(), kExitBadInput);
    std::printf("%s\n", formatVector(*v).c_str());
    return std::fflush(stdout) == 0 ? kExitOk : kExitFailure;
}

} // namespace hc::cli
