// What a student sees, tested on the screen itself (under Xvfb, the real main window):
// * every shipped lesson runs to the end with its widgets, and from each receptive step (a
//   word spelled, a letter, number or entry shown) until the question about it is answered,
//   the answer and the shown name appear in no visible text, title, status message, tooltip
//   or accessible name;
// * student mode hides the workbench and gives it back as it was;
// * the letters pose the hand only for a reproduce question, never from the answer box;
// * no two actions of the window share a shortcut;
// * the lesson's words stay up until read, the first instruction is seen, a caption belongs
//   to its own step, feedback names the answer as it was asked, a spelled word ends held and
//   relaxed.
#include "gui_fixture.h"

#include "authoring.h"
#include "lessonplayer.h"
#include "lessonsession.h"
#include "librarypanel.h"
#include "mainwindow.h"
#include "studentmode.h"

#include "lesson_files.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTextDocumentFragment>
#include <QThread>

#include <functional>
#include <map>
#include <set>

namespace hc {
namespace {

using test::settle;
using test::waitUntil;

using scripting::StepKind;

QString plain(const QString& text) {
    return Qt::mightBeRichText(text) ? QTextDocumentFragment::fromHtml(text).toPlainText() : text;
}

// Every text a visible widget of `window` shows or announces, with where it was found.
// Widgets named in `skip` (the score, the speed value) carry no answer by construction.
std::vector<std::pair<QString, QString>> visibleTexts(QMainWindow& window,
                                                     const std::set<QWidget*>& skipWidgets = {}) {
    static const QStringList skipNames = {"lessonScore", "lessonSpeedValue", "lessonTitle"};
    std::vector<std::pair<QString, QString>> out;
    auto add = [&out](const QString& where, const QString& text) {
        if (!text.trimmed().isEmpty())
            out.emplace_back(where, plain(text).remove(QLatin1Char('&'))); // mnemonics
    };
    add("window title", window.windowTitle());
    add("status bar", window.statusBar()->currentMessage());
    for (QAction* top : window.menuBar()->actions())
        if (top->isVisible()) {
            add("menu", top->text());
            if (top->menu())
                for (QAction* a : top->menu()->actions())
                    if (a->isVisible())
                        add("menu item", a->text() + " " + a->toolTip());
        }
    for (QWidget* w : window.findChildren<QWidget*>()) {
        if (!w->isVisible() || skipNames.contains(w->objectName()) || skipWidgets.count(w))
            continue;
        QString where = QString::fromLatin1(w->metaObject()->className()) +
                        (w->objectName().isEmpty() ? QString() : "#" + w->objectName());
        for (QWidget* p = w->parentWidget(); p && p != &window; p = p->parentWidget())
            if (!p->objectName().isEmpty() || qobject_cast<QLabel*>(w))
                where += QStringLiteral(" in ") + QString::fromLatin1(p->metaObject()->className()) +
                         (p->objectName().isEmpty() ? QString() : "#" + p->objectName());
        add(where + " tooltip", w->toolTip());
        add(where + " accessible name", w->accessibleName());
        add(where + " accessible description", w->accessibleDescription());
        add(where + " status tip", w->statusTip());
        if (auto* l = qobject_cast<QLabel*>(w))
            add(where, l->text());
        else if (auto* b = qobject_cast<QAbstractButton*>(w))
            add(where, b->text());
        else if (auto* e = qobject_cast<QLineEdit*>(w))
            add(where, e->text() + " " + e->placeholderText());
        else if (auto* c = qobject_cast<QComboBox*>(w))
            add(where, c->currentText());
        else if (auto* v = qobject_cast<QAbstractItemView*>(w)) {
            if (QAbstractItemModel* m = v->model())
                for (int r = 0; r < std::min(m->rowCount(), 200); ++r)
                    add(where + " row", m->index(r, 0).data().toString());
        }
    }
    return out;
}

// True when `text` shows `answer`: as a whole word (a single character only in its own case,
// so that "a" in a sentence is not the letter A), or as a phrase for a longer answer.
bool shows(const QString& text, const QString& answer) {
    const QString a = answer.trimmed();
    if (a.isEmpty())
        return false;
    if (a.contains(QLatin1Char(' ')))
        return text.contains(a, Qt::CaseInsensitive);
    static const QRegularExpression split(QStringLiteral("[^\\p{L}\\p{N}]+"));
    for (const QString& token : text.split(split, Qt::SkipEmptyParts)) {
        if (a.size() == 1 ? token == a : token.compare(a, Qt::CaseInsensitive) == 0)
            return true;
    }
    return false;
}

struct Leak {
    QString answer, where, text;
};

class StudentScreen : public ::testing::Test {
protected:
    void SetUp() override {
        test::guiApp();
        ASSERT_TRUE(m_dir.isValid());
        QSettings().remove(QStringLiteral("window"));
        m_window = std::make_unique<MainWindow>();
        ASSERT_TRUE(m_window->openLibrary(m_dir.filePath("library.sqlite").toStdString()).ok());
        m_window->resize(1280, 768); // a laptop's, inside the test display's 1280x1024
        m_window->show();
        lesson()->setReadingScale(0.02); // the holds are real, only shorter
    }
    void TearDown() override {
        if (m_window) {
            m_window->leaveStudentMode();
            m_window->close();
        }
        m_window.reset();
    }
    LessonSession* lesson() { return m_window->studentMode()->lessonSession(); }
    LessonPlayer* player() { return m_window->studentMode()->player(); }
    QString shipped(const QString& file) {
        return QDir(QString::fromStdString(scripting::shippedLessonsDir())).filePath(file);
    }
    QString writeLesson(const QString& name, const char* text) {
        QFile f(m_dir.filePath(name));
        EXPECT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(text);
        return f.fileName();
    }
    // Runs the lesson until a question waits or it ends, moving on from every presentation.
    bool untilQuestion() {
        return waitUntil([this] {
            if (lesson()->awaitingAnswer() || !lesson()->isRunning())
                return true;
            lesson()->next();
            return false;
        });
    }

