#include "lessonsession.h"

#include "libraryhost.h"
#include "qtext.h"
#include "session.h"

#include "progress.h"

#include "grading.h"
#include "lesson_files.h"

#include "fingerspelling.h"

#include <QDateTime>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace hc {

using scripting::Grade;
using scripting::Step;
using scripting::StepKind;

const char* const LessonSession::kReviewTitle = "Review";

namespace {

std::int64_t now() {
    return QDateTime::currentSecsSinceEpoch();
}

// A Lua string literal of any bytes: everything but letters, digits and spaces as \ddd.
std::string luaString(const std::string& s) {
    std::string out = "\"";
    for (unsigned char c : s) {
        if (std::isalnum(c) || c == ' ')
            out += char(c);
        else
            out += "\\" + std::to_string(int(c));
    }
    return out + "\"";
}

bool isSpellable(const std::string& word) {
    return !word.empty() && std::all_of(word.begin(), word.end(), [](unsigned char c) {
        return std::isalnum(c) || c == ' ';
    });
}

// Steps after which the script goes on at once (nothing to watch or answer).
constexpr int kStepsPerTurn = 64;

// Steps that change the card, the feedback or the question: they wait until what is there
// has been read.
bool replacesText(StepKind kind) {
    switch (kind) {
    case StepKind::View:
    case StepKind::Hand:
    case StepKind::Wait:
    case StepKind::Record:
        return false;
    default:
        return true;
    }
}

// Grace after an animation's expected end before the lesson goes on without the player's
// finished() (a user who replaced the animation meanwhile).
constexpr int kPresentationGraceMs = 1500;

} // namespace

LessonSession::LessonSession(Session* session, QObject* parent)
    : QObject(parent), m_session(session) {
    m_timer.setSingleShot(true);
    connect(&m_timer, &QTimer::timeout, this, [this] {
        if (m_waiting == Waiting::Presentation)
            schedule();
    });
    // The hand has shown the word or the animation: the lesson goes on.
    connect(m_session->player(), &AnimationPlayer::finished, this, [this] {
        if (m_waiting == Waiting::Presentation && !m_deferred &&
            (m_step.kind == StepKind::Spell || m_step.kind == StepKind::Play ||
             m_step.kind == StepKind::Show))
            schedule();
    });
    // The host reads the library: a lesson cannot outlive it.
    connect(m_session, &Session::libraryAboutToChange, this, &LessonSession::stop);
}

LessonSession::~LessonSession() {
    flushPending();
}

void LessonSession::setProgress(db::ProgressStore* store, std::int64_t student) {
    flushPending();
    m_store = store;
    m_student = student;
}

QString LessonSession::title() const {
    return m_run && m_run->info() ? qstr(m_run->info()->title) : QString();
}

bool LessonSession::awaitingAnswer() const {
    // The script may already wait in ask() while the question itself waits to be shown.
    return m_run && m_run->awaitingAnswer() && m_waiting == Waiting::Answer;
}

bool LessonSession::isPresenting() const {
    return m_run && m_waiting == Waiting::Presentation;
}

bool LessonSession::lettersPoseTheHand() const {
    return awaitingAnswer() && m_step.kind == StepKind::Reproduce;
}

double LessonSession::readingSeconds(qsizetype characters) {
    if (characters <= 0)
        return 0;
    // About 15 characters a second (a slow reader of a second language), with a floor for a
    // glance and a ceiling so that a long note does not stall the lesson.
    return std::clamp(1.5 + double(characters) / 15.0, 2.0, 12.0);
}

Status LessonSession::startFile(const QString& path) {
    const std::string file = path.toStdString();
    auto source = scripting::readLessonSource(file);
    if (!source) {
        const Error e{file + ":1: " + source.error().message};
        emit failed(qstr(e.message));
        return e;
    }
    return startSource(*source, file);
}

Status LessonSession::startSource(const std::string& source, const std::string& fileName) {
    stop();
    auto host = std::make_unique<LibraryHost>(m_session->library());
    scripting::RunOptions options;
    options.seed = m_seed ? *m_seed : std::uint64_t(QDateTime::currentMSecsSinceEpoch());
    auto run = scripting::LessonRun::load(source, fileName, *host, options);
    if (!run) {
        emit failed(qstr(run.error().message));
        return run.error();
    }
    return begin(std::move(run).value(), std::move(host));
}

