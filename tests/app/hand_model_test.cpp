// View -> Hand model: a rigged glTF hand drawn in place of the default hand, a refused file
// leaving the default hand, and back; our own hand exported as .glb (core/interop) and loaded
// back. With HANDCODE_SCREENSHOT_DIR set, also writes hand_model_exported.png (that hand) and,
// with the WebXR hand in the tests' cache (tests/rig fetches it), hand_model_webxr.png: the
// window at 1366x768 signing V:
//   HANDCODE_SCREENSHOT_DIR=docs/screenshots xvfb-run -a -s "-screen 0 1366x768x24"
//       build/tests/app_tests --gtest_filter='HandModel*'   (one command line)
#include "gui_fixture.h"
#include "modal_driver.h"
#include "window_shot.h"

#include "../rig/webxr_cache.h"
#include "authoringui.h"
#include "export.h"
#include "handmodelmenu.h"
#include "handview.h"
#include "mainwindow.h"
#include "motion.h"

#include <QFile>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

#include <filesystem>

namespace hc {
namespace {

const QString kCorpus = QStringLiteral(HANDCODE_SOURCE_DIR "/tests/fuzz/corpus/rig_loader/");

QAction* viewAction(MainWindow& w, const QString& text) {
    for (QAction* menu : w.menuBar()->actions())
        if (menu->text() == QStringLiteral("&View") && menu->menu())
            for (QAction* a : menu->menu()->actions())
                if (a->text() == text)
                    return a;
    return nullptr;
}

TEST(HandModel, TheViewMenuOffersAHandModelAndTheDefaultHand) {
    HC_REQUIRE_RENDERING();
    MainWindow w;
    w.authoringUi()->setPromptOnClose(false);
    ASSERT_NE(viewAction(w, QStringLiteral("Hand &model…")), nullptr);
    QAction* standard = viewAction(w, QStringLiteral("&Default hand"));
    ASSERT_NE(standard, nullptr);
    EXPECT_FALSE(standard->isEnabled()); // the default hand is the one drawn
}

TEST(HandModel, ARigIsDrawnAndARefusedFileKeepsTheHand) {
    HC_REQUIRE_RENDERING();
    HandView view;
    view.window()->resize(320, 320);
    view.window()->show();
    ASSERT_TRUE(view.waitUntilExposed());
    view.setPose(test::poseOf("0V0"));
    const QImage standard = view.grabFrame();
    ASSERT_FALSE(isUniformImage(standard));

    Status refused = loadHandModel(view, kCorpus + QStringLiteral("error_truncated.glb"));
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.error().message.find("truncated"), std::string::npos);
    EXPECT_FALSE(view.hasRiggedHand());

    ASSERT_TRUE(loadHandModel(view, kCorpus + QStringLiteral("mixamo_right.glb")).ok());
    EXPECT_TRUE(view.hasRiggedHand());
    const QImage rigged = view.grabFrame();
    EXPECT_FALSE(isUniformImage(rigged));
    EXPECT_NE(rigged, standard); // the rig's boxes, not our skin
    view.setRiggedHand(nullptr);
    EXPECT_FALSE(view.hasRiggedHand());
}

TEST(HandModel, OurExportedHandLoadsBack) {
    HC_REQUIRE_RENDERING();
    interop::ExportInput in;
    auto neutral = parseMotion("");
    ASSERT_TRUE(neutral.ok());
    in.clips.push_back(interop::Clip{"neutral", *neutral, paperProfile()});
    auto glb = interop::glbBytes(in);
    ASSERT_TRUE(glb.ok()) << glb.error().describe();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("handcode-hand.glb"));
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(glb->data(), qint64(glb->size()));
    file.close();
    QSettings().remove(QStringLiteral("window"));
    MainWindow w;
    ASSERT_TRUE(w.openLibrary(dir.filePath(QStringLiteral("lib.sqlite")).toStdString()));
    w.authoringUi()->setPromptOnClose(false);
    test::showOnALaptopScreen(w);
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    ASSERT_TRUE(loadHandModel(*w.view(), path).ok());
    EXPECT_TRUE(w.view()->hasRiggedHand());
    QTest::keyClicks(w.viewContainer(),
                     QStringLiteral("aaaaaabccccdddhhLLmmmmmmmnnnnnnnnnnooooooooo"
                                    "qqqqqqqrrrrrrrrrrsssssssss"));
    EXPECT_EQ(w.view()->pose(), test::poseOf("0V0"));
    EXPECT_FALSE(isUniformImage(w.view()->grabFrame()));
    ASSERT_NO_FATAL_FAILURE(test::saveScreenshot(w, QStringLiteral("hand_model_exported.png")));
}

TEST(HandModel, ScreenshotOfTheWebXrHand) {
    HC_REQUIRE_RENDERING();
    const std::filesystem::path cache = rig::test::webxrHandFile(false);
    if (qEnvironmentVariable("HANDCODE_SCREENSHOT_DIR").isEmpty() ||
        !std::filesystem::exists(cache))
        GTEST_SKIP() << "only writes a screenshot (HANDCODE_SCREENSHOT_DIR, the WebXR hand cached)";
    QTemporaryDir dir;
    QSettings().remove(QStringLiteral("window"));
    MainWindow w;
    ASSERT_TRUE(w.openLibrary(dir.filePath(QStringLiteral("lib.sqlite")).toStdString()));
    w.authoringUi()->setPromptOnClose(false);
    test::showOnALaptopScreen(w);
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    ASSERT_TRUE(loadHandModel(*w.view(), QString::fromStdString(cache.string())).ok());
    QTest::keyClicks(w.viewContainer(),
                     QStringLiteral("aaaaaabccccdddhhLLmmmmmmmnnnnnnnnnnooooooooo"
                                    "qqqqqqqrrrrrrrrrrsssssssss"));
    EXPECT_EQ(w.view()->pose(), test::poseOf("0V0"));
    ASSERT_NO_FATAL_FAILURE(test::saveScreenshot(w, QStringLiteral("hand_model_webxr.png")));
}

} // namespace
} // namespace hc
