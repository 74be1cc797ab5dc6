#include "gui_fixture.h"

#include "../core/seed_codes.h"
#include "contactsheet.h"
#include "motion.h"
#include "offscreenrender.h"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace hc {
namespace {

std::vector<SheetEntry> entries(int n) {
    std::vector<SheetEntry> out;
    for (int i = 0; i < n; ++i)
        out.push_back({QStringLiteral("Shape %1").arg(i),
                       QStringLiteral("a%1").arg(i + 2),
                       {},
                       std::nullopt,
                       std::nullopt,
                       std::nullopt});
    return out;
}

TEST(ContactSheet, GridGrowsByRowsOfTheGivenColumns) {
    test::guiApp(); // fonts
    SheetOptions o;
    o.columns = 3;
    o.cellSize = QSize(100, 80);
    const QImage one = composeSheet(entries(3), {}, o);
    const QImage two = composeSheet(entries(4), {}, o);
    EXPECT_EQ(one.width(), two.width());
    EXPECT_GT(two.height(), one.height() + 80);
    EXPECT_GT(one.width(), 3 * 100);
}

TEST(ContactSheet, PicturesAreDrawnOnAWhitePage) {
    test::guiApp();
    SheetOptions o;
    o.columns = 2;
    o.cellSize = QSize(64, 64);
    QImage red(64, 64, QImage::Format_RGB32);
    red.fill(Qt::red);
    const QImage page = composeSheet(entries(2), {red, red}, o);
    EXPECT_EQ(page.pixel(1, 1) & 0xffffff, 0xffffffu);
    int redPixels = 0;
    for (int y = 0; y < page.height(); ++y)
        for (int x = 0; x < page.width(); ++x)
            redPixels += (page.pixel(x, y) & 0xffffff) == 0xff0000u;
    EXPECT_GT(redPixels, 2 * 60 * 60);
}

TEST(ContactSheet, RejectsAnEmptyListAndBadSizes) {
    test::guiApp();
    SheetOptions o;
    EXPECT_FALSE(renderContactSheet({}, o).ok());
    o.cellSize = QSize(8, 8);
    EXPECT_FALSE(renderContactSheet(entries(1), o).ok());
}

// A sign that moves shows its start faintly behind its end, both taken with one camera.
TEST(ContactSheet, AMotionShowsItsStartFaintlyBehindItsEnd) {
    HC_REQUIRE_RENDERING();
    const PoseVector fist = test::poseOf("a2b4c3D2e7f9g8i7j9k8m7n9o8q7r9s8");
    const PoseVector victory = test::poseOf("a4b3c3DhLm4n9o6pq5r9s6T");
    const QSize cell(128, 128);

    // The two ends line up: one camera, so the forearm (which neither pose moves) ends at
    // the same row in both and is as wide there.
    Appearance appearance;
    PoseRenderer renderer(cell);
    auto motion = renderer.renderMotion(victory, fist, appearance);
    ASSERT_TRUE(motion) << motion.error().describe();
    ASSERT_EQ(motion->first.size(), cell);
    ASSERT_EQ(motion->last.size(), cell);
    const auto covered = [](const QImage& img, int x, int y) {
        return qAlpha(img.pixel(x, y)) > 200;
    };
    const auto lowestRow = [&](const QImage& img) {
        for (int y = img.height() - 1; y >= 0; --y)
            for (int x = 0; x < img.width(); ++x)
                if (covered(img, x, y))
                    return y;
        return -1;
    };
    const auto widthAt = [&](const QImage& img, int y) {
        int n = 0;
        for (int x = 0; x < img.width(); ++x)
            n += covered(img, x, y);
        return n;
    };
    const int bottom = lowestRow(motion->first);
    ASSERT_GT(bottom, cell.height() / 2);
    EXPECT_LE(std::abs(lowestRow(motion->last) - bottom), 1);
    EXPECT_GT(widthAt(motion->first, bottom - 4), 10);
    EXPECT_LE(std::abs(widthAt(motion->first, bottom - 4) - widthAt(motion->last, bottom - 4)), 2);

    // On the sheet, where only the start has the hand, it shows at kStartOpacity over white.
    SheetOptions o;
    o.columns = 1;
    o.cellSize = cell;
    o.clearestViews = false;
    const SheetEntry moving{QStringLiteral("A fist from victory"),
                            QStringLiteral("fist"),
                            fist,
                            victory,
                            std::nullopt,
                            std::nullopt};
    auto page = renderContactSheet({moving}, o);
    ASSERT_TRUE(page) << page.error().describe();
    const int margin = std::max(16, cell.width() / 8); // where composeSheet puts the cell
    const int top = margin + 2 * std::max(18, cell.width() / 7);
    const QImage shown = page->copy(margin, top, cell.width(), cell.height());
    int onlyStart = 0, wrong = 0;
    for (int y = 1; y < cell.height() - 1; ++y)
        for (int x = 1; x < cell.width() - 1; ++x) {
            const QRgb f = motion->first.pixel(x, y);
            if (qAlpha(f) < 255 || qAlpha(motion->last.pixel(x, y)) > 0)
                continue;
            if (x > cell.width() * 3 / 4 && y < cell.height() / 4)
                continue; // the motion mark
            ++onlyStart;
            const QRgb s = shown.pixel(x, y);
            const auto expect = [](int c) { return 0.38 * c + 0.62 * 255; };
            if (std::abs(qRed(s) - expect(qRed(f))) > 8 ||
                std::abs(qGreen(s) - expect(qGreen(f))) > 8 ||
                std::abs(qBlue(s) - expect(qBlue(f))) > 8)
                ++wrong;
        }
    EXPECT_GT(onlyStart, 100) << "the start and the end cover the same pixels";
    EXPECT_LT(wrong, onlyStart / 50) << "of " << onlyStart;
    // and the mark is drawn in the top right corner
    int mark = 0;
    for (int y = 0; y < cell.height() / 4; ++y)
        for (int x = cell.width() * 3 / 4; x < cell.width(); ++x)
            mark += qBlue(shown.pixel(x, y)) > qRed(shown.pixel(x, y)) + 40;
    EXPECT_GT(mark, 10);
}

// The letters of the shipped alphabet, as the seed file has them (name, code); motion
// letters by their most distinctive key, as the sheet shows them.
std::vector<std::pair<std::string, PoseVector>> shippedLetters() {
    std::vector<std::pair<std::string, PoseVector>> out;
    for (const test::SeedEntry& e : test::readSeedEntries("fingerspelling.tsv")) {
        auto motion = parseMotion(e.code);
        EXPECT_TRUE(motion) << e.name;
        if (motion)
            out.emplace_back(e.name, motion->still());
    }
    return out;
}

// P and Q point at the viewer from the front and read from the side; every other letter is
// clearest (and stays, for a uniform sheet) in the front view.
TEST(ContactSheet, OnlyPAndQAreShownFromTheSide) {
    const auto letters = shippedLetters();
    ASSERT_EQ(letters.size(), 26u);
    for (const auto& [name, pose] : letters) {
        const bool side = name == "P" || name == "Q";
        EXPECT_EQ(clearestView(pose, ViewPreset::Front),
                  side ? ViewPreset::Side : ViewPreset::Front)
            << name;
        EXPECT_EQ(clearestView(pose, ViewPreset::Top), ViewPreset::Top) << name;
    }
}

// M, N and T put the thumb under three, two and one fingers: from the front the fingers hide
// it, so a sheet draws it through them. So do H, whose hand points sideways with the thumb
// behind the ring and little fingers, and J, whose last key turns the hand so the curled
// fingers come in front of the thumb. Every other letter shows its thumb from the front.
TEST(ContactSheet, TheThumbIsSeenThroughTheFingersOfMNAndT) {
    const auto letters = shippedLetters();
    ASSERT_EQ(letters.size(), 26u);
    for (const auto& [name, pose] : letters) {
        const bool hidden = name == "M" || name == "N" || name == "T" || name == "H" || name == "J";
        EXPECT_EQ(thumbHidden(pose, ViewPreset::Front), hidden) << name;
        EXPECT_FALSE(thumbHidden(pose, ViewPreset::Side)) << name;
    }
}

// Drawn through, the thumb shows where the fingers hide it, tinted toward the thumb's
// overlay colour (red): the picture of M changes there and only gets redder.
TEST(ContactSheet, AThumbSeenThroughShowsTintedOverTheFingers) {
    HC_REQUIRE_RENDERING();
    const auto letters = shippedLetters();
    const auto m =
        std::find_if(letters.begin(), letters.end(), [](const auto& l) { return l.first == "M"; });
    ASSERT_NE(m, letters.end());
    PoseRenderer renderer(QSize(128, 128));
    Appearance plain;
    plain.background = {Background::Kind::Solid, Qt::white};
    Appearance through = plain;
    through.thumbThrough = true;
    auto a = renderer.render(m->second, plain);
    auto b = renderer.render(m->second, through);
    ASSERT_TRUE(a && b);
    int changed = 0, redder = 0;
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x) {
            const QRgb p = a->pixel(x, y), q = b->pixel(x, y);
            const int d = std::abs(qRed(p) - qRed(q)) + std::abs(qGreen(p) - qGreen(q)) +
                          std::abs(qBlue(p) - qBlue(q));
            if (d < 24)
                continue;
            ++changed;
            redder += (qRed(q) - qGreen(q)) > (qRed(p) - qGreen(p));
        }
    EXPECT_GT(changed, 60) << "the thumb does not show through";
    EXPECT_GE(redder, changed * 9 / 10);
    // and off again, the picture is the plain one
    auto c = renderer.render(m->second, plain);
    ASSERT_TRUE(c);
    EXPECT_LT(test::compareImages(*a, *c).meanAbsolute, 0.2);
}

} // namespace
} // namespace hc