Status LessonSession::startReview(const std::vector<std::string>& items) {
    if (items.empty())
        return Error{"nothing to review: every item has been answered right recently"};
    LibraryHost probe(m_session->library());
    std::string lua = std::string("lesson { title = ") + luaString(kReviewTitle) +
                      ", level = 0 }\nlocal n = " + std::to_string(items.size()) + "\n";
    int i = 0;
    for (const std::string& item : items) {
        const std::string progress = luaString("Review " + std::to_string(++i) + " of ") + " .. n";
        // The progress line is said before the item, so that it names nothing shown.
        if (probe.codeOf(item))
            lua += "say(" + progress + ")\nshow(" + luaString(item) +
                   ")\nask(\"What is this?\", " + luaString(item) + ")\n";
        else if (isSpellable(item))
            lua += "say(" + progress + ")\nspell(" + luaString(item) +
                   ", 2)\nask(\"Which word?\", " + luaString(item) + ")\n";
        // Anything else (an entry since deleted) cannot be shown: it stays in the queue.
    }
    return startSource(lua, "review.lua");
}

Status LessonSession::begin(std::unique_ptr<scripting::LessonRun> run,
                            std::unique_ptr<LibraryHost> host) {
    m_host = std::move(host);
    m_run = std::move(run);
    m_ok = m_asked = 0;
    m_lastLettersPerSecond = 0;
    m_lastShown = Step{};
    m_deferred.reset();
    m_readUntil = {};
    m_revealed = false;
    setCard({});
    setFeedback({});
    m_wasLooping = m_session->player()->isLooping();
    m_session->setLooping(false); // the lesson goes on at the end of each animation
    emit scoreChanged(0, 0);
    schedule();
    return Ok{};
}

void LessonSession::stop() {
    if (!m_run)
        return;
    flushPending();
    end();
}

void LessonSession::end() {
    const bool letters = lettersPoseTheHand();
    m_timer.stop();
    m_waiting = Waiting::Nothing;
    m_deferred.reset();
    m_run.reset();
    m_host.reset();
    m_session->setLooping(m_wasLooping);
    if (letters)
        emit handInputChanged(false);
}

void LessonSession::schedule() {
    m_waiting = Waiting::Nothing;
    m_timer.stop();
    if (m_scheduled)
        return;
    m_scheduled = true;
    QTimer::singleShot(0, this, [this] {
        m_scheduled = false;
        pump();
    });
}

double LessonSession::readingLeft() const {
    const auto left = std::chrono::duration<double>(m_readUntil - Clock::now()).count();
    return std::max(0.0, left);
}

void LessonSession::hold(double seconds) {
    const auto until =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(std::max(0.0, seconds * m_readingScale)));
    m_readUntil = std::max(m_readUntil, until);
}

// Takes steps until one must be watched, read or answered; a long run of steps that need
// none of that yields to the event loop now and then.
void LessonSession::pump() {
    for (int n = 0; m_run && m_waiting == Waiting::Nothing; ++n) {
        if (n == kStepsPerTurn) {
            schedule();
            return;
        }
        Step s;
        if (m_deferred) {
            s = std::move(*m_deferred);
            m_deferred.reset();
        } else {
            s = m_run->next();
        }
        if (s.kind == StepKind::Failed) {
            flushPending();
            const QString message = qstr(s.error.message);
            end();
            emit failed(message);
            return;
        }
        if (s.kind == StepKind::Record) {
            record(s);
            continue;
        }
        take(s);
    }
}

// A step that would replace text not yet read waits for it (next() ends the wait).
void LessonSession::take(const Step& s) {
    if (replacesText(s.kind)) {
        if (const double left = readingLeft(); left > 0) {
            m_deferred = s;
            m_waiting = Waiting::Presentation;
            m_timer.start(int(std::ceil(left * 1000)));
            return;
        }
    }
    if (s.kind == StepKind::Finished) {
        finish();
        return;
    }
    flushPending();
    if (m_targetShown) {
        m_targetShown = false;
        emit targetHidden();
    }
    m_step = s;
    present(m_step);
    emit stepShown(m_step);
    if (lettersPoseTheHand())
        emit handInputChanged(true);
}