    QTemporaryDir m_dir;
    std::unique_ptr<MainWindow> m_window;
};

// --- no answer in sight -------------------------------------------------------------------

class EveryShippedLesson : public StudentScreen,
                           public ::testing::WithParamInterface<const char*> {};

TEST_P(EveryShippedLesson, ShowsNoAnswerBeforeItIsGiven) {
    HC_REQUIRE_RENDERING();
    ASSERT_TRUE(m_window->startStudent("Tester").ok());
    lesson()->setSeed(11);
    m_window->studentMode()->startLesson(shipped(GetParam()));
    // What is on screen before the lesson's first step (the player's buttons, tooltips and
    // menus) names no item of it.
    std::set<QString> before;
    for (const auto& t : visibleTexts(*m_window))
        before.insert(t.second);
    ASSERT_FALSE(before.empty());
    std::vector<std::pair<QString, QString>> seen; // since the last receptive step
    QString shownName;
    bool shownIsItem = false; // a word spelled, or an entry (not a code) shown
    std::vector<Leak> leaks;
    int questions = 0, receptive = 0;
    // Every step as it is shown (several may pass between two repaints).
    QObject::connect(lesson(), &LessonSession::stepShown, m_window.get(),
                     [&](const scripting::Step& s) {
                         if (s.kind != StepKind::Show && s.kind != StepKind::Spell &&
                             s.kind != StepKind::Play)
                             return;
                         seen.clear();
                         shownName = QString::fromStdString(s.subject);
                         auto entry = m_window->session()->library()->find(s.subject);
                         shownIsItem = s.kind == StepKind::Spell || (entry && *entry);
                     });
    QDeadlineTimer deadline(120000);
    while (lesson()->isRunning() && !deadline.hasExpired()) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        const scripting::Step& s = lesson()->step();
        // The workbench stays away for the whole lesson.
        EXPECT_FALSE(m_window->libraryPanel()->isVisible());
        for (QDockWidget* dock : m_window->findChildren<QDockWidget*>())
            EXPECT_FALSE(dock->isVisible()) << dock->windowTitle().toStdString();
        std::set<QWidget*> choices;
        if (lesson()->awaitingAnswer() && s.kind == StepKind::Choose)
            for (QPushButton* b : player()->choiceButtons())
                choices.insert(b);
        for (auto& t : visibleTexts(*m_window, choices))
            if (!before.count(t.second))
                seen.push_back(std::move(t));
        if (!lesson()->awaitingAnswer()) {
            lesson()->next();
            continue;
        }
        ++questions;
        const StepKind kind = s.kind;
        if (kind == StepKind::Reproduce) {
            // Expressive: the question names the shape; the hand starts at neutral.
            EXPECT_EQ(m_window->session()->pose(), neutralPose());
            player()->submit(); // checks the hand as it is
        } else if (kind == StepKind::Choose) {
            player()->choiceButtons().front()->click();
        } else {
            player()->answerBox()->setText(QStringLiteral("zz"));
            player()->checkButton()->click();
        }
        if (kind != StepKind::Reproduce && shownIsItem) {
            ++receptive;
            // The grade names the expected answer: it and the shown name were nowhere.
            const QString feedback = lesson()->feedbackText();
            const QString expected =
                feedback.contains(QStringLiteral("Right: "))
                    ? feedback.section(QStringLiteral("Right: "), 1).trimmed()
                    : feedback.section(QStringLiteral("it was "), 1)
                          .section(QStringLiteral(", you answered"), 0, 0)
                          .trimmed();
            EXPECT_FALSE(expected.isEmpty()) << feedback.toStdString();
            for (const QString& answer : {expected, shownName})
                for (const auto& [where, text] : seen)
                    if (shows(text, answer))
                        leaks.push_back({answer, where, text});
        }
        seen.clear();
    }
    EXPECT_FALSE(lesson()->isRunning()) << "the lesson did not end in time";
    EXPECT_GT(questions, 0);
    for (const Leak& l : leaks)
        ADD_FAILURE() << GetParam() << ": '" << l.answer.toStdString() << "' shown in "
                      << l.where.toStdString() << ": " << l.text.toStdString();
    RecordProperty("receptive_questions", receptive);
}

INSTANTIATE_TEST_SUITE_P(Lessons, EveryShippedLesson,
                         ::testing::Values("01_hotkeys_tutorial.lua", "02_alphabet_a_to_i.lua",
                                           "03_alphabet_j_to_r.lua", "04_alphabet_s_to_z.lua",
                                           "05_confusable_letters.lua",
                                           "06_numbers_0_to_10.lua", "07_numbers_11_to_20.lua",
                                           "08_receptive_words.lua",
                                           "09_expressive_practice.lua",
                                           "10_manipulative_tasks.lua"),
                         [](const auto& info) {
                             std::string name = info.param;
                             name = name.substr(0, name.find('.'));
                             for (char& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c)))
                                     c = '_';
                             return "L" + name;
                         });

