// The Class view under Xvfb: opened from the workbench's Student menu, it imports a results CSV
// through its file dialog and shows the imported students beside this machine's, refuses a
// malformed file with its line and column, sorts, and is out of reach in student mode.
#include "gui_fixture.h"
#include "modal_driver.h"

#include "classview.h"
#include "mainwindow.h"
#include "studentmode.h"

#include "progress.h"
#include "results_csv.h"

#include <QAction>
#include <QDateTime>
#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>

namespace hc {
namespace {

using test::ModalDriver;
using test::settle;
using test::waitUntil;

const std::string kAlphabet = "The alphabet 1: A to I";

std::string answerLine(std::int64_t at, const std::string& student, const std::string& item,
                       bool ok) {
    return db::csvLine({db::isoDate(at), student, kAlphabet, item, item, ok ? "yes" : "no", ""});
}

class ClassViewTest : public test::WindowTest {
protected:
    void SetUp() override {
        WindowTest::SetUp();
        if (!windowOpen())
            return;
        // this machine: Maya finished the first alphabet lesson with 2 of 3 right
        StudentMode* mode = m_window->studentMode();
        ASSERT_TRUE(mode->addStudent(QStringLiteral("Maya")).ok());
        db::ProgressStore* store = mode->store();
        const std::int64_t now = QDateTime::currentSecsSinceEpoch();
        for (const char* item : {"A", "B", "C"})
            ASSERT_TRUE(
                store
                    ->recordAttempt(mode->currentStudent(), db::Attempt{now - 100, kAlphabet, item,
                                                                        item, item[0] != 'B', 0})
                    .ok());
        ASSERT_TRUE(store->finishLesson(mode->currentStudent(), kAlphabet, 2, 3, now - 90).ok());
        // another machine: Noah 3 of 3, Olivia 1 of 3
        std::string csv = std::string(db::kResultsCsvHeader) + "\r\n";
        for (const char* item : {"A", "B", "C"})
            csv += answerLine(now - 3000, "Noah", item, true);
        for (const char* item : {"A", "B", "C"})
            csv += answerLine(now - 2000, "Olivia", item, item[0] == 'A');
        writeFile("lab-2.csv", csv);
        writeFile("broken.csv", std::string(db::kResultsCsvHeader) + "\r\n" +
                                    answerLine(now, "Pia", "A", true) +
                                    "2026-12-20T09:15:02Z,Pia,L,B,B,perhaps,\r\n");
    }
    void writeFile(const char* name, const std::string& text) {
        QFile f(m_dir.filePath(QString::fromLatin1(name)));
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(text.data(), qint64(text.size()));
    }
    QString path(const char* name) const { return m_dir.filePath(QString::fromLatin1(name)); }

