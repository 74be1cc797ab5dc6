#pragma once
// File > New drill...: a drill without Lua. The instructor types letters, numbers or words,
// or ticks entries of the library by category; sets the display speeds and rounds, the
// question type and the slow replay after a miss; sees the lesson being written, and opens it
// in the lesson editor. The Lua comes from drillLesson() (app/session/drillbuilder.h).

#include "drillbuilder.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPlainTextEdit;
class QPushButton;
class QRadioButton;
class QSpinBox;

namespace hc {

namespace db {
class Library;
} // namespace db

class DrillBuilderDialog : public QDialog {
    Q_OBJECT
public:
    /// Offers the entries of `library` (may be null: typed items only).
    explicit DrillBuilderDialog(db::Library* library, QWidget* parent = nullptr);

    /// The drill as set in the dialog.
    DrillSpec spec() const;
    /// Its lesson, or the reason it cannot be written.
    Result<std::string> lesson() const;

    QLineEdit* titleBox() const { return m_title; }
    QLineEdit* itemsBox() const { return m_items; }
    QComboBox* categoryBox() const { return m_category; }
    QListWidget* entryList() const { return m_entries; }
    QLineEdit* lettersPerSecondBox() const { return m_lettersPerSecond; }
    QSpinBox* roundsBox() const { return m_rounds; }
    /// Type the answer, multiple choice among look-alikes, reproduce with the keyboard.
    QRadioButton* questionButton(DrillQuestion q) const;
    QCheckBox* slowReplayBox() const { return m_slowReplay; }
    QPlainTextEdit* preview() const { return m_preview; }
    QString errorText() const;

private:
    void listCategory();
    void update();

    db::Library* m_library;
    QLineEdit* m_title;
    QLineEdit* m_items;
    QComboBox* m_category;
    QListWidget* m_entries;
    QLineEdit* m_lettersPerSecond;
    QSpinBox* m_rounds;
    QSpinBox* m_level;
    QRadioButton* m_type;
    QRadioButton* m_choose;
    QRadioButton* m_reproduce;
    QCheckBox* m_slowReplay;
    QPlainTextEdit* m_preview;
    QLabel* m_error;
    QPushButton* m_ok = nullptr;
    QStringList m_checked; ///< ticked entries, across categories
};

} // namespace hc
