#include "library.h"

#include "library_format.h"
#include "library_resolver.h"
#include "library_sql.h"
#include "motion.h"
#include "paths.h"
#include "profile.h"
#include "schema.h"
#include "sqlite_db.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <system_error>

namespace hc::db {

using namespace dbsql;

namespace {

namespace fs = std::filesystem;

} // namespace

namespace dbsql {

Entry readEntry(const Statement& st) {
    Entry e;
    e.name = st.text(0);
    e.category = categoryFromName(st.text(1)).value_or(Category::Custom);
    e.code = st.text(2);
    e.profile = st.text(3);
    e.notes = st.text(4);
    e.tags = parseTags(st.text(5));
    e.author = st.text(6);
    e.created = st.integer(7);
    e.modified = st.integer(8);
    e.builtin = st.integer(9) != 0;
    e.contentVersion = static_cast<int>(st.integer(10));
    return e;
}

Statement& bindEntry(Statement& st, const Entry& e, std::int64_t time) {
    return st.bind(1, e.name)
        .bind(2, categoryName(e.category))
        .bind(3, e.code)
        .bind(4, e.profile)
        .bind(5, e.notes)
        .bind(6, joinTags(e.tags))
        .bind(7, e.author)
        .bind(8, time);
}

Error inFile(const std::string& path, const Error& e) {
    return Error{"'" + path + "': " + e.message, e.line, e.column};
}

} // namespace dbsql

Status validateCodeText(std::string_view code, const AslResolver& resolver) {
    MotionOptions options;
    options.ignoreWhitespace = false; // stored and file text: a code is one token
    options.resolver = &resolver;
    auto motion = parseMotion(code, options);
    if (!motion)
        return Error{motion.error().message, 0, motion.error().column};
    return Ok{};
}

Library::Library(std::string path, std::unique_ptr<Connection> db)
    : m_path(std::move(path)), m_db(std::move(db)) {}

Library::~Library() = default;

Result<std::unique_ptr<Library>> Library::open(const std::string& path,
                                               const OpenOptions& options) {
    std::error_code ec;
    auto status = fs::status(path, ec);
    bool fresh = !fs::exists(status);
    if (!fresh && fs::is_directory(status))
        return Error{"'" + path + "' is a folder, not a library file"};
    if (!fresh && fs::file_size(path, ec) == 0 && !ec)
        fresh = true; // an empty file (e.g. from mktemp) holds nothing to lose

    int version = 0;
    bool needsSeeds = options.seed;
    if (!fresh) {
        // Read-only first: nothing is written before the file is known to be ours.
        auto ro = Connection::open(path, Connection::Mode::ReadOnly);
        if (!ro)
            return Error{ro.error().message};
        auto v = verifySchema(**ro);
        if (!v)
            return inFile(path, v.error());
        version = *v;
        if (version >= 1 && options.seed) {
            auto& st = (*ro)->cached("SELECT value FROM meta WHERE key = 'seed_signature'");
            std::string signature;
            if (auto row = st.firstRow([&] { signature = st.text(0); }); !row)
                return inFile(path, row.error());
            needsSeeds = signature != seedSignature();
        }
        if (version == kSchemaVersion && !needsSeeds) {
            if (auto s = configureConnection(**ro); !s)
                return inFile(path, s.error());
            return std::unique_ptr<Library>(new Library(path, std::move(ro.value())));
        }
    }

    auto rw =
        Connection::open(path, fresh ? Connection::Mode::Create : Connection::Mode::ReadWrite);
    if (!rw) {
        if (!fresh && version == kSchemaVersion) {
            // Only a seed update was due and the file is read-only: use it as it is.
            auto ro = Connection::open(path, Connection::Mode::ReadOnly);
            if (!ro)
                return ro.error();
            return std::unique_ptr<Library>(new Library(path, std::move(ro.value())));
        }
        return rw.error();
    }
    if (!fresh) { // verify again: the file may have changed between the two opens
        if (auto v = verifySchema(**rw); !v)
            return inFile(path, v.error());
    }
    if (auto s = configureConnection(**rw); !s)
        return inFile(path, s.error());
    if (auto s = migrate(**rw); !s)
        return inFile(path, s.error());
    std::unique_ptr<Library> library(new Library(path, std::move(rw.value())));
    if (needsSeeds)
        if (auto s = library->applySeeds(); !s)
            return inFile(path, s.error());
    return library;
}

Status Library::makeWritable() {
    if (!m_db->readOnly())
        return Ok{};
    auto rw = Connection::open(m_path, Connection::Mode::ReadWrite);
    if (!rw)
        return rw.error();
    if (auto v = verifySchema(**rw); !v)
        return inFile(m_path, v.error());
    if (auto s = configureConnection(**rw); !s)
        return s;
    m_db = std::move(rw.value());
    return Ok{};
}

std::optional<std::string> Library::codeOf(std::string_view name) {
    std::optional<std::string> code;
    for (std::string_view sql :
         {"SELECT code FROM entry WHERE name = ?1",
          "SELECT code FROM entry WHERE replace(name, ' ', '') = ?1 COLLATE NOCASE LIMIT 1"}) {
        auto& st = m_db->cached(sql);
        if (auto row = st.bind(1, name).firstRow([&] { code = st.text(0); }); row && *row)
            return code;
    }
    return std::nullopt;
}

AslResolver Library::resolver() {
    return makeResolver([this](std::string_view name) { return codeOf(name); });
}

Result<int> Library::count() {
    auto n = m_db->queryInteger("SELECT count(*) FROM entry");
    if (!n)
        return n.error();
    return static_cast<int>(*n);
}

Result<std::vector<Entry>> Library::query(std::string_view sql, std::optional<Category> category) {
    auto& st = m_db->cached(sql);
    if (category)
        st.bind(1, categoryName(*category));
    std::vector<Entry> out;
    if (auto s = st.forEachRow([&] { out.push_back(readEntry(st)); }); !s)
        return s.error();
    return out;
}

Result<std::vector<Entry>> Library::list(std::optional<Category> category) {
    static const std::string sql = std::string(kSelectEntry) +
                                   "WHERE ?1 IS NULL OR category = ?1 ORDER BY " +
                                   std::string(kCategoryOrder) + ", name";
    auto entries = query(sql, category);
    if (entries) // numbers in counting order, the way a teacher lists them
        std::stable_sort(entries.value().begin(), entries.value().end(),
                         [](const Entry& a, const Entry& b) {
                             if (a.category != b.category || a.category != Category::Number)
                                 return false;
                             auto key = [](const Entry& e) {
                                 const int v = numberValue(e.name);
                                 return v >= 0 ? v : std::numeric_limits<int>::max();
                             };
                             return key(a) < key(b);
                         });
    return entries;
}

Result<std::optional<Entry>> Library::find(std::string_view name) {
    static const std::string sql = std::string(kSelectEntry) + "WHERE name = ?1";
    auto& st = m_db->cached(sql);
    std::optional<Entry> e;
    if (auto row = st.bind(1, name).firstRow([&] { e = readEntry(st); }); !row)
        return row.error();
    return e;
}

Result<std::string> Library::exportText(std::optional<Category> category) {
    // Paper-profile entries first, so most exports need no profile switch line.
    static const std::string sql = std::string(kSelectEntry) +
                                   "WHERE ?1 IS NULL OR category = ?1 ORDER BY profile <> 'paper', "
                                   "profile, " +
                                   std::string(kCategoryOrder) + ", name";
    auto entries = query(sql, category);
    if (!entries)
        return entries.error();
    return formatLibraryText(*entries);
}

Status Library::validateStored(const Entry& e, const AslResolver& resolver) {
    if (auto s = validateName(e.name); !s)
        return s;
    if (!builtinProfile(e.profile))
        return Error{"unknown quantization profile '" + e.profile + "'"};
    if (auto s = validateCodeText(e.code, resolver); !s) {
        const Error& err = s.error();
        return Error{(err.column > 0 ? "column " + std::to_string(err.column) + " of the code: "
                                     : std::string("code: ")) +
                     err.message};
    }
    return Ok{};
}

Result<CheckReport> Library::check() {
    CheckReport report;
    auto& integrity = m_db->cached("PRAGMA integrity_check");
    auto checked = integrity.forEachRow([&] {
        if (std::string line = integrity.text(0); line != "ok")
            report.problems.push_back("integrity: " + line);
    });
    if (!checked)
        return checked.error();
    // The FTS index check is a (change-free) write statement: it needs a writable file.
    if (makeWritable()) {
        auto s = m_db->exec("BEGIN; INSERT INTO entry_fts(entry_fts, rank) "
                            "VALUES ('integrity-check', 1)");
        (void)m_db->exec("ROLLBACK");
        if (!s)
            report.problems.push_back("search index: " + s.error().message);
    }
    auto entries = list();
    if (!entries)
        return entries.error();
    report.entries = static_cast<int>(entries->size());
    AslResolver resolver = this->resolver();
    for (const Entry& e : *entries)
        if (auto s = validateStored(e, resolver); !s)
            report.problems.push_back("entry '" + e.name + "': " + s.error().message);
    return report;
}

Result<std::string> defaultLibraryPath() {
    auto folder = userDataFolder();
    if (!folder)
        return folder.error();
    return (fs::path(*folder) / "library.sqlite").string();
}

Status createParentFolders(const std::string& path) {
    fs::path parent = fs::path(path).parent_path();
    if (parent.empty())
        return Ok{};
    std::error_code ec;
    fs::create_directories(parent, ec);
    if (ec)
        return Error{"cannot create the folder '" + parent.string() + "': " + ec.message()};
    return Ok{};
}

Result<std::unique_ptr<Library>> openLibrary(const std::optional<std::string>& path) {
    auto file = path ? Result<std::string>(*path) : defaultLibraryPath();
    if (!file)
        return file.error();
    // A missing file is created and seeded, and so are the folders it would live in.
    if (auto s = createParentFolders(*file); !s)
        return s.error();
    return Library::open(*file);
}

} // namespace hc::db
