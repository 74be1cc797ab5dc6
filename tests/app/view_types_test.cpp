#include "orbitcamera.h"
#include "viewtypes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hc {
namespace {

TEST(SkinTone, NamesRoundTripCaseInsensitively) {
    for (SkinTone t : kSkinTones) {
        EXPECT_EQ(skinToneFromName(skinToneName(t)), t);
        std::string upper(skinToneName(t));
        for (char& c : upper)
            c = char(std::toupper(static_cast<unsigned char>(c)));
        EXPECT_EQ(skinToneFromName(upper), t);
    }
    EXPECT_FALSE(skinToneFromName("green").has_value());
    EXPECT_FALSE(skinToneFromName("").has_value());
}

TEST(SkinTone, TonesGetDarkerInOrder) {
    double previous = 1e9;
    for (SkinTone t : kSkinTones) {
        const double lightness = skinToneColor(t).lightnessF();
        EXPECT_LT(lightness, previous) << skinToneName(t);
        previous = lightness;
    }
}

TEST(ViewPreset, NamesRoundTrip) {
    for (ViewPreset v : {ViewPreset::Front, ViewPreset::Back, ViewPreset::Side, ViewPreset::Top})
        EXPECT_EQ(viewPresetFromName(viewPresetName(v)), v);
    EXPECT_EQ(viewPresetFromName("TOP"), ViewPreset::Top);
    EXPECT_FALSE(viewPresetFromName("below").has_value());
}

void expectNear(glm::vec3 a, glm::vec3 b) {
    EXPECT_NEAR(a.x, b.x, 1e-3f);
    EXPECT_NEAR(a.y, b.y, 1e-3f);
    EXPECT_NEAR(a.z, b.z, 1e-3f);
}

TEST(OrbitCamera, PresetsLookFromTheSpecifiedSides) {
    const glm::vec3 t(0, 80, 0);
    expectNear(OrbitCamera::preset(ViewPreset::Front, Handedness::Right, t, 100).eye(),
               t + glm::vec3(0, 0, 100));
    expectNear(OrbitCamera::preset(ViewPreset::Back, Handedness::Right, t, 100).eye(),
               t + glm::vec3(0, 0, -100));
    expectNear(OrbitCamera::preset(ViewPreset::Side, Handedness::Right, t, 100).eye(),
               t + glm::vec3(100, 0, 0));
    const OrbitCamera top = OrbitCamera::preset(ViewPreset::Top, Handedness::Right, t, 100);
    expectNear(top.eye(), t + glm::vec3(0, 100, 0));
    // From above, the viewer's side of the hand (+z) is at the bottom of the picture.
    expectNear(top.up(), glm::vec3(0, 0, -1));
}

TEST(OrbitCamera, LeftHandGetsTheMirroredSideView) {
    const OrbitCamera c = OrbitCamera::preset(ViewPreset::Side, Handedness::Left, {}, 100);
    expectNear(c.eye(), glm::vec3(-100, 0, 0));
}

TEST(OrbitCamera, UpStaysPerpendicularToTheViewEverywhere) {
    OrbitCamera c;
    for (float el = -90; el <= 90; el += 15)
        for (float az = -180; az <= 180; az += 30) {
            c.azimuth = az;
            c.elevation = el;
            EXPECT_NEAR(glm::dot(c.up(), c.forward()), 0.0f, 1e-4f);
            EXPECT_NEAR(glm::length(c.up()), 1.0f, 1e-4f);
        }
}

TEST(OrbitCamera, OrbitClampsElevationAndZoomClampsDistance) {
    OrbitCamera c;
    c.orbit(10, 500);
    EXPECT_FLOAT_EQ(c.elevation, 90);
    c.orbit(0, -1000);
    EXPECT_FLOAT_EQ(c.elevation, -90);
    c.zoom(1e-6f);
    EXPECT_GT(c.distance, 0);
    c.zoom(-3); // ignored
    c.zoom(std::nanf(""));
    EXPECT_TRUE(std::isfinite(c.distance));
}

TEST(OrbitCamera, PanMovesTargetAndEyeTogether) {
    OrbitCamera c = OrbitCamera::preset(ViewPreset::Front, Handedness::Right, {}, 300);
    const glm::vec3 offset = c.eye() - c.target;
    c.pan(10, 5);
    expectNear(c.target, glm::vec3(10, 5, 0));
    expectNear(c.eye() - c.target, offset);
}

TEST(OrbitCamera, FitDistanceGrowsWithRadiusAndNarrowImages) {
    OrbitCamera c;
    EXPECT_GT(c.fitDistance(200, 1), c.fitDistance(100, 1));
    EXPECT_GT(c.fitDistance(100, 0.5f), c.fitDistance(100, 1));
    EXPECT_FLOAT_EQ(c.fitDistance(100, 2), c.fitDistance(100, 1));
}

} // namespace
} // namespace hc
