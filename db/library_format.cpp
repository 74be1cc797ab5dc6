#include "library_format.h"

#include "animation_text.h"
#include "profile.h"
#include "text.h"

#include <algorithm>

namespace hc::db {
namespace {

constexpr std::string_view kMagic = "handcode-library";
constexpr int kMaxContentVersion = 1'000'000'000;
// Version 1 files have no timing words; everything else reads the same.
constexpr int kFirstTimingVersion = 2;

bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

using text::columnOf;
using text::findInvalidUtf8;

struct Word {
    std::string_view text;
    std::size_t offset;
};

std::vector<Word> splitWords(std::string_view line) {
    std::vector<Word> words;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isBlank(line[i]))
            ++i;
        std::size_t start = i;
        while (i < line.size() && !isBlank(line[i]))
            ++i;
        if (i > start)
            words.push_back({line.substr(start, i - start), start});
    }
    return words;
}

Status checkProfile(std::string_view name) {
    if (!builtinProfile(name))
        return Error{"unknown quantization profile '" + std::string(name) +
                     "' (known: paper, fine)"};
    return Ok{};
}

// The name stem bookmark entries get: the file name without folder and extension.
std::string bookmarkStem(std::string_view source) {
    if (auto slash = source.find_last_of('/'); slash != std::string_view::npos)
        source.remove_prefix(slash + 1);
    if (auto dot = source.rfind('.'); dot != std::string_view::npos && dot > 0)
        source = source.substr(0, dot);
    std::string stem;
    for (char c : source)
        stem += static_cast<unsigned char>(c) < 0x20 || c == 0x7f ? '_' : c;
    while (!stem.empty() && (stem.front() == ' ' || stem.front() == '#'))
        stem.erase(stem.begin());
    while (!stem.empty() && stem.back() == ' ')
        stem.pop_back();
    if (stem.size() > 80 || stem.empty() || findInvalidUtf8(stem) != std::string_view::npos)
        stem = "bookmark";
    return stem;
}

// The header line of an animation with this timing, as formatAnimation writes it.
std::string timingHeader(double fps, Interpolation mode) {
    return "# fps=" + text::formatExact(fps) +
           " interpolation=" + std::string(interpolationName(mode));
}

// key=value with an identifier key and a value: a word of an animation header line.
bool isSetting(std::string_view word) {
    const std::size_t eq = word.find('=');
    if (eq == 0 || eq == std::string_view::npos || eq + 1 == word.size() ||
        text::isAsciiDigit(static_cast<unsigned char>(word[0])))
        return false;
    for (char c : word.substr(0, eq))
        if (!text::isAsciiLetter(static_cast<unsigned char>(c)) &&
            !text::isAsciiDigit(static_cast<unsigned char>(c)) && c != '_')
            return false;
    return true;
}

// A stored code split into its timing (the header line's words) and its keys on one line.
struct CodeParts {
    std::string timing;
    std::string keys;
};

CodeParts splitCode(std::string_view code) {
    if (code.find('\n') == std::string_view::npos)
        return {{}, std::string(code)};
    CodeParts parts;
    // Not text::splitLines: a '\r' before a '\n' stays in the keys kept as written below.
    for (std::size_t pos = 0; pos <= code.size();) {
        const std::size_t end = std::min(code.find('\n', pos), code.size());
        const std::string_view line = code.substr(pos, end - pos);
        pos = end + 1;
        const auto words = splitWords(line);
        if (words.empty())
            continue;
        if (line[words[0].offset] != '#') {
            // A line without tabs is kept as written, so that what the reader stored (the
            // keys as the field had them) is written back unchanged.
            std::string keys;
            if (line.find('\t') == std::string_view::npos)
                keys = std::string(line.substr(words[0].offset));
            else
                for (const Word& w : words)
                    keys += (keys.empty() ? "" : " ") + std::string(w.text);
            parts.keys += (parts.keys.empty() ? "" : " ") + keys;
            continue;
        }
        // Animation text: a '#' line of key=value words before the keys is the header; any
        // other '#' line is a comment, which a one-line field cannot hold.
        const auto settings = splitWords(line.substr(words[0].offset + 1));
        if (!parts.keys.empty() || !parts.timing.empty() || settings.empty() ||
            !std::all_of(settings.begin(), settings.end(),
                         [](const Word& w) { return isSetting(w.text); }))
            continue;
        for (const Word& w : settings)
            parts.timing += (parts.timing.empty() ? "" : " ") + std::string(w.text);
    }
    return parts;
}

std::string joinParts(const CodeParts& parts) {
    if (parts.timing.empty())
        return parts.keys;
    return parts.keys.empty() ? parts.timing : parts.timing + " " + parts.keys;
}

class Reader {
public:
    Reader(std::string_view source) : m_stem(bookmarkStem(source)) {}

