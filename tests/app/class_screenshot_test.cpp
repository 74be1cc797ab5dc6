// A screenshot of the Class view for docs/screenshots/, on a 1366x768 laptop screen: three
// students of this machine and two imported from another machine's results CSV, one cell's
// items below the table. Runs only when HANDCODE_SCREENSHOT_DIR names the folder to write to:
//   HANDCODE_SCREENSHOT_DIR=docs/screenshots xvfb-run -a -s "-screen 0 1366x768x24"
//       build/tests/app_tests --gtest_filter='ClassScreenshot.*'
#include "gui_fixture.h"
#include "modal_driver.h"
#include "window_shot.h"

#include "classview.h"
#include "mainwindow.h"

#include "library.h"
#include "progress.h"
#include "results_csv.h"

#include <QAction>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QSettings>
#include <QTableWidget>
#include <QTemporaryDir>

namespace hc {
namespace {

constexpr std::int64_t kDay = 24 * 60 * 60;

struct Taken {
    const char* lesson;
    const char* items;
    int wrongEvery; ///< every n-th answer is wrong (0: none)
    int daysAgo;
};

// One sitting of a lesson: its items answered a minute apart, and the run finished.
void takeLesson(db::ProgressStore& store, std::int64_t student, const Taken& t, std::int64_t now) {
    const std::int64_t start = now - t.daysAgo * kDay;
    int ok = 0, n = 0;
    for (const char* c = t.items; *c; ++c, ++n) {
        const bool right = t.wrongEvery == 0 || (n + 1) % t.wrongEvery != 0;
        ok += right;
        (void)store.recordAttempt(student, db::Attempt{start + n * 60, t.lesson, std::string(1, *c),
                                                       right ? "" : "?", right, 0});
    }
    (void)store.finishLesson(student, t.lesson, ok, n, start + n * 60);
}

// What another machine's "Export student results as CSV…" wrote for one student.
std::string exported(const std::string& student, const Taken& t, std::int64_t now) {
    std::string csv;
    const std::int64_t start = now - t.daysAgo * kDay;
    int n = 0;
    for (const char* c = t.items; *c; ++c, ++n) {
        const bool right = t.wrongEvery == 0 || (n + 1) % t.wrongEvery != 0;
        csv += db::csvLine({db::isoDate(start + n * 60), student, t.lesson, std::string(1, *c),
                            right ? std::string(1, *c) : "S", right ? "yes" : "no", ""});
    }
    return csv;
}

TEST(ClassScreenshot, ClassResults) {
    const QString out = qEnvironmentVariable("HANDCODE_SCREENSHOT_DIR");
    if (out.isEmpty())
        GTEST_SKIP() << "set HANDCODE_SCREENSHOT_DIR to write the screenshot";
    HC_REQUIRE_RENDERING();
    test::useTestSettings();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const std::string library = dir.filePath("library.sqlite").toStdString();
    const std::int64_t now = QDateTime::currentSecsSinceEpoch();
    const char* a1 = "The alphabet 1: A to I";
    const char* a2 = "The alphabet 2: J to R";
    const char* a3 = "The alphabet 3: S to Z";
    const char* alike = "Letters that look alike";
    const char* n1 = "Numbers 0 to 10";
    {
        ASSERT_TRUE(db::Library::open(library, {}).ok());
        auto store = db::ProgressStore::open(library);
        ASSERT_TRUE(store.ok());
        const std::vector<std::pair<const char*, std::vector<Taken>>> students = {
            {"Maya",
             {{a1, "ABCDEFGHI", 0, 12},
              {a2, "JKLMNOPQR", 4, 9},
              {a3, "STUVWXYZ", 3, 2},
              {alike, "AESTMN", 3, 1}}},
            {"Liam", {{a1, "ABCDEFGHI", 3, 10}, {a1, "ABCDEFGHI", 5, 3}, {n1, "0123456789", 4, 2}}},
            {"Sofia", {{a1, "ABCDEFGHI", 2, 6}, {a2, "JKLMNOPQR", 2, 0}}},
        };
        for (const auto& [name, lessons] : students) {
            auto s = (*store)->addStudent(name, now - 30 * kDay);
            ASSERT_TRUE(s.ok());
            for (const Taken& t : lessons)
                takeLesson(**store, s->id, t, now);
        }
    }
    std::string csv = std::string(db::kResultsCsvHeader) + "\r\n" +
                      exported("Noah", {a1, "ABCDEFGHI", 0, 8}, now) +
                      exported("Noah", {a2, "JKLMNOPQR", 5, 4}, now) +
                      exported("Noah", {n1, "0123456789", 0, 1}, now) +
                      exported("Olivia", {a1, "ABCDEFGHI", 3, 5}, now) +
                      exported("Olivia", {alike, "AESTMN", 2, 1}, now);
    const QString csvPath = dir.filePath("lab-2-results.csv");
    {
        QFile f(csvPath);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(csv.data(), qint64(csv.size()));
    }

    QSettings().remove(QStringLiteral("window"));
    MainWindow w;
    ASSERT_TRUE(w.openLibrary(library).ok());
    test::showOnALaptopScreen(w);
    auto* action = w.findChild<QAction*>(QStringLiteral("classResults"));
    ASSERT_TRUE(action);
    action->trigger();
    auto* view = w.findChild<ClassView*>();
    ASSERT_TRUE(view);
    ASSERT_TRUE(view->importFile(csvPath).ok());
    view->setGeometry(0, 0, 1366, 768);
    ASSERT_EQ(view->grid()->rowCount(), 5);
    const int olivia = [&] {
        for (int r = 0; r < view->grid()->rowCount(); ++r)
            if (view->grid()->item(r, 0)->text() == "Olivia")
                return r;
        return -1;
    }();
    ASSERT_GE(olivia, 0);
    view->grid()->setCurrentCell(olivia, ClassView::kFixedColumns + 1); // the first alphabet
    test::settle(400);
    const QImage shot = view->grab().toImage();
    EXPECT_EQ(shot.size(), QSize(1366, 768));
    EXPECT_TRUE(shot.save(QDir(out).filePath("class-view.png")));
}

} // namespace
} // namespace hc
