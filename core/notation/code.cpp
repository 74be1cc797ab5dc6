#include "code.h"

#include "text.h"

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <limits>

// Grammar (docs/spec.md §4.1), read left to right:
//   item  := letter [count] | '0' name '0'
//   count := [1-9][0-9]*          (a '0' right after a letter starts a reference: a0B0)
//   name  := letter+
// White space, when options.ignoreWhitespace is set, separates items and is otherwise
// ignored: it ends a count ("a1 0B0" is a1 + 0B0) and may not appear inside a reference.
// The parser is a single pass over the bytes with no allocation unless it fails; the
// std::function resolver is only called when a reference appears.

namespace hc {
namespace {

using text::isAsciiDigit;
using text::isAsciiLetter;

constexpr bool isSpace(unsigned char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

// The character at offset, quoted for a message: 'x', '\t', '\x01', or a whole UTF-8 character.
std::string quoteAt(std::string_view text, std::size_t offset) {
    return text::quoteCharacterAt(text, offset, text::ControlEscapes::CStyle);
}

// Reference text for a message, shortened so a runaway name cannot flood the output.
std::string shortened(std::string_view s) {
    constexpr std::size_t kMax = 40;
    return s.size() <= kMax ? std::string(s) : std::string(s.substr(0, kMax)) + "...";
}

class Parser {
public:
    Parser(std::string_view text, const ParseOptions& options) : m_text(text), m_opt(options) {}

    Result<PoseVector> run() {
        const char* s = m_text.data();
        const std::size_t n = m_text.size();
        std::size_t i = 0;
        while (i < n) {
            const auto c = static_cast<unsigned char>(s[i]);
            if (isAsciiLetter(c)) {
                const std::size_t letterAt = i++;
                // Bounded by 2 * kMaxSteps: any larger count leaves the range from any start,
                // so the accumulation can never overflow however many digits follow.
                int count = 1;
                if (i < n && isAsciiDigit(static_cast<unsigned char>(s[i]))) {
                    if (s[i] == '0') {
                        const auto next = i + 1 < n ? static_cast<unsigned char>(s[i + 1]) : 0;
                        if (isAsciiDigit(next))
                            return fail(i, "count has a leading zero (" +
                                               shortened(digitsAt(letterAt + 1)) + ")");
                        if (!isAsciiLetter(next))
                            return fail(i, "count " + quoteAt(m_text, i) + " of " +
                                               quoteAt(m_text, letterAt) + " must be at least 1");
                        // else: the '0' opens a reference; this letter counts once.
                    } else {
                        count = 0;
                        while (i < n && isAsciiDigit(static_cast<unsigned char>(s[i]))) {
                            count = count * 10 + (s[i] - '0');
                            ++i;
                            if (count > 2 * kMaxSteps)
                                return exceeds(letterAt);
                        }
                    }
                }
                const int dof = (c | 0x20) - 'a';
                const int value = m_v[dof] + (c >= 'a' ? count : -count);
                if (value > kMaxSteps || value < -kMaxSteps)
                    return exceeds(letterAt);
                m_v[dof] = value;
            } else if (c == '0') {
                auto status = reference(i);
                if (!status)
                    return status.error();
            } else if (m_opt.ignoreWhitespace && isSpace(c)) {
                ++i;
            } else {
                return fail(i, "unexpected " + quoteAt(m_text, i));
            }
        }
        return m_v;
    }

private:
    // Parses `0NAME0` at i and adds its pose; advances i past the closing zero.
    Status reference(std::size_t& i) {
        const char* s = m_text.data();
        const std::size_t n = m_text.size();
        const std::size_t start = i++;
        const std::size_t nameStart = i;
        while (i < n && isAsciiLetter(static_cast<unsigned char>(s[i])))
            ++i;
        if (i >= n)
            return fail(start,
                        "unterminated ASL reference '" + shortened(m_text.substr(start)) + "'");
        if (s[i] != '0')
            return fail(i, "unexpected " + quoteAt(m_text, i) + " in ASL reference '" +
                               shortened(m_text.substr(start, i - start)) + "'");
        if (i == nameStart)
            return fail(start, "empty ASL reference '00'");
        const std::string_view name = m_text.substr(nameStart, i - nameStart);
        ++i;
        const std::string shown = "'0" + shortened(name) + "0'";
        const AslResolver& resolver = m_opt.resolver ? *m_opt.resolver : builtinAslResolver();
        const std::optional<PoseVector> pose = resolver ? resolver(name) : std::nullopt;
        if (!pose)
            return fail(start, "unknown ASL reference " + shown);
        for (int d = 0; d < kDofCount; ++d) {
            const long long value = static_cast<long long>(m_v[d]) + (*pose)[d];
            if (value > kMaxSteps || value < -kMaxSteps)
                return fail(start, shown + " makes '" + std::string(1, char('a' + d)) +
                                       "' exceed " + std::to_string(kMaxSteps) + " steps");
            m_v[d] = static_cast<int>(value);
        }
        return Ok{};
    }

    std::string_view digitsAt(std::size_t from) const {
        std::size_t to = from;
        while (to < m_text.size() && isAsciiDigit(static_cast<unsigned char>(m_text[to])))
            ++to;
        return m_text.substr(from, to - from);
    }

    Error fail(std::size_t offset, std::string message) const {
        return Error{std::move(message), m_opt.line, text::columnOf(m_text, offset)};
    }
    Error exceeds(std::size_t letterAt) const {
        return fail(letterAt,
                    quoteAt(m_text, letterAt) + " exceeds " + std::to_string(kMaxSteps) + " steps");
    }

    std::string_view m_text;
    const ParseOptions& m_opt;
    PoseVector m_v{};
};

Result<PoseVector> checkedSum(const PoseVector& a, const PoseVector& b, int sign) {
    PoseVector out{};
    for (int d = 0; d < kDofCount; ++d) {
        const long long value = static_cast<long long>(a[d]) + sign * static_cast<long long>(b[d]);
        if (value > kMaxSteps || value < -kMaxSteps)
            return Error{"'" + std::string(1, char('a' + d)) + "' exceeds " +
                         std::to_string(kMaxSteps) + " steps (" + std::to_string(value) + ")"};
        out[d] = static_cast<int>(value);
    }
    return out;
}

} // namespace

Result<PoseVector> parseCode(std::string_view text, const ParseOptions& options) {
    return Parser(text, options).run();
}

void appendCompact(std::string& out, const PoseVector& v) {
    // Worst case: 26 letters, each with a sign-free 10-digit int.
    char buf[kDofCount * 11];
    char* p = buf;
    char* const end = buf + sizeof buf;
    for (int d = 0; d < kDofCount; ++d) {
        const int x = v[d];
        if (x == 0)
            continue;
        *p++ = static_cast<char>((x > 0 ? 'a' : 'A') + d);
        const unsigned long long magnitude =
            x > 0 ? static_cast<unsigned long long>(x) : 0ull - static_cast<unsigned long long>(x);
        if (magnitude != 1)
            p = std::to_chars(p, end, magnitude).ptr;
    }
    out.append(buf, static_cast<std::size_t>(p - buf));
}

std::string compact(const PoseVector& v) {
    std::string out;
    appendCompact(out, v);
    return out;
}

Result<std::string> compactCode(std::string_view text, const ParseOptions& options) {
    auto v = parseCode(text, options);
    if (!v)
        return v.error();
    return compact(*v);
}

std::string formatVector(const PoseVector& v) {
    char buf[kDofCount * 12 + 2];
    char* p = buf;
    char* const end = buf + sizeof buf;
    *p++ = '[';
    for (int d = 0; d < kDofCount; ++d) {
        if (d > 0)
            *p++ = ',';
        p = std::to_chars(p, end, v[d]).ptr;
    }
    *p++ = ']';
    return std::string(buf, static_cast<std::size_t>(p - buf));
}

Result<PoseVector> add(const PoseVector& a, const PoseVector& b) {
    return checkedSum(a, b, 1);
}

Result<PoseVector> difference(const PoseVector& from, const PoseVector& to) {
    return checkedSum(to, from, -1);
}

PoseVector negate(const PoseVector& v) {
    PoseVector out{};
    for (int d = 0; d < kDofCount; ++d)
        // Saturating only matters for out-of-range vectors built by hand (INT_MIN has no negation).
        out[d] = v[d] == std::numeric_limits<int>::min() ? std::numeric_limits<int>::max() : -v[d];
    return out;
}

} // namespace hc
