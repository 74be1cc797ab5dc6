#pragma once
// Keyboard authoring (the paper's hand-configuration window, without widgets): one hotkey
// moves one DOF one step of the active profile, the keystrokes echo as raw text, and codes
// are executed from neutral or added to the pose. Every change goes through
// Session::changePose(), so PoseHistory (app/session/posecommands.h) can undo it.
//
// Profiles. Codes typed or shown here count steps of the active profile: the paper's, or
// the fine one (progressive refinement). Switching converts the pose (core/notation/profile.h);
// paper to fine is exact, fine to paper rounds the DOFs between paper steps and says which.
// ASL references (0B0) name paper-profile poses and are converted to the active profile.

#include "posecommands.h"
#include "session.h"

#include <QObject>
#include <QString>

#include <optional>

namespace hc {

class Authoring : public QObject {
    Q_OBJECT
public:
    explicit Authoring(Session* session, QObject* parent = nullptr);

    Session* session() const { return m_session; }
    PoseHistory* history() const { return m_history; }
    QUndoStack* undoStack() const { return m_history->stack(); }

    /// One hotkey: a..z moves that DOF one step, A..Z one step back. False (and a message in
    /// error()) when the letter is not a hotkey or the DOF is at ±kMaxSteps.
    bool keystroke(char letter);
    /// The keystrokes typed since the last reset or clearRaw() (what the raw field echoes).
    const QString& rawText() const { return m_raw; }
    void setRawText(const QString& text);
    void clearRaw();

    /// The standard compact code of the pose, in the active profile ("" for neutral).
    QString compactCode() const;
    /// Folds the keystrokes into the code: they are cleared, and notice() says what they came
    /// to ("Compacted 37 keystrokes into a4b3…"). The pose is already theirs.
    void foldKeystrokes();
    /// The compact form of any code text (e.g. the raw keystrokes), or nullopt and error().
    std::optional<QString> compactText(const QString& text);
    /// Poses the hand with `text` executed from neutral (a code or 0NAME0 references).
    bool executeCode(const QString& text);
    /// Poses the hand with the ASL shape `name` ("B", "Bent B"...): executes 0name0.
    bool executeAsl(const QString& name);
    /// Executes `text` starting from the current pose.
    bool addCode(const QString& text);
    /// Back to neutral in the paper profile; clears the raw keystrokes.
    void reset();

    /// True in the fine profile.
    bool isFine() const;
    /// Switches between the paper and the fine profile, converting the pose.
    bool toggleProfile();

    /// The last error of an authoring action ("column 3: unexpected '9'"), "" when none.
    const QString& error() const { return m_error; }
    /// What the last action reported besides errors (e.g. roundings), "" when nothing.
    const QString& notice() const { return m_notice; }

signals:
    void rawTextChanged(const QString& text);
    /// error() or notice() changed.
    void messageChanged();

private:
    std::optional<PoseVector> parse(const QString& text);
    void setMessage(const QString& error, const QString& notice = {});

    Session* m_session;
    PoseHistory* m_history;
    QString m_raw;
    QString m_error;
    QString m_notice;
};

} // namespace hc
