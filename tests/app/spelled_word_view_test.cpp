// The workbench's view of a spelled word: every letter, fingers included, stays inside the
// picture the app frames at start (the neutral hand and the first 100 mm of its forearm), on a
// 1366x768 laptop screen. With HANDCODE_SCREENSHOT_DIR set it also writes
// spelling-hello.png, HELLO being spelled with its H on the hand:
//   HANDCODE_SCREENSHOT_DIR=docs/screenshots xvfb-run -a -s "-screen 0 1366x768x24"
//       build/tests/app_tests --gtest_filter='SpelledWordView.*'
#include "gui_fixture.h"
#include "window_shot.h"

#include "handview.h"
#include "mainwindow.h"
#include "session.h"

#include "asl_builtin.h"
#include "fingerspelling.h"
#include "kinematics.h"

#include <QDir>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

#include <glm/gtc/matrix_transform.hpp>

#include <string>

namespace hc {
namespace {

// Where `p` lands in the view's picture: x and y in -1..1 inside it.
glm::vec2 onScreen(const OrbitCamera& c, float aspect, glm::vec3 p) {
    const glm::mat4 view = glm::lookAt(c.eye(), c.target, c.up());
    const glm::mat4 projection = glm::perspective(glm::radians(c.fieldOfView), aspect, 1.0f, 1e4f);
    const glm::vec4 clip = projection * view * glm::vec4(p, 1);
    return glm::vec2(clip) / clip.w;
}

TEST(SpelledWordView, EveryLetterStaysInsideTheWorkbenchView) {
    HC_REQUIRE_RENDERING();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    QSettings().remove(QStringLiteral("window")); // the default layout, not a saved one
    MainWindow w;
    ASSERT_TRUE(w.openLibrary(dir.filePath("library.sqlite").toStdString()).ok());
    test::showOnALaptopScreen(w);
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    test::settle(1500); // the hand built, the camera framing it
    const QWidget* container = w.viewContainer();
    const float aspect = float(container->width()) / float(std::max(1, container->height()));
    const OrbitCamera camera = w.view()->camera();
    const HandModel model = HandModel::standard();
    for (const char c : std::string("ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789")) {
        const std::optional<std::string> name = letterName(c);
        ASSERT_TRUE(name);
        const std::optional<LetterShape> shape = builtinLetterProvider()(*name);
        ASSERT_TRUE(shape) << c;
        for (const Keyframe& k : shape->motion.keys()) {
            const JointTransforms t = forwardKinematics(model, k.pose);
            for (Digit d : kDigits)
                for (JointId j : {digitJoints(d).mid, digitJoints(d).tip}) {
                    // The joint and the skin round it (a fingertip's pad is ~8 mm).
                    const glm::vec2 s = onScreen(camera, aspect, jointPosition(t, j));
                    EXPECT_LT(std::abs(s.x), 0.95f) << c << " " << jointName(j);
                    EXPECT_LT(std::abs(s.y), 0.95f) << c << " " << jointName(j);
                }
        }
    }

    if (qEnvironmentVariable("HANDCODE_SCREENSHOT_DIR").isEmpty())
        return;
    ASSERT_TRUE(w.spell(QStringLiteral("HELLO")));
    w.session()->pause();
    const Spelling& spelling = *w.session()->spelling();
    double at = 0;
    while (at < w.session()->duration() && spelling.letterAt(at) < 0)
        at += 0.02;
    w.session()->seek(at + 0.12);
    test::settle(400);
    EXPECT_TRUE(test::windowShot(w).save(
        QDir(qEnvironmentVariable("HANDCODE_SCREENSHOT_DIR")).filePath("spelling-hello.png")));
}

} // namespace
} // namespace hc
