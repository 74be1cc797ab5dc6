// Writes bookmarks-timeline.png into HANDCODE_SCREENSHOT_DIR when it names a folder
// (command: tests/app/authoring_screenshot_test.cpp):
// the main window with bookmarks and a timeline of keys (the screen is grabbed, so the 3D view
// is in the picture). Without the variable it only checks that the docks are shown.
#include "gui_fixture.h"
#include "modal_driver.h"

#include "authoringui.h"
#include "bookmarksdock.h"
#include "mainwindow.h"
#include "timelinedock.h"
#include "timelinewidget.h"

#include <QDir>
#include <QElapsedTimer>
#include <QScreen>
#include <QTemporaryDir>

namespace hc {
namespace {

TEST(BookmarksScreenshot, MainWindowShowsBookmarksAndTimelineOfKeys) {
    HC_REQUIRE_RENDERING();
    QTemporaryDir dir;
    MainWindow w;
    ASSERT_TRUE(w.openLibrary(dir.filePath(QStringLiteral("lib.sqlite")).toStdString()));
    AuthoringUi* ui = w.authoringUi();
    ui->setPromptOnClose(false);
    Bookmarks* b = ui->authoring()->bookmarks();
    b->insert(-1, {QStringLiteral("a4b3c3DhLm4n9o6pq5r9s6T"), true});
    b->insert(-1, {QStringLiteral("Ah2PT3"), false});
    b->insert(-1, {QStringLiteral("0B0"), false});
    b->insert(-1, {QStringLiteral("u2"), true});
    const char* keys[] = {"Ah2PT3", "a4b3c3DhLm4n9o6pq5r9s6T", "a4b3c3DhLm4n9o6pq5r9s6Tu2", "0B0"};
    double frame = 0;
    for (const char* k : keys) {
        ASSERT_TRUE(ui->authoring()->setKey(frame, *parseCode(k)));
        frame += 15;
    }
    ui->authoring()->setCurrentFrame(22);
    ui->timelineDock()->timeline()->selectKey(1);
    w.resize(1240, 900);
    w.show();
    EXPECT_TRUE(ui->bookmarksDock()->isVisible());
    EXPECT_TRUE(ui->timelineDock()->isVisible());
    ASSERT_NO_FATAL_FAILURE(test::saveScreenshot(w, QStringLiteral("bookmarks-timeline.png")));
}

} // namespace
} // namespace hc