void LessonSession::finish() {
    flushPending();
    const QString lessonTitle = title();
    const int ok = m_ok, asked = m_asked;
    end();
    if (m_store && m_student)
        if (m_store->finishLesson(m_student, lessonTitle.toStdString(), ok, asked, now()))
            emit progressSaved();
    setCard(asked > 0 ? tr("Lesson complete. You answered %1 of %2 right.").arg(ok).arg(asked)
                      : tr("Lesson complete."));
    emit finished(ok, asked);
}

void LessonSession::setCard(const QString& text) {
    if (text == m_card)
        return;
    m_card = text;
    emit cardChanged(m_card);
}

void LessonSession::setFeedback(const QString& text) {
    if (text == m_feedback)
        return;
    m_feedback = text;
    emit feedbackChanged(m_feedback);
}

// Shows a step through the session; true when the lesson must wait for it.
bool LessonSession::present(const Step& s) {
    const QString text = qstr(s.text);
    switch (s.kind) {
    case StepKind::View:
        emit viewRequested(text);
        return false;
    case StepKind::Hand:
        emit handRequested(text);
        return false;
    case StepKind::Say:
        setCard(text);
        hold(readingSeconds(text.size()));
        return false;
    case StepKind::Show:
        m_lastShown = s;
        m_revealed = false;
        setCard(text);
        setFeedback({});
        hold(readingSeconds(text.size()));
        m_session->showMotion(s.motion, tr("Lesson step"));
        if (s.motion.isAnimation()) {
            m_waiting = Waiting::Presentation;
            m_timer.start(int(s.motion.animation().duration() * 1000) + kPresentationGraceMs);
            return true;
        }
        return false;
    case StepKind::Spell:
    case StepKind::Play: {
        m_lastShown = s;
        m_revealed = false;
        setCard(text);
        setFeedback({});
        hold(readingSeconds(text.size()));
        if (s.kind == StepKind::Spell)
            m_lastLettersPerSecond = s.lettersPerSecond;
        playLastShown(s.lettersPerSecond, 1, false);
        m_waiting = Waiting::Presentation;
        // The player's finished() goes on; the timer only guards against an animation the
        // user replaced by something else meanwhile.
        m_timer.start(int(s.seconds / std::max(s.speed, 0.25) * 1000) + kPresentationGraceMs);
        return true;
    }
    case StepKind::Wait:
        m_waiting = Waiting::Presentation;
        m_timer.start(int(s.seconds * 1000));
        return true;
    case StepKind::Reproduce:
        // The student builds the shape from neutral, the way its code counts; the target is
        // not on the hand until the answer.
        setFeedback({});
        m_session->changePose(neutralPose(), paperProfile(), tr("Lesson step"));
        m_waiting = Waiting::Answer;
        return true;
    case StepKind::Ask:
    case StepKind::Choose:
        setFeedback({});
        m_waiting = Waiting::Answer;
        return true;
    default:
        return false;
    }
}

// Puts the last shown step on the hand again; true when it is an animation to wait for.
bool LessonSession::playLastShown(double lettersPerSecond, double speed, bool captioned) {
    const Step& s = m_lastShown;
    switch (s.kind) {
    case StepKind::Spell: {
        const double clampedLettersPerSecond = clampLessonLettersPerSecond(lettersPerSecond);
        Spelling spelling;
        if (std::abs(clampedLettersPerSecond - s.lettersPerSecond) < 1e-9 &&
            s.motion.isAnimation()) {
            spelling.animation = s.motion.animation();
            spelling.letters = s.letters;
        } else {
            LibraryHost fallback(m_session->library());
            scripting::LessonHost& host = m_host ? *m_host : fallback;
            auto spelled = scripting::spellForLesson(s.subject, clampedLettersPerSecond, host);
            if (!spelled)
                return false;
            spelling = std::move(spelled).value();
        }
        m_session->playSpelling(std::move(spelling), qstr(s.subject).toUpper(), captioned);
        return true;
    }
    case StepKind::Play:
        m_session->showMotion(s.motion, tr("Lesson step"));
        m_session->setSpeed(s.speed * speed);
        return s.motion.isAnimation();
    case StepKind::Show:
        m_session->showMotion(s.motion, tr("Lesson step"));
        return s.motion.isAnimation();
    default:
        return false;
    }
}

std::optional<Grade> LessonSession::answer(const QString& text) {
    if (!awaitingAnswer())
        return std::nullopt;
    const QByteArray utf8 = text.trimmed().toUtf8();
    std::optional<Grade> g = m_run->answer(std::string_view(utf8.constData(), utf8.size()));
    if (g)
        onAnswered(*g);
    return g;
}

