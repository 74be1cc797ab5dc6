#include "lessoneditor.h"

#include "authoringui.h"
#include "lessonauthoring.h"
#include "libraryhost.h"
#include "luaeditor.h"
#include "mainwindow.h"
#include "qtext.h"
#include "studentmode.h"

#include "lesson_api_list.h"
#include "lesson_files.h"
#include "lesson_transcript.h"

#include <QAction>
#include <QCloseEvent>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QSaveFile>
#include <QShortcut>
#include <QSplitter>
#include <QStatusBar>
#include <QToolBar>
#include <QVBoxLayout>

#include <random>

namespace hc {
namespace {

constexpr int kSignatureRole = Qt::UserRole + 1;

const char kTemplate[] = R"(-- What this lesson teaches, in a sentence.
lesson {
  title = "My lesson",
  level = 1,
  description = "What the student learns.",
}

view("front")
show("A", "this is A")
wait(1)
show("A")
local ok = ask("Which letter is this?", "A")
record("A", ok)
)";

// The call a signature stands for, its optional arguments left out: "spell(word)".
QString callTemplate(const QString& signature) {
    QString call = signature;
    const int open = int(call.indexOf(QLatin1String(" [")));
    const int close = int(call.lastIndexOf(QLatin1Char(']')));
    if (open > 0 && close > open)
        call.remove(open, close - open + 1);
    return call;
}

} // namespace

LessonEditor::LessonEditor(MainWindow* workbench)
    : QMainWindow(workbench, Qt::Window), m_workbench(workbench) {
    setObjectName(QStringLiteral("lessonEditor"));
    m_editor = new LuaEditor(this);
    auto* textPane = new QWidget(this);
    auto* textLayout = new QVBoxLayout(textPane);
    textLayout->setContentsMargins(0, 0, 0, 0);
    textLayout->setSpacing(2);
    textLayout->addWidget(m_editor, 1);
    textLayout->addWidget(buildFindBar());
    m_status = new QLabel(textPane);
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    textLayout->addWidget(m_status);

    auto* bottom = new QWidget(this);
    auto* bottomLayout = new QVBoxLayout(bottom);
    bottomLayout->setContentsMargins(0, 4, 0, 0);
    auto* answersRow = new QHBoxLayout;
    answersRow->addWidget(new QLabel(tr("Transcript of Check. Answers:"), bottom));
    m_answers = new QLineEdit(bottom);
    m_answers->setPlaceholderText(
        tr("A,S,2 \u2014 the student's answers in order; none: every question skipped"));
    answersRow->addWidget(m_answers, 1);
    bottomLayout->addLayout(answersRow);
    m_transcript = new QPlainTextEdit(bottom);
    m_transcript->setReadOnly(true);
    m_transcript->setFont(m_editor->font());
    m_transcript->setPlaceholderText(
        tr("Check runs the lesson as `handcode-cli lesson run` does: one line per thing the "
           "student sees, is asked and answers, with the expected answer."));
    bottomLayout->addWidget(m_transcript, 1);

    auto* vertical = new QSplitter(Qt::Vertical, this);
    vertical->addWidget(textPane);
    vertical->addWidget(bottom);
    vertical->setStretchFactor(0, 3);
    vertical->setStretchFactor(1, 2);
    vertical->setChildrenCollapsible(false);
    auto* split = new QSplitter(Qt::Horizontal, this);
    split->addWidget(vertical);
    split->addWidget(buildSidePane());
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 0);
    split->setChildrenCollapsible(false);
    split->setSizes({820, 300});
    setCentralWidget(split);
    buildToolBar();

    connect(m_editor->document(), &QTextDocument::modificationChanged, this,
            &LessonEditor::updateTitle);
    connect(m_answers, &QLineEdit::returnPressed, this, [this] { check(); });
    connect(m_workbench->studentMode(), &StudentMode::previewEnded, this, [this] {
        // Queued: the student mode that emitted it is still being left.
        QMetaObject::invokeMethod(this, &LessonEditor::previewEnded, Qt::QueuedConnection);
    });
    resize(1120, 700);
    setSource(QString::fromUtf8(kTemplate));
}

