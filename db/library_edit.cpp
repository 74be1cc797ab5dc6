// Library::save, remove and rename: the user's edits of single entries.
#include "library.h"

#include "library_sql.h"

#include <functional>

namespace hc::db {

using namespace dbsql;

namespace {

} // namespace

Result<Entry> Library::existing(std::string_view name) {
    auto found = find(name);
    if (!found)
        return found.error();
    if (!*found)
        return Error{"no entry named '" + std::string(name) + "'"};
    return **found;
}

Status Library::writing(const std::function<Status()>& change) {
    if (auto s = makeWritable(); !s)
        return s;
    auto tx = Transaction::begin(*m_db);
    if (!tx)
        return tx.error();
    if (auto s = change(); !s)
        return s; // rolled back
    return (*tx)->commit();
}

// A shipped name is remembered as removed even when the user had edited the entry (builtin
// = 0): otherwise the next seed update would add the shipped one back.
Status Library::rememberRemoved(const Entry& e) {
    if (!e.builtin && !isShippedName(e.name))
        return Ok{};
    return m_db->cached(kRemoveBuiltin).bind(1, e.name).bind(2, now()).run();
}

Status Library::save(const Entry& entry) {
    if (auto s = validateStored(entry, resolver()); !s)
        return s;
    Entry e = entry;
    e.tags = parseTags(joinTags(entry.tags));
    return writing([&]() -> Status {
        if (auto s = m_db->cached(kRestoreName).bind(1, e.name).run(); !s)
            return s;
        auto s = bindEntry(m_db->cached(kInsert), e, now())
                     .bind(9, std::int64_t{0})
                     .bind(10, std::int64_t{0})
                     .run();
        if (s && m_db->changes() == 0)
            s = bindEntry(m_db->cached(kReplace), e, now()).run();
        return s;
    });
}

Status Library::remove(std::string_view name) {
    auto found = existing(name);
    if (!found)
        return found.error();
    const Entry& e = *found;
    return writing([&]() -> Status {
        if (auto s = rememberRemoved(e); !s)
            return s;
        return m_db->cached("DELETE FROM entry WHERE name = ?1").bind(1, e.name).run();
    });
}

Status Library::rename(std::string_view from, std::string_view to) {
    if (auto s = validateName(to); !s)
        return s;
    auto found = existing(from);
    if (!found)
        return found.error();
    const Entry& e = *found;
    auto clash = find(to);
    if (!clash)
        return clash.error();
    if (*clash && foldCase((*clash)->name) != foldCase(e.name)) // a change of case is fine
        return Error{"an entry named '" + (*clash)->name + "' already exists"};
    return writing([&]() -> Status {
        if (auto s = rememberRemoved(e); !s)
            return s;
        // After the line above, so that a change of case leaves the name not removed.
        if (auto s = m_db->cached(kRestoreName).bind(1, to).run(); !s)
            return s;
        return m_db->cached("UPDATE entry SET name = ?2, modified = ?3, builtin = 0, "
                            "content_version = 0 WHERE name = ?1")
            .bind(1, e.name)
            .bind(2, to)
            .bind(3, now())
            .run();
    });
}

} // namespace hc::db
