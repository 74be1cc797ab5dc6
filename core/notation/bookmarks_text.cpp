#include "bookmarks_text.h"

#include "text.h"

namespace hc {

namespace {

constexpr std::string_view kNamePrefix = "#: ";

constexpr bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

} // namespace

Result<std::vector<BookmarkToken>> parseBookmarks(std::string_view text,
                                                  const AslResolver* resolver) {
    if (const std::size_t bad = text::findInvalidUtf8(text); bad != std::string_view::npos) {
        // Report the line and column of the first ill-formed byte.
        const std::size_t lineStart = text.rfind('\n', bad == 0 ? 0 : bad - 1);
        const std::size_t from = lineStart == std::string_view::npos || bad == 0 ? 0 : lineStart + 1;
        int line = 1;
        for (std::size_t i = 0; i < from; ++i)
            line += text[i] == '\n';
        return Error{"not valid UTF-8: " + text::quoteByte(text[bad]), line,
                     text::columnOf(text.substr(from), bad - from)};
    }
    std::vector<BookmarkToken> out;
    std::string pendingName; // from a "#: NAME" line, for the next line's first code
    int lineNo = 0;
    // A line's final '\r', which splitLines drops, is a blank to this reader anyway.
    for (const std::string_view line : text::splitLines(text)) {
        ++lineNo;
        std::size_t i = 0;
        while (i < line.size() && isBlank(line[i]))
            ++i;
        if (i < line.size() && line[i] == '#' && line.substr(i).starts_with(kNamePrefix)) {
            std::string_view name = line.substr(i + kNamePrefix.size());
            while (!name.empty() && isBlank(name.back()))
                name.remove_suffix(1);
            pendingName = std::string(name);
        }
        if (i < line.size() && line[i] != '#') {
            while (i < line.size()) {
                const std::size_t start = i;
                while (i < line.size() && !isBlank(line[i]))
                    ++i;
                const std::string_view token = line.substr(start, i - start);
                const int column = text::columnOf(line, start);
                ParseOptions options;
                options.line = lineNo;
                options.ignoreWhitespace = false;
                options.resolver = resolver;
                auto pose = parseCode(token, options);
                if (!pose)
                    return text::relocate(pose.error(), lineNo, column - 1);
                out.push_back({std::string(token), std::move(pendingName), *pose, lineNo, column});
                pendingName.clear();
                while (i < line.size() && isBlank(line[i]))
                    ++i;
            }
        }
    }
    return out;
}

std::string formatBookmarks(const std::vector<std::string>& codes) {
    std::string out;
    for (const std::string& code : codes) {
        if (code.empty())
            continue;
        out += code;
        out += '\n';
    }
    return out;
}

std::string formatBookmarks(const std::vector<NamedCode>& codes) {
    std::string out;
    for (const NamedCode& c : codes) {
        if (c.code.empty())
            continue;
        std::string name = c.name;
        for (char& ch : name)
            if (ch == '\n' || ch == '\r')
                ch = ' ';
        while (!name.empty() && isBlank(name.back()))
            name.pop_back();
        if (!name.empty())
            out += std::string(kNamePrefix) + name + '\n';
        out += c.code;
        out += '\n';
    }
    return out;
}

} // namespace hc
