// Library::save, remove and rename: the user's edits of single entries.
#include "library.h"

#include "library_sql.h"

namespace hc::db {

using namespace dbsql;

namespace {

Error noEntry(std::string_view name) {
    return Error{"no entry named '" + std::string(name) + "'"};
}

} // namespace

Status Library::save(const Entry& entry) {
    if (auto s = validateStored(entry, resolver()); !s)
        return s;
    if (auto s = makeWritable(); !s)
        return s;
    auto tx = Transaction::begin(*m_db);
    if (!tx)
        return tx.error();
    Entry e = entry;
    e.tags = parseTags(joinTags(entry.tags));
    auto s = m_db->cached(kRestoreName).bind(1, e.name).run();
    if (s)
        s = bindEntry(m_db->cached(kInsert), e, now())
                .bind(9, std::int64_t{0})
                .bind(10, std::int64_t{0})
                .run();
    if (s && m_db->changes() == 0)
        s = bindEntry(m_db->cached(kReplace), e, now()).run();
    if (!s)
        return s;
    return (*tx)->commit();
}

// A shipped name is remembered as removed even when the user had edited the entry (builtin
// = 0): otherwise the next seed update would add the shipped one back.
Status Library::remove(std::string_view name) {
    auto found = find(name);
    if (!found)
        return found.error();
    if (!*found)
        return noEntry(name);
    const Entry& e = **found;
    if (auto s = makeWritable(); !s)
        return s;
    auto tx = Transaction::begin(*m_db);
    if (!tx)
        return tx.error();
    Status s = Ok{};
    if (e.builtin || isShippedName(e.name))
        s = m_db->cached(kRemoveBuiltin).bind(1, e.name).bind(2, now()).run();
    if (s)
        s = m_db->cached("DELETE FROM entry WHERE name = ?1").bind(1, e.name).run();
    if (!s)
        return s;
    return (*tx)->commit();
}

Status Library::rename(std::string_view from, std::string_view to) {
    if (auto s = validateName(to); !s)
        return s;
    auto found = find(from);
    if (!found)
        return found.error();
    if (!*found)
        return noEntry(from);
    const Entry& e = **found;
    auto clash = find(to);
    if (!clash)
        return clash.error();
    if (*clash && foldCase((*clash)->name) != foldCase(e.name)) // a change of case is fine
        return Error{"an entry named '" + (*clash)->name + "' already exists"};
    if (auto s = makeWritable(); !s)
        return s;
    auto tx = Transaction::begin(*m_db);
    if (!tx)
        return tx.error();
    Status s = Ok{};
    if (e.builtin || isShippedName(e.name))
        s = m_db->cached(kRemoveBuiltin).bind(1, e.name).bind(2, now()).run();
    if (s) // after the line above, so that a change of case leaves the name not removed
        s = m_db->cached(kRestoreName).bind(1, to).run();
    if (s)
        s = m_db->cached("UPDATE entry SET name = ?2, modified = ?3, builtin = 0, "
                         "content_version = 0 WHERE name = ?1")
                .bind(1, e.name)
                .bind(2, to)
                .bind(3, now())
                .run();
    if (!s)
        return s;
    return (*tx)->commit();
}

} // namespace hc::db
