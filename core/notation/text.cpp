#include "text.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>

namespace hc::text {

std::vector<std::string_view> splitLines(std::string_view text) {
    std::vector<std::string_view> lines;
    for (std::size_t pos = 0; pos <= text.size();) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string_view::npos)
            end = text.size();
        std::string_view line = text.substr(pos, end - pos);
        if (!line.empty() && line.back() == '\r')
            line.remove_suffix(1);
        lines.push_back(line);
        pos = end + 1;
    }
    return lines;
}

std::vector<std::string_view> splitTabs(std::string_view line) {
    std::vector<std::string_view> fields;
    for (std::size_t start = 0;;) {
        const std::size_t tab = line.find('\t', start);
        fields.push_back(line.substr(start, tab == std::string_view::npos ? tab : tab - start));
        if (tab == std::string_view::npos)
            return fields;
        start = tab + 1;
    }
}

int columnOf(std::string_view line, std::size_t offset) {
    // A character starts at every byte that is not a continuation byte (10xxxxxx). The readers
    // ask this for every word they report, so count eight bytes at a time: a byte is a
    // continuation byte when its top bit is set and the bit below it is clear.
    const std::size_t end = std::min(offset, line.size());
    std::size_t starts = 0;
    std::size_t i = 0;
    for (; i + 8 <= end; i += 8) {
        std::uint64_t w;
        std::memcpy(&w, line.data() + i, 8);
        const std::uint64_t continuation = w & ~(w << 1) & 0x8080808080808080ull;
        starts += 8 - static_cast<std::size_t>(std::popcount(continuation));
    }
    for (; i < end; ++i)
        starts += isContinuationByte(static_cast<unsigned char>(line[i])) ? 0 : 1;
    constexpr auto kMax = static_cast<std::size_t>(std::numeric_limits<int>::max());
    return static_cast<int>(std::min(starts + 1, kMax));
}

std::size_t utf8SequenceLength(std::string_view text, std::size_t offset) {
    const auto at = [&](std::size_t k) {
        return offset + k < text.size() ? static_cast<unsigned char>(text[offset + k]) : 0;
    };
    const unsigned char lead = at(0);
    if (offset >= text.size())
        return 0;
    if (lead < 0x80)
        return 1;
    std::size_t length = 0;
    unsigned char lo = 0x80, hi = 0xBF; // allowed range of the second byte
    if (lead >= 0xC2 && lead <= 0xDF) {
        length = 2;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
        length = 3;
        lo = lead == 0xE0 ? 0xA0 : 0x80; // no overlong forms
        hi = lead == 0xED ? 0x9F : 0xBF; // no surrogates
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        length = 4;
        lo = lead == 0xF0 ? 0x90 : 0x80;
        hi = lead == 0xF4 ? 0x8F : 0xBF; // nothing beyond U+10FFFF
    } else {
        return 0;
    }
    if (at(1) < lo || at(1) > hi)
        return 0;
    for (std::size_t k = 2; k < length; ++k)
        if (!isContinuationByte(at(k)))
            return 0;
    return length;
}

std::size_t findInvalidUtf8(std::string_view text) {
    std::size_t i = 0;
    while (i < text.size()) {
        const std::size_t n = utf8SequenceLength(text, i);
        if (n == 0)
            return i;
        i += n;
    }
    return std::string_view::npos;
}

std::string quoteCharacterAt(std::string_view text, std::size_t offset, ControlEscapes escapes) {
    const std::size_t n = utf8SequenceLength(text, offset);
    const auto c = offset < text.size() ? static_cast<unsigned char>(text[offset]) : 0;
    if (n == 1 && escapes == ControlEscapes::CStyle) {
        if (c == '\t')
            return "'\\t'";
        if (c == '\n')
            return "'\\n'";
        if (c == '\r')
            return "'\\r'";
    }
    if (n == 0 || (n == 1 && (c < 0x20 || c == 0x7F))) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\x%02X", c);
        return std::string("'") + buf + "'";
    }
    return "'" + std::string(text.substr(offset, n)) + "'";
}

std::string quoteByte(char c) {
    return quoteCharacterAt(std::string_view(&c, 1), 0);
}

std::string toLowerAscii(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        if (c >= 'A' && c <= 'Z')
            c = char(c - 'A' + 'a');
    return out;
}

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
    if (a.size() != b.size())
        return false;
    const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; };
    for (std::size_t i = 0; i < a.size(); ++i)
        if (lower(a[i]) != lower(b[i]))
            return false;
    return true;
}

std::string formatNumber(double v, int significant) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*g", significant, v);
    return buf;
}

std::string formatExact(double v) {
    char buf[512]; // the longest fixed form of a double fits
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
    if (r.ec != std::errc())
        return std::to_string(v);
    return std::string(buf, r.ptr);
}

Error relocate(Error e, int line, int columnOffset) {
    if (line > 0)
        e.line = line;
    if (e.column > 0)
        e.column += columnOffset;
    return e;
}

} // namespace hc::text
