#include "entry.h"

#include "motion.h"
#include "text.h"

#include <algorithm>
#include <array>

namespace hc::db {
namespace {

constexpr std::array<std::string_view, kCategoryCount> kCategoryNames = {
    "fingerspelling", "number", "handshape", "manipulative", "gesture", "custom"};

constexpr std::size_t kMaxNameLength = 100;

bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

} // namespace

std::string_view categoryName(Category c) {
    return kCategoryNames[static_cast<int>(c)];
}

std::optional<Category> categoryFromName(std::string_view name) {
    for (int i = 0; i < kCategoryCount; ++i)
        if (text::equalsIgnoreCase(name, kCategoryNames[i]))
            return static_cast<Category>(i);
    return std::nullopt;
}

std::string categoryList() {
    std::string out;
    for (auto n : kCategoryNames)
        out += (out.empty() ? "" : ", ") + std::string(n);
    return out;
}

bool Entry::isAnimationText(std::string_view code) {
    return hc::isAnimationText(code);
}

Status validateName(std::string_view name) {
    if (name.empty())
        return Error{"the name is empty"};
    if (text::findInvalidUtf8(name) != std::string_view::npos)
        return Error{"the name is not valid UTF-8"};
    std::size_t characters = 0;
    for (char c : name) {
        auto u = static_cast<unsigned char>(c);
        if (u < 0x20 || u == 0x7f)
            return Error{"the name contains a control character"};
        characters += !text::isContinuationByte(u);
    }
    if (characters > kMaxNameLength)
        return Error{"the name is longer than " + std::to_string(kMaxNameLength) + " characters"};
    if (name.front() == ' ' || name.back() == ' ')
        return Error{"the name starts or ends with a blank"};
    if (name.front() == '#') // it would read back as a comment line
        return Error{"the name starts with '#'"};
    return Ok{};
}

std::vector<std::string> parseTags(std::string_view text) {
    std::vector<std::string> tags;
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && (isBlank(text[i]) || text[i] == ','))
            ++i;
        std::size_t start = i;
        while (i < text.size() && !isBlank(text[i]) && text[i] != ',')
            ++i;
        if (i > start)
            tags.push_back(foldCase(text.substr(start, i - start)));
    }
    std::sort(tags.begin(), tags.end());
    tags.erase(std::unique(tags.begin(), tags.end()), tags.end());
    return tags;
}

std::string joinTags(const std::vector<std::string>& tags) {
    std::string out;
    for (const auto& t : tags)
        out += (out.empty() ? "" : ",") + t;
    return out;
}

std::string foldCase(std::string_view s) {
    return text::toLowerAscii(s);
}

int numberValue(std::string_view name) {
    static constexpr std::string_view kWords[] = {
        "zero",     "one",     "two",     "three",     "four",     "five",     "six",
        "seven",    "eight",   "nine",    "ten",       "eleven",   "twelve",   "thirteen",
        "fourteen", "fifteen", "sixteen", "seventeen", "eighteen", "nineteen", "twenty"};
    static constexpr std::string_view kTens[] = {"thirty",  "forty",  "fifty", "sixty",
                                                 "seventy", "eighty", "ninety"};
    const std::string folded = foldCase(name);
    for (std::size_t i = 0; i < std::size(kWords); ++i)
        if (folded == kWords[i])
            return static_cast<int>(i);
    for (std::size_t i = 0; i < std::size(kTens); ++i)
        if (folded == kTens[i])
            return 30 + 10 * static_cast<int>(i);
    return -1;
}

} // namespace hc::db