std::optional<Grade> LessonSession::checkPose() {
    if (!awaitingAnswer() || m_step.kind != StepKind::Reproduce)
        return std::nullopt;
    std::optional<Grade> g = m_run->reproduced(m_session->pose());
    if (g)
        onAnswered(*g);
    return g;
}

QString LessonSession::feedbackFor(const Grade& g, const Step& question) {
    if (question.kind == StepKind::Reproduce) {
        const QString shape = qstr(question.subject);
        QString line = g.ok        ? tr("\u2714 Right: that is %1").arg(shape)
                       : g.skipped ? tr("\u2718 Skipped: the shape was %1").arg(shape)
                                   : tr("\u2718 Not quite %1").arg(shape);
        if (!g.hint.empty())
            line += QStringLiteral(" (%1)").arg(qstr(g.hint));
        return line;
    }
    const QString expected = qstr(g.expected);
    if (g.ok)
        return tr("\u2714 Right: %1").arg(expected);
    if (g.skipped)
        return tr("\u2718 Skipped: it was %1").arg(expected);
    return tr("\u2718 Not quite: it was %1, you answered \u201c%2\u201d")
        .arg(expected, qstr(g.given));
}

void LessonSession::onAnswered(const Grade& g) {
    const bool wasReproduce = m_step.kind == StepKind::Reproduce;
    m_asked = m_run->questionsAsked();
    m_ok = m_run->questionsOk();
    db::Attempt a;
    a.at = now();
    a.lesson = title().toStdString();
    a.item = wasReproduce && !m_step.subject.empty() ? m_step.subject : g.expected;
    a.answer = g.given;
    a.ok = g.ok;
    a.lettersPerSecond = m_lastShown.kind == StepKind::Spell ? m_lastLettersPerSecond : 0;
    m_pending = std::make_unique<db::Attempt>(std::move(a));
    m_revealed = true;
    const QString feedback = feedbackFor(g, m_step);
    setFeedback(feedback);
    double held = readingSeconds(feedback.size());
    if (wasReproduce) {
        emit handInputChanged(false);
        m_targetShown = true;
        emit targetShown(m_step.motion.still());
    } else if (m_lastShown.kind == StepKind::Spell) {
        // The word again, its letters highlighted; slower after a miss.
        const double lettersPerSecond = g.ok ? m_lastLettersPerSecond : m_lastLettersPerSecond / 2;
        if (playLastShown(lettersPerSecond, 1, true))
            held = std::max(held, m_session->duration() + 0.3);
    }
    hold(held);
    emit answered(g);
    emit scoreChanged(m_ok, m_asked);
    schedule();
}

// record(item, ok, lps): completes the answer just given to the same item, else is an
// answer of its own.
void LessonSession::record(const Step& s) {
    if (m_pending && scripting::sameAnswer(m_pending->item, s.subject)) {
        m_pending->ok = s.ok;
        if (s.lettersPerSecond > 0)
            m_pending->lettersPerSecond = s.lettersPerSecond;
        flushPending();
        return;
    }
    flushPending();
    db::Attempt a;
    a.at = now();
    a.lesson = title().toStdString();
    a.item = s.subject;
    a.ok = s.ok;
    a.lettersPerSecond = s.lettersPerSecond;
    save(a);
}

void LessonSession::flushPending() {
    if (!m_pending)
        return;
    const std::unique_ptr<db::Attempt> a = std::move(m_pending);
    save(*a);
}

void LessonSession::save(const db::Attempt& a) {
    if (!m_store || !m_student || a.item.empty())
        return;
    if (m_store->recordAttempt(m_student, a))
        emit progressSaved();
}

void LessonSession::next() {
    if (m_waiting != Waiting::Presentation)
        return;
    m_readUntil = {};
    if (!m_deferred)
        m_session->pause();
    schedule();
}

void LessonSession::replay(double lettersPerSecond, double speed) {
    if (!playLastShown(lettersPerSecond, speed, m_revealed))
        return;
    if (m_waiting == Waiting::Presentation && !m_deferred) // goes on when the replay has ended
        m_timer.start(int(m_session->duration() / std::max(speed, 0.25) * 1000) +
                      kPresentationGraceMs);
}

} // namespace hc
