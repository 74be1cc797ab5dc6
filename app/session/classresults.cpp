#include "classresults.h"

#include "lesson_files.h"
#include "results_csv.h"
#include "text.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace hc {
namespace {

// Items are compared as the review queue compares them (COLLATE NOCASE).
std::string itemKey(const std::string& item) {
    return text::toLowerAscii(item);
}

// Adds one answer to a cell and its item.
void addAnswer(ClassCell& cell, std::map<std::string, std::size_t>& index, const db::Attempt& a) {
    ++cell.answers;
    cell.ok += a.ok;
    cell.last = std::max(cell.last, a.at);
    auto [it, added] = index.try_emplace(itemKey(a.item), cell.items.size());
    if (added)
        cell.items.push_back(ItemResult{a.item});
    ItemResult& item = cell.items[it->second];
    ++item.answers;
    item.ok += a.ok;
    item.last = std::max(item.last, a.at);
}

// The items' boxes and due flags from the queue; the cell's count of items due.
void markQueue(ClassCell& cell, const std::map<std::string, const db::ReviewItem*>& queue,
               std::int64_t now) {
    cell.due = 0;
    for (ItemResult& item : cell.items) {
        auto q = queue.find(itemKey(item.item));
        if (q == queue.end())
            continue;
        item.box = q->second->box;
        item.due = q->second->due <= now;
        cell.due += item.due;
    }
    std::sort(cell.items.begin(), cell.items.end(), [](const ItemResult& a, const ItemResult& b) {
        return itemKey(a.item) < itemKey(b.item);
    });
}

ClassStudent studentResults(const StudentRecord& r, const std::vector<std::string>& lessons,
                            const std::map<std::string, std::size_t>& lessonIndex,
                            std::int64_t now) {
    ClassStudent s;
    s.name = r.name;
    s.imported = r.imported;
    s.sources = r.sources;
    s.lessons.resize(lessons.size());
    std::vector<std::map<std::string, std::size_t>> itemIndex(lessons.size());
    std::map<std::string, std::size_t> totalIndex;
    for (const db::Attempt& a : r.attempts) {
        const std::size_t l = lessonIndex.at(a.lesson);
        addAnswer(s.lessons[l], itemIndex[l], a);
        addAnswer(s.total, totalIndex, a);
    }
    const std::vector<db::LessonSummary> estimated =
        r.imported ? sittings(r.attempts) : std::vector<db::LessonSummary>{};
    for (const db::LessonSummary& run : r.imported ? estimated : r.runs) {
        ClassCell& cell = s.lessons[lessonIndex.at(run.lesson)];
        cell.runs = run.runs;
        cell.bestOk = run.bestOk;
        cell.bestAsked = run.bestAsked;
        cell.last = std::max(cell.last, run.last);
        s.total.runs += run.runs;
        s.total.last = std::max(s.total.last, run.last);
    }
    const std::vector<db::ReviewItem> replayed = r.imported && r.queue.empty()
                                                     ? replayReviewQueue(r.attempts)
                                                     : std::vector<db::ReviewItem>{};
    const std::vector<db::ReviewItem>& queue = replayed.empty() ? r.queue : replayed;
    std::map<std::string, const db::ReviewItem*> byItem;
    for (const db::ReviewItem& q : queue)
        byItem[itemKey(q.item)] = &q;
    for (ClassCell& cell : s.lessons)
        markQueue(cell, byItem, now);
    markQueue(s.total, byItem, now);
    // The whole queue: items answered elsewhere (another lesson title) count too.
    s.total.due = int(std::count_if(queue.begin(), queue.end(),
                                    [now](const db::ReviewItem& q) { return q.due <= now; }));
    return s;
}

std::string percent(const ClassCell& c) {
    return c.answers > 0 ? std::to_string(int(std::lround(100.0 * c.accuracy()))) : "";
}

} // namespace

std::vector<db::ReviewItem> replayReviewQueue(const std::vector<db::Attempt>& attempts) {
    std::map<std::string, db::ReviewItem> queue;
    for (const db::Attempt& a : attempts) {
        auto it = queue.find(itemKey(a.item));
        const int box = it == queue.end() ? 0 : it->second.box;
        db::ReviewItem next =
            db::nextReview(it == queue.end() ? a.item : it->second.item, box, a.ok, a.at);
        queue[itemKey(a.item)] = std::move(next);
    }
    std::vector<db::ReviewItem> out;
    for (auto& [key, item] : queue)
        out.push_back(std::move(item));
    std::sort(out.begin(), out.end(), [](const db::ReviewItem& a, const db::ReviewItem& b) {
        return a.due != b.due ? a.due < b.due : itemKey(a.item) < itemKey(b.item);
    });
    return out;
}

