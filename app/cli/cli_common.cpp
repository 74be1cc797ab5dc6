#include "cli_common.h"

#include "library.h"
#include "spelling_path.h"

#include <charconv>
#include <cmath>

#include <cstdio>
#include <memory>

namespace hc::cli {

namespace {

// The library stays open for the rest of the process: resolvers point into it.
struct LazyLibrary {
    std::optional<std::string> path;
    bool tried = false;
    std::unique_ptr<db::Library> library;
    AslResolver resolver;
    Error error;

    const AslResolver* get(bool quiet = false) {
        if (!tried) {
            tried = true;
            auto opened = db::openLibrary(path);
            if (opened) {
                library = std::move(opened).value();
                resolver = library->resolver();
            } else {
                error = opened.error();
                if (!quiet)
                    std::fprintf(stderr, "handcode-cli: %s (using the built-in shapes)\n",
                                 error.describe().c_str());
            }
        }
        return library ? &resolver : nullptr;
    }
};

} // namespace

Result<AslResolver> openResolver(const Args& args) {
    // docs/spec.md §4.2: the library is opened (created and seeded on first use) only when a code
    // actually refers to it, so plain codes work without touching any file.
    auto lazy = std::make_shared<LazyLibrary>();
    lazy->path = args.get("db");
    if (lazy->path) {
        // An explicit --db is checked at once so that a broken file is reported clearly.
        if (!lazy->get(true))
            return lazy->error;
    }
    return AslResolver([lazy](std::string_view name) -> std::optional<PoseVector> {
        if (const AslResolver* r = lazy->get())
            return (*r)(name);
        return builtinAslResolver()(name);
    });
}

std::optional<double> parseNumber(const std::string& text) {
    double value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value, std::chars_format::fixed);
    if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value))
        return std::nullopt;
    return value;
}

std::optional<int> readSpellOptions(const Invocation& inv, SpellOptions& options) {
    for (const char* name : {"lps", "fps"}) {
        const std::optional<std::string> text = inv.args.get(name);
        if (!text)
            continue;
        const std::optional<double> value = parseNumber(*text);
        if (!value)
            return inv.usageError("--" + std::string(name) + " expects a number, not '" + *text +
                                  "'");
        (name == std::string("lps") ? options.lettersPerSecond : options.fps) = *value;
    }
    if (Status s = checkSpellOptions(options); !s)
        return inv.fail(s.error(), kExitBadInput);
    options.planner = builtinTransitionPlanner(); // transitions around finger collisions
    return std::nullopt;
}

Result<Spelling> spellWord(const Args& args, const std::string& word, const SpellOptions& options) {
    auto resolver = openResolver(args);
    if (!resolver)
        return resolver.error();
    return fingerspell(word, letterProviderFrom(std::move(resolver).value()), options);
}

} // namespace hc::cli