QWidget* LessonEditor::buildSidePane() {
    auto* pane = new QWidget(this);
    auto* layout = new QVBoxLayout(pane);
    layout->setContentsMargins(4, 0, 0, 0);
    layout->addWidget(new QLabel(tr("Lesson API (double-click or Enter inserts)"), pane));
    m_api = new QListWidget(pane);
    for (const scripting::ApiFunction& f : scripting::lessonApiFunctions()) {
        auto* item = new QListWidgetItem(
            QString::fromUtf8(f.signature.data(), qsizetype(f.signature.size())), m_api);
        item->setData(kSignatureRole,
                      QString::fromUtf8(f.signature.data(), qsizetype(f.signature.size())));
        item->setToolTip(QString::fromUtf8(f.help.data(), qsizetype(f.help.size())));
    }
    m_api->setFont(m_editor->font());
    m_api->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff); // long signatures elide
    m_api->setCurrentRow(0);
    layout->addWidget(m_api, 1);
    m_apiHelp = new QLabel(pane);
    m_apiHelp->setWordWrap(true);
    m_apiHelp->setMinimumHeight(m_apiHelp->fontMetrics().height() * 4);
    m_apiHelp->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    layout->addWidget(m_apiHelp);
    connect(m_api, &QListWidget::currentItemChanged, this, [this](QListWidgetItem* item) {
        m_apiHelp->setText(item ? item->text() + QStringLiteral(": ") + item->toolTip()
                                : QString());
    });
    connect(m_api, &QListWidget::itemActivated, this, &LessonEditor::insertCall);
    emit m_api->currentItemChanged(m_api->currentItem(), nullptr);
    pane->setMinimumWidth(260);
    return pane;
}

QWidget* LessonEditor::buildFindBar() {
    m_findBar = new QWidget(this);
    auto* row = new QHBoxLayout(m_findBar);
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(new QLabel(tr("Find:"), m_findBar));
    m_find = new QLineEdit(m_findBar);
    m_find->setClearButtonEnabled(true);
    row->addWidget(m_find, 1);
    auto* previous = new QPushButton(tr("Previous"), m_findBar);
    auto* next = new QPushButton(tr("Next"), m_findBar);
    auto* close = new QPushButton(tr("Close"), m_findBar);
    row->addWidget(previous);
    row->addWidget(next);
    row->addWidget(close);
    connect(m_find, &QLineEdit::returnPressed, this,
            [this] { findNext(QGuiApplication::keyboardModifiers() & Qt::ShiftModifier); });
    connect(m_find, &QLineEdit::textEdited, this, [this] {
        // Incremental: from the start of the current match.
        QTextCursor c = m_editor->textCursor();
        c.setPosition(c.selectionStart());
        m_editor->setTextCursor(c);
        findNext(false);
    });
    connect(next, &QPushButton::clicked, this, [this] { findNext(false); });
    connect(previous, &QPushButton::clicked, this, [this] { findNext(true); });
    connect(close, &QPushButton::clicked, this, [this] {
        m_findBar->hide();
        m_editor->setFocus();
    });
    m_findBar->hide();
    return m_findBar;
}

void LessonEditor::buildToolBar() {
    QToolBar* bar = addToolBar(tr("Lesson"));
    bar->setObjectName(QStringLiteral("lessonEditorToolBar"));
    bar->setMovable(false);
    bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    auto add = [&](const QString& text, const QKeySequence& key, const QString& tip, auto slot) {
        QAction* a = bar->addAction(text, this, slot);
        a->setShortcut(key);
        a->setToolTip(tip + (key.isEmpty() ? QString()
                                           : QStringLiteral(" (%1)").arg(
                                                 key.toString(QKeySequence::NativeText))));
        return a;
    };
    add(tr("New"), QKeySequence::New, tr("A new lesson from the template"),
        [this] { newLesson(); });
    add(tr("Open\u2026"), QKeySequence::Open, tr("Open a lesson file"),
        [this] { openInteractively(); });
    add(tr("Save"), QKeySequence::Save, tr("Save into your lessons folder"),
        [this] { saveInteractively(); });
    bar->addSeparator();
    add(tr("Undo"), QKeySequence::Undo, tr("Undo"), [this] { m_editor->undo(); });
    add(tr("Redo"), QKeySequence::Redo, tr("Redo"), [this] { m_editor->redo(); });
    add(tr("Find"), QKeySequence::Find, tr("Find in the lesson"), [this] { showFind(); });
    bar->addSeparator();
    add(tr("Check"), QKeySequence(Qt::Key_F7),
        tr("Run the lesson headless, as `handcode-cli lesson run` does"), [this] { check(); });
    add(tr("Try it"), QKeySequence(Qt::Key_F6),
        tr("Play the lesson in student mode for a preview student (nothing recorded)"),
        [this] { tryIt(); });
    bar->addSeparator();
    add(tr("Insert pose"), QKeySequence(QStringLiteral("Ctrl+I")),
        tr("The workbench's pose as show(...) at the cursor"), [this] {
            if (Status s = insertPose(); !s)
                setStatus(qstr(s.error().message), true);
        });
    add(tr("Insert animation"), QKeySequence(QStringLiteral("Ctrl+Shift+I")),
        tr("The workbench's timeline as play(...) at the cursor"), [this] {
            if (Status s = insertAnimation(); !s)
                setStatus(qstr(s.error().message), true);
        });
    auto* findAgain = new QShortcut(QKeySequence::FindNext, this);
    connect(findAgain, &QShortcut::activated, this, [this] { findNext(false); });
    auto* findBack = new QShortcut(QKeySequence::FindPrevious, this);
    connect(findBack, &QShortcut::activated, this, [this] { findNext(true); });
}

