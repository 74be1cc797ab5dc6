#pragma once
// What the user works on, kept in one model that every front end drives (the desktop window,
// keyboard authoring, the lesson runtime, the student mode) and that tests drive without a
// window: the pose and its profile, the joint angles shown, the animation and its playing
// state, the word being fingerspelled and its caption, the last error and the input it
// belongs to, and the library that resolves 0NAME0 references. Qt Core only: no widgets, no
// Qt 3D. A view observes it through the signals below.
//
// The undo hook. Every change of the pose goes through changePose(): typing a code, picking a
// still entry, setPose(), reset(). A later QUndoStack wraps exactly that function (record the
// old pose and profile, call it with the new ones, call it with the old ones to undo), so no
// other path may assign the pose. Animations do not change the pose: they change the angles
// shown (anglesChanged) while the pose stays what the user last set.

#include "animationplayer.h"
#include "code.h"
#include "dof.h"
#include "entry.h"
#include "fingerspelling.h"
#include "motion.h"
#include "profile.h"
#include "result.h"
#include "sessionlibrary.h"

#include <QObject>
#include <QString>

#include <optional>
#include <string>

namespace hc {

/// The inputs whose text the session applies, and that an error belongs to.
enum class SessionInput { Code, Spell };

/// The word being fingerspelled, and which of its characters the hand is signing.
struct Caption {
    QString word;     ///< as typed ("" when nothing is spelled)
    int current = -1; ///< index in `word` of the letter being signed, -1 for none (yet)
};

class Session : public QObject {
    Q_OBJECT
public:
    explicit Session(QObject* parent = nullptr);
    ~Session() override;

    // --- the library -------------------------------------------------------------------
    /// Opens the library at `path` (nullopt: the user's default library); on failure the
    /// built-in shapes stand in and the error is returned. Stops any animation or spelling.
    Status openLibrary(const std::optional<std::string>& path);
    /// The open library (possibly the in-memory fallback), or nullptr.
    db::Library* library() const { return m_library.library(); }
    /// True when the user's library could not be opened and the built-in shapes are shown.
    bool libraryIsFallback() const { return m_library.isFallback(); }
    /// The open library file ("" when the built-in shapes are shown instead).
    QString libraryPath() const;
    /// Why the user's library could not be opened (nullopt when it was).
    const std::optional<Error>& libraryError() const { return m_library.openError(); }
    /// Resolves 0NAME0 through the open library, then the built-in table.
    const AslResolver& resolver() const { return m_library.resolver(); }

    // --- the pose ----------------------------------------------------------------------
    /// The pose the user set (step counts in profile()).
    const PoseVector& pose() const { return m_pose; }
    const Profile& profile() const { return m_profile; }
    /// The joint values shown: those of pose(), or an animation's, between its keys.
    const JointAngles& angles() const { return m_angles; }
    /// The step vector nearest to angles() in shownProfile(): what a still of the hand shows.
    PoseVector shownPose() const;
    /// The profile of what angles() show: profile(), or the animation's.
    const Profile& shownProfile() const { return m_shownProfile; }

    /// THE path of every pose change (the undo hook, see the top of this file): stops the
    /// animation and the spelling, sets the pose and its profile, shows it, and emits
    /// poseChanged with `description` (what an undo stack would name the step).
    void changePose(const PoseVector& pose, const Profile& profile, const QString& description);
    /// changePose() in the current profile.
    void changePose(const PoseVector& pose, const QString& description);
    /// Poses the hand (changePose, described as "Set pose").
    void setPose(const PoseVector& pose);
    /// Back to the neutral pose in the paper profile: no animation, spelling or error.
    void reset();

    // --- user text ---------------------------------------------------------------------
    /// Applies a code or FRAME:CODE animation text as typed in the code input (parseMotion:
    /// white space ignored, references through the library): poses the hand or plays the
    /// animation. On an error keeps everything as it was and sets error(). Also becomes the
    /// code input's text.
    bool applyText(const QString& text);
    /// Fingerspells `word` at `lettersPerSecond` and plays it; errors name the column. Also
    /// becomes the spell input's text; on success the code input is cleared.
    bool spell(const QString& word, double lettersPerSecond = kDefaultLettersPerSecond);
    /// Poses the hand or plays the animation of a library entry, in its profile; its code
    /// becomes the code input's text. A stored code that does not parse sets error().
    bool showEntry(const db::Entry& entry);
    /// Shows a motion a lesson built (a still through changePose, an animation played in the
    /// paper profile). No input's text changes: what a lesson shows is not typed by the user.
    void showMotion(const Motion& motion, const QString& description);
    /// Plays a spelling a lesson built (planned, timed) as it is; the input texts are left as
    /// they were. `captioned` false: caption() has no word, so no view can show the word.
    void playSpelling(Spelling spelling, const QString& word, bool captioned);
    /// The text last applied to an input (what its field should show).
    QString inputText(SessionInput input) const;

