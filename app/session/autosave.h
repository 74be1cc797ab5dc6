#pragma once
// Autosave of the authoring state (the pose, the bookmarks, the animation on the timeline) to
// one file, a few seconds after a change. A clean exit removes the file, so one found at the
// next start is what a crash left behind and can be offered back. The policy is here: when to
// save, what counts as unsaved work, and what to do with a leftover file; the desktop's
// prompts (app/desktop/closeprompts.h) only ask the user.
//
// The file is text, version 1:
//   # handcode-autosave 1
//   pose a4b3c3DhLm4n9o6pq5r9s6T        (compact code, may be empty; profile name after it)
//   frame 12                            (the timeline's current frame)
//   entry Ten                           (the library entry being edited, optional)
//   bookmark 1 a4b3                     (checked flag, code; one line per bookmark, in order)
//   animation                           (the rest is animation text,
//   core/notation/animation_text.h) # fps=30 interpolation=flat 0:a4b3

#include "animation.h"
#include "bookmarks.h"
#include "dof.h"
#include "result.h"

#include <QObject>
#include <QString>
#include <QTimer>

#include <vector>

namespace hc {

class AnimationAuthoring;

/// How long after the first change of a burst the state is written.
constexpr int kAutosaveDelayMs = 3000;

/// The autosave file of the user (in the application-data folder).
QString defaultAutosavePath();

/// The unsaved parts of the authoring: the bookmarks, and keys on the timeline (an empty
/// timeline holds nothing to lose).
struct UnsavedWork {
    bool bookmarks = false;
    bool animation = false;
    bool any() const { return bookmarks || animation; }
};
UnsavedWork unsavedWork(const AnimationAuthoring& authoring);

struct AuthoringState {
    PoseVector pose{};
    std::string profile = "paper";
    std::vector<Bookmark> bookmarks;
    Animation animation;
    QString entryName;
    double frame = 0;
};

/// The state in the autosave text format.
QString formatAuthoringState(const AuthoringState& state);
/// Reads the autosave text format; errors name the line.
Result<AuthoringState> parseAuthoringState(const QString& text);

class Autosave : public QObject {
    Q_OBJECT
public:
    /// What an earlier run left: nothing, a state to offer back, or a file that could not be
    /// read, already moved aside to `keptAs` ("" when it could only be removed), so that
    /// saying so loses nothing.
    struct Leftover {
        enum class Kind { None, Readable, Unreadable };
        Kind kind = Kind::None;
        AuthoringState state;
        Error error;
        QString keptAs;
    };

    /// Saves `authoring`'s state to `path` `delayMs` after the first of a burst of changes.
    Autosave(AnimationAuthoring* authoring, QString path, int delayMs = kAutosaveDelayMs,
             QObject* parent = nullptr);

    const QString& path() const { return m_path; }
    /// The state of the authoring (and its session) right now.
    AuthoringState capture() const;
    /// Puts a state back: pose, bookmarks, animation and cursor.
    void restore(const AuthoringState& state);

    /// True when a file from an earlier run is there (a crash: a clean exit removes it).
    bool hasLeftover() const;
    /// Reads the file an earlier run left.
    Result<AuthoringState> readLeftover() const;
    /// Reads the file an earlier run left; an unreadable one is moved aside (to
    /// path() + ".unreadable") and is no longer a leftover.
    Leftover examineLeftover();
    /// Writes the file now; false when it cannot be written.
    bool writeNow();
    /// Removes the file (a clean exit, or the user declined to restore it).
    void discard();
    /// A save is due (a change happened and the timer runs).
    bool isPending() const { return m_timer.isActive(); }

private:
    void changed();

    AnimationAuthoring* m_authoring;
    QString m_path;
    QTimer m_timer;
    bool m_restoring = false;
};

} // namespace hc
