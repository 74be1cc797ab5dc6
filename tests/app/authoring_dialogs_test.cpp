// The authoring dialogs and menus: every dock action is in the Pose menu with a shortcut,
// the keyboard reference draws the hand with its letters, the proportions dialog round-trips
// its values and clamps what the settings file holds.
#include "gui_fixture.h"

#include "handconfigdock.h"
#include "keyboardreference.h"
#include "mainwindow.h"
#include "proportionsdialog.h"

#include <QAction>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>

namespace hc {
namespace {

TEST(AuthoringMenus, EveryDockActionIsInThePoseMenuWithAShortcut) {
    HC_REQUIRE_RENDERING();
    MainWindow w;
    QMenu* pose = nullptr;
    for (QAction* a : w.menuBar()->actions())
        if (a->menu() && a->text() == QStringLiteral("&Pose"))
            pose = a->menu();
    ASSERT_TRUE(pose);
    const QList<QAction*> inMenu = pose->actions();
    for (QAction* a : w.configDock()->poseActions()) {
        if (!a)
            continue;
        EXPECT_TRUE(inMenu.contains(a)) << a->text().toStdString();
        EXPECT_FALSE(a->shortcut().isEmpty()) << a->text().toStdString();
    }
}

TEST(KeyboardReferenceDialog, DrawsTheHandWithItsLetters) {
    HC_REQUIRE_RENDERING();
    KeyboardReference reference(BendOrder::TipToBase);
    EXPECT_TRUE(reference.hasPicture());
}

TEST(ProportionsDialogTest, RoundTripsItsValues) {
    test::guiApp();
    HandProportions p;
    p.overall = 0.9;
    p.digit[2] = 1.15;
    ProportionsDialog dialog(p);
    EXPECT_EQ(dialog.proportions(), p);
}

TEST(HandProportionsTest, SettingsOutsideTheRangeAreClamped) {
    test::guiApp();
    {
        QSettings settings;
        settings.setValue(QStringLiteral("hand/overall"), 40.0);
        settings.setValue(QStringLiteral("hand/index"), QStringLiteral("not a number"));
    }
    const HandProportions p = HandProportions::load();
    EXPECT_DOUBLE_EQ(p.overall, HandProportions::kMax);
    EXPECT_DOUBLE_EQ(p.digit[1], HandProportions::kMin); // "not a number" reads as 0
    HandProportions{}.save();
    EXPECT_TRUE(HandProportions::load().isStandard());
}

TEST(HandProportionsTest, ScalesThePhalangesOfOneDigit) {
    HandProportions p;
    p.digit[std::size_t(Digit::Ring)] = 1.2;
    const HandModel m = p.toModel();
    const HandModel standard = HandModel::standard();
    const DigitJoints ring = digitJoints(Digit::Ring);
    EXPECT_NEAR(m.boneLength(idx(ring.mid)), standard.boneLength(idx(ring.mid)) * 1.2, 1e-4);
    EXPECT_NEAR(m.boneLength(idx(ring.base)), standard.boneLength(idx(ring.base)), 1e-4);
    const DigitJoints index = digitJoints(Digit::Index);
    EXPECT_NEAR(m.boneLength(idx(index.mid)), standard.boneLength(idx(index.mid)), 1e-4);
}

} // namespace
} // namespace hc