// --- the document ----------------------------------------------------------------------------

void LessonEditor::newLesson() {
    if (confirmDiscard())
        setSource(QString::fromUtf8(kTemplate));
}

void LessonEditor::setSource(const QString& source, const QString& path) {
    m_editor->setPlainText(source);
    m_editor->document()->setModified(path.isEmpty() && source != QString::fromUtf8(kTemplate));
    m_path = path;
    m_editor->clearErrors();
    m_transcript->clear();
    setStatus({});
    updateTitle();
}

Status LessonEditor::openFile(const QString& path) {
    auto source = scripting::readLessonSource(path.toStdString());
    if (!source)
        return source.error();
    setSource(qstr(*source), QFileInfo(path).absoluteFilePath());
    m_editor->document()->setModified(false);
    updateTitle();
    return Ok{};
}

void LessonEditor::openInteractively() {
    if (!confirmDiscard())
        return;
    auto user = scripting::userLessonsDir();
    const QString start =
        user && QFileInfo(qstr(*user)).isDir() ? qstr(*user) : qstr(scripting::shippedLessonsDir());
    const QString path = QFileDialog::getOpenFileName(this, tr("Open lesson"), start,
                                                      tr("Lessons (*.lua);;All files (*)"));
    if (path.isEmpty())
        return;
    if (Status s = openFile(path); !s)
        QMessageBox::warning(this, tr("Open lesson"), qstr(s.error().message));
}

Status LessonEditor::save() {
    auto folder = scripting::userLessonsDir();
    if (!folder)
        return folder.error();
    const QString dir = qstr(*folder);
    if (!QDir().mkpath(dir))
        return Error{"cannot create the lessons folder " + *folder};
    if (!m_path.isEmpty() && QFileInfo(m_path).absolutePath() == QDir(dir).absolutePath())
        return saveTo(m_path);
    // A new lesson, or a shipped one: a file of its own, named after its title.
    auto info = scripting::readLessonInfo(source().toStdString(), fileName().toStdString());
    const std::string base = lessonFileName(info ? info->title : std::string("lesson"));
    QString path = QDir(dir).filePath(qstr(base));
    for (int n = 2; QFileInfo::exists(path); ++n)
        path = QDir(dir).filePath(qstr(base.substr(0, base.size() - 4)) +
                                  QStringLiteral("_%1.lua").arg(n));
    return saveTo(path);
}

Status LessonEditor::saveTo(const QString& path) {
    QSaveFile f(path);
    const QByteArray bytes = source().toUtf8();
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit())
        return Error{"cannot write " + path.toStdString() + ": " + f.errorString().toStdString()};
    m_path = QFileInfo(path).absoluteFilePath();
    m_editor->document()->setModified(false);
    updateTitle();
    setStatus(tr("Saved %1: it is in every student's lesson list.").arg(m_path));
    emit saved(m_path);
    return Ok{};
}

void LessonEditor::saveInteractively() {
    if (Status s = save(); !s)
        QMessageBox::warning(this, tr("Save lesson"), qstr(s.error().message));
}

QString LessonEditor::source() const {
    return m_editor->toPlainText();
}

QString LessonEditor::fileName() const {
    return m_path.isEmpty() ? QStringLiteral("untitled.lua") : QFileInfo(m_path).fileName();
}

// An unsaved lesson requires modules from where it will be saved (lesson_run.h,
// moduleFolders()).
QString LessonEditor::modulePath() const {
    if (!m_path.isEmpty())
        return m_path;
    auto folder = scripting::userLessonsDir();
    return folder ? QDir(qstr(*folder)).filePath(fileName()) : fileName();
}

bool LessonEditor::isModified() const {
    return m_editor->document()->isModified();
}

