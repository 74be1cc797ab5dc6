#pragma once
// Saving a pose or an animation to the library: name, category, description and tags.

#include "entry.h"
#include "result.h"

#include <QDialog>

class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QRadioButton;

namespace hc {

class EntryDialog : public QDialog {
    Q_OBJECT
public:
    explicit EntryDialog(QWidget* parent = nullptr);

    /// Fills the fields from an entry (its name, category, notes, tags).
    void setEntry(const db::Entry& entry);
    /// The codes the entry can hold: the pose's, and the animation's (empty: no animation).
    void setContent(const QString& poseCode, const QString& animationCode, bool preferAnimation);
    /// The entry as filled in, or what is wrong with it (the name).
    Result<db::Entry> entry() const;
    /// True when the entry will hold the animation rather than the pose.
    bool savesAnimation() const;

    QLineEdit* nameField() const { return m_name; }
    QComboBox* categoryBox() const { return m_category; }
    QPlainTextEdit* notesField() const { return m_notes; }
    QLineEdit* tagsField() const { return m_tags; }

    void accept() override;

private:
    QLineEdit* m_name;
    QComboBox* m_category;
    QPlainTextEdit* m_notes;
    QLineEdit* m_tags;
    QRadioButton* m_pose;
    QRadioButton* m_animation;
    QLabel* m_error;
    QString m_poseCode;
    QString m_animationCode;
    db::Entry m_base;
};

} // namespace hc
