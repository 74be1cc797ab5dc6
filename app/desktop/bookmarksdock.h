#pragma once
// The bookmarks window of the paper, as a dock: a list of codes with check boxes (add,
// delete, drag to reorder, edit in place), "Execute checked" (their sum, top to bottom) and
// "Set keyframe" (the sum keyed at the timeline's current frame). It shows and edits the
// Bookmarks of an AnimationAuthoring (app/session/animationauthoring.h).

#include <QDockWidget>

class QLabel;
class QListWidget;
class QListWidgetItem;
class QPushButton;

namespace hc {

class AnimationAuthoring;

class BookmarksDock : public QDockWidget {
    Q_OBJECT
public:
    explicit BookmarksDock(AnimationAuthoring* authoring, QWidget* parent = nullptr);

    QListWidget* list() const { return m_list; }
    /// Adds a bookmark holding the code of the pose shown, selected for editing.
    void addCurrentPose();
    /// Deletes the selected bookmarks.
    void deleteSelected();
    /// Executes the checked bookmarks; errors show under the list. True on success.
    bool executeChecked();
    /// Keys the checked bookmarks at the current frame. True on success.
    bool setKeyframe();
    /// The error shown under the list ("" when none).
    QString message() const;

    /// Names the selected bookmark; false when none is selected.
    bool nameSelected(const QString& name);

private:
    void nameSelectedInteractively();
    void rebuild();
    void syncFromList();
    void showStatus(const QString& text, bool error);

    AnimationAuthoring* m_authoring;
    QListWidget* m_list;
    QLabel* m_message;
    QPushButton* m_execute;
    QPushButton* m_key;
    bool m_syncing = false;
};

} // namespace hc