TEST_F(StudentScreen, EveryShippedLessonIsCovered) {
    const QStringList files =
        QDir(QString::fromStdString(scripting::shippedLessonsDir())).entryList({"*.lua"});
    EXPECT_EQ(files.size(), 10) << "add the new lesson to EveryShippedLesson";
}

// --- the student's own screen ---------------------------------------------------------------

TEST_F(StudentScreen, StudentModeHidesTheWorkbenchAndGivesItBackAsItWas) {
    HC_REQUIRE_RENDERING();
    m_window->applyCode(QStringLiteral("a4b3c3DhLm4n9o6pq5r9s6T"));
    settle(50);
    const QSize size = m_window->size();
    const QList<int> split = m_window->findChild<QSplitter*>()->sizes();
    std::map<QString, QRect> dockRects;
    for (QDockWidget* d : m_window->findChildren<QDockWidget*>())
        dockRects[d->objectName()] = d->geometry();
    const PoseVector pose = m_window->session()->pose();
    const int undoCount = m_window->authoring()->undoStack()->count();
    std::map<QString, bool> docks;
    for (QDockWidget* d : m_window->findChildren<QDockWidget*>())
        docks[d->objectName()] = d->isVisible();

    m_window->enterStudentMode();
    settle(50);
    EXPECT_FALSE(m_window->libraryPanel()->isVisible());
    for (QDockWidget* d : m_window->findChildren<QDockWidget*>())
        EXPECT_FALSE(d->isVisible()) << d->objectName().toStdString();
    for (QLineEdit* e : m_window->findChildren<QLineEdit*>()) {
        if (e->isVisible()) {
            EXPECT_TRUE(m_window->studentMode()->isAncestorOf(e))
                << e->placeholderText().toStdString();
        }
    }
    EXPECT_FALSE(m_window->poseStatusText().isEmpty()); // kept, but not on screen:
    for (const auto& [where, text] : visibleTexts(*m_window))
        EXPECT_FALSE(text.contains("Code:") || text.contains("Compact:") ||
                     text.contains("Vector:"))
            << where.toStdString() << ": " << text.toStdString();
    QStringList menus;
    for (QAction* a : m_window->menuBar()->actions())
        if (a->isVisible())
            menus << a->text();
    EXPECT_EQ(menus, QStringList({"&View", "&Student", "&Help"}));
    QMenu* student = nullptr;
    for (QAction* a : m_window->menuBar()->actions())
        if (a->text() == "&Student")
            student = a->menu();
    ASSERT_TRUE(student);
    QStringList items;
    for (QAction* a : student->actions())
        if (!a->isSeparator())
            items << a->text().remove('&');
    for (const char* want : {"Start lesson\u2026", "Review due items", "Progress",
                             "Switch student\u2026", "Leave student mode", "Quit"})
        EXPECT_TRUE(items.contains(QString::fromUtf8(want))) << want;
    // Ctrl+Z, Ctrl+V and the rest do nothing here.
    QTest::keyClick(m_window.get(), Qt::Key_Z, Qt::ControlModifier);
    settle(30);
    EXPECT_EQ(m_window->session()->pose(), relaxedRestPose());

    m_window->leaveStudentMode();
    settle(50);
    EXPECT_EQ(m_window->size(), size);
    EXPECT_EQ(m_window->findChild<QSplitter*>()->sizes(), split);
    for (QDockWidget* d : m_window->findChildren<QDockWidget*>()) {
        if (d->isVisible()) {
            EXPECT_EQ(d->geometry(), dockRects[d->objectName()]) << d->objectName().toStdString();
        }
    }
    EXPECT_EQ(m_window->session()->pose(), pose);
    EXPECT_EQ(m_window->authoring()->undoStack()->count(), undoCount);
    for (QDockWidget* d : m_window->findChildren<QDockWidget*>())
        EXPECT_EQ(d->isVisible(), docks[d->objectName()]) << d->objectName().toStdString();
    EXPECT_TRUE(m_window->libraryPanel()->isVisible());
}