std::vector<db::LessonSummary> sittings(const std::vector<db::Attempt>& attempts) {
    struct Open {
        db::LessonSummary sum;
        int ok = 0, asked = 0;
        std::int64_t last = 0;
    };
    std::map<std::string, Open> byLesson;
    for (const db::Attempt& a : attempts) {
        Open& o = byLesson[a.lesson];
        if (o.asked > 0 && a.at - o.last > kSittingGap) {
            db::addLessonRun(o.sum, o.ok, o.asked, o.last);
            o.ok = o.asked = 0;
        }
        o.ok += a.ok;
        ++o.asked;
        o.last = a.at;
    }
    std::vector<db::LessonSummary> out;
    for (auto& [title, o] : byLesson) {
        o.sum.lesson = title;
        if (o.asked > 0)
            db::addLessonRun(o.sum, o.ok, o.asked, o.last);
        out.push_back(std::move(o.sum));
    }
    return out;
}

ClassResults classResults(const std::vector<StudentRecord>& students,
                          std::vector<std::string> lessons, std::int64_t now) {
    ClassResults out;
    std::map<std::string, std::size_t> index;
    for (const std::string& title : lessons)
        if (index.try_emplace(title, out.lessons.size()).second)
            out.lessons.push_back(title);
    std::set<std::string> others; // titles answered that no lesson folder lists, by name
    for (const StudentRecord& r : students) {
        for (const db::Attempt& a : r.attempts)
            if (!index.count(a.lesson))
                others.insert(a.lesson);
        for (const db::LessonSummary& run : r.runs)
            if (!index.count(run.lesson))
                others.insert(run.lesson);
    }
    for (const std::string& title : others) {
        index[title] = out.lessons.size();
        out.lessons.push_back(title);
    }
    for (const StudentRecord& r : students)
        out.students.push_back(studentResults(r, out.lessons, index, now));
    std::stable_sort(out.students.begin(), out.students.end(),
                     [](const ClassStudent& a, const ClassStudent& b) {
                         if (a.imported != b.imported)
                             return !a.imported;
                         return text::toLowerAscii(a.name) < text::toLowerAscii(b.name);
                     });
    return out;
}

Result<ClassResults> loadClassResults(db::ProgressStore& store, std::vector<std::string> lessons,
                                      std::int64_t now) {
    std::vector<StudentRecord> records;
    auto local = store.students();
    if (!local)
        return local.error();
    for (const db::Student& s : *local) {
        StudentRecord r;
        r.name = s.name;
        auto attempts = store.attempts(s.id);
        auto runs = store.lessonSummaries(s.id);
        auto queue = store.reviewQueue(s.id);
        if (!attempts || !runs || !queue)
            return !attempts ? attempts.error() : !runs ? runs.error() : queue.error();
        r.attempts = std::move(attempts).value();
        r.runs = std::move(runs).value();
        r.queue = std::move(queue).value();
        records.push_back(std::move(r));
    }
    auto imported = store.importedStudents();
    if (!imported)
        return imported.error();
    for (const db::ImportedStudent& s : *imported) {
        StudentRecord r;
        r.name = s.name;
        r.imported = true;
        r.sources = s.sources;
        auto attempts = store.importedAttempts(s.name);
        if (!attempts)
            return attempts.error();
        r.attempts = std::move(attempts).value();
        records.push_back(std::move(r));
    }
    return classResults(records, std::move(lessons), now);
}

std::vector<std::string> classLessonTitles() {
    std::vector<std::string> titles;
    std::vector<std::string> dirs = {scripting::shippedLessonsDir()};
    if (auto user = scripting::userLessonsDir())
        dirs.push_back(*user);
    for (const std::string& dir : dirs) {
        if (dir.empty())
            continue;
        auto files = scripting::listLessons(dir);
        if (!files)
            continue;
        for (const scripting::LessonFile& f : *files)
            if (f.info && std::find(titles.begin(), titles.end(), f.info->title) == titles.end())
                titles.push_back(f.info->title);
    }
    return titles;
}

std::string classCsv(const ClassResults& results) {
    std::string csv =
        db::csvLine({"student", "machine", "sources", "lesson", "runs", "best_ok", "best_asked",
                     "answers", "ok", "accuracy_percent", "last_taken", "due"});
    for (const ClassStudent& s : results.students)
        for (std::size_t l = 0; l < results.lessons.size(); ++l) {
            const ClassCell& c = s.lessons[l];
            if (!c.taken())
                continue;
            csv += db::csvLine({s.name, s.imported ? "imported" : "this", s.sources,
                                results.lessons[l], std::to_string(c.runs),
                                c.runs ? std::to_string(c.bestOk) : "",
                                c.runs ? std::to_string(c.bestAsked) : "",
                                std::to_string(c.answers), std::to_string(c.ok), percent(c),
                                c.last ? db::isoDate(c.last) : "", std::to_string(c.due)});
        }
    return csv;
}

} // namespace hc
