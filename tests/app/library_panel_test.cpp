// The library panel over a temporary, freshly seeded library file (needs no OpenGL).
#include "gui_fixture.h"

#include "librarypanel.h"

#include <QComboBox>
#include <QLineEdit>
#include <QTemporaryDir>

#include <algorithm>
#include <memory>

namespace hc {
namespace {

class DesktopLibraryPanel : public ::testing::Test {
protected:
    void SetUp() override {
        test::guiApp();
        ASSERT_TRUE(m_dir.isValid());
        auto opened = db::Library::open(m_dir.filePath(QStringLiteral("lib.sqlite")).toStdString());
        ASSERT_TRUE(opened) << opened.error().describe();
        m_library = std::move(opened).value();
        m_panel = std::make_unique<LibraryPanel>();
        m_panel->setLibrary(m_library.get());
    }
    void TearDown() override { m_panel.reset(); }

    QTemporaryDir m_dir;
    std::unique_ptr<db::Library> m_library;
    std::unique_ptr<LibraryPanel> m_panel;
};

TEST_F(DesktopLibraryPanel, ListsTheSeededCategoriesAndEntries) {
    const std::vector<db::Category> expected = {
        db::Category::Fingerspelling, db::Category::Number, db::Category::Handshape,
        db::Category::Manipulative, db::Category::Gesture}; // nothing custom yet: no group
    EXPECT_EQ(m_panel->listedCategories(), expected);

    const QStringList names = m_panel->listedNames();
    for (const char* name :
         {"A", "B", "J", "Z", "Ten", "Flattened O", "Victory", "Infant CPR Compression"})
        EXPECT_TRUE(names.contains(QString::fromLatin1(name))) << name;
    auto count = m_library->count();
    ASSERT_TRUE(count);
    EXPECT_EQ(names.size(), *count);
    EXPECT_EQ(m_panel->statusText(), QStringLiteral("%1 entries").arg(*count));
}

TEST_F(DesktopLibraryPanel, SearchingAsYouTypeFindsFlattenedO) {
    // when: typed, not submitted
    m_panel->searchField()->setText(QStringLiteral("fla"));
    const QStringList names = m_panel->listedNames();
    EXPECT_TRUE(names.contains(QStringLiteral("Flattened O")));
    EXPECT_FALSE(names.contains(QStringLiteral("Victory")));

    m_panel->searchField()->setText(QStringLiteral("zzqqxx"));
    EXPECT_TRUE(m_panel->listedNames().isEmpty());
    EXPECT_EQ(m_panel->statusText(), QStringLiteral("Nothing found"));

    m_panel->searchField()->clear(); // empty search: everything again
    EXPECT_EQ(m_panel->listedNames().size(), *m_library->count());
}

TEST_F(DesktopLibraryPanel, CategoryFilterListsOneCategory) {
    m_panel->setCategoryFilter(db::Category::Number);
    EXPECT_EQ(m_panel->listedCategories(), std::vector<db::Category>{db::Category::Number});
    const QStringList names = m_panel->listedNames();
    EXPECT_TRUE(names.contains(QStringLiteral("Ten")));
    EXPECT_FALSE(names.contains(QStringLiteral("A")));

    // The filter also narrows a search.
    m_panel->searchField()->setText(QStringLiteral("fist"));
    for (const QString& n : m_panel->listedNames()) {
        auto e = m_library->find(n.toStdString());
        ASSERT_TRUE(e && *e);
        EXPECT_EQ((*e)->category, db::Category::Number) << n.toStdString();
    }

    m_panel->categoryFilter()->setCurrentIndex(0); // all
    m_panel->searchField()->clear();
    EXPECT_EQ(m_panel->listedNames().size(), *m_library->count());
}

TEST_F(DesktopLibraryPanel, SelectingAnEntryReportsItOnce) {
    std::vector<std::string> reported;
    QObject::connect(m_panel.get(), &LibraryPanel::entrySelected,
                     [&](const db::Entry& e) { reported.push_back(e.name); });
    ASSERT_TRUE(m_panel->selectEntry(QStringLiteral("flattened o"))); // any case
    EXPECT_EQ(reported, std::vector<std::string>{"Flattened O"});
    const auto entry = m_panel->currentEntry();
    ASSERT_TRUE(entry);
    EXPECT_EQ(entry->name, "Flattened O");
    EXPECT_EQ(entry->category, db::Category::Handshape);
    EXPECT_FALSE(m_panel->selectEntry(QStringLiteral("No Such Shape")));
}

TEST_F(DesktopLibraryPanel, KeepsTheSelectionWhileItStaysListed) {
    ASSERT_TRUE(m_panel->selectEntry(QStringLiteral("Flattened O")));
    m_panel->searchField()->setText(QStringLiteral("flat"));
    ASSERT_TRUE(m_panel->currentEntry());
    EXPECT_EQ(m_panel->currentEntry()->name, "Flattened O");
    m_panel->searchField()->setText(QStringLiteral("victory"));
    EXPECT_FALSE(m_panel->currentEntry());
}

TEST_F(DesktopLibraryPanel, WithoutALibraryListsNothing) {
    m_panel->setLibrary(nullptr);
    EXPECT_TRUE(m_panel->listedNames().isEmpty());
    m_panel->searchField()->setText(QStringLiteral("a"));
    EXPECT_TRUE(m_panel->listedNames().isEmpty());
}

} // namespace
} // namespace hc