TEST_F(StudentScreen, NoTwoActionsShareAShortcut) {
    std::map<QString, QStringList> owners;
    for (QAction* a : m_window->findChildren<QAction*>())
        for (const QKeySequence& k : a->shortcuts())
            owners[k.toString()] << a->text();
    for (const auto& [key, names] : owners)
        EXPECT_EQ(names.size(), 1) << key.toStdString() << ": "
                                   << names.join(", ").toStdString();
    EXPECT_GT(owners.size(), 20u);
    EXPECT_TRUE(owners.count("F5") && owners.count("Shift+F5") && owners.count("F8"));
}

TEST_F(StudentScreen, LettersReachTheHandOnlyForAReproduceQuestion) {
    HC_REQUIRE_RENDERING();
    const QString file = writeLesson("keys.lua", R"lua(lesson { title = "Keys", level = 1 }
show("B")
ask("Which letter is this?", "B")
reproduce("a3", "make it")
)lua");
    ASSERT_TRUE(m_window->startStudent("Keys").ok());
    m_window->studentMode()->startLesson(file);
    ASSERT_TRUE(untilQuestion());
    const PoseVector shown = m_window->session()->pose();
    // typed into the answer box: text, never the hand
    QTest::keyClicks(player()->answerBox(), QStringLiteral("abc"));
    EXPECT_EQ(player()->answerBox()->text(), "abc");
    // typed on the view: nothing
    QTest::keyClicks(m_window->viewContainer(), QStringLiteral("aaa"));
    settle(30);
    EXPECT_EQ(m_window->session()->pose(), shown);
    player()->answerBox()->setText("B");
    QTest::keyClick(player()->answerBox(), Qt::Key_Return); // Enter checks
    EXPECT_TRUE(lesson()->feedbackText().contains("Right"));
    ASSERT_TRUE(untilQuestion());
    ASSERT_EQ(lesson()->step().kind, StepKind::Reproduce);
    EXPECT_EQ(m_window->session()->pose(), neutralPose()); // not the target
    EXPECT_TRUE(lesson()->lettersPoseTheHand());
    QTest::keyClicks(m_window->viewContainer(), QStringLiteral("aaa"));
    settle(30);
    EXPECT_EQ(compact(m_window->session()->pose()), "a3");
    EXPECT_FALSE(m_window->view()->targetPose()) << "the target only after the answer";
    QTest::keyClick(m_window->viewContainer(), Qt::Key_Return); // Enter checks on the hand too
    EXPECT_TRUE(lesson()->feedbackText().contains("Right")) << lesson()->feedbackText().toStdString();
    EXPECT_FALSE(lesson()->lettersPoseTheHand());
    // the target drawn over the student's hand, which keeps the student's shape
    ASSERT_TRUE(m_window->view()->targetPose());
    EXPECT_EQ(compact(*m_window->view()->targetPose()), "a3");
    EXPECT_EQ(compact(m_window->session()->pose()), "a3");
}

