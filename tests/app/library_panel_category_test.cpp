// The library panel's category filter over a search with many matches in other categories:
// the filter narrows the query itself, so no match of the wanted category is cut off by the
// search limit (needs no OpenGL).
#include "gui_fixture.h"

#include "librarypanel.h"

#include <QLineEdit>
#include <QTemporaryDir>

#include <memory>

namespace hc {
namespace {

TEST(DesktopLibraryPanelCategory, SearchFindsTheWantedCategoryBehindMoreThanAHundredOthers) {
    test::guiApp();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    db::OpenOptions empty;
    empty.seed = false;
    auto opened =
        db::Library::open(dir.filePath(QStringLiteral("lib.sqlite")).toStdString(), empty);
    ASSERT_TRUE(opened) << opened.error().describe();
    std::unique_ptr<db::Library> library = std::move(opened).value();

    // given: 150 gestures named "Drill 000".."Drill 149", which sort before the three
    // numbers "Drill Zed 1".."Drill Zed 3" that match the same search
    for (int i = 0; i < 150; ++i) {
        db::Entry e;
        e.name = QStringLiteral("Drill %1").arg(i, 3, 10, QLatin1Char('0')).toStdString();
        e.category = db::Category::Gesture;
        e.code = "a" + std::to_string(i % 9 + 1);
        ASSERT_TRUE(library->save(e)) << e.name;
    }
    for (int i = 1; i <= 3; ++i) {
        db::Entry e;
        e.name = "Drill Zed " + std::to_string(i);
        e.category = db::Category::Number;
        e.code = "b" + std::to_string(i);
        ASSERT_TRUE(library->save(e)) << e.name;
    }
    LibraryPanel panel;
    panel.setLibrary(library.get());

    // when: the numbers are searched for
    panel.setCategoryFilter(db::Category::Number);
    panel.searchField()->setText(QStringLiteral("drill"));

    // then: all three are listed, and nothing else
    EXPECT_EQ(panel.listedNames().join(QStringLiteral(", ")).toStdString(),
              "Drill Zed 1, Drill Zed 2, Drill Zed 3");
    EXPECT_EQ(panel.statusText().toStdString(), "3 entries");
    panel.setLibrary(nullptr);
}

} // namespace
} // namespace hc
