// File > Export lesson pack... and Import lesson pack... under Xvfb, their dialogs answered by
// the modal driver: a pack of a lesson of the user's and a shipped one is exported with the
// user's entry it names, imported into the user's lessons folder and library, and imported
// again without duplicating or losing anything.
#include "gui_fixture.h"
#include "modal_driver.h"

#include "duplicatesdialog.h"
#include "lesson_files.h"
#include "lessonpack.h"
#include "lessonpackui.h"
#include "librarypanel.h"
#include "mainwindow.h"

#include <QAction>
#include <QFile>
#include <QTemporaryDir>

namespace hc {
namespace {

using test::ModalDriver;

class LessonPackMenu : public ::testing::Test {
protected:
    void SetUp() override {
        HC_REQUIRE_RENDERING();
        test::useTestSettings();
        ASSERT_TRUE(m_dir.isValid());
        // The user's lessons folder (userLessonsDir()) lives in this test's folder.
        m_oldDataHome = qgetenv("XDG_DATA_HOME");
        qputenv("XDG_DATA_HOME", m_dir.filePath(QStringLiteral("data")).toUtf8());
        ASSERT_NO_FATAL_FAILURE(test::openMainWindow(m_dir, m_window, false));
        db::Entry wave;
        wave.name = "Pack wave";
        wave.category = db::Category::Gesture;
        wave.code = "0:e2 12:E2";
        ASSERT_TRUE(library().save(wave));
        QFile lesson(m_dir.filePath(QStringLiteral("waves.lua")));
        ASSERT_TRUE(lesson.open(QIODevice::WriteOnly));
        lesson.write("lesson { title = 'Waves', level = 2 }\nplay('Pack wave')\n");
    }
    void TearDown() override {
        m_window.reset();
        qputenv("XDG_DATA_HOME", m_oldDataHome);
    }
    db::Library& library() const { return *m_window->session()->library(); }
    QString file(const char* name) const { return m_dir.filePath(QString::fromLatin1(name)); }
    QString installed(const char* name) const {
        return QString::fromStdString(*scripting::userLessonsDir()) + QLatin1Char('/') +
               QString::fromLatin1(name);
    }
    QString shipped03() const {
        return QString::fromStdString(scripting::shippedLessonsDir()) +
               QStringLiteral("/03_alphabet_j_to_r.lua");
    }
    void trigger(const QString& text) {
        for (QAction* a : m_window->findChildren<QAction*>())
            if (a->text() == text) {
                a->trigger();
                return;
            }
        ADD_FAILURE() << "no action " << text.toStdString();
    }
    int entryCount() const {
        auto n = library().count();
        return n ? *n : -1;
    }
    std::string codeOf(const char* name) const { return library().codeOf(name).value_or(""); }
    static QByteArray contents(const QString& path) {
        QFile f(path);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("(missing)");
    }
    // Exports waves.lua and the shipped lesson 03 through the menu into class.zip.
    void exportThroughTheMenu() {
        bool listedShipped = false;
        ModalDriver driver(
            {[&](QWidget* w) {
                 auto* d = qobject_cast<ExportPackDialog*>(w);
                 ASSERT_TRUE(d);
                 listedShipped = d->listed().contains(shipped03());
                 d->addLesson(file("waves.lua"), true);
                 d->setChecked(shipped03(), true);
                 const QString shots = qEnvironmentVariable("HANDCODE_SCREENSHOT_DIR");
                 if (!shots.isEmpty())
                     d->grab().save(shots + QStringLiteral("/export_pack_dialog.png"));
                 d->accept();
             },
             ModalDriver::chooseFile(file("class.zip"))});
        trigger(QStringLiteral("Export lesson &pack..."));
        EXPECT_EQ(driver.pending(), 0u);
        EXPECT_EQ(driver.unexpected(), 0);
        EXPECT_TRUE(listedShipped);
    }