// --- the lesson's words stay readable -------------------------------------------------------

TEST_F(StudentScreen, TextStaysUntilReadAndCaptionsBelongToTheirStep) {
    HC_REQUIRE_RENDERING();
    lesson()->setReadingScale(1);
    const QString file = writeLesson("words.lua", R"lua(lesson { title = "Words", level = 1 }
say("Read the whole word: do not try to name each letter.")
spell("CAT", 6, "Once more, at full speed.")
spell("DOG", 6)
local ok = ask("Which word was spelled?", "DOG")
say("It was DOG.")
show("A")
)lua");
    ASSERT_TRUE(m_window->startStudent("Reader").ok());
    m_window->studentMode()->startLesson(file);
    // The first instruction is on the card, and stays through its reading time.
    ASSERT_TRUE(waitUntil([&] { return !lesson()->cardText().isEmpty(); }, 5000));
    EXPECT_TRUE(player()->captionText().startsWith("Read the whole word"));
    settle(int(LessonSession::readingSeconds(40) * 1000 * 0.5));
    EXPECT_TRUE(player()->captionText().startsWith("Read the whole word"));
    // A caption belongs to its own step: the next word has none.
    lesson()->next();
    ASSERT_TRUE(waitUntil([&] { return lesson()->step().kind == StepKind::Spell; }, 5000));
    EXPECT_EQ(player()->captionText(), "Once more, at full speed.");
    ASSERT_TRUE(waitUntil(
        [&] {
            lesson()->next();
            return lesson()->step().kind == StepKind::Spell && lesson()->step().subject == "DOG";
        },
        5000));
    EXPECT_EQ(player()->captionText(), "");
    // The spelled word ends on its last letter held, then the relaxed rest.
    const Animation& a = m_window->session()->player()->animation();
    const Keyframe& end = a.keys().back();
    EXPECT_EQ(end.pose, relaxedRestPose());
    EXPECT_NE(end.pose, neutralPose());
    const auto& keys = a.keys();
    ASSERT_GE(keys.size(), 3u);
    EXPECT_EQ(keys[keys.size() - 2].pose, keys[keys.size() - 3].pose) << "the last letter is held";
    EXPECT_GE((keys[keys.size() - 2].frame - keys[keys.size() - 3].frame) / a.fps(), 0.6);
    ASSERT_TRUE(untilQuestion());
    player()->answerBox()->setText("dog");
    player()->checkButton()->click();
    // Feedback names the answer as it was asked, and stays while the next say waits.
    EXPECT_EQ(player()->feedbackText(), QString::fromUtf8("\u2714 Right: DOG"));
    settle(300);
    EXPECT_EQ(player()->feedbackText(), QString::fromUtf8("\u2714 Right: DOG"));
    EXPECT_NE(player()->captionText(), "It was DOG.") << "the feedback is not yet read";
    // the answer given, the word may show: replayed with its letters highlighted
    EXPECT_TRUE(lesson()->revealed());
    EXPECT_EQ(m_window->session()->caption().word, "DOG");
}

TEST_F(StudentScreen, AShownLetterHasNoCaptionButTheAuthors) {
    HC_REQUIRE_RENDERING();
    const QString file = writeLesson("letters.lua", R"lua(lesson { title = "Letters", level = 1 }
show("D")
ask("Which letter is this?", "D")
show("D", "this is D")
wait(0.2)
)lua");
    ASSERT_TRUE(m_window->startStudent("Letters").ok());
    m_window->studentMode()->startLesson(file);
    ASSERT_TRUE(untilQuestion());
    EXPECT_EQ(player()->captionText(), "");
    for (const auto& [where, text] : visibleTexts(*m_window))
        EXPECT_FALSE(shows(text, "D")) << where.toStdString() << ": " << text.toStdString();
    player()->answerBox()->setText("B");
    player()->checkButton()->click();
    EXPECT_TRUE(player()->feedbackText().contains("it was D")) << player()->feedbackText().toStdString();
    ASSERT_TRUE(waitUntil([&] {
        if (lesson()->step().kind == StepKind::Wait || !lesson()->isRunning())
            return true;
        lesson()->next();
        return false;
    }));
    EXPECT_EQ(player()->captionText(), "this is D");
}