    QAction* classAction() const {
        return m_window->findChild<QAction*>(QStringLiteral("classResults"));
    }
    ClassView* openView() {
        QAction* action = classAction();
        EXPECT_TRUE(action && action->isVisible() && action->isEnabled());
        if (!action)
            return nullptr;
        action->trigger();
        auto* view = m_window->findChild<ClassView*>();
        EXPECT_TRUE(view && waitUntil([view] { return view->isVisible(); }, 5000));
        return view;
    }
    // The grid's row of `student`, -1 when it shows none.
    static int rowOf(QTableWidget* grid, const QString& student) {
        for (int r = 0; r < grid->rowCount(); ++r)
            if (grid->item(r, 0) && grid->item(r, 0)->text() == student)
                return r;
        return -1;
    }
    static int columnOf(QTableWidget* grid, const QString& lesson) {
        for (int c = 0; c < grid->columnCount(); ++c)
            if (grid->horizontalHeaderItem(c)->toolTip() == lesson)
                return c;
        return -1;
    }
    void clickImport(ClassView* view) {
        view->findChild<QPushButton*>(QStringLiteral("importButton"))->click();
    }
};

TEST_F(ClassViewTest, ImportsACsvAndShowsTheWholeClass) {
    ClassView* view = openView();
    ASSERT_TRUE(view);
    QTableWidget* grid = view->grid();
    // given only this machine's students: Maya, and the profile a first start makes
    ASSERT_EQ(grid->rowCount(), 2);
    const int maya = rowOf(grid, "Maya");
    ASSERT_GE(maya, 0);
    EXPECT_EQ(grid->item(maya, 1)->text(), "this machine");
    const int alphabet = columnOf(grid, QString::fromStdString(kAlphabet));
    ASSERT_GE(alphabet, ClassView::kFixedColumns);
    EXPECT_TRUE(grid->item(maya, alphabet)->text().startsWith("2/3\n"));
    // every shipped lesson has its column, taken or not
    EXPECT_GE(columnOf(grid, QStringLiteral("Numbers 11 to 20")), ClassView::kFixedColumns);

    // when the instructor imports another machine's CSV through the file dialog
    {
        ModalDriver driver({ModalDriver::chooseFile(path("lab-2.csv"))});
        clickImport(view);
        EXPECT_EQ(driver.unexpected(), 0);
        EXPECT_EQ(driver.pending(), 0u);
    }
    // then its two students are in the table, marked as imported, with their best scores
    ASSERT_EQ(grid->rowCount(), 4);
    const int noah = rowOf(grid, "Noah");
    const int olivia = rowOf(grid, "Olivia");
    ASSERT_GE(noah, 0);
    ASSERT_GE(olivia, 0);
    EXPECT_EQ(grid->item(noah, 1)->text(), "imported");
    EXPECT_EQ(grid->item(noah, 1)->toolTip(), "From another machine: lab-2.csv");
    EXPECT_TRUE(grid->item(noah, alphabet)->text().startsWith("3/3\n"));
    EXPECT_TRUE(grid->item(olivia, alphabet)->text().startsWith("1/3\n"));
    EXPECT_EQ(grid->item(olivia, 2)->text(), "33% of 3");
    EXPECT_EQ(grid->item(olivia, 3)->text(), "2"); // B and C, answered wrong, are due
    EXPECT_TRUE(view->status()->text().contains("6 answers of Noah, Olivia; 6 new"))
        << view->status()->text().toStdString();

    // the selected cell's items below the table
    grid->setCurrentCell(olivia, alphabet);
    EXPECT_TRUE(view->detail()->text().contains("best 1/3 of 1 run"))
        << view->detail()->text().toStdString();
    ASSERT_EQ(view->items()->rowCount(), 3);
    EXPECT_EQ(view->items()->item(1, 0)->text(), "B");
    EXPECT_EQ(view->items()->item(1, 3)->text(), "0%");
    EXPECT_EQ(view->items()->item(1, 6)->text(), "due now");

    // sorted by the lesson's score, best first
    grid->sortItems(alphabet, Qt::DescendingOrder);
    EXPECT_EQ(grid->item(0, 0)->text(), "Noah");
    EXPECT_EQ(grid->item(1, 0)->text(), "Maya");
    EXPECT_EQ(grid->item(2, 0)->text(), "Olivia");
    EXPECT_EQ(grid->item(3, 0)->text(), "Student"); // not taken: last

    // importing the same file again adds nothing
    ASSERT_TRUE(view->importFile(path("lab-2.csv")).ok());
    EXPECT_EQ(grid->rowCount(), 4);
    EXPECT_TRUE(view->status()->text().contains("0 new, 6 imported before"));

    // the class table as CSV
    ASSERT_TRUE(view->exportFile(path("class.csv")).ok());
    QFile out(path("class.csv"));
    ASSERT_TRUE(out.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(out.readAll());
    EXPECT_TRUE(text.startsWith("student,machine,sources,lesson,runs,best_ok,best_asked"));
    EXPECT_TRUE(text.contains("\r\nNoah,imported,lab-2.csv,The alphabet 1: A to I,1,3,3,3,3,100,"))
        << text.toStdString();
    EXPECT_EQ(text.count("\r\n"), 4);
}

TEST_F(ClassViewTest, AMalformedCsvIsRefusedWithItsLineAndNothingIsImported) {
    ClassView* view = openView();
    ASSERT_TRUE(view);
    {
        ModalDriver driver(
            {ModalDriver::chooseFile(path("broken.csv")), ModalDriver::press(QMessageBox::Ok)});
        clickImport(view);
        ASSERT_TRUE(waitUntil([&] { return driver.pending() == 0; }, 10000));
        ASSERT_EQ(driver.seen().size(), 2u);
        EXPECT_EQ(driver.seen()[1].type, "QMessageBox");
        EXPECT_TRUE(driver.seen()[1].text.contains(
            "broken.csv: line 3, column 6: ok field: expected yes or no, found 'perhaps'"))
            << driver.seen()[1].text.toStdString();
        EXPECT_TRUE(driver.seen()[1].text.contains("Nothing was imported."));
    }
    // Pia's good first line is not imported either
    EXPECT_EQ(view->grid()->rowCount(), 2);
    EXPECT_EQ(rowOf(view->grid(), "Pia"), -1);
    auto imported = m_window->studentMode()->store()->importedStudents();
    ASSERT_TRUE(imported.ok());
    EXPECT_TRUE(imported->empty());
}

TEST_F(ClassViewTest, IsOutOfReachInStudentMode) {
    ClassView* view = openView();
    ASSERT_TRUE(view);
    m_window->enterStudentMode();
    EXPECT_FALSE(classAction()->isVisible());
    EXPECT_FALSE(classAction()->isEnabled());
    EXPECT_TRUE(waitUntil([view] { return !view->isVisible(); }, 5000));
    m_window->leaveStudentMode();
    EXPECT_TRUE(classAction()->isVisible());
    EXPECT_TRUE(classAction()->isEnabled());
}

} // namespace
} // namespace hc
