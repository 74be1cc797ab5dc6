#include "sqlite_db.h"

#include <sqlite3.h>

namespace hc::db {

Error sqliteError(sqlite3* db, int rc, std::string_view what) {
    std::string detail;
    switch (rc & 0xff) {
    case SQLITE_NOTADB:
        detail = "the file is not a SQLite database";
        break;
    case SQLITE_CORRUPT:
        detail = "the file is damaged (" + std::string(sqlite3_errstr(rc)) + ")";
        break;
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
        detail = "the library is in use by another program";
        break;
    case SQLITE_READONLY:
        detail = "the file is read-only";
        break;
    case SQLITE_FULL:
        detail = "the disk is full";
        break;
    default:
        detail = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
        if (detail == "not an error" || detail.empty())
            detail = sqlite3_errstr(rc);
    }
    return Error{std::string(what) + ": " + detail};
}

Statement::Statement(sqlite3* db, std::string_view sql) : m_db(db), m_sql(sql) {
    m_pendingError = sqlite3_prepare_v3(db, sql.data(), static_cast<int>(sql.size()),
                                        SQLITE_PREPARE_PERSISTENT, &m_stmt, nullptr);
}

Statement::~Statement() {
    sqlite3_finalize(m_stmt);
}

Statement& Statement::bind(int index, std::string_view text) {
    if (m_pendingError == 0)
        m_pendingError = sqlite3_bind_text(m_stmt, index, text.data(),
                                           static_cast<int>(text.size()), SQLITE_TRANSIENT);
    return *this;
}

Statement& Statement::bind(int index, std::int64_t value) {
    if (m_pendingError == 0)
        m_pendingError = sqlite3_bind_int64(m_stmt, index, value);
    return *this;
}

Result<bool> Statement::step() {
    if (m_pendingError != 0) {
        Error e = sqliteError(m_db, m_pendingError, "preparing a query");
        if (m_stmt) // a failed bind: clear it so the cached statement can be reused
            reset();
        return e;
    }
    int rc = sqlite3_step(m_stmt);
    if (rc == SQLITE_ROW)
        return true;
    if (rc == SQLITE_DONE) {
        reset();
        return false;
    }
    Error e = sqliteError(
        m_db, rc, sqlite3_stmt_readonly(m_stmt) ? "reading the library" : "writing the library");
    reset();
    return e;
}

Status Statement::run() {
    return forEachRow([] {});
}

void Statement::reset() {
    if (!m_stmt)
        return;
    sqlite3_reset(m_stmt);
    sqlite3_clear_bindings(m_stmt);
    m_pendingError = 0;
}

std::int64_t Statement::integer(int column) const {
    return sqlite3_column_int64(m_stmt, column);
}

std::string Statement::text(int column) const {
    auto p = reinterpret_cast<const char*>(sqlite3_column_text(m_stmt, column));
    return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(m_stmt, column)))
             : std::string();
}

Result<std::unique_ptr<Connection>> Connection::open(const std::string& path, Mode mode) {
    int flags = SQLITE_OPEN_NOMUTEX;
    flags |= mode == Mode::ReadOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE;
    if (mode == Mode::Create)
        flags |= SQLITE_OPEN_CREATE;
    sqlite3* db = nullptr;
    int rc = sqlite3_open_v2(path.c_str(), &db, flags, nullptr);
    if (rc != SQLITE_OK) {
        Error e = sqliteError(db, rc, "cannot open '" + path + "'");
        sqlite3_close_v2(db);
        return e;
    }
    sqlite3_extended_result_codes(db, 1);
    sqlite3_busy_timeout(db, 2000); // the desktop app and the CLI may share one library
    return std::unique_ptr<Connection>(new Connection(db, mode));
}

Connection::~Connection() {
    m_cache.clear(); // statements must be finalized before the connection closes
    sqlite3_close_v2(m_db);
}

Status Connection::exec(std::string_view sql) {
    std::string text(sql);
    int rc = sqlite3_exec(m_db, text.c_str(), nullptr, nullptr, nullptr);
    if (rc != SQLITE_OK)
        return sqliteError(m_db, rc, "updating the library");
    return Ok{};
}

int Connection::changes() const {
    return sqlite3_changes(m_db);
}

Statement& Connection::cached(std::string_view sql) {
    auto& slot = m_cache[std::string(sql)];
    if (!slot)
        slot = std::make_unique<Statement>(m_db, sql);
    return *slot;
}

Result<std::int64_t> Connection::queryInteger(std::string_view sql) {
    Statement st(m_db, sql);
    auto r = st.step();
    if (!r)
        return r.error();
    return *r ? st.integer(0) : std::int64_t{0};
}

Result<std::unique_ptr<Transaction>> Transaction::begin(Connection& db) {
    if (auto s = db.exec("BEGIN IMMEDIATE"); !s)
        return s.error();
    return std::unique_ptr<Transaction>(new Transaction(db));
}

Transaction::~Transaction() {
    if (m_open)
        (void)m_db.exec("ROLLBACK");
}

Status Transaction::commit() {
    auto s = m_db.exec("COMMIT");
    if (!s)
        (void)m_db.exec("ROLLBACK");
    m_open = false;
    return s;
}

} // namespace hc::db
