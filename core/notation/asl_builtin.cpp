#include "asl_builtin.h"

#include "text.h"

#include "code.h"
#include "paper_codes.h"

#include <iterator>
#include <string>

namespace hc {
namespace {

// The manual alphabet A..Z, generated from db/seed/fingerspelling.tsv (the library's seed
// content, tuned by rendering); J and Z contribute the first key of their motion.
constexpr std::pair<std::string_view, std::string_view> kLetters[] = {
#include "builtin_letters.inc"
};

// Names are letters only (so `0BentFive0` can be typed); numbers are spelled out.
const std::vector<std::pair<std::string_view, std::string_view>>& table() {
    static const std::vector<std::pair<std::string_view, std::string_view>> t = [] {
        std::vector<std::pair<std::string_view, std::string_view>> out;
        for (const PaperCode& p : kPaperCodes)
            out.emplace_back(p.reference, p.code);
        out.insert(out.end(), std::begin(kLetters), std::end(kLetters));
        return out;
    }();
    return t;
}

struct ParsedEntry {
    std::string_view name;
    PoseVector pose;
};

// Parsed on first use. Entries may not themselves use references (a resolver that knows
// nothing keeps this from recursing into its own initialisation); a bad entry is left out
// here and caught by the tests.
const std::vector<ParsedEntry>& parsedTable() {
    static const std::vector<ParsedEntry> parsed = [] {
        const AslResolver none = [](std::string_view) { return std::optional<PoseVector>(); };
        ParseOptions options;
        options.ignoreWhitespace = false;
        options.resolver = &none;
        std::vector<ParsedEntry> out;
        out.reserve(table().size());
        for (const auto& [name, code] : table())
            if (auto pose = parseCode(code, options))
                out.push_back({name, *pose});
        return out;
    }();
    return parsed;
}

} // namespace

const std::vector<std::pair<std::string_view, std::string_view>>& builtinAslTable() {
    return table();
}

std::optional<PoseVector> builtinAslPose(std::string_view name) {
    for (const auto& entry : parsedTable())
        if (text::equalsIgnoreCase(entry.name, name))
            return entry.pose;
    return std::nullopt;
}

const AslResolver& builtinAslResolver() {
    static const AslResolver resolver = [](std::string_view name) { return builtinAslPose(name); };
    return resolver;
}

} // namespace hc