    ParsedText run(std::string_view text) {
        if (text.substr(0, 3) == "\xef\xbb\xbf") // a byte-order mark some editors write
            text.remove_prefix(3);
        const std::vector<std::string_view> lines = text::splitLines(text);
        m_out.entries.reserve(lines.size());
        m_out.format = TextFormat::Bookmarks;
        for (std::string_view line : lines) {
            auto words = splitWords(line);
            if (words.empty())
                continue;
            if (words[0].text == "#" && words.size() > 1 && words[1].text == kMagic)
                m_out.format = TextFormat::Library;
            break;
        }
        bool headerSeen = false;
        for (std::size_t i = 0; i < lines.size(); ++i) {
            m_line = static_cast<int>(i) + 1;
            std::string_view line = lines[i];
            std::size_t first = 0;
            while (first < line.size() && isBlank(line[first]))
                ++first;
            if (auto bad = findInvalidUtf8(line); bad != std::string_view::npos) {
                fail(columnOf(line, bad), "the text is not valid UTF-8");
                // A broken header is still the header: no later '#' line may become one
                // (and switch the format version after entries were read).
                if (first < line.size())
                    headerSeen = true;
                continue;
            }
            if (first == line.size())
                continue;
            if (line[first] == '#') {
                if (m_out.format == TextFormat::Library && !headerSeen) {
                    headerSeen = true;
                    header(line, splitWords(line));
                } else if (m_out.format == TextFormat::Library) {
                    directive(line, splitWords(line));
                }
                continue;
            }
            if (m_out.format == TextFormat::Library)
                libraryLine(line);
            else
                bookmarkLine(line, splitWords(line));
        }
        orderByName();
        return std::move(m_out);
    }

private:
    void fail(int column, std::string message) {
        m_out.errors.push_back(Error{std::move(message), m_line, column});
    }

    void header(std::string_view line, const std::vector<Word>& words) {
        if (words[0].text != "#" || words.size() < 3) {
            fail(1, "the header must read '# handcode-library " +
                        std::to_string(kLibraryFormatVersion) + " profile=NAME'");
            return;
        }
        const Word& version = words[2];
        int v = 0;
        for (int known = 1; known <= kLibraryFormatVersion; ++known)
            if (version.text == std::to_string(known))
                v = known;
        if (v == 0) {
            bool digits = version.text.find_first_not_of("0123456789") == std::string::npos;
            fail(columnOf(line, version.offset),
                 digits ? "library format version " + std::string(version.text) +
                              " is not supported (this program reads versions 1 to " +
                              std::to_string(kLibraryFormatVersion) + ")"
                        : "expected the format version after 'handcode-library'");
            return;
        }
        m_out.version = v;
        for (std::size_t i = 3; i < words.size(); ++i) {
            std::string_view w = words[i].text;
            int column = columnOf(line, words[i].offset);
            auto eq = w.find('=');
            std::string_view key = w.substr(0, eq);
            std::string_view value = eq == std::string_view::npos ? "" : w.substr(eq + 1);
            if (key == "profile" && eq != std::string_view::npos) {
                if (auto s = checkProfile(value); !s)
                    fail(column, s.error().message);
                else
                    m_profile = std::string(value);
            } else if (key == "content" && eq != std::string_view::npos) {
                int v = 0;
                bool okDigits = !value.empty() && value.size() <= 9 &&
                                value.find_first_not_of("0123456789") == std::string::npos;
                if (okDigits)
                    v = std::stoi(std::string(value));
                if (!okDigits || v > kMaxContentVersion)
                    fail(column,
                         "content version '" + std::string(value) + "' is not a whole number");
                else
                    m_out.contentVersion = v;
            } else {
                fail(column, "unknown header setting '" + std::string(w) +
                                 "' (expected profile=NAME or content=N)");
            }
        }
    }

    // "# profile=NAME" switches the profile; any other comment is ignored.
    void directive(std::string_view line, const std::vector<Word>& words) {
        if (words.size() != 2 || words[0].text != "#" || words[1].text.substr(0, 8) != "profile=")
            return;
        std::string_view value = words[1].text.substr(8);
        if (auto s = checkProfile(value); !s)
            fail(columnOf(line, words[1].offset), s.error().message);
        else
            m_profile = std::string(value);
    }

