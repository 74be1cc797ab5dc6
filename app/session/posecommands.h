#pragma once
// Undo and redo of every pose change. Session::changePose() is the one path that sets the pose
// (app/session/session.h), so the history observes it: each poseChanged becomes one
// PoseCommand holding the pose and profile before and after, whichever front end caused it
// (a hotkey, a code, a library entry, reset). Undo and redo call changePose() again.
//
// Merging: consecutive presses of the same letter key (including key repeat) merge into one
// step, "'e' ×4", so holding a key down is undone with one Ctrl+Z; a different letter, a
// code, or any other change starts a new step. Different letters are kept apart because the
// instructor corrects one joint at a time.

#include "profile.h"
#include "session.h"

#include <QObject>
#include <QUndoCommand>
#include <QUndoStack>

namespace hc {

/// The pose and the profile its steps count in.
struct PoseState {
    PoseVector pose{};
    Profile profile;
};

/// One pose change; its first redo() does nothing (the session already made the change).
class PoseCommand : public QUndoCommand {
public:
    /// `key`: the letter of a hotkey step (merged with the next press of the same letter),
    /// or 0 for a change that never merges.
    PoseCommand(Session* session, PoseState before, PoseState after, const QString& description,
                char key, bool* applying);
    void undo() override;
    void redo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

    char key() const { return m_key; }
    int presses() const { return m_presses; }
    const PoseState& before() const { return m_before; }
    const PoseState& after() const { return m_after; }

private:
    void apply(const PoseState& state);
    void updateText();

    Session* m_session;
    PoseState m_before, m_after;
    QString m_description;
    char m_key;
    int m_presses = 1;
    bool m_done = true; ///< the change is already shown (the first redo() skips)
    bool* m_applying;
};

/// The undo stack of a session's pose.
class PoseHistory : public QObject {
    Q_OBJECT
public:
    explicit PoseHistory(Session* session, QObject* parent = nullptr);

    QUndoStack* stack() const { return m_stack; }
    /// The next pose change is a press of letter `key` (merges with a run of the same key).
    void setNextKey(char key) { m_nextKey = key; }
    /// Forgets every step (e.g. after opening another library).
    void clear();
    /// While paused, pose changes are not steps (a lesson posing the hand in student mode);
    /// resuming takes the pose as it is then as the new starting point.
    void setPaused(bool paused);

private:
    void onPoseChanged(const PoseVector& pose, const QString& description);

    Session* m_session;
    QUndoStack* m_stack;
    PoseState m_last;
    char m_nextKey = 0;
    bool m_applying = false;
    bool m_paused = false;
};

/// A description shortened for a menu entry: at most `max` characters, "…" when cut.
QString elideDescription(const QString& text, int max = 24);

} // namespace hc
