// ProgressStore: results imported from other machines' CSV exports (schema 6, imported_attempt).
#include "progress.h"

#include "results_csv.h"
#include "sqlite_db.h"
#include "text.h"

#include <map>
#include <set>
#include <tuple>

namespace hc::db {

Result<ImportSummary> ProgressStore::importCsv(std::string_view text, std::string_view source,
                                               std::int64_t now) {
    auto answers = parseResultsCsv(text);
    if (!answers)
        return answers.error();
    ImportSummary summary;
    summary.answers = int(answers->size());
    auto tx = Transaction::begin(*m_db);
    if (!tx)
        return tx.error();
    auto& insert = m_db->cached(
        "INSERT INTO imported_attempt(student, at, lesson, item, seq, answer, ok, lps_milli, "
        "source, imported) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10) "
        "ON CONFLICT(student, lesson, item, at, seq) DO NOTHING");
    // seq: how many answers of the same student, lesson, item and second came before in the
    // file (the student's name compared as the schema does, ignoring ASCII case).
    std::map<std::tuple<std::string, std::string, std::string, std::int64_t>, int> seen;
    std::set<std::string> students;
    for (const CsvAnswer& a : *answers) {
        const std::string student = text::toLowerAscii(a.student);
        const int seq = seen[{student, a.attempt.lesson, a.attempt.item, a.attempt.at}]++;
        if (students.insert(student).second)
            summary.students.push_back(a.student);
        insert.bind(1, a.student)
            .bind(2, a.attempt.at)
            .bind(3, a.attempt.lesson)
            .bind(4, a.attempt.item)
            .bind(5, std::int64_t(seq))
            .bind(6, a.attempt.answer)
            .bind(7, std::int64_t(a.attempt.ok))
            .bind(8, lettersPerSecondMilli(a.attempt.lettersPerSecond))
            .bind(9, source)
            .bind(10, now);
        if (auto s = insert.run(); !s)
            return Error{s.error().message, a.line, 0};
        summary.added += m_db->changes();
    }
    if (auto s = (*tx)->commit(); !s)
        return s.error();
    return summary;
}

Result<std::vector<ImportedStudent>> ProgressStore::importedStudents() {
    // One row per student and file; GROUP BY and ORDER BY compare names ignoring case, as the
    // column does, so a student's files come one after the other.
    auto& st = m_db->cached("SELECT student, source, count(*) FROM imported_attempt "
                            "GROUP BY student, source ORDER BY student, source");
    std::vector<ImportedStudent> out;
    auto s = st.forEachRow([&] {
        const std::string name = st.text(0);
        if (!out.empty() && text::toLowerAscii(out.back().name) == text::toLowerAscii(name)) {
            out.back().sources += "," + st.text(1);
            out.back().answers += int(st.integer(2));
        } else {
            out.push_back(ImportedStudent{name, st.text(1), int(st.integer(2))});
        }
    });
    if (!s)
        return s.error();
    return out;
}

Result<std::vector<Attempt>> ProgressStore::importedAttempts(std::string_view student) {
    auto& st = m_db->cached("SELECT at, lesson, item, answer, ok, lps_milli FROM imported_attempt "
                            "WHERE student = ?1 ORDER BY at, seq, id");
    st.bind(1, student);
    std::vector<Attempt> out;
    auto s = st.forEachRow([&] {
        Statement& r = st;
        out.push_back(Attempt{r.integer(0), r.text(1), r.text(2), r.text(3), r.integer(4) != 0,
                              double(r.integer(5)) / 1000.0});
    });
    if (!s)
        return s.error();
    return out;
}

} // namespace hc::db
