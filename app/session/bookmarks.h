#pragma once
// The bookmarks the user authors with (the paper's second window): an ordered list of codes,
// each checked or not. Executing the checked codes adds them top to bottom (hc::add); the
// list is saved and opened in the bookmarks text format (core/notation/bookmarks.h).
// Qt Core only: the dock in app/desktop shows it.

#include "code.h"
#include "result.h"

#include <QObject>
#include <QString>

#include <utility>
#include <vector>

namespace hc {

struct Bookmark {
    Bookmark() = default;
    Bookmark(QString code, bool checked = false, QString name = {})
        : code(std::move(code)), checked(checked), name(std::move(name)) {}

    QString code;
    bool checked = false;
    QString name; ///< what the instructor calls it ("" when unnamed)

    bool operator==(const Bookmark&) const = default;
};

class Bookmarks : public QObject {
    Q_OBJECT
public:
    explicit Bookmarks(QObject* parent = nullptr);

    const std::vector<Bookmark>& items() const { return m_items; }
    int count() const { return int(m_items.size()); }
    const Bookmark& at(int row) const { return m_items.at(std::size_t(row)); }

    /// Replaces the whole list.
    void setItems(std::vector<Bookmark> items);
    /// Inserts a bookmark at `row` (clamped; -1 appends) and returns its row.
    int insert(int row, const Bookmark& bookmark);
    /// Removes a row; false when out of range.
    bool remove(int row);
    /// Moves a row to another position (both clamped); false when `from` is out of range.
    bool move(int from, int to);
    void setCode(int row, const QString& code);
    /// Names a bookmark (kept in the file as a `#: NAME` comment line, bookmarks_text.h).
    void setName(int row, const QString& name);
    void setChecked(int row, bool checked);
    void clear() { setItems({}); }

    /// The error of a row's code (white space ignored, as typed in the UI), or nullopt.
    std::optional<Error> problem(int row, const AslResolver* resolver) const;
    /// The checked codes added top to bottom from neutral. An error names the bookmark (its
    /// 1-based row as the line) and the column in its code, or a DOF leaving its range.
    Result<PoseVector> checkedSum(const AslResolver* resolver) const;
    /// True when at least one bookmark is checked.
    bool anyChecked() const;

    /// The list in the bookmarks text format: one code per line.
    QString toText() const;
    /// Reads bookmarks text (nothing checked); on an error the list is unchanged.
    Status loadText(const QString& text, const AslResolver* resolver);

    /// Changed since the last markSaved() (or construction).
    bool isModified() const { return m_modified; }
    void markSaved();

signals:
    /// Anything in the list changed (rows, codes or checks).
    void changed();
    void modifiedChanged(bool modified);

private:
    void touch();

    std::vector<Bookmark> m_items;
    bool m_modified = false;
};

} // namespace hc
