#pragma once
// The library panel: search as you type, a category filter, the entries grouped by
// category, and the selected entry's description and code.

#include "entry.h"
#include "library.h"

#include <QWidget>

#include <optional>
#include <vector>

class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QTreeWidget;

namespace hc {

class LibraryPanel : public QWidget {
    Q_OBJECT
public:
    explicit LibraryPanel(QWidget* parent = nullptr);

    /// Shows the entries of `library` (not owned; must outlive the panel or be replaced).
    void setLibrary(db::Library* library);
    /// A line above the list, e.g. why the user's library could not be opened.
    void setNotice(const QString& text);
    /// Runs the search and the category filter again.
    void refresh();

    /// Selects the entry of a name (case-insensitive) if it is listed; true when it is.
    bool selectEntry(const QString& name);
    /// The selected entry, if any.
    std::optional<db::Entry> currentEntry() const;
    /// Names of the listed entries, in the order shown.
    QStringList listedNames() const;
    /// Categories that have a group in the list, in the order shown.
    std::vector<db::Category> listedCategories() const;
    /// Shows only one category (nullopt: all).
    void setCategoryFilter(std::optional<db::Category> category);

    QLineEdit* searchField() const { return m_search; }
    QComboBox* categoryFilter() const { return m_category; }
    QTreeWidget* tree() const { return m_tree; }
    /// The text of the status line under the list ("26 entries", or a query error).
    QString statusText() const;

signals:
    /// The user (or selectEntry) picked an entry.
    void entrySelected(const db::Entry& entry);

private:
    void showDetails(const db::Entry* entry);
    void onSelectionChanged();

    db::Library* m_library = nullptr;
    std::vector<db::Entry> m_entries; ///< what the tree lists; items hold indexes into it
    QLabel* m_notice;
    QLineEdit* m_search;
    QComboBox* m_category;
    QTreeWidget* m_tree;
    QLabel* m_status;
    QLabel* m_title;
    QLabel* m_meta;
    QLabel* m_notes;
    QPlainTextEdit* m_code;
};

/// "Fingerspelling", "Number", ... for headings.
QString categoryTitle(db::Category category);

} // namespace hc
