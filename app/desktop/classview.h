#pragma once
// The Class view, for the instructor (Student > Class results…, from the workbench only):
// every student of this machine and those imported from other machines' results CSVs against
// every lesson, a table sorted by any column, and the selected student's items (of the lesson
// selected, or of every lesson) below it. Imports results CSVs and exports the class table.
// Widgets only: the figures are ClassResults (app/session/classresults.h).

#include "classresults.h"

#include <QDialog>

#include <functional>

class QAction;
class QLabel;
class QMenu;
class QTableWidget;

namespace hc {

class Session;
class StudentMode;

class ClassView : public QDialog {
    Q_OBJECT
public:
    /// `store` gives the progress store open now (null when there is none).
    ClassView(std::function<db::ProgressStore*()> store, QWidget* parent = nullptr);

    /// Reads the class again from the store.
    void reload();
    /// Imports a results CSV: all or nothing, errors name the file, line and column.
    Status importFile(const QString& path);
    /// Writes the class table as CSV.
    Status exportFile(const QString& path);
    /// Asks for a file (the buttons); problems are shown in a message box.
    void importInteractively();
    void exportInteractively();

    const ClassResults& results() const { return m_results; }
    QTableWidget* grid() const { return m_grid; }
    QTableWidget* items() const { return m_items; }
    QLabel* detail() const { return m_detail; }
    QLabel* status() const { return m_status; }

    /// The grid's columns before the lessons': Student, Machine, Accuracy, Due, Last taken.
    static constexpr int kFixedColumns = 5;

private:
    void fillGrid();
    void showSelection();

    std::function<db::ProgressStore*()> m_store;
    std::vector<std::string> m_lessons; ///< the lesson folders' titles, read once
    bool m_lessonsRead = false;
    ClassResults m_results;
    QLabel* m_summary;
    QLabel* m_status;
    QTableWidget* m_grid;
    QLabel* m_detail;
    QTableWidget* m_items;
};

/// Adds "Class results…" to `menu`: it opens `window`'s Class view over `student`'s store,
/// which follows `session` to another library.
QAction* addClassResultsAction(QMenu* menu, QWidget* window, StudentMode* student,
                               Session* session);
/// Hides that entry, and closes the view, while a student has the screen (`on` false).
void setClassResultsReachable(QWidget* window, bool on);

} // namespace hc
