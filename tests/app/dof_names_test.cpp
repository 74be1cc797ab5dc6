// What the desktop says a letter moves follows the hand's bend order (core/hand/skeleton.h
// jointNameOfDof): with the shipped TipToBase order 'e' bends the index DIP, not its MCP.
#include "gui_fixture.h"

#include "dofpanel.h"
#include "session.h"

#include <QTreeWidget>

namespace hc {
namespace {

TEST(DofNames, TheMotionOfABendIsTheJointOfTheOrder) {
    EXPECT_EQ(dofMotion(dofIndex('e'), BendOrder::TipToBase), QStringLiteral("index DIP flexion"));
    EXPECT_EQ(dofMotion(dofIndex('e'), BendOrder::BaseToTip), QStringLiteral("index MCP flexion"));
    EXPECT_EQ(dofMotion(dofIndex('q'), BendOrder::TipToBase), QStringLiteral("pinky DIP flexion"));
    EXPECT_EQ(dofMotion(dofIndex('a'), BendOrder::TipToBase), QStringLiteral("thumb CMC flexion"));
    // Order-free motions keep their table names.
    EXPECT_EQ(dofMotion(dofIndex('h'), BendOrder::TipToBase), QStringLiteral("index MCP sideways"));
    EXPECT_EQ(dofMotion(kWristRollDof, BendOrder::TipToBase), QStringLiteral("wrist roll"));
}

TEST(DofNames, ThePanelRowOfALetterNamesItsJointAndItsPlace) {
    test::guiApp(); // widgets need the application first
    Session session;
    DofPanel panel(&session, BendOrder::TipToBase);
    // The index group is the second; 'e' its first row.
    QTreeWidgetItem* e = panel.tree()->topLevelItem(1)->child(0);
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(e->text(0), QStringLiteral("e / E"));
    EXPECT_EQ(e->text(1), QStringLiteral("index DIP flexion"));
    EXPECT_TRUE(e->toolTip(1).contains(QStringLiteral("index bend 1")))
        << e->toolTip(1).toStdString();
    EXPECT_FALSE(e->toolTip(1).contains(QStringLiteral("MCP")));
}

} // namespace
} // namespace hc