    void libraryLine(std::string_view line) {
        auto fields = text::splitTabs(line);
        if (fields.size() < 4 || fields.size() > 5) {
            fail(0, "expected 4 or 5 tab-separated fields (name, category, code, notes[, tags]), "
                    "found " +
                        std::to_string(fields.size()));
            return;
        }
        ParsedEntry p;
        p.line = m_line;
        Entry& e = p.entry;
        e.name = std::string(fields[0]);
        if (auto s = validateName(e.name); !s) {
            fail(1, s.error().message);
            return;
        }
        std::size_t categoryAt = fields[0].size() + 1;
        auto category = categoryFromName(fields[1]);
        if (!category) {
            fail(columnOf(line, categoryAt), "unknown category '" + std::string(fields[1]) +
                                                 "' (expected one of: " + categoryList() + ")");
            return;
        }
        e.category = *category;
        std::size_t codeAt = categoryAt + fields[1].size() + 1;
        p.codeColumn = columnOf(line, codeAt);
        e.code = std::string(fields[2]);
        if (m_out.version >= kFirstTimingVersion) {
            if (!timing(line, codeAt, fields[2], p))
                return;
        } else if (const auto words = splitWords(fields[2]);
                   !words.empty() && words[0].text.find('=') != std::string_view::npos) {
            // Not a code in any form; refused here so that the entries read can always be
            // written as version 2, where such a word would be read as timing.
            fail(columnOf(line, codeAt + words[0].offset),
                 "'" + std::string(words[0].text) +
                     "' is not a code (timing words need library format 2)");
            return;
        }
        e.notes = unescapeNotes(fields[3]);
        if (fields.size() == 5)
            e.tags = parseTags(fields[4]);
        e.profile = m_profile;
        add(std::move(p));
    }

    // Leading "fps=N interpolation=MODE" words of a code field (version 2) become the header
    // line of the stored animation text; the keys after them stay as written, and codeColumn
    // points at them. False (after an error) when the timing is wrong.
    bool timing(std::string_view line, std::size_t fieldAt, std::string_view field,
                ParsedEntry& p) {
        const auto words = splitWords(field);
        std::size_t n = 0;
        while (n < words.size() && words[n].text.find('=') != std::string_view::npos)
            ++n;
        if (n == 0)
            return true;
        std::optional<double> fps;
        std::optional<Interpolation> mode;
        for (std::size_t i = 0; i < n; ++i) {
            const Word& w = words[i];
            const int column = columnOf(line, fieldAt + w.offset);
            const std::size_t eq = w.text.find('=');
            const std::string_view key = w.text.substr(0, eq);
            if (key != "fps" && key != "interpolation") {
                fail(column, "unknown timing setting '" + std::string(w.text) +
                                 "' (expected fps=N or interpolation=MODE before the keys)");
                return false;
            }
            if ((key == "fps" && fps) || (key == "interpolation" && mode)) {
                fail(column, "repeated timing setting '" + std::string(key) + "'");
                return false;
            }
            if (eq + 1 == w.text.size()) {
                fail(column, "timing setting '" + std::string(key) + "' has no value");
                return false;
            }
            // The animation header's own rules decide what a good value is.
            auto header = parseAnimation("# " + std::string(w.text));
            if (!header) {
                const int at = header.error().column; // in "# " + word, where the word is at 3
                fail(at > 0 ? column + at - 3 : column, header.error().message);
                return false;
            }
            if (key == "fps")
                fps = header->fps();
            else
                mode = header->interpolation();
        }
        // What follows must read as keys on the stored text's second line: a '#' there would
        // make it a comment, and a pose has no timing.
        if (n == words.size() ||
            !text::isAsciiDigit(static_cast<unsigned char>(words[n].text[0])) ||
            field.find(':', words[n].offset) == std::string_view::npos) {
            const std::size_t at = n == words.size() ? words[0].offset : words[n].offset;
            fail(columnOf(line, fieldAt + at),
                 "timing settings must be followed by the animation's FRAME:CODE keys");
            return false;
        }
        Entry& e = p.entry;
        e.code = timingHeader(fps.value_or(kDefaultFps), mode.value_or(Interpolation::Flat)) +
                 "\n" + std::string(field.substr(words[n].offset));
        p.codeColumn = columnOf(line, fieldAt + words[n].offset);
        return true;
    }

    void bookmarkLine(std::string_view line, const std::vector<Word>& words) {
        if (std::count(line.begin(), line.end(), '\t') >= 3) {
            fail(0,
                 "this looks like a library export without its header line '# handcode-library " +
                     std::to_string(kLibraryFormatVersion) + " profile=paper'");
            return;
        }
        for (const Word& w : words) {
            ParsedEntry p;
            p.line = m_line;
            p.codeColumn = columnOf(line, w.offset);
            p.nameColumn = p.codeColumn;
            p.entry.name = m_stem + " " + std::to_string(++m_bookmarks);
            p.entry.category = Category::Custom;
            p.entry.code = std::string(w.text);
            p.entry.notes = "Bookmark from " + m_stem + ".";
            add(std::move(p));
        }
    }

    void add(ParsedEntry p) { m_out.entries.push_back(std::move(p)); }