TEST_F(StudentScreen, ALessonShowsTheMotionItsStepBuilt) {
    HC_REQUIRE_RENDERING();
    const QString file = writeLesson("motion.lua", R"lua(lesson { title = "Motion", level = 1 }
spell("HELLO", 4)
)lua");
    ASSERT_TRUE(m_window->startStudent("Motion").ok());
    m_window->studentMode()->startLesson(file);
    ASSERT_TRUE(waitUntil([&] { return lesson()->step().kind == StepKind::Spell; }, 5000));
    const scripting::Step& step = lesson()->step();
    EXPECT_DOUBLE_EQ(m_window->session()->duration(), step.seconds);
    EXPECT_EQ(m_window->session()->player()->animation().keys(),
              step.motion.animation().keys());
    EXPECT_EQ(m_window->session()->spelling()->letters.size(), 5u);
    // and the workbench's fields were not written to
    EXPECT_TRUE(m_window->session()->inputText(SessionInput::Spell).isEmpty());
    EXPECT_TRUE(m_window->session()->caption().word.isEmpty());
}

TEST_F(StudentScreen, TheLessonTakesTheKeyboardAlone) {
    HC_REQUIRE_RENDERING();
    const QString file = writeLesson("keyboard.lua", R"lua(lesson { title = "Keyboard", level = 1 }
spell("CAB", 3)
choose("Which word?", {"CAB", "CAT"}, "CAB")
ask("Which letter comes first in CAB?", "C")
)lua");
    ASSERT_TRUE(m_window->startStudent("Keys").ok());
    m_window->studentMode()->startLesson(file);
    ASSERT_TRUE(untilQuestion());
    m_window->activateWindow();
    QWidget* box = player()->answerBox();
    box->setFocus();
    ASSERT_TRUE(waitUntil([&] { return box->hasFocus(); }, 3000));
    // Tab order: the answer, Check, the choices, then replay and Next
    QList<QWidget*> order;
    for (int i = 0; i < 6; ++i) {
        order << QApplication::focusWidget();
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_Tab);
    }
    ASSERT_EQ(order.size(), 6);
    EXPECT_EQ(order[0], box);
    EXPECT_EQ(order[1], player()->checkButton());
    EXPECT_EQ(order[2], player()->choiceButtons()[0]);
    EXPECT_EQ(order[3], player()->choiceButtons()[1]);
    EXPECT_EQ(order[4], player()->replayButton());
    EXPECT_EQ(order[5], player()->slowReplayButton());
    // F5 replays at the slider's speed, Shift+F5 at half of it
    player()->setLettersPerSecond(3);
    QTest::keyClick(box, Qt::Key_F5);
    const double normal = m_window->session()->duration();
    EXPECT_TRUE(m_window->session()->isPlaying());
    QTest::keyClick(box, Qt::Key_F5, Qt::ShiftModifier);
    EXPECT_GT(m_window->session()->duration(), 1.5 * normal);
    // Enter checks (a choice may be typed), Enter on Next moves on
    box->setFocus();
    QTest::keyClicks(box, QStringLiteral("1"));
    QTest::keyClick(box, Qt::Key_Return);
    EXPECT_TRUE(lesson()->feedbackText().contains("Right: CAB"))
        << lesson()->feedbackText().toStdString();
    EXPECT_TRUE(player()->nextButton()->hasFocus());
    QTest::keyClick(player()->nextButton(), Qt::Key_Return);
    ASSERT_TRUE(waitUntil([&] { return lesson()->awaitingAnswer(); }, 5000));
    EXPECT_EQ(lesson()->step().kind, StepKind::Ask);
}

TEST_F(StudentScreen, StartsFromTheCommandLineForAStudentAndALesson) {
    HC_REQUIRE_RENDERING();
    const QString file = writeLesson("cli.lua", R"lua(lesson { title = "From the command line", level = 1 }
ask("Ready?", "yes")
)lua");
    ASSERT_TRUE(m_window->startStudent("Noor", file).ok());
    EXPECT_TRUE(m_window->inStudentMode());
    auto names = [this] {
        QStringList out;
        auto students = m_window->studentMode()->store()->students();
        if (students)
            for (const db::Student& s : *students)
                out << QString::fromStdString(s.name);
        return out;
    };
    EXPECT_EQ(names().count("Noor"), 1);
    ASSERT_TRUE(untilQuestion());
    EXPECT_EQ(lesson()->title(), "From the command line");
    // the same name again is the same student
    m_window->leaveStudentMode();
    ASSERT_TRUE(m_window->startStudent("noor").ok());
    EXPECT_EQ(names().filter(QRegularExpression("^noor$", QRegularExpression::CaseInsensitiveOption))
                  .size(),
              1);
}

} // namespace
} // namespace hc