    QTemporaryDir m_dir;
    QByteArray m_oldDataHome;
    std::unique_ptr<MainWindow> m_window;
};

TEST_F(LessonPackMenu, ExportThenImportBringsTheLessonsModuleAndEntry) {
    ASSERT_NO_FATAL_FAILURE(exportThroughTheMenu());
    // the pack holds both lessons, the module 03 requires and the user's entry
    const QByteArray zip = contents(file("class.zip"));
    auto pack =
        readLessonPack(std::string_view(zip.constData(), std::size_t(zip.size())), "class.zip");
    ASSERT_TRUE(pack) << pack.error().message;
    ASSERT_EQ(pack->lessons.size(), 2u);
    ASSERT_EQ(pack->modules.size(), 1u);
    EXPECT_EQ(pack->modules[0].name, "teach_quiz.lua");
    EXPECT_NE(pack->library.find("Pack wave\tgesture"), std::string::npos) << pack->library;

    // when the entry is gone and the pack is imported through the menu
    ASSERT_TRUE(library().remove("Pack wave"));
    const int before = entryCount();
    {
        ModalDriver driver({ModalDriver::chooseFile(file("class.zip"))});
        trigger(QStringLiteral("Import lesson pac&k..."));
        EXPECT_EQ(driver.unexpected(), 0);
        EXPECT_EQ(driver.seen().size(), 1u) << "no question for a clean install";
    }
    // then the lessons and the module are in the user's lessons folder, the entry is back
    EXPECT_EQ(contents(installed("waves.lua")), contents(file("waves.lua")));
    EXPECT_EQ(contents(installed("03_alphabet_j_to_r.lua")), contents(shipped03()));
    EXPECT_TRUE(QFile::exists(installed("teach_quiz.lua")));
    EXPECT_EQ(entryCount(), before + 1);
    EXPECT_EQ(codeOf("Pack wave"), "0:e2 12:E2");
    EXPECT_TRUE(m_window->libraryPanel()->listedNames().contains(QStringLiteral("Pack wave")));
}

TEST_F(LessonPackMenu, ImportingAgainDuplicatesNothingAndLosesNothing) {
    ASSERT_NO_FATAL_FAILURE(exportThroughTheMenu());
    {
        ModalDriver driver({ModalDriver::chooseFile(file("class.zip"))});
        trigger(QStringLiteral("Import lesson pac&k..."));
    }
    const int count = entryCount();
    const QByteArray lesson = contents(installed("waves.lua"));
    // the same pack again: nothing to ask, nothing changes
    {
        ModalDriver driver({ModalDriver::chooseFile(file("class.zip"))});
        trigger(QStringLiteral("Import lesson pac&k..."));
        EXPECT_EQ(driver.seen().size(), 1u);
        EXPECT_EQ(driver.unexpected(), 0);
    }
    EXPECT_EQ(entryCount(), count);
    EXPECT_EQ(contents(installed("waves.lua")), lesson);
    // the user changed the entry and the lesson: the entry goes through the duplicate-names
    // dialog (Skip keeps the user's), the lesson is only replaced when the user says so
    db::Entry mine;
    mine.name = "Pack wave";
    mine.category = db::Category::Gesture;
    mine.code = "0:a 10:b";
    ASSERT_TRUE(library().save(mine));
    {
        QFile f(installed("waves.lua"));
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("lesson { title = 'My waves' }\n");
    }
    bool duplicatesAsked = false;
    {
        ModalDriver driver({ModalDriver::chooseFile(file("class.zip")),
                            [&](QWidget* w) {
                                auto* d = qobject_cast<DuplicatesDialog*>(w);
                                duplicatesAsked = d && d->count() == 1;
                                if (d)
                                    d->accept(); // every row starts as Skip
                                else
                                    w->close();
                            },
                            ModalDriver::press(QMessageBox::Cancel)});
        trigger(QStringLiteral("Import lesson pac&k..."));
        EXPECT_EQ(driver.pending(), 0u);
        ASSERT_EQ(driver.seen().size(), 3u);
        EXPECT_EQ(driver.seen()[2].title, QStringLiteral("Replace your lessons?"));
    }
    EXPECT_TRUE(duplicatesAsked);
    EXPECT_EQ(entryCount(), count);
    EXPECT_EQ(codeOf("Pack wave"), "0:a 10:b");
    EXPECT_EQ(contents(installed("waves.lua")), QByteArray("lesson { title = 'My waves' }\n"));
    // and with Yes the pack's lesson replaces it, the user's entry still kept
    {
        ModalDriver driver({ModalDriver::chooseFile(file("class.zip")),
                            [](QWidget* w) { static_cast<QDialog*>(w)->accept(); },
                            ModalDriver::press(QMessageBox::Yes)});
        trigger(QStringLiteral("Import lesson pac&k..."));
        EXPECT_EQ(driver.unexpected(), 0);
    }
    EXPECT_EQ(contents(installed("waves.lua")), contents(file("waves.lua")));
    EXPECT_EQ(codeOf("Pack wave"), "0:a 10:b");
    EXPECT_EQ(entryCount(), count);
}

TEST_F(LessonPackMenu, AHostilePackIsRefusedWithItsReason) {
    QFile bad(file("bad.zip"));
    ASSERT_TRUE(bad.open(QIODevice::WriteOnly));
    bad.write("PK\x03\x04 this is not really a zip");
    bad.close();
    ModalDriver driver(
        {ModalDriver::chooseFile(file("bad.zip")), ModalDriver::press(QMessageBox::Ok)});
    trigger(QStringLiteral("Import lesson pac&k..."));
    ASSERT_EQ(driver.seen().size(), 2u);
    EXPECT_TRUE(driver.seen()[1].text.contains(QStringLiteral("nothing was changed")));
    EXPECT_TRUE(driver.seen()[1].text.contains(QStringLiteral("bad.zip: ")))
        << driver.seen()[1].text.toStdString();
    EXPECT_FALSE(QFile::exists(QString::fromStdString(*scripting::userLessonsDir())));
}

} // namespace
} // namespace hc
