// Library::importText (all-or-nothing) and the seeding of shipped content.
#include "library.h"

#include "library_format.h"
#include "library_resolver.h"
#include "library_sql.h"
#include "schema.h"
#include "seeds.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <set>

namespace hc::db {

using namespace dbsql;

namespace {

constexpr std::string_view kSeedAuthor = "handcode";
// Imports of at least this many entries index them for search in one statement.
constexpr std::size_t kBulkImport = 200;

Error atLine(const Error& e, int line, int codeColumn) {
    return Error{e.message, line, e.column > 0 ? codeColumn + e.column - 1 : codeColumn};
}

} // namespace

namespace dbsql {

// FNV-1a over every seed file: when it changes, the shipped content changed.
std::string seedSignature() {
    std::uint64_t h = 1469598103934665603ULL;
    auto mix = [&h](std::string_view s) {
        for (unsigned char c : s)
            h = (h ^ c) * 1099511628211ULL;
        h = (h ^ 0xff) * 1099511628211ULL; // separator, so "ab"+"c" != "a"+"bc"
    };
    mix("seed-rules-1"); // bump when applySeeds() changes what it does
    for (const SeedFile& f : seedFiles()) {
        mix(f.name);
        mix(f.text);
    }
    char buf[20];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

bool isShippedName(std::string_view name) {
    static const std::set<std::string> names = [] {
        std::set<std::string> out;
        for (const SeedFile& f : seedFiles())
            for (const ParsedEntry& p : parseLibraryText(f.text, f.name).entries)
                out.insert(foldCase(p.entry.name));
        return out;
    }();
    return names.count(foldCase(name)) != 0;
}

} // namespace dbsql

ImportReport Library::importText(std::string_view text, std::string_view sourceName,
                                 const ImportOptions& options) {
    ImportReport report;
    ParsedText parsed = parseLibraryText(text, sourceName);
    report.problems = std::move(parsed.errors);

    // References may name entries of the same file, so the file's names shadow the library's.
    std::map<std::string, std::string> byName;
    bool indexed = false;
    AslResolver resolver = makeResolver([&](std::string_view name) -> std::optional<std::string> {
        if (!indexed) { // built on the first reference only: most files have none
            for (const ParsedEntry& p : parsed.entries)
                byName.emplace(foldCase(p.entry.name), p.entry.code);
            indexed = true;
        }
        if (auto it = byName.find(foldCase(name)); it != byName.end())
            return it->second;
        return codeOf(name);
    });
    for (const ParsedEntry& p : parsed.entries)
        if (auto s = validateCodeText(p.entry.code, resolver); !s)
            report.problems.push_back(atLine(s.error(), p.line, p.codeColumn));
    auto fail = [&report]() {
        std::stable_sort(report.problems.begin(), report.problems.end(),
                         [](const Error& a, const Error& b) { return a.line < b.line; });
        report.added = report.replaced = 0;
        return report;
    };
    if (!report.problems.empty())
        return fail();

    if (auto s = makeWritable(); !s) {
        report.problems.push_back(s.error());
        return fail();
    }
    auto tx = Transaction::begin(*m_db);
    if (!tx) {
        report.problems.push_back(tx.error());
        return fail();
    }
    // A bulk import indexes its new rows with one INSERT ... SELECT instead of one trigger run
    // per row (several times faster). The trigger is dropped and re-created inside the
    // transaction, so a failure rolls that back too.
    const bool bulk = parsed.entries.size() >= kBulkImport;
    std::int64_t lastId = 0;
    if (bulk) {
        auto maxId = m_db->queryInteger("SELECT coalesce(max(id), 0) FROM entry");
        auto dropped = maxId ? m_db->exec("DROP TRIGGER entry_fts_insert") : Status(maxId.error());
        if (!dropped) {
            report.problems.push_back(dropped.error());
            return fail();
        }
        lastId = *maxId;
    }
    std::int64_t time = now();
    Statement& insert = m_db->cached(kInsert);
    Statement& replace = m_db->cached(kReplace);
    Statement& restore = m_db->cached(kRestoreName);
    // Inserting in name order appends to the name index instead of splitting pages all over
    // it (problems are reported in line order all the same).
    for (std::size_t index : parsed.byName) {
        ParsedEntry& p = parsed.entries[index];
        p.entry.author = options.author;
        auto s = restore.bind(1, p.entry.name).run();
        if (s)
            s = bindEntry(insert, p.entry, time)
                    .bind(9, std::int64_t{0})
                    .bind(10, std::int64_t{0})
                    .run();
        if (s && m_db->changes() == 1) {
            ++report.added;
            continue;
        }
        if (s && options.replace) {
            s = bindEntry(replace, p.entry, time).run();
            if (s) {
                ++report.replaced;
                continue;
            }
        }
        report.problems.push_back(
            s ? Error{"an entry named '" + p.entry.name +
                          "' already exists (import with --replace to overwrite it)",
                      p.line, p.nameColumn}
              : Error{s.error().message, p.line});
    }
    if (!report.problems.empty())
        return fail(); // the transaction rolls back: nothing was written
    if (bulk) {
        auto& index = m_db->cached("INSERT INTO entry_fts(rowid, name, tags, notes) "
                                   "SELECT id, name, tags, notes FROM entry WHERE id > ?1");
        auto s = index.bind(1, lastId).run();
        if (s)
            s = m_db->exec(kFtsInsertTrigger);
        if (!s) {
            report.problems.push_back(s.error());
            return fail();
        }
    }
    if (auto s = (*tx)->commit(); !s) {
        report.problems.push_back(s.error());
        return fail();
    }
    return report;
}

// Adds shipped entries that are missing and updates built-in ones the user has not edited
// when the shipped content is newer (or, at the same version, different). Entries the user
// made or edited (builtin = 0) are never touched, nor are shipped entries the user removed
// brought back (removed_builtin). Invalid seed lines are skipped (the seed
// tests keep them out of a release).
Status Library::applySeeds() {
    return writing([this] { return addSeeds(); });
}

Status Library::addSeeds() {
    AslResolver resolver = this->resolver();
    std::int64_t time = now();
    Statement& existing =
        m_db->cached("SELECT id, builtin, content_version, category, code, profile, notes, tags "
                     "FROM entry WHERE name = ?1");
    Statement& insert = m_db->cached(kInsert);
    Statement& removed = m_db->cached("SELECT 1 FROM removed_builtin WHERE name = ?1");
    Statement& update = m_db->cached(
        "UPDATE entry SET category = ?2, code = ?3, profile = ?4, notes = ?5, tags = ?6, "
        "modified = ?7, content_version = ?8 WHERE id = ?1");
    for (const SeedFile& file : seedFiles()) {
        ParsedText parsed = parseLibraryText(file.text, file.name);
        if (parsed.format != TextFormat::Library)
            continue;
        for (ParsedEntry& p : parsed.entries) {
            Entry& e = p.entry;
            if (!validateCodeText(e.code, resolver))
                continue;
            e.author = std::string(kSeedAuthor);
            struct Stored {
                std::int64_t id;
                bool builtin;
                std::int64_t version;
                bool same; // holds exactly the shipped content
            };
            std::optional<Stored> stored;
            auto row = existing.bind(1, e.name).firstRow([&] {
                stored = Stored{existing.integer(0), existing.integer(1) != 0, existing.integer(2),
                                existing.text(3) == categoryName(e.category) &&
                                    existing.text(4) == e.code && existing.text(5) == e.profile &&
                                    existing.text(6) == e.notes &&
                                    existing.text(7) == joinTags(e.tags)};
            });
            if (!row)
                return row.error();
            Status s = Ok{};
            if (!stored) {
                auto gone = removed.bind(1, e.name).firstRow([] {});
                if (!gone)
                    return gone.error();
                if (*gone) // the user deleted it: it stays deleted
                    continue;
                s = bindEntry(insert, e, time)
                        .bind(9, std::int64_t{1})
                        .bind(10, std::int64_t{parsed.contentVersion})
                        .run();
            } else if (stored->builtin && (parsed.contentVersion > stored->version ||
                                           (parsed.contentVersion == stored->version &&
                                            !stored->same))) {
                s = update.bind(1, stored->id)
                        .bind(2, categoryName(e.category))
                        .bind(3, e.code)
                        .bind(4, e.profile)
                        .bind(5, e.notes)
                        .bind(6, joinTags(e.tags))
                        .bind(7, time)
                        .bind(8, std::int64_t{parsed.contentVersion})
                        .run();
            }
            if (!s)
                return s;
        }
    }
    auto& meta = m_db->cached("INSERT INTO meta(key, value) VALUES ('seed_signature', ?1) "
                              "ON CONFLICT(key) DO UPDATE SET value = excluded.value");
    return meta.bind(1, seedSignature()).run();
}

} // namespace hc::db
