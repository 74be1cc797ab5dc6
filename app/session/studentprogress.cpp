#include "studentprogress.h"

#include <QDateTime>
#include <QObject>

#include <algorithm>
#include <cctype>

namespace hc {

ProgressFigures progressFigures(const std::vector<db::Attempt>& attempts,
                                const std::vector<db::ReviewItem>& queue, std::int64_t now) {
    ProgressFigures f;
    int asked[26] = {};
    int ok[26] = {};
    for (const db::Attempt& a : attempts) {
        ++f.answers;
        f.ok += a.ok;
        if (a.item.size() == 1 && std::isalpha(static_cast<unsigned char>(a.item[0]))) {
            const int i = std::toupper(static_cast<unsigned char>(a.item[0])) - 'A';
            ++asked[i];
            ok[i] += a.ok;
        }
        // Word drills: a word (more than one character) answered right at a known speed.
        if (a.ok && a.lettersPerSecond > 0 && a.item.size() > 1)
            f.lettersPerSecond.push_back(a.lettersPerSecond);
    }
    for (int i = 0; i < 26; ++i)
        if (asked[i] > 0)
            f.letterAccuracy.push_back(
                {QString(QChar('A' + i)), double(ok[i]) / asked[i], asked[i]});
    f.boxes.resize(db::kLeitnerBoxes);
    for (int b = 0; b < db::kLeitnerBoxes; ++b)
        f.boxes[b].label = QString::number(b + 1);
    for (const db::ReviewItem& r : queue) {
        f.boxes[std::clamp(r.box, 1, db::kLeitnerBoxes) - 1].value += 1;
        f.due += r.due <= now;
    }
    return f;
}

StudentProgress::StudentProgress() = default;
StudentProgress::~StudentProgress() = default;

std::int64_t StudentProgress::now() {
    return QDateTime::currentSecsSinceEpoch();
}

void StudentProgress::open(const std::string& libraryPath) {
    m_store.reset();
    auto store = db::ProgressStore::open(libraryPath);
    if (!store) {
        m_notice = QObject::tr("Progress cannot be saved: %1")
                       .arg(QString::fromStdString(store.error().describe()));
        store = db::ProgressStore::open("");
    } else if ((*store)->inMemory()) {
        m_notice = QObject::tr("The built-in shapes are shown: progress is kept until you quit.");
    } else {
        m_notice.clear();
    }
    if (!store)
        return;
    m_store = std::move(store).value();
    auto students = m_store->students();
    if (students && students->empty())
        (void)m_store->addStudent(QObject::tr("Student").toStdString(), now());
}

void StudentProgress::close() {
    m_store.reset();
}

std::vector<db::Student> StudentProgress::students() const {
    if (!m_store)
        return {};
    auto students = m_store->students();
    return students ? std::move(students).value() : std::vector<db::Student>{};
}

Result<db::Student> StudentProgress::addStudent(const std::string& name) {
    if (!m_store)
        return Error{"no progress store is open"};
    return m_store->addStudent(name, now());
}

Result<db::Student> StudentProgress::studentNamed(const std::string& name) {
    const QString wanted = QString::fromStdString(name).trimmed();
    for (const db::Student& s : students())
        if (QString::fromStdString(s.name).compare(wanted, Qt::CaseInsensitive) == 0)
            return s;
    return addStudent(wanted.toStdString());
}

Result<ProgressFigures> StudentProgress::figures(std::int64_t student) const {
    if (!m_store || !student)
        return Error{"no student is selected"};
    auto attempts = m_store->attempts(student);
    if (!attempts)
        return attempts.error();
    auto queue = m_store->reviewQueue(student);
    if (!queue)
        return queue.error();
    return progressFigures(*attempts, *queue, now());
}

std::vector<std::string> StudentProgress::dueItems(std::int64_t student) const {
    std::vector<std::string> items;
    if (!m_store || !student)
        return items;
    if (auto due = m_store->dueItems(student, now()))
        for (const db::ReviewItem& r : *due)
            items.push_back(r.item);
    return items;
}

} // namespace hc
