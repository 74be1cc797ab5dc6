#include "gui_fixture.h"

#include "contactsheet.h"

namespace hc {
namespace {

std::vector<SheetEntry> entries(int n) {
    std::vector<SheetEntry> out;
    for (int i = 0; i < n; ++i)
        out.push_back({QStringLiteral("Shape %1").arg(i), QStringLiteral("a%1").arg(i + 2), {}});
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

} // namespace
} // namespace hc
