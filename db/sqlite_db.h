#pragma once
// A thin RAII layer over the SQLite C API. Every failure becomes an hc::Error through one
// helper (sqliteError), so callers check once per step instead of after every call.

#include "result.h"

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>

struct sqlite3;
struct sqlite3_stmt;

namespace hc::db {

/// The one error helper: "what: SQLite's message", with friendlier words for common codes.
Error sqliteError(sqlite3* db, int rc, std::string_view what);

/// A prepared statement. A failed prepare or bind is remembered and reported by step().
class Statement {
public:
    Statement(sqlite3* db, std::string_view sql);
    ~Statement();
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;

    /// Binds text (copied) to a 1-based parameter.
    Statement& bind(int index, std::string_view text);
    /// Binds an integer to a 1-based parameter.
    Statement& bind(int index, std::int64_t value);
    /// true: a row is ready; false: done (the statement is reset and can run again).
    Result<bool> step();
    /// Steps to the end, discarding rows.
    Status run();
    /// Steps through every row, calling onRow() on each; stops at the first error.
    template <class F> Status forEachRow(F&& onRow);
    /// Steps to the first row only: calls onRow() on it and resets. True when there was one.
    template <class F> Result<bool> firstRow(F&& onRow);
    /// Ends the current run early and clears the bindings.
    void reset();

    /// Column value of the current row as an integer (0 for NULL).
    std::int64_t integer(int column) const;
    /// Column value of the current row as text ("" for NULL).
    std::string text(int column) const;

private:
    sqlite3* m_db;
    sqlite3_stmt* m_stmt = nullptr;
    int m_pendingError = 0; ///< SQLite code of a failed prepare/bind, 0 if none
    std::string m_sql;
};

template <class F> Status Statement::forEachRow(F&& onRow) {
    for (;;) {
        auto row = step();
        if (!row)
            return row.error();
        if (!*row)
            return Ok{};
        onRow();
    }
}

template <class F> Result<bool> Statement::firstRow(F&& onRow) {
    auto row = step();
    if (!row)
        return row.error();
    if (*row) {
        onRow();
        reset();
    }
    return *row;
}

/// One SQLite connection with a cache of prepared statements.
class Connection {
public:
    enum class Mode { ReadOnly, ReadWrite, Create };
    /// Opens a file; ReadOnly never writes, Create makes the file when it is missing.
    static Result<std::unique_ptr<Connection>> open(const std::string& path, Mode mode);
    ~Connection();
    Connection(const Connection&) = delete;
    Connection& operator=(const Connection&) = delete;

    /// Runs SQL text (several statements allowed, no results).
    Status exec(std::string_view sql);
    /// The cached prepared statement for this SQL, reset and ready to bind.
    Statement& cached(std::string_view sql);
    /// The first column of the first row of a query as an integer.
    Result<std::int64_t> queryInteger(std::string_view sql);
    /// Rows changed by the last INSERT, UPDATE or DELETE.
    int changes() const;
    /// Frees every cached statement (before a schema change, or to save memory).
    void clearCache() { m_cache.clear(); }
    /// True when opened with Mode::ReadOnly.
    bool readOnly() const { return m_mode == Mode::ReadOnly; }

private:
    Connection(sqlite3* db, Mode mode) : m_db(db), m_mode(mode) {}
    sqlite3* m_db;
    Mode m_mode;
    std::unordered_map<std::string, std::unique_ptr<Statement>> m_cache;
};

/// BEGIN IMMEDIATE ... COMMIT; rolls back when destroyed uncommitted.
class Transaction {
public:
    /// Starts a write transaction.
    static Result<std::unique_ptr<Transaction>> begin(Connection& db);
    ~Transaction();
    /// Commits; after a failed commit the transaction is rolled back.
    Status commit();

private:
    explicit Transaction(Connection& db) : m_db(db) {}
    Connection& m_db;
    bool m_open = true;
};

} // namespace hc::db
