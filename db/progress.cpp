#include "progress.h"

#include "results_csv.h"
#include "schema.h"
#include "sqlite_db.h"

#include <algorithm>

namespace hc::db {
namespace {

// Reads every row of a prepared statement through `row`.
template <class F> Status eachRow(Statement& st, F row) {
    for (;;) {
        auto more = st.step();
        if (!more)
            return more.error();
        if (!*more)
            return Ok{};
        row(st);
    }
}

std::vector<ReviewItem> reviewRows(Statement& st, Status& status) {
    std::vector<ReviewItem> out;
    status = eachRow(st, [&](Statement& s) {
        out.push_back(ReviewItem{s.text(0), int(s.integer(1)), s.integer(2)});
    });
    return out;
}

} // namespace

void addLessonRun(LessonSummary& sum, int ok, int asked, std::int64_t finished) {
    ++sum.runs;
    sum.last = std::max(sum.last, finished);
    // The best run: the highest share right (compared without division), then more asked.
    const long long mine = (long long)ok * std::max(sum.bestAsked, 1);
    const long long best = (long long)sum.bestOk * std::max(asked, 1);
    if (sum.runs == 1 || mine > best || (mine == best && asked > sum.bestAsked)) {
        sum.bestOk = ok;
        sum.bestAsked = asked;
    }
}

ProgressStore::ProgressStore(std::unique_ptr<Connection> db, bool inMemory)
    : m_db(std::move(db)), m_inMemory(inMemory) {}

ProgressStore::~ProgressStore() = default;

Result<std::unique_ptr<ProgressStore>> ProgressStore::open(const std::string& path) {
    const bool memory = path.empty() || path == ":memory:";
    auto db = Connection::open(memory ? ":memory:" : path,
                               memory ? Connection::Mode::Create : Connection::Mode::ReadWrite);
    if (!db)
        return db.error();
    if (auto s = configureConnection(**db); !s)
        return s.error();
    // Only a handcode library (or an empty in-memory database) is written to.
    auto version = verifySchema(**db);
    if (!version)
        return version.error();
    if (*version == 0 && !memory)
        return Error{"not a handcode library (an empty file): open it as a library first"};
    if (*version < kSchemaVersion)
        if (auto s = migrate(**db); !s)
            return s.error();
    return std::unique_ptr<ProgressStore>(new ProgressStore(std::move(db).value(), memory));
}

Result<std::vector<Student>> ProgressStore::students() {
    auto& st = m_db->cached("SELECT id, name FROM student ORDER BY name");
    std::vector<Student> out;
    if (auto s = eachRow(st, [&](Statement& r) { out.push_back({r.integer(0), r.text(1)}); }); !s)
        return s.error();
    return out;
}

Result<Student> ProgressStore::addStudent(std::string_view name, std::int64_t now) {
    const auto first = name.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos)
        return Error{"a student needs a name"};
    name = name.substr(first, name.find_last_not_of(" \t\r\n") - first + 1);
    if (name.size() > 100)
        return Error{"a student's name is at most 100 bytes"};
    auto& find = m_db->cached("SELECT count(*) FROM student WHERE name = ?1");
    find.bind(1, name);
    auto found = find.step();
    if (!found)
        return found.error();
    const bool taken = find.integer(0) > 0;
    find.reset();
    if (taken)
        return Error{"there is already a student called '" + std::string(name) + "'"};
    auto& insert = m_db->cached("INSERT INTO student(name, created) VALUES (?1, ?2)");
    insert.bind(1, name).bind(2, now);
    if (auto s = insert.run(); !s)
        return s.error();
    auto id = m_db->queryInteger("SELECT last_insert_rowid()");
    if (!id)
        return id.error();
    return Student{*id, std::string(name)};
}