bool LessonEditor::confirmDiscard() {
    if (!m_prompt || !isModified())
        return true;
    const auto answer = QMessageBox::question(
        this, tr("Lesson editor"), tr("%1 has unsaved changes. Save them first?").arg(fileName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel)
        return false;
    if (answer == QMessageBox::Save) {
        if (Status s = save(); !s) {
            QMessageBox::warning(this, tr("Save lesson"), qstr(s.error().message));
            return false;
        }
    }
    return true;
}

void LessonEditor::closeEvent(QCloseEvent* event) {
    if (confirmDiscard())
        event->accept();
    else
        event->ignore();
}

void LessonEditor::updateTitle() {
    setWindowTitle(tr("%1%2 \u2014 Lesson editor").arg(fileName(), isModified() ? "*" : ""));
}

void LessonEditor::setStatus(const QString& text, bool error) {
    m_status->setText(text);
    m_status->setStyleSheet(error ? QStringLiteral("color: #c0392b; font-weight: bold;")
                                  : QString());
}

QString LessonEditor::statusText() const {
    return m_status->text();
}

// --- Check and Try it ------------------------------------------------------------------------

bool LessonEditor::check() {
    std::vector<std::string> answers;
    const QString typed = m_answers->text();
    if (!typed.isEmpty())
        for (const QString& a : typed.split(QLatin1Char(',')))
            answers.push_back(a.toStdString());
    scripting::RunOptions options;
    options.seed = m_seed.value_or(std::random_device{}());
    options.moduleDirs = scripting::moduleFolders(modulePath().toStdString());
    LibraryHost host(m_workbench->session()->library());
    QStringList lines;
    const std::string name = fileName().toStdString();
    const Status ran =
        scripting::runTranscript(source().toStdString(), name, host, options, answers,
                                 [&](const std::string& l) { lines << qstr(l); });
    m_editor->clearErrors();
    if (ran) {
        m_transcript->setPlainText(lines.join(QLatin1Char('\n')));
        m_transcript->moveCursor(QTextCursor::End);
        setStatus(tr("Check: the lesson runs to its end (%1).").arg(lines.back()));
        return true;
    }
    const QString message = qstr(ran.error().message);
    const QString first = message.section(QLatin1Char('\n'), 0, 0);
    lines << QString() << message;
    m_transcript->setPlainText(lines.join(QLatin1Char('\n')));
    m_transcript->moveCursor(QTextCursor::End);
    if (ran.error().line > 0 && first.startsWith(qstr(name) + QLatin1Char(':'))) {
        m_editor->setErrors({{ran.error().line, first}});
        m_editor->goToLine(ran.error().line);
    }
    setStatus(first, true);
    return false;
}

void LessonEditor::tryIt() {
    if (!check())
        return;
    m_trying = true;
    m_workbench->enterStudentMode();
    m_workbench->studentMode()->startPreview(source(), modulePath());
    hide();
}

void LessonEditor::previewEnded() {
    if (!m_trying)
        return;
    m_trying = false;
    m_workbench->leaveStudentMode();
    show();
    raise();
    activateWindow();
    setStatus(tr("Back from trying %1 (nothing was recorded).").arg(fileName()));
}

// --- inserting -------------------------------------------------------------------------------

void LessonEditor::insertCall(QListWidgetItem* item) {
    if (!item)
        return;
    const QString call = callTemplate(item->data(kSignatureRole).toString());
    m_editor->insertLine(call);
    // The first argument selected, to be typed over.
    const int open = int(call.indexOf(QLatin1Char('(')));
    const int end = int(call.indexOf(QRegularExpression(QStringLiteral("[,)]")), open + 1));
    if (open > 0 && end > open + 1) {
        QTextCursor c = m_editor->textCursor();
        c.movePosition(QTextCursor::StartOfBlock);
        const int indent = int(c.block().text().indexOf(call));
        c.movePosition(QTextCursor::Right, QTextCursor::MoveAnchor, indent + open + 1);
        c.movePosition(QTextCursor::Right, QTextCursor::KeepAnchor, end - open - 1);
        m_editor->setTextCursor(c);
    }
    m_editor->setFocus();
}

Status LessonEditor::insertPose() {
    const std::string line =
        showLine(m_workbench->session()->pose(), m_workbench->session()->library());
    m_editor->insertLine(qstr(line));
    setStatus(tr("Inserted %1 at line %2.").arg(qstr(line)).arg(m_editor->cursorLine()));
    return Ok{};
}

Status LessonEditor::insertAnimation() {
    const AnimationAuthoring* a = m_workbench->authoringUi()->authoring();
    auto line = playLine(a->animation(), a->entryName().toStdString(), a->isModified());
    if (!line)
        return line.error();
    m_editor->insertLine(qstr(*line));
    setStatus(tr("Inserted %1 at line %2.").arg(qstr(*line)).arg(m_editor->cursorLine()));
    return Ok{};
}

// --- find ------------------------------------------------------------------------------------

void LessonEditor::showFind() {
    m_findBar->show();
    const QString selected = m_editor->textCursor().selectedText();
    if (!selected.isEmpty() && !selected.contains(QChar::ParagraphSeparator))
        m_find->setText(selected);
    m_find->setFocus();
    m_find->selectAll();
}

void LessonEditor::findNext(bool backwards) {
    if (m_find->text().isEmpty())
        return;
    const bool found = m_editor->find(m_find->text(), backwards);
    m_find->setStyleSheet(found ? QString() : QStringLiteral("background: #fdecea;"));
    if (!found)
        setStatus(tr("\"%1\" is not in the lesson.").arg(m_find->text()));
}

} // namespace hc