    // --- the animation -----------------------------------------------------------------
    /// The player of the current animation (owned by the session).
    AnimationPlayer* player() const { return m_player; }
    bool hasAnimation() const { return m_player->hasAnimation(); }
    bool isPlaying() const { return m_player->isPlaying(); }
    /// The animation time shown, in seconds (0 without an animation).
    double time() const { return m_time; }
    double duration() const { return m_player->duration(); }
    void play() { m_player->play(); }
    void pause() { m_player->pause(); }
    void togglePlaying() { m_player->togglePlaying(); }
    /// Moves to an animation time (clamped) and shows it.
    void seek(double seconds) { m_player->seek(seconds); }
    void setSpeed(double factor) { m_player->setSpeed(factor); }
    void setLooping(bool on) { m_player->setLooping(on); }
    /// Shows an animation being authored (app/session/authoring.h): loaded into the player at
    /// `seconds`, playing or paused; the pose stays what the user set. Stops any spelling.
    void showAnimation(Animation animation, const Profile& profile, double seconds, bool play);

    // --- the spelling ------------------------------------------------------------------
    /// The word being fingerspelled, or nullopt.
    const std::optional<Spelling>& spelling() const { return m_spelling; }
    /// The word as typed ("" when nothing is spelled).
    const QString& spelledWord() const { return m_spelledWord; }
    /// Index in spelling()->letters of the letter signed at time(), or -1.
    int currentLetter() const { return m_currentLetter; }
    /// The word and its current character, for a caption (no word while a spelling plays
    /// uncaptioned, see playSpelling()).
    Caption caption() const;

    // --- errors ------------------------------------------------------------------------
    /// The last error (with its position), cleared by the next success; nullopt when none.
    const std::optional<Error>& error() const { return m_error; }
    /// The input the last error belongs to.
    SessionInput errorInput() const { return m_errorInput; }
    /// The message of the error if it belongs to `input` ("column 3: ..."), else "".
    QString errorMessage(SessionInput input) const;
    /// Index in inputText(errorInput()) of the character the error points at, or -1.
    int errorIndex() const;
    /// Forgets the error if it belongs to `input` (e.g. when the user edits that input).
    void clearError(SessionInput input);

signals:
    /// The pose was changed through changePose(); `description` names the step.
    void poseChanged(const PoseVector& pose, const QString& description);
    /// New joint values to show (a pose change, or an animation frame).
    void anglesChanged(const JointAngles& angles);
    /// An animation was loaded or dropped.
    void animationChanged();
    void playingChanged(bool playing);
    /// The animation time shown moved.
    void timeChanged(double seconds);
    /// A word started or stopped being spelled.
    void spellingChanged();
    /// The caption's word or its current letter changed.
    void captionChanged();
    /// error() was set or cleared.
    void errorChanged();
    /// The text of an input was set by the session (applyText, spell, showEntry).
    void inputTextChanged(SessionInput input, const QString& text);
    /// The library is about to be replaced: drop every pointer into library().
    void libraryAboutToChange();
    /// A library was opened (library(), resolver() are the new ones).
    void libraryChanged();

private:
    void playAnimation(Animation animation, const Profile& profile);
    void stopAnimation();
    void setSpelling(std::optional<Spelling> spelling, const QString& word, bool captioned = true);
    void setError(const Error& error, SessionInput input);
    void clearAnyError();
    void setInputText(SessionInput input, const QString& text);
    void onFrame(const JointAngles& angles, double seconds);

    AnimationPlayer* m_player;
    SessionLibrary m_library;
    PoseVector m_pose{};
    Profile m_profile;
    Profile m_shownProfile; ///< of what angles() show: the pose's, or the animation's
    JointAngles m_angles{};
    double m_time = 0;
    std::optional<Spelling> m_spelling;
    QString m_spelledWord;
    int m_currentLetter = -1;
    bool m_captioned = true;
    std::optional<Error> m_error;
    SessionInput m_errorInput = SessionInput::Code;
    QString m_codeText;
    QString m_spellText;
};

} // namespace hc