    // Sorts the entries by name once, for both the duplicate check and the importer (which
    // inserts in name order); a repeated name is reported on its later lines and left out.
    void orderByName() {
        auto& entries = m_out.entries;
        // Folded names in one buffer, compared with memcmp: several times faster than folding
        // inside the comparator.
        std::string folded;
        std::vector<std::size_t> offsets(entries.size() + 1, 0);
        for (std::size_t i = 0; i < entries.size(); ++i) {
            folded += foldCase(entries[i].entry.name);
            offsets[i + 1] = folded.size();
        }
        auto key = [&](std::size_t i) {
            return std::string_view(folded).substr(offsets[i], offsets[i + 1] - offsets[i]);
        };
        std::vector<std::size_t> order(entries.size());
        for (std::size_t i = 0; i < order.size(); ++i)
            order[i] = i;
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
        std::vector<char> repeated(entries.size(), 0);
        std::size_t groupStart = 0;
        for (std::size_t k = 1; k < order.size(); ++k) {
            const ParsedEntry& first = entries[order[groupStart]];
            const ParsedEntry& p = entries[order[k]];
            if (key(order[groupStart]) != key(order[k])) {
                groupStart = k;
                continue;
            }
            repeated[order[k]] = 1;
            m_out.errors.push_back(Error{"duplicate name '" + p.entry.name + "' (first on line " +
                                             std::to_string(first.line) + ")",
                                         p.line, p.nameColumn});
        }
        std::vector<std::size_t> newIndex(entries.size());
        std::size_t kept = 0;
        for (std::size_t i = 0; i < entries.size(); ++i) {
            newIndex[i] = kept;
            if (repeated[i])
                continue;
            if (kept != i) // self-move-assignment would empty the strings
                entries[kept] = std::move(entries[i]);
            ++kept;
        }
        entries.resize(kept);
        m_out.byName.clear();
        m_out.byName.reserve(kept);
        for (std::size_t i : order)
            if (!repeated[i])
                m_out.byName.push_back(newIndex[i]);
        std::stable_sort(m_out.errors.begin(), m_out.errors.end(),
                         [](const Error& a, const Error& b) { return a.line < b.line; });
    }

    std::string m_stem; ///< what bookmark entries are named after (see bookmarkStem)
    ParsedText m_out;
    std::string m_profile = "paper";
    int m_line = 0;
    int m_bookmarks = 0;
};

} // namespace

ParsedText parseLibraryText(std::string_view text, std::string_view sourceName) {
    return Reader(sourceName).run(text);
}

std::string formatLibraryText(const std::vector<Entry>& entries) {
    // Version 1 when no entry has timing, so that older programs still read the file.
    std::vector<std::string> fields;
    fields.reserve(entries.size());
    int version = 1;
    for (const Entry& e : entries) {
        const CodeParts parts = splitCode(e.code);
        if (!parts.timing.empty())
            version = kLibraryFormatVersion;
        fields.push_back(joinParts(parts));
    }
    std::string profile = entries.empty() ? "paper" : entries.front().profile;
    std::string out = "# " + std::string(kMagic) + " " + std::to_string(version) +
                      " profile=" + profile + "\n# name\tcategory\tcode\tnotes\ttags\n";
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const Entry& e = entries[i];
        if (e.profile != profile) {
            profile = e.profile;
            out += "# profile=" + profile + "\n";
        }
        out += e.name;
        out += '\t';
        out += categoryName(e.category);
        out += '\t';
        out += fields[i];
        out += '\t';
        out += escapeNotes(e.notes);
        if (!e.tags.empty())
            out += "\t" + joinTags(e.tags);
        out += '\n';
    }
    return out;
}

std::string codeField(std::string_view code) {
    return joinParts(splitCode(code));
}

std::string animationCode(const Animation& animation) {
    std::string code;
    if (animation.fps() != kDefaultFps || animation.interpolation() != Interpolation::Flat)
        code = timingHeader(animation.fps(), animation.interpolation()) + "\n";
    return code + splitCode(formatAnimation(animation)).keys;
}

std::string escapeNotes(std::string_view notes) {
    std::string out;
    out.reserve(notes.size());
    for (char c : notes) {
        switch (c) {
        case '\\':
            out += "\\\\";
            break;
        case '\t':
            out += "\\t";
            break;
        case '\n':
            out += "\\n";
            break;
        case '\r':
            break; // line ends are normalised to \n
        default:
            out += c;
        }
    }
    return out;
}

std::string unescapeNotes(std::string_view field) {
    std::string out;
    out.reserve(field.size());
    for (std::size_t i = 0; i < field.size(); ++i) {
        char c = field[i];
        if (c == '\\' && i + 1 < field.size()) {
            char n = field[i + 1];
            if (n == '\\' || n == 't' || n == 'n') {
                out += n == 't' ? '\t' : n == 'n' ? '\n' : '\\';
                ++i;
                continue;
            }
        }
        out += c;
    }
    return out;
}

} // namespace hc::db
