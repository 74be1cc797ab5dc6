// The live view's skin in motion and at rest: an animation's frames skip the untangling (the
// costly part of the skinning), the still hand gets it (docs/skinning.md, "The stages").

#include "gui_fixture.h"

#include "code.h"
#include "handview.h"

#include <QWindow>

#include <memory>

namespace hc {
namespace {

// A D whose thumb's metacarpal is pressed flat across the palm (not the shipped D): the blend
// turns the thumb's web inside out.
constexpr const char* kLetterD = "a5BcD4i4j7k5m8n8o2p2q4r7s5";

TEST(HandViewMotion, FramesInMotionSkipTheUntanglingAndHeldOrStillHandsGetIt) {
    HC_REQUIRE_RENDERING();
    auto view = std::make_unique<HandView>();
    view->window()->resize(96, 96);
    view->window()->show();
    ASSERT_FALSE(view->grabFrame().isNull()); // the mesh is ready
    const auto d = parseCode(kLetterD);
    ASSERT_TRUE(d.ok());
    view->setPose(d.value());
    EXPECT_GT(view->untangledVertices(), 0u);

    view->setMoving(true);
    EXPECT_TRUE(view->isMoving());
    JointAngles moved = view->jointAngles();
    moved[0] += 1; // a frame of the animation
    view->setJointAngles(moved);
    EXPECT_EQ(view->untangledVertices(), 0u);
    view->setJointAngles(moved); // the animation holds the shape
    EXPECT_GT(view->untangledVertices(), 0u);
    view->setJointAngles(moved); // still held: not skinned again
    EXPECT_GT(view->untangledVertices(), 0u);
    moved[0] += 1; // moving on
    view->setJointAngles(moved);
    EXPECT_EQ(view->untangledVertices(), 0u);

    view->setMoving(false); // drawn again, untangled
    EXPECT_GT(view->untangledVertices(), 0u);
    EXPECT_FALSE(view->grabFrame().isNull());
}

} // namespace
} // namespace hc
