#pragma once
// A lesson driven from the Qt event loop (what app/cli/cli_lesson.cpp does headless): the
// script's steps are shown through the Session (the hand shows what the session says), the
// lesson resumes when an animation has finished or a wait is over, and questions wait for
// answer() or checkPose(). Nothing blocks: every step is taken from a queued call.
//
// This back end decides what the student sees and when; the widgets only draw it:
// * The card (cardText()) holds what the lesson says: a say() text, or a display step's own
//   caption. A display step without a caption clears it: a caption belongs to its step.
// * Nothing names what is shown before it is asked about: a spelled word plays with no
//   caption (Session::caption() has no word), a shown letter or entry with none but the
//   author's. After the answer the feedback names it as it was asked (feedbackText()), and a
//   spelled word is replayed with its letters highlighted (revealed()).
// * Text stays readable: after a card text or a feedback the lesson holds for a reading time
//   that grows with its length (readingSeconds()), unless the student moves on (next()).
// * A reproduce question puts the hand at neutral and lets the letter keys pose it
//   (lettersPoseTheHand()); the target is shown only after the answer (targetShown()).
//
// Every answer and every record() of the lesson goes to the student's progress
// (db/progress.h): a record() of the item just asked completes that answer (its verdict and
// speed) instead of counting twice in the review queue. A lesson that fails stops with
// "FILE:LINE: message"; what was answered before is saved.

#include "lesson_run.h"

