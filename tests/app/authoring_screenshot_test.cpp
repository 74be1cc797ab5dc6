// Writes authoring.png into HANDCODE_SCREENSHOT_DIR when it names a folder: the main
// window with a pose being authored from the keyboard, the hand-configuration dock and the DOF
// panel (the screen is grabbed, so the 3D view is in the picture):
//   HANDCODE_SCREENSHOT_DIR=docs/screenshots xvfb-run -a -s "-screen 0 1400x1024x24"
//       build/tests/app_tests --gtest_filter='*Screenshot*'   (one command line)
// Without the variable it only checks that the keys reached the pose and the panel is shown.
#include "gui_fixture.h"
#include "modal_driver.h"

#include "authoringui.h"
#include "dofpanel.h"
#include "handview.h"
#include "mainwindow.h"

#include <QDir>
#include <QElapsedTimer>
#include <QScreen>
#include <QTemporaryDir>
#include <QTest>

namespace hc {
namespace {

TEST(AuthoringScreenshot, PoseBeingAuthoredWithTheDofPanel) {
    HC_REQUIRE_RENDERING();
    QTemporaryDir dir;
    MainWindow w;
    ASSERT_TRUE(w.openLibrary(dir.filePath(QStringLiteral("lib.sqlite")).toStdString()));
    w.authoringUi()->setPromptOnClose(false);
    w.resize(1270, 940);
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    // an instructor curling the index and middle fingers, one key at a time
    QTest::keyClicks(w.viewContainer(), QStringLiteral("eeeffffffffggiijjjjjjjjkk"));
    EXPECT_EQ(w.view()->pose(), test::poseOf("e3f8g2i2j8k2"));
    EXPECT_TRUE(w.dofPanel()->isVisible());
    ASSERT_NO_FATAL_FAILURE(test::saveScreenshot(w, QStringLiteral("authoring.png")));
}

} // namespace
} // namespace hc
