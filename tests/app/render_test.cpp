// Golden-image and consistency tests of the offscreen renderer. They need OpenGL (run under
// xvfb-run) and skip otherwise. HANDCODE_UPDATE_GOLDEN=1 rewrites the golden files instead
// of comparing (look at them before committing: docs/rendering.md, "Tests and golden images").
#include "gui_fixture.h"

#include "code.h"
#include "handview.h"
#include "offscreenrender.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QPointer>
#include <QWindow>

#include <malloc.h>

#include <memory>

namespace hc {
namespace {

constexpr const char* kVictory = "a4b3c3DhLm4n9o6pq5r9s6T";
constexpr const char* kFist = "a2b4c3D2e7f9g8i7j9k8m7n9o8q7r9s8";
const QSize kSize(256, 256);

PoseVector pose(const char* code) {
    auto v = parseCode(code);
    EXPECT_TRUE(v.ok()) << code;
    return v.ok() ? *v : PoseVector{};
}

// One renderer per test process: the window and shaders are set up once.
PoseRenderer& renderer() {
    static PoseRenderer* r = [] {
        auto* p = new PoseRenderer(kSize);
        test::atTearDown([p] { delete p; });
        return p;
    }();
    return *r;
}

QImage render(const char* code, ViewPreset view, bool joints = false, Background background = {}) {
    Appearance a;
    a.view = view;
    a.joints = joints;
    a.background = background;
    auto image = renderer().render(pose(code), a);
    EXPECT_TRUE(image.ok()) << (image.ok() ? "" : image.error().describe());
    return image.ok() ? *image : QImage();
}

void expectMatchesGolden(const QImage& image, const QString& name) {
    const QString path = QStringLiteral(HANDCODE_TEST_DATA "/golden/") + name + ".png";
    if (qEnvironmentVariableIntValue("HANDCODE_UPDATE_GOLDEN") == 1) {
        QDir().mkpath(QFileInfo(path).path());
        ASSERT_TRUE(image.save(path, "PNG")) << path.toStdString();
        return;
    }
    const QImage golden(path);
    ASSERT_FALSE(golden.isNull()) << "missing golden image " << path.toStdString();
    ASSERT_EQ(golden.size(), image.size());
    const test::ImageDifference d = test::compareImages(image, golden);
    // Loose enough for another CPU's software rasteriser, tight enough to catch a wrong
    // pose, view, framing or material.
    EXPECT_LT(d.meanAbsolute, 2.5) << name.toStdString();
    EXPECT_LT(d.fractionLarge, 0.01) << name.toStdString();
    if (d.meanAbsolute >= 2.5 || d.fractionLarge >= 0.01)
        image.save(QDir::temp().filePath(name + "-actual.png"), "PNG");
}

TEST(RenderGolden, NeutralHandFromTheFront) {
    HC_REQUIRE_RENDERING();
    expectMatchesGolden(render("", ViewPreset::Front), "neutral-front");
}

TEST(RenderGolden, VictorySignFromTheSide) {
    HC_REQUIRE_RENDERING();
    expectMatchesGolden(render(kVictory, ViewPreset::Side), "victory-side");
}

TEST(RenderGolden, FistFromTheTop) {
    HC_REQUIRE_RENDERING();
    expectMatchesGolden(render(kFist, ViewPreset::Top), "fist-top");
}

TEST(RenderGolden, JointsOverlayOfTheVictorySign) {
    HC_REQUIRE_RENDERING();
    expectMatchesGolden(render(kVictory, ViewPreset::Front, true), "victory-front-joints");
}

TEST(Render, DifferentCodesGiveDifferentPictures) {
    HC_REQUIRE_RENDERING();
    const QImage a = render("", ViewPreset::Front);
    const QImage b = render(kVictory, ViewPreset::Front);
    EXPECT_GT(test::compareImages(a, b).fractionLarge, 0.02);
}

TEST(Render, SameCodeTwiceGivesTheSamePicture) {
    HC_REQUIRE_RENDERING();
    const QImage a = render(kVictory, ViewPreset::Front);
    (void)render(kFist, ViewPreset::Top); // something else in between
    const QImage b = render(kVictory, ViewPreset::Front);
    const test::ImageDifference d = test::compareImages(a, b);
    EXPECT_LT(d.meanAbsolute, 0.05);
    EXPECT_EQ(d.fractionLarge, 0.0);
}

// The capture takes one warm-up frame, then each picture is the next frame drawn: a change
// must already be in that frame (the third picture would otherwise still show the second).
TEST(Render, EachPictureAfterTheFirstIsOneFrameAndShowsTheChange) {
    HC_REQUIRE_RENDERING();
    PoseRenderer fresh(QSize(96, 96));
    Appearance a;
    auto first = fresh.render(pose(kVictory), a);
    ASSERT_TRUE(first.ok()) << first.error().describe();
    EXPECT_EQ(fresh.framesCaptured(), 2);
    auto other = fresh.render(pose(kFist), a);
    ASSERT_TRUE(other.ok()) << other.error().describe();
    EXPECT_EQ(fresh.framesCaptured(), 3);
    auto again = fresh.render(pose(kVictory), a);
    ASSERT_TRUE(again.ok()) << again.error().describe();
    EXPECT_EQ(fresh.framesCaptured(), 4);
    EXPECT_GT(test::compareImages(*first, *other).fractionLarge, 0.02);
    EXPECT_EQ(*again, *first);
}

TEST(Render, TransparentBackgroundLeavesOnlyTheHandOpaque) {
    HC_REQUIRE_RENDERING();
    const QImage image = render("", ViewPreset::Front, false, {Background::Kind::Transparent, {}});
    ASSERT_FALSE(image.isNull());
    EXPECT_EQ(qAlpha(image.pixel(2, 2)), 0);
    EXPECT_EQ(qAlpha(image.pixel(image.width() - 3, 2)), 0);
    // The palm is at the centre of the neutral hand.
    EXPECT_EQ(qAlpha(image.pixel(image.width() / 2, image.height() / 2)), 255);
}

TEST(Render, SolidBackgroundFillsTheCorners) {
    HC_REQUIRE_RENDERING();
    const QImage image = render("", ViewPreset::Front, false, {Background::Kind::Solid, Qt::white});
    ASSERT_FALSE(image.isNull());
    EXPECT_EQ(image.pixel(1, 1) & 0xffffff, 0xffffffu);
}

TEST(Render, RenderPoseToImageHasTheRequestedSize) {
    HC_REQUIRE_RENDERING();
    RenderOptions options;
    options.size = QSize(160, 120);
    auto image = renderPoseToImage(pose(kVictory), options);
    ASSERT_TRUE(image.ok()) << image.error().describe();
    EXPECT_EQ(image->size(), QSize(160, 120));
}

// A view never deletes its Qt 3D window (Qt 3D 6.4 cannot be shut down safely,
// app/view/handview.h): it parks it, and the next view draws with it. Freed memory is
// filled (glibc's M_PERTURB), so a use of it would crash or show in the pictures.
TEST(RenderTeardown, AViewThatGoesParksItsWindowAndTheNextDrawsWithIt) {
    HC_REQUIRE_RENDERING();
    mallopt(M_PERTURB, 165);
    const int parkedBefore = parkedWindowCount();
    QImage first[2];
    for (int i = 0; i < 6; ++i) {
        auto view = std::make_unique<HandView>();
        QPointer<QWindow> window = view->window();
        window->resize(96, 96);
        window->show();
        ASSERT_FALSE(view->grabFrame().isNull());
        view->setPose(pose(i % 2 ? kVictory : kFist));
        const QImage image = view->grabFrame();
        ASSERT_FALSE(image.isNull());
        ASSERT_FALSE(isUniformImage(image)) << "view " << i;
        if (first[i % 2].isNull()) {
            first[i % 2] = image;
        } else {
            // the same picture as the first view drew with that pose
            const auto d = test::compareImages(image, first[i % 2]);
            EXPECT_LT(d.meanAbsolute, 0.5) << "view " << i;
        }
        view->setPose(pose(i % 2 ? kFist : kVictory));
        if (i % 3 == 1)
            QCoreApplication::processEvents(); // the change reaches the engine first
        view.reset();                          // with a change pending
        ASSERT_FALSE(window.isNull()) << "the window was deleted";
        EXPECT_FALSE(window->isVisible());
        EXPECT_EQ(parkedWindowCount(), std::max(parkedBefore, 1)) << "view " << i;
    }
    EXPECT_GT(test::compareImages(first[0], first[1]).meanAbsolute, 1.0);
    mallopt(M_PERTURB, 0);
}

// Qt 3D 6.4 builds each leaf's render view in a job of its own, and two leaves below one
// capture node can both take the one request, which corrupts the heap (docs/rendering.md,
// "The capture race"). So the view's capture node has one leaf below it, the last; the golden
// images check that a picture still shows what the leaves before it drew.
TEST(Render, TheCaptureNodeHasOneLeafBelowIt) {
    HC_REQUIRE_RENDERING();
    HandView view;
    EXPECT_EQ(view.leavesBelowCapture(), 1);
}

TEST(Render, RejectsAbsurdSizes) {
    RenderOptions options;
    options.size = QSize(0, 100);
    EXPECT_FALSE(renderPoseToImage(PoseVector{}, options).ok());
}

} // namespace
} // namespace hc