#include <QObject>
#include <QString>
#include <QTimer>

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hc {

namespace db {
class ProgressStore;
struct Attempt;
} // namespace db
class LibraryHost;
class Session;

class LessonSession : public QObject {
    Q_OBJECT
public:
    /// Title of the review drill's lesson (also its name in the progress tables).
    static const char* const kReviewTitle;

    explicit LessonSession(Session* session, QObject* parent = nullptr);
    ~LessonSession() override;

    /// Where answers are saved: `store` (not owned, may be null) for `student`.
    void setProgress(db::ProgressStore* store, std::int64_t student);
    std::int64_t student() const { return m_student; }
    /// Seeds the lessons started from now on (pick(), shuffle(), math.random), so that a run
    /// repeats (the documentation's screenshots); nullopt, the default, seeds from the clock.
    void setSeed(std::optional<std::uint64_t> seed) { m_seed = seed; }

    /// Reads and starts a lesson file; a file that cannot be read or loaded is an error
    /// "FILE:LINE: message" (also emitted as failed()).
    Status startFile(const QString& path);
    /// Starts a lesson from its text; `fileName` names it in errors.
    Status startSource(const std::string& source, const std::string& fileName);
    /// Starts a quick drill over review items: each is shown (an entry) or spelled (a word),
    /// then asked. An error when there is nothing to review.
    Status startReview(const std::vector<std::string>& items);
    /// Abandons the lesson (answers given so far are kept).
    void stop();

    bool isRunning() const { return m_run != nullptr; }
    /// The lesson's title ("" before its header ran).
    QString title() const;
    /// The step shown or asked last.
    const scripting::Step& step() const { return m_step; }
    /// True while a question waits for the student.
    bool awaitingAnswer() const;
    int ok() const { return m_ok; }
    int asked() const { return m_asked; }

    /// Answers the current question with typed text (a code for a reproduce step).
    std::optional<scripting::Grade> answer(const QString& text);
    /// Answers a reproduce step with the session's current pose.
    std::optional<scripting::Grade> checkPose();
    /// The student moves on: ends the current wait, reading time or animation at once.
    void next();
    /// next() (the name the tests and the CLI driver knew).
    void skipPresentation() { next(); }
    /// True while the lesson waits for something to be watched or read (next() goes on).
    bool isPresenting() const;
    /// Shows the last spelled word, animation or shape again: a word at `lettersPerSecond`
    /// (brought into the lessons' range), an animation at `speed` times its rate. After the
    /// answer a word is replayed with its letters highlighted.
    void replay(double lettersPerSecond, double speed = 1);
    /// The letters per second of the last word spelled (0 when none was).
    double lettersPerSecond() const { return m_lastLettersPerSecond; }

    /// What the lesson card shows: the last say() text, or the current display step's caption.
    const QString& cardText() const { return m_card; }
    /// The verdict of the last answer, the right answer named as it was asked ("" before one).
    const QString& feedbackText() const { return m_feedback; }
    /// True once the current item has been answered: its name may be shown.
    bool revealed() const { return m_revealed; }
    /// True while the letter keys should pose the hand (a reproduce question waits).
    bool lettersPoseTheHand() const;
    /// Seconds a text of `characters` characters is held before a later step replaces it.
    static double readingSeconds(qsizetype characters);
    /// Scales every reading time and hold (1 by default; tests and screenshots use less).
    void setReadingScale(double scale) { m_readingScale = scale; }

    /// The feedback line for `grade` of the question `question`, the right answer as it was
    /// asked ("JUMP" for a word asked as JUMP, "B" for a shape to make).
    static QString feedbackFor(const scripting::Grade& grade, const scripting::Step& question);

signals:
    /// A step is shown or asked (Say, Show, Spell, Play, Wait, Ask, Choose, Reproduce).
    void stepShown(const scripting::Step& step);
    void answered(const scripting::Grade& grade);
    /// cardText() changed.
    void cardChanged(const QString& text);
    /// feedbackText() changed.
    void feedbackChanged(const QString& text);
    /// lettersPoseTheHand() changed.
    void handInputChanged(bool lettersPoseTheHand);
    /// After a reproduce answer: the shape that was asked for, to show beside the student's.
    void targetShown(const PoseVector& target);
    /// The target is no longer shown (the next step began).
    void targetHidden();
    void scoreChanged(int ok, int asked);
    /// The camera or the hand the lesson asks for ("front"...; "right"/"left").
    void viewRequested(const QString& view);
    void handRequested(const QString& hand);
    /// An answer or a finished lesson was saved.
    void progressSaved();
    void finished(int ok, int asked);
    /// The lesson failed: "FILE:LINE: message" and a traceback.
    void failed(const QString& message);

private:
    enum class Waiting { Nothing, Presentation, Answer };
    using Clock = std::chrono::steady_clock;

    Status begin(std::unique_ptr<scripting::LessonRun> run, std::unique_ptr<LibraryHost> host);
    void schedule();
    void pump();
    void take(const scripting::Step& s); ///< shows a step now (or, when reading, later)
    void finish();
    double readingLeft() const; ///< seconds until the card and feedback may change
    bool present(const scripting::Step& s); ///< false: the step is done at once
    void setCard(const QString& text);
    void setFeedback(const QString& text);
    void hold(double seconds); ///< waits `seconds` (scaled) unless next() is called
    bool playLastShown(double lettersPerSecond, double speed, bool captioned);
    void onAnswered(const scripting::Grade& g);
    void record(const scripting::Step& s);
    void flushPending();
    void save(const db::Attempt& a);
    void end();

    Session* m_session;
    db::ProgressStore* m_store = nullptr;
    std::int64_t m_student = 0;
    std::optional<std::uint64_t> m_seed;
    std::unique_ptr<LibraryHost> m_host; ///< the lesson's view of the session's library
    std::unique_ptr<scripting::LessonRun> m_run;
    scripting::Step m_step;
    scripting::Step m_lastShown; ///< the last Show, Spell or Play (for replay)
    std::optional<scripting::Step> m_deferred; ///< taken, shown once the reading time is over
    Clock::time_point m_readUntil{};
    Waiting m_waiting = Waiting::Nothing;
    QTimer m_timer; ///< a wait, or the latest end of an animation
    bool m_scheduled = false;
    bool m_wasLooping = true;
    double m_lastLettersPerSecond = 0;
    double m_readingScale = 1;
    QString m_card;
    QString m_feedback;
    bool m_revealed = false;
    bool m_targetShown = false;
    int m_ok = 0;
    int m_asked = 0;
    std::unique_ptr<db::Attempt> m_pending; ///< the last answer, until a record() may amend it
};

} // namespace hc
