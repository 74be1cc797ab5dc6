#include "studentmode.h"

#include "lessonpicker.h"
#include "lessonplayer.h"
#include "lessonsession.h"
#include "progressview.h"
#include "qtext.h"
#include "session.h"

#include "lesson_files.h"

#include <QComboBox>
#include <QDateTime>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QStackedWidget>
#include <QTimer>
#include <QVBoxLayout>

namespace hc {

StudentMode::StudentMode(Session* session, QWidget* parent)
    : QWidget(parent), m_session(session), m_lesson(new LessonSession(session, this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(8, 8, 8, 8);
    layout->setSpacing(8);

    auto* profile = new QHBoxLayout;
    profile->addWidget(new QLabel(tr("Student:"), this));
    m_students = new QComboBox(this);
    m_students->setMinimumContentsLength(12);
    profile->addWidget(m_students, 1);
    m_newStudent = new QPushButton(tr("New student\u2026"), this);
    profile->addWidget(m_newStudent);
    layout->addLayout(profile);
    m_notice = new QLabel(this);
    m_notice->setWordWrap(true);
    m_notice->setStyleSheet(QStringLiteral("color: #7d6608;"));
    m_notice->hide();
    layout->addWidget(m_notice);

    m_pages = new QStackedWidget(this);
    m_picker = new LessonPicker(m_pages);
    m_player = new LessonPlayer(session, m_lesson, m_pages);
    m_progressPage = new QWidget(m_pages);
    auto* progressLayout = new QVBoxLayout(m_progressPage);
    progressLayout->setContentsMargins(0, 0, 0, 0);
    m_progress = new ProgressView(m_progressPage);
    progressLayout->addWidget(m_progress, 1);
    auto* back = new QPushButton(tr("Back to lessons"), m_progressPage);
    progressLayout->addWidget(back, 0, Qt::AlignRight);
    m_pages->addWidget(m_picker);
    m_pages->addWidget(m_player);
    m_pages->addWidget(m_progressPage);
    layout->addWidget(m_pages, 1);

    connect(m_newStudent, &QPushButton::clicked, this, &StudentMode::newStudentInteractively);
    connect(m_students, &QComboBox::currentIndexChanged, this, &StudentMode::studentChanged);
    connect(m_picker, &LessonPicker::startRequested, this, &StudentMode::startLesson);
    connect(m_picker, &LessonPicker::reviewRequested, this, [this] {
        if (Status s = startReview(); !s)
            m_notice->setText(qstr(s.error().message)), m_notice->show();
    });
    connect(m_picker, &LessonPicker::progressRequested, this, &StudentMode::showProgress);
    connect(m_player, &LessonPlayer::closeRequested, this, &StudentMode::showLessons);
    connect(back, &QPushButton::clicked, this, &StudentMode::showLessons);
    connect(m_lesson, &LessonSession::progressSaved, this, &StudentMode::refresh);
    // Progress lives in the library file: follow the session to another library.
    connect(m_session, &Session::libraryAboutToChange, this, [this] {
        m_lesson->setProgress(nullptr, 0);
        m_progressData.close();
    });
    connect(m_session, &Session::libraryChanged, this, &StudentMode::openStore);

    // The shipped lessons are read once the event loop runs (about 45 ms of Lua): that
    // overlaps with Qt 3D setting up its first frame on its own threads, instead of
    // delaying the window. A folder set before then wins.
    QTimer::singleShot(0, this, [this] {
        if (!m_folderSet)
            useDefaultFolders();
    });
    openStore();
}

StudentMode::~StudentMode() {
    m_lesson->stop();
    m_lesson->setProgress(nullptr, 0);
}

void StudentMode::setLessonFolders(const QString& shipped, const QString& user) {
    m_folderSet = true;
    m_shippedDir = shipped;
    m_userDir = user;
    reloadLessons();
}

void StudentMode::useDefaultFolders() {
    auto user = scripting::userLessonsDir();
    setLessonFolders(qstr(scripting::shippedLessonsDir()), user ? qstr(*user) : QString());
}

void StudentMode::reloadLessons() {
    if (!m_folderSet)
        return useDefaultFolders();
    m_picker->setFolders(m_shippedDir, m_userDir);
    refresh();
}

void StudentMode::startPreview(const QString& source, const QString& fileName) {
    m_lesson->stop();
    m_previewing = true;
    m_lesson->setProgress(nullptr, 0); // the preview student's answers go nowhere
    m_students->setEnabled(false);
    m_newStudent->setEnabled(false);
    m_notice->setText(
        tr("Trying out %1 as a preview student: no answer is recorded.")
            .arg(QFileInfo(fileName).fileName()));
    m_notice->show();
    m_player->begin({});
    m_pages->setCurrentWidget(m_player);
    (void)m_lesson->startSource(source.toStdString(), fileName.toStdString());
}

void StudentMode::endPreview() {
    if (!m_previewing)
        return;
    m_previewing = false;
    m_lesson->stop();
    m_lesson->setProgress(m_progressData.store(), currentStudent());
    m_students->setEnabled(true);
    m_newStudent->setEnabled(true);
    m_notice->setText(m_progressData.notice());
    m_notice->setVisible(!m_progressData.notice().isEmpty());
    emit previewEnded();
}

void StudentMode::openStore() {
    m_progressData.open(m_session->libraryPath().toStdString());
    m_notice->setText(m_progressData.notice());
    m_notice->setVisible(!m_progressData.notice().isEmpty());
    reloadStudents();
}

void StudentMode::reloadStudents(std::optional<std::int64_t> select) {
    const QSignalBlocker block(m_students);
    m_students->clear();
    for (const db::Student& s : m_progressData.students()) {
        m_students->addItem(qstr(s.name), qlonglong(s.id));
        if (select && s.id == *select)
            m_students->setCurrentIndex(m_students->count() - 1);
    }
    studentChanged();
}

std::int64_t StudentMode::currentStudent() const {
    return m_students->currentIndex() < 0 ? 0 : m_students->currentData().toLongLong();
}

bool StudentMode::selectStudent(const QString& name) {
    const int i = m_students->findText(name, Qt::MatchFixedString);
    if (i < 0)
        return false;
    m_students->setCurrentIndex(i);
    return true;
}

void StudentMode::studentChanged() {
    endPreview();
    m_lesson->stop();
    m_lesson->setProgress(m_progressData.store(), currentStudent());
    if (m_pages->currentWidget() == m_player)
        m_pages->setCurrentWidget(m_picker);
    refresh();
}

Status StudentMode::makeCurrent(const Result<db::Student>& student) {
    if (!student)
        return student.error();
    reloadStudents(student->id);
    return Ok{};
}

Status StudentMode::addStudent(const QString& name) {
    return makeCurrent(m_progressData.addStudent(name.toStdString()));
}

Status StudentMode::selectOrAddStudent(const QString& name) {
    return makeCurrent(m_progressData.studentNamed(name.toStdString()));
}

void StudentMode::switchStudentInteractively() {
    QStringList names;
    for (int i = 0; i < m_students->count(); ++i)
        names << m_students->itemText(i);
    bool ok = false;
    const QString name = QInputDialog::getItem(
        this, tr("Switch student"), tr("Student (type a new name to add one):"), names,
        std::max(0, m_students->currentIndex()), true, &ok);
    if (!ok || name.trimmed().isEmpty())
        return;
    if (Status s = selectOrAddStudent(name); !s)
        QMessageBox::warning(this, tr("Switch student"), qstr(s.error().message));
}

void StudentMode::newStudentInteractively() {
    bool ok = false;
    const QString name =
        QInputDialog::getText(this, tr("New student"), tr("Name:"), QLineEdit::Normal, {}, &ok);
    if (!ok)
        return;
    if (Status s = addStudent(name); !s)
        QMessageBox::warning(this, tr("New student"), qstr(s.error().message));
}

// The lesson list's completion marks, the Review button and the charts follow the db.
void StudentMode::refresh() {
    const std::int64_t student = currentStudent();
    db::ProgressStore* store = m_progressData.store();
    if (!store || !student) {
        m_picker->setSummaries({});
        m_picker->setDueCount(0);
        return;
    }
    if (auto s = store->lessonSummaries(student))
        m_picker->setSummaries(*s);
    m_picker->setDueCount(int(m_progressData.dueItems(student).size()));
    if (m_pages->currentWidget() == m_progressPage)
        showProgress();
}

void StudentMode::startLesson(const QString& path) {
    endPreview();
    m_notice->hide();
    m_player->begin({});
    m_pages->setCurrentWidget(m_player);
    (void)m_lesson->startFile(path); // an error is shown by the player (failed())
}

Status StudentMode::startReview() {
    endPreview();
    if (!m_progressData.store() || !currentStudent())
        return Error{"no student is selected"};
    const std::vector<std::string> items = m_progressData.dueItems(currentStudent());
    m_player->begin(tr("Review"));
    m_pages->setCurrentWidget(m_player);
    Status s = m_lesson->startReview(items);
    if (!s)
        m_pages->setCurrentWidget(m_picker);
    return s;
}

void StudentMode::showProgress() {
    m_pages->setCurrentWidget(m_progressPage);
    if (auto figures = m_progressData.figures(currentStudent()))
        m_progress->setFigures(std::move(figures).value(), m_students->currentText());
}

void StudentMode::showLessons() {
    if (m_lesson->isRunning()) {
        m_lesson->stop();
        m_session->changePose(relaxedRestPose(), paperProfile(), tr("Lesson stopped"));
    }
    m_pages->setCurrentWidget(m_picker);
    endPreview();
    refresh();
}

Status StudentMode::exportCsv(const QString& path) {
    if (!m_progressData.store() || !currentStudent())
        return Error{"no student is selected"};
    auto csv = m_progressData.store()->exportCsv(currentStudent());
    if (!csv)
        return csv.error();
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return Error{path.toStdString() + ": " + file.errorString().toStdString()};
    if (file.write(csv->data(), qint64(csv->size())) != qint64(csv->size()) || !file.flush())
        return Error{path.toStdString() + ": " + file.errorString().toStdString()};
    return Ok{};
}

void StudentMode::exportCsvInteractively() {
    const QString suggested = m_students->currentText() + QStringLiteral("-results.csv");
    const QString path = QFileDialog::getSaveFileName(this, tr("Export results as CSV"), suggested,
                                                      tr("CSV files (*.csv)"));
    if (path.isEmpty())
        return;
    if (Status s = exportCsv(path); !s)
        QMessageBox::warning(this, tr("Export results"), qstr(s.error().message));
}

} // namespace hc
