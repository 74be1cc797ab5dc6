#include "animation_text.h"

#include "text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

namespace hc {

namespace {

bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}
bool isDigit(char c) {
    return text::isAsciiDigit(static_cast<unsigned char>(c));
}
bool isIdentStart(char c) {
    return text::isAsciiLetter(static_cast<unsigned char>(c)) || c == '_';
}
bool isIdentChar(char c) {
    return isIdentStart(c) || isDigit(c);
}

// Between a frame and its ':', marks a through key (Keyframe::through).
constexpr char kThroughMark = '~';

using text::columnOf;
using text::quoteByte;

struct Word {
    std::string_view text;
    int column; // 1-based
};

// The white-space separated words of `line` from byte `from` on.
std::vector<Word> splitWords(std::string_view line, std::size_t from) {
    std::vector<Word> words;
    std::size_t i = from;
    // Columns are counted as we go, so a long line costs linear time.
    int column = columnOf(line, from);
    const auto step = [&] {
        if (!text::isContinuationByte(static_cast<unsigned char>(line[i])))
            ++column;
        ++i;
    };
    while (i < line.size()) {
        while (i < line.size() && isBlank(line[i]))
            step();
        const std::size_t start = i;
        const int startColumn = column;
        while (i < line.size() && !isBlank(line[i]))
            step();
        if (i > start)
            words.push_back({line.substr(start, i - start), startColumn});
    }
    return words;
}

// key=value with an identifier key and a non-empty value.
bool isSetting(std::string_view word) {
    const std::size_t eq = word.find('=');
    if (eq == std::string_view::npos || eq == 0 || eq + 1 == word.size())
        return false;
    if (!isIdentStart(word[0]))
        return false;
    for (std::size_t i = 1; i < eq; ++i) {
        if (!isIdentChar(word[i]))
            return false;
    }
    return true;
}

// A plain positive decimal: digits, optionally '.' and more digits (no sign, no exponent).
std::optional<double> parseDecimal(std::string_view s) {
    std::size_t i = 0;
    while (i < s.size() && isDigit(s[i]))
        ++i;
    if (i == 0)
        return std::nullopt;
    if (i < s.size()) {
        if (s[i] != '.' || i + 1 == s.size())
            return std::nullopt;
        for (std::size_t j = i + 1; j < s.size(); ++j) {
            if (!isDigit(s[j]))
                return std::nullopt;
        }
    }
    double v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::fixed);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size())
        return std::nullopt;
    return v;
}

class Parser {
public:
    explicit Parser(const AslResolver* resolver) : m_resolver(resolver) {}

    Result<Animation> run(std::string_view text) {
        // A line's final '\r', which splitLines drops, is a blank to this reader anyway.
        int lineNo = 0;
        for (const std::string_view line : text::splitLines(text)) {
            ++lineNo;
            if (Status s = parseLine(line, lineNo); !s)
                return s.error();
        }
        return Animation::fromKeys(std::move(m_keys), m_fps, m_mode);
    }

private:
    static Error at(int line, int column, std::string message) {
        return Error{std::move(message), line, column};
    }

    Status parseLine(std::string_view line, int lineNo) {
        std::size_t first = 0;
        while (first < line.size() && isBlank(line[first]))
            ++first;
        if (first < line.size() && line[first] == '#')
            return parseCommentOrHeader(line, first, lineNo);
        for (const Word& w : splitWords(line, first)) {
            if (Status s = parseKey(w, lineNo); !s)
                return s;
        }
        return Ok{};
    }

    Status parseCommentOrHeader(std::string_view line, std::size_t hash, int lineNo) {
        const std::vector<Word> words = splitWords(line, hash + 1);
        if (words.empty())
            return Ok{};
        for (const Word& w : words) {
            if (!isSetting(w.text))
                return Ok{}; // an ordinary comment
        }
        const int hashColumn = columnOf(line, hash);
        if (m_headerSeen)
            return at(lineNo, hashColumn, "only one header line is allowed");
        if (!m_keys.empty())
            return at(lineNo, hashColumn, "the header must come before the first key");
        m_headerSeen = true;

        bool fpsSeen = false;
        bool modeSeen = false;
        for (const Word& w : words) {
            const std::size_t eq = w.text.find('=');
            const std::string_view key = w.text.substr(0, eq);
            const std::string_view value = w.text.substr(eq + 1);
            const int valueColumn = w.column + static_cast<int>(eq) + 1;
            if (key == "fps") {
                if (fpsSeen)
                    return at(lineNo, w.column, "repeated header key 'fps'");
                fpsSeen = true;
                const std::optional<double> fps = parseDecimal(value);
                if (!fps || !(*fps > 0) || *fps > kMaxFps)
                    return at(lineNo, valueColumn,
                              "bad fps '" + std::string(value) +
                                  "' (expected a number above 0 and at most " +
                                  text::formatExact(kMaxFps) + ")");
                m_fps = *fps;
            } else if (key == "interpolation") {
                if (modeSeen)
                    return at(lineNo, w.column, "repeated header key 'interpolation'");
                modeSeen = true;
                const std::optional<Interpolation> mode = interpolationFromName(value);
                if (!mode)
                    return at(lineNo, valueColumn,
                              "unknown interpolation '" + std::string(value) +
                                  "' (expected flat, linear, stepped or smooth)");
                m_mode = *mode;
            } else {
                return at(lineNo, w.column,
                          "unknown header key '" + std::string(key) +
                              "' (expected fps or interpolation)");
            }
        }
        return Ok{};
    }

