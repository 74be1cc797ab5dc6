#pragma once
// Asked during a library import when entries of the file have names the library already
// holds: for each, skip it, replace the library's entry, or import it under a new name.

#include "libraryimport.h"

#include <QDialog>

#include <vector>

class QTableWidget;

namespace hc {

class DuplicatesDialog : public QDialog {
    Q_OBJECT
public:
    explicit DuplicatesDialog(QWidget* parent = nullptr);

    /// Lists the duplicates of `plan`, each with a suggested new name; all start as Skip.
    void setPlan(const ImportPlan& plan);
    int count() const;
    void setChoice(int row, DuplicateChoice choice);
    DuplicateChoice choice(int row) const;
    /// The name a renamed entry gets.
    void setNewName(int row, const QString& name);
    /// The same choice for every row.
    void setAllChoices(DuplicateChoice choice);
    /// One decision per duplicate, in the plan's order.
    std::vector<DuplicateDecision> decisions() const;

private:
    QTableWidget* m_table;
};

} // namespace hc