Status ProgressStore::recordAttempt(std::int64_t student, const Attempt& a) {
    if (a.item.empty())
        return Error{"an answer needs the item it is about"};
    auto tx = Transaction::begin(*m_db);
    if (!tx)
        return tx.error();
    auto& insert = m_db->cached("INSERT INTO attempt(student_id, at, lesson, item, answer, "
                                "ok, lps_milli) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
    insert.bind(1, student)
        .bind(2, a.at)
        .bind(3, a.lesson)
        .bind(4, a.item)
        .bind(5, a.answer)
        .bind(6, std::int64_t(a.ok))
        .bind(7, lettersPerSecondMilli(a.lettersPerSecond));
    if (auto s = insert.run(); !s)
        return s;
    auto& box = m_db->cached("SELECT box FROM review WHERE student_id = ?1 AND item = ?2");
    box.bind(1, student).bind(2, a.item);
    auto has = box.step();
    if (!has)
        return has.error();
    const int current = *has ? int(box.integer(0)) : 0;
    box.reset();
    const ReviewItem next = nextReview(a.item, current, a.ok, a.at);
    auto& upsert = m_db->cached(
        "INSERT INTO review(student_id, item, box, due) VALUES (?1, ?2, ?3, ?4) "
        "ON CONFLICT(student_id, item) DO UPDATE SET box = excluded.box, due = excluded.due");
    upsert.bind(1, student).bind(2, a.item).bind(3, std::int64_t(next.box)).bind(4, next.due);
    if (auto s = upsert.run(); !s)
        return s;
    return (*tx)->commit();
}

Result<std::vector<Attempt>> ProgressStore::attempts(std::int64_t student) {
    auto& st = m_db->cached("SELECT at, lesson, item, answer, ok, lps_milli FROM attempt "
                            "WHERE student_id = ?1 ORDER BY at, id");
    st.bind(1, student);
    std::vector<Attempt> out;
    auto s = eachRow(st, [&](Statement& r) {
        out.push_back(Attempt{r.integer(0), r.text(1), r.text(2), r.text(3), r.integer(4) != 0,
                              double(r.integer(5)) / 1000.0});
    });
    if (!s)
        return s.error();
    return out;
}

Status ProgressStore::finishLesson(std::int64_t student, std::string_view lesson, int ok, int asked,
                                   std::int64_t now) {
    auto& st = m_db->cached("INSERT INTO lesson_run(student_id, lesson, ok, asked, "
                            "finished) VALUES (?1, ?2, ?3, ?4, ?5)");
    st.bind(1, student)
        .bind(2, lesson)
        .bind(3, std::int64_t(ok))
        .bind(4, std::int64_t(asked))
        .bind(5, now);
    return st.run();
}

Result<std::vector<LessonSummary>> ProgressStore::lessonSummaries(std::int64_t student) {
    auto& st = m_db->cached("SELECT lesson, ok, asked, finished FROM lesson_run "
                            "WHERE student_id = ?1 ORDER BY lesson, id");
    st.bind(1, student);
    std::vector<LessonSummary> out;
    auto s = eachRow(st, [&](Statement& r) {
        if (out.empty() || out.back().lesson != r.text(0))
            out.push_back(LessonSummary{r.text(0), 0, 0, 0, 0});
        addLessonRun(out.back(), int(r.integer(1)), int(r.integer(2)), r.integer(3));
    });
    if (!s)
        return s.error();
    return out;
}

Result<std::vector<ReviewItem>> ProgressStore::reviewQueue(std::int64_t student) {
    auto& st =
        m_db->cached("SELECT item, box, due FROM review WHERE student_id = ?1 ORDER BY due, item");
    st.bind(1, student);
    Status status = Ok{};
    auto rows = reviewRows(st, status);
    if (!status)
        return status.error();
    return rows;
}

Result<std::vector<ReviewItem>> ProgressStore::dueItems(std::int64_t student, std::int64_t now) {
    auto& st = m_db->cached("SELECT item, box, due FROM review WHERE student_id = ?1 AND "
                            "due <= ?2 ORDER BY due, item");
    st.bind(1, student).bind(2, now);
    Status status = Ok{};
    auto rows = reviewRows(st, status);
    if (!status)
        return status.error();
    return rows;
}

Result<std::string> ProgressStore::studentName(std::int64_t student) {
    auto& st = m_db->cached("SELECT name FROM student WHERE id = ?1");
    st.bind(1, student);
    auto row = st.step();
    if (!row)
        return row.error();
    if (!*row)
        return Error{"no student with id " + std::to_string(student)};
    std::string name = st.text(0);
    st.reset();
    return name;
}

Result<std::string> ProgressStore::exportCsv(std::int64_t student) {
    auto name = studentName(student);
    if (!name)
        return name.error();
    auto& st = m_db->cached("SELECT at, lesson, item, answer, ok, lps_milli FROM attempt "
                            "WHERE student_id = ?1 ORDER BY at, id");
    st.bind(1, student);
    std::string csv = std::string(kResultsCsvHeader) + "\r\n";
    auto s = eachRow(st, [&](Statement& r) {
        csv += csvLine({isoDate(r.integer(0)), *name, r.text(1), r.text(2), r.text(3),
                        r.integer(4) ? "yes" : "no",
                        lettersPerSecondText(double(r.integer(5)) / 1000.0)});
    });
    if (!s)
        return s.error();
    return csv;
}

} // namespace hc::db