    Status parseKey(const Word& w, int lineNo) {
        const std::string_view t = w.text;
        std::size_t i = 0;
        double frame = 0;
        bool tooLarge = false;
        while (i < t.size() && isDigit(t[i])) {
            frame = frame * 10 + (t[i] - '0');
            if (frame > kMaxFrame)
                tooLarge = true; // keep scanning so the message can be exact about why
            ++i;
        }
        if (i == 0) {
            if (t[0] == ':')
                return at(lineNo, w.column, "expected a frame number before ':'");
            if (t[0] == '-')
                return at(lineNo, w.column, "frames must be non-negative");
            return at(lineNo, w.column, "expected a frame number, found " + quoteByte(t[0]));
        }
        const std::size_t digits = i;
        if (i < t.size() && t[i] == '.')
            return at(lineNo, w.column + static_cast<int>(i), "frames must be whole numbers");
        const bool through = i < t.size() && t[i] == kThroughMark;
        if (through)
            ++i;
        const int afterFrame = w.column + static_cast<int>(i);
        if (i == t.size())
            return at(lineNo, afterFrame,
                      "expected ':' after frame " + std::string(t.substr(0, i)));
        if (t[i] != ':')
            return at(lineNo, afterFrame,
                      std::string(through ? "expected ':' after the '~' of a through key"
                                          : "expected ':' after the frame number") +
                          ", found " + quoteByte(t[i]));
        if (tooLarge)
            return at(lineNo, w.column,
                      "frame " + std::string(t.substr(0, std::min<std::size_t>(digits, 20))) +
                          (digits > 20 ? "..." : "") + " is beyond the last allowed frame " +
                          text::formatExact(kMaxFrame));
        if (!m_keys.empty()) {
            const double previous = m_keys.back().frame;
            if (frame == previous)
                return at(lineNo, w.column, "frame " + text::formatExact(frame) + " appears twice");
            if (frame < previous)
                return at(lineNo, w.column,
                          "frames must ascend (" + text::formatExact(frame) + " after " +
                              text::formatExact(previous) + ")");
        }

        const int codeColumn = afterFrame + 1;
        ParseOptions options;
        options.line = lineNo;
        options.ignoreWhitespace = false;
        options.resolver = m_resolver;
        Result<PoseVector> pose = parseCode(t.substr(i + 1), options);
        if (!pose) {
            Error e = text::relocate(pose.error(), lineNo, codeColumn - 1);
            if (e.column == 0)
                e.column = codeColumn;
            return e;
        }
        m_keys.push_back({frame, pose.value(), through});
        return Ok{};
    }

    const AslResolver* m_resolver;
    std::vector<Keyframe> m_keys;
    double m_fps = kDefaultFps;
    Interpolation m_mode = Interpolation::Flat;
    bool m_headerSeen = false;
};

} // namespace

Result<Animation> parseAnimation(std::string_view text, const AslResolver* resolver) {
    return Parser(resolver).run(text);
}

std::string formatAnimation(const Animation& animation) {
    std::string out = "# fps=" + text::formatExact(animation.fps()) + " interpolation=" +
                      std::string(interpolationName(animation.interpolation())) + "\n";
    // Round fractional frames; a later key that lands on the same whole frame replaces it.
    std::vector<std::pair<long long, const Keyframe*>> lines;
    for (const Keyframe& k : animation.keys()) {
        const long long frame = std::llround(k.frame);
        if (!lines.empty() && lines.back().first == frame)
            lines.back().second = &k;
        else
            lines.emplace_back(frame, &k);
    }
    for (const auto& [frame, key] : lines) {
        out += std::to_string(frame);
        if (key->through)
            out += kThroughMark;
        out += ":" + compact(key->pose) + "\n";
    }
    return out;
}

} // namespace hc
