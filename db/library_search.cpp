// Library::search: name-prefix matches from the name index, then full-text matches.
#include "library.h"

#include "library_sql.h"

#include <algorithm>
#include <cctype>
#include <set>

namespace hc::db {

using namespace dbsql;

namespace {

// Search orders at most this many full-text matches (see search()).
constexpr int kSearchCandidates = 500;

// The words of search text, lower-cased: runs of the characters FTS5's unicode61 tokenizer
// keeps (ASCII letters and digits; any non-ASCII byte is passed on as part of a word).
std::vector<std::string> searchWords(std::string_view text) {
    std::vector<std::string> words;
    auto isWord = [](unsigned char c) { return c >= 0x80 || std::isalnum(c); };
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && !isWord(static_cast<unsigned char>(text[i])))
            ++i;
        std::size_t start = i;
        while (i < text.size() && isWord(static_cast<unsigned char>(text[i])))
            ++i;
        if (i > start)
            words.push_back(foldCase(text.substr(start, i - start)));
    }
    return words;
}

// "fla o" -> "\"fla\"* \"o\"*": every word a prefix, all required; quoting makes every word
// a plain string, never query syntax.
std::string ftsQuery(std::string_view text) {
    std::string query;
    for (const std::string& w : searchWords(text))
        query += (query.empty() ? "\"" : " \"") + w + "\"*";
    return query;
}

// True when every wanted word is a prefix of some word of the (folded) name.
bool nameHasWords(std::string_view foldedName, const std::vector<std::string>& wanted) {
    std::vector<std::string> words = searchWords(foldedName);
    for (const std::string& w : wanted) {
        bool any = false;
        for (const std::string& n : words)
            any = any || n.compare(0, w.size(), w) == 0;
        if (!any)
            return false;
    }
    return true;
}

} // namespace

Result<std::vector<Entry>> Library::search(std::string_view text,
                                           std::optional<Category> category, int limit) {
    std::string match = ftsQuery(text);
    if (limit <= 0)
        return std::vector<Entry>();
    if (match.empty()) {
        if (!category)
            return std::vector<Entry>();
        // No words: the whole category, in the order list() gives it.
        auto all = list(category);
        if (all && static_cast<int>(all->size()) > limit)
            all.value().resize(static_cast<std::size_t>(limit));
        return all;
    }
    // The category is a bound parameter (NULL: any) of both queries, so it filters before
    // their LIMITs: matches of other categories never crowd out the wanted ones.
    const std::string_view categoryText = category ? categoryName(*category) : std::string_view();
    std::vector<Entry> out;
    std::set<std::string> seen; // folded names already in `out`

    // 1. Names that begin with the text, alphabetically: a range scan of the name index, so
    //    its cost does not grow with the number of matches. The exact name sorts first.
    std::string_view trimmed = text;
    while (!trimmed.empty() && trimmed.front() == ' ')
        trimmed.remove_prefix(1);
    while (!trimmed.empty() && trimmed.back() == ' ')
        trimmed.remove_suffix(1);
    static const std::string byName =
        std::string(kSelectEntry) +
        "WHERE name >= ?1 AND name < ?2 AND (?4 IS NULL OR category = ?4) ORDER BY name LIMIT ?3";
    Statement& names = m_db->cached(byName);
    // No valid UTF-8 byte is 0xff, so every name extending the text sorts below text + 0xff.
    names.bind(1, trimmed).bind(2, std::string(trimmed) + "\xff").bind(3, std::int64_t{limit});
    if (category)
        names.bind(4, categoryText);
    auto named = names.forEachRow([&] {
        if (static_cast<int>(out.size()) < limit && seen.insert(foldCase(names.text(0))).second)
            out.push_back(readEntry(names));
    });
    if (!named)
        return named.error();
    if (static_cast<int>(out.size()) >= limit)
        return out;
    // 2. Entries with words (in names, tags or notes) starting with every word of the text:
    //    entries whose name has the words first, then the others, alphabetically. Only the
    //    first kSearchCandidates full-text matches are considered, which bounds the cost for
    //    very common prefixes in very large libraries (bm25 ranking was 10x slower).
    static const std::string candidatesSql =
        "SELECT entry.id, entry.name FROM entry_fts JOIN entry ON entry.id = entry_fts.rowid "
        "WHERE entry_fts MATCH ?1 AND (?2 IS NULL OR entry.category = ?2) LIMIT " +
        std::to_string(kSearchCandidates);
    Statement& candidates = m_db->cached(candidatesSql);
    candidates.bind(1, match);
    if (category)
        candidates.bind(2, categoryText);
    std::vector<std::string> wanted = searchWords(text);
    struct Candidate {
        bool inName;
        std::string folded;
        std::int64_t id;
    };
    std::vector<Candidate> found;
    auto matched = candidates.forEachRow([&] {
        std::string folded = foldCase(candidates.text(1));
        if (!seen.count(folded))
            found.push_back({nameHasWords(folded, wanted), folded, candidates.integer(0)});
    });
    if (!matched)
        return matched.error();
    std::sort(found.begin(), found.end(), [](const Candidate& a, const Candidate& b) {
        return a.inName != b.inName ? a.inName : a.folded < b.folded;
    });
    static const std::string byId = std::string(kSelectEntry) + "WHERE id = ?1";
    Statement& entry = m_db->cached(byId);
    for (const Candidate& c : found) {
        if (static_cast<int>(out.size()) >= limit)
            break;
        if (auto row = entry.bind(1, c.id).firstRow([&] { out.push_back(readEntry(entry)); });
            !row)
            return row.error();
    }
    return out;
}

} // namespace hc::db
