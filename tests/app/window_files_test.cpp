// Files reaching the main window from outside its dialogs, under Xvfb: files dropped onto it
// (a synthetic QDropEvent with file URLs) and File > Open recent, whose list lives in the
// (test-only) QSettings. Whatever cannot be read shows an error and changes nothing.
#include "gui_fixture.h"
#include "modal_driver.h"

#include "authoringui.h"
#include "librarypanel.h"
#include "mainwindow.h"

#include "motion.h"

#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileInfo>
#include <QMenu>
#include <QMimeData>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>

namespace hc {
namespace {

using test::ModalDriver;

class WindowFiles : public ::testing::Test {
protected:
    void SetUp() override {
        HC_REQUIRE_RENDERING();
        test::useTestSettings();
        QSettings().remove(QStringLiteral("files/recentBookmarks"));
        ASSERT_TRUE(m_dir.isValid());
        openWindow();
    }
    void openWindow() { ASSERT_NO_FATAL_FAILURE(test::openMainWindow(m_dir, m_window, false)); }
    AuthoringUi* ui() const { return m_window->authoringUi(); }
    Bookmarks* bookmarks() const { return ui()->authoring()->bookmarks(); }
    QString file(const char* name) const { return m_dir.filePath(QString::fromLatin1(name)); }
    static void write(const QString& path, const QByteArray& text) {
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(text);
    }
    // Drags `mime` onto the window and drops it there, as the drag manager does (the drop
    // goes to the widget that accepted the drag), and lets the queued open run. Returns
    // whether the window took the drag.
    bool drop(QMimeData* mime) {
        QDragEnterEvent enter(QPoint(40, 40), Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(m_window.get(), &enter);
        const bool taken = enter.isAccepted();
        if (taken) {
            QDropEvent event(QPointF(40, 40), Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(m_window.get(), &event);
            QTest::qWait(50);
        }
        delete mime;
        return taken;
    }
    static QMimeData* urls(const QList<QUrl>& list) {
        auto* mime = new QMimeData;
        mime->setUrls(list);
        return mime;
    }
    QMenu* recentMenu() const {
        for (QMenu* m : m_window->findChildren<QMenu*>())
            if (m->title() == QStringLiteral("Open &recent"))
                return m;
        return nullptr;
    }
    // Waits until the driver has seen `n` dialogs (the queued opens show theirs later).
    static bool waitForDialogs(const ModalDriver& driver, std::size_t n) {
        return QTest::qWaitFor([&] { return driver.seen().size() >= n; }, 3000);
    }
    std::string exportText() const {
        auto text = m_window->session()->library()->exportText();
        EXPECT_TRUE(text);
        return text ? *text : std::string();
    }

    QTemporaryDir m_dir;
    std::unique_ptr<MainWindow> m_window;
};

TEST_F(WindowFiles, ADroppedBookmarksFileLoadsIntoTheDock) {
    write(file("dropped.txt"), "# two codes\na4b3\n0B0\n");
    ModalDriver driver({});
    ASSERT_TRUE(drop(urls({QUrl::fromLocalFile(file("dropped.txt"))})));
    ASSERT_EQ(bookmarks()->count(), 2);
    EXPECT_EQ(bookmarks()->at(0).code, QStringLiteral("a4b3"));
    EXPECT_EQ(bookmarks()->at(1).code, QStringLiteral("0B0"));
    EXPECT_TRUE(driver.seen().empty());
    EXPECT_EQ(ui()->recentFiles().value(0), QFileInfo(file("dropped.txt")).absoluteFilePath());
}

TEST_F(WindowFiles, ADroppedLibraryExportIsImportedWithItsTiming) {
    // a version-2 export, with a byte-order mark as some editors write it
    write(file("export.tsv"), "\xef\xbb\xbf# handcode-library 2 profile=paper\n"
                              "Dropped wave\tgesture\tfps=24 interpolation=smooth 0:e2 12:E2\tx\n"
                              "Dropped pose\tcustom\ta4b3\ty\n");
    ModalDriver driver({});
    ASSERT_TRUE(drop(urls({QUrl::fromLocalFile(file("export.tsv"))})));
    EXPECT_TRUE(driver.seen().empty());
    db::Library* library = m_window->session()->library();
    auto wave = library->find("Dropped wave");
    ASSERT_TRUE(wave && wave->has_value());
    auto motion = parseMotion((*wave)->code);
    ASSERT_TRUE(motion && motion->isAnimation());
    EXPECT_EQ(motion->animation().fps(), 24);
    EXPECT_EQ(motion->animation().interpolation(), Interpolation::Smooth);
    EXPECT_TRUE(m_window->libraryPanel()->listedNames().contains(QStringLiteral("Dropped pose")));
    EXPECT_EQ(bookmarks()->count(), 0); // imported, not read as bookmarks
}

TEST_F(WindowFiles, DroppingWhatCannotBeReadShowsAnErrorAndChangesNothing) {
    // given bookmarks in the dock and the library as it is
    bookmarks()->insert(-1, {QStringLiteral("c3"), false});
    const std::string library = exportText();
    write(file("bad.txt"), "a4b3 a4!\n");
    write(file("bad.tsv"), "# handcode-library 2 profile=paper\nX\tcustom\tfps=0 0:a\tx\n");
    QDir(m_dir.path()).mkdir(QStringLiteral("folder.txt"));
    struct Case {
        QMimeData* mime;
        QString says;
    };
    const Case cases[] = {
        {urls({QUrl(QStringLiteral("https://example.com/marks.txt"))}),
         QStringLiteral("is not a file on this computer")},
        {urls({QUrl::fromLocalFile(file("missing.txt"))}), QStringLiteral("cannot open")},
        {urls({QUrl::fromLocalFile(file("folder.txt"))}), QStringLiteral("cannot open")},
        {urls({QUrl::fromLocalFile(file("bad.txt"))}), QStringLiteral("line 1, column 8")},
        {urls({QUrl::fromLocalFile(file("bad.tsv"))}), QStringLiteral("line 2, column 14")},
    };
    for (const Case& c : cases) {
        ModalDriver driver({ModalDriver::press(QMessageBox::Ok)});
        EXPECT_TRUE(drop(c.mime)) << c.says.toStdString();
        ASSERT_TRUE(waitForDialogs(driver, 1)) << c.says.toStdString();
        const QString seen = driver.seen()[0].text;
        EXPECT_TRUE(seen.contains(c.says)) << seen.toStdString();
        EXPECT_EQ(driver.unexpected(), 0) << seen.toStdString();
        // then nothing changed
        ASSERT_EQ(bookmarks()->count(), 1);
        EXPECT_EQ(bookmarks()->at(0).code, QStringLiteral("c3"));
        EXPECT_EQ(exportText(), library);
    }
    EXPECT_TRUE(ui()->recentFiles().isEmpty());
    // and a drag of text only is not taken at all
    auto* text = new QMimeData;
    text->setText(QStringLiteral("a4b3"));
    ModalDriver driver({});
    EXPECT_FALSE(drop(text));
    EXPECT_TRUE(driver.seen().empty());
    EXPECT_EQ(bookmarks()->count(), 1);
}

TEST_F(WindowFiles, OpeningAFilePutsItFirstInOpenRecent) {
    write(file("first.txt"), "a4\n");
    write(file("second.txt"), "b4\n");
    ASSERT_TRUE(ui()->openBookmarks(file("first.txt")));
    ASSERT_TRUE(ui()->openBookmarks(file("second.txt")));
    ASSERT_TRUE(ui()->openBookmarks(file("first.txt")));
    QMenu* menu = recentMenu();
    ASSERT_TRUE(menu);
    ASSERT_EQ(menu->actions().size(), 2);
    EXPECT_EQ(menu->actions()[0]->text(), QStringLiteral("first.txt"));
    EXPECT_EQ(menu->actions()[1]->text(), QStringLiteral("second.txt"));
    // choosing one opens it
    ModalDriver driver({});
    menu->actions()[1]->trigger();
    QTest::qWait(50);
    ASSERT_EQ(bookmarks()->count(), 1);
    EXPECT_EQ(bookmarks()->at(0).code, QStringLiteral("b4"));
    EXPECT_EQ(recentMenu()->actions()[0]->text(), QStringLiteral("second.txt"));
    EXPECT_TRUE(driver.seen().empty());
}

TEST_F(WindowFiles, TheRecentListSurvivesANewWindow) {
    write(file("kept.txt"), "a4\n");
    ASSERT_TRUE(ui()->openBookmarks(file("kept.txt")));
    // when this window goes away without a clean close (a crash) and a new one opens
    openWindow();
    // then it lists the file
    ASSERT_FALSE(ui()->recentFiles().isEmpty());
    EXPECT_EQ(ui()->recentFiles().front(), QFileInfo(file("kept.txt")).absoluteFilePath());
    ASSERT_TRUE(recentMenu());
    EXPECT_EQ(recentMenu()->actions().value(0)->text(), QStringLiteral("kept.txt"));
}

TEST_F(WindowFiles, AMissingRecentFileIsSaidSoAndRemoved) {
    write(file("gone.txt"), "a4\n");
    write(file("here.txt"), "b4\n");
    ASSERT_TRUE(ui()->openBookmarks(file("here.txt")));
    ASSERT_TRUE(ui()->openBookmarks(file("gone.txt")));
    ASSERT_TRUE(QFile::remove(file("gone.txt")));
    const int before = bookmarks()->count();
    // when the missing file is chosen from the menu
    ModalDriver driver({ModalDriver::press(QMessageBox::Ok)});
    recentMenu()->actions()[0]->trigger();
    ASSERT_TRUE(waitForDialogs(driver, 1));
    // then a message names it, it leaves the list (here and in a new window), nothing changes
    EXPECT_TRUE(driver.seen()[0].text.contains(QStringLiteral("gone.txt no longer exists")))
        << driver.seen()[0].text.toStdString();
    EXPECT_EQ(bookmarks()->count(), before);
    EXPECT_EQ(ui()->recentFiles(), QStringList{QFileInfo(file("here.txt")).absoluteFilePath()});
    ASSERT_EQ(recentMenu()->actions().size(), 1);
    openWindow();
    EXPECT_EQ(ui()->recentFiles(), QStringList{QFileInfo(file("here.txt")).absoluteFilePath()});
}

} // namespace
} // namespace hc
