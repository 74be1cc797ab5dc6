#include "lessonsession.h"

#include "libraryhost.h"
#include "session.h"

#include "progress.h"

#include "grading.h"
#include "lesson_files.h"

#include <QDateTime>

#include <algorithm>
#include <cctype>

namespace hc {

using scripting::Grade;
using scripting::Step;
using scripting::StepKind;

const char* const LessonSession::kReviewTitle = "Review";

namespace {

QString qstr(const std::string& s) {
    return QString::fromUtf8(s.data(), qsizetype(s.size()));
}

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
        if (m_waiting == Waiting::Presentation &&
            (m_step.kind == StepKind::Spell || m_step.kind == StepKind::Play))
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
    return m_run && m_run->awaitingAnswer();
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
        if (probe.codeOf(item))
            lua += "show(" + luaString(item) + ", " + progress + ")\nask(\"What is this?\", " +
                   luaString(item) + ")\n";
        else if (isSpellable(item))
            lua += "spell(" + luaString(item) + ", 2, " + progress + ")\nask(\"Which word?\", " +
                   luaString(item) + ")\n";
        // Anything else (an entry since deleted) cannot be shown: it stays in the queue.
    }
    return startSource(lua, "review.lua");
}

Status LessonSession::begin(std::unique_ptr<scripting::LessonRun> run,
                            std::unique_ptr<LibraryHost> host) {
    m_host = std::move(host);
    m_run = std::move(run);
    m_right = m_asked = 0;
    m_lastLps = 0;
    m_lastShown = Step{};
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
    m_timer.stop();
    m_waiting = Waiting::Nothing;
    m_run.reset();
    m_host.reset();
    m_session->setLooping(m_wasLooping);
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

// Takes steps until one must be watched or answered; a long run of steps that need neither
// yields to the event loop now and then.
void LessonSession::pump() {
    for (int n = 0; m_run && m_waiting == Waiting::Nothing; ++n) {
        if (n == kStepsPerTurn) {
            schedule();
            return;
        }
        Step s = m_run->next();
        if (s.kind == StepKind::Failed) {
            flushPending();
            const QString message = qstr(s.error.message);
            end();
            emit failed(message);
            return;
        }
        if (s.kind == StepKind::Finished) {
            flushPending();
            const QString lessonTitle = title();
            end();
            if (m_store && m_student)
                if (m_store->finishLesson(m_student, lessonTitle.toStdString(), m_right, m_asked,
                                          now()))
                    emit progressSaved();
            emit finished(m_right, m_asked);
            return;
        }
        if (s.kind == StepKind::Record) {
            record(s);
            continue;
        }
        flushPending();
        m_step = s;
        present(m_step);
        emit stepShown(m_step);
    }
}

// Shows a step through the session; true when the lesson must wait for it.
bool LessonSession::present(const Step& s) {
    switch (s.kind) {
    case StepKind::View:
        emit viewRequested(qstr(s.text));
        return false;
    case StepKind::Hand:
        emit handRequested(qstr(s.text));
        return false;
    case StepKind::Show:
        m_lastShown = s;
        m_session->changePose(s.motion.still(), paperProfile(), tr("Lesson: %1").arg(qstr(s.name)));
        return false;
    case StepKind::Spell:
    case StepKind::Play: {
        m_lastShown = s;
        if (s.kind == StepKind::Spell) {
            m_lastLps = s.lettersPerSecond;
            m_session->spell(qstr(s.name), s.lettersPerSecond);
        } else {
            m_session->applyText(qstr(s.code));
            m_session->setSpeed(s.speed);
        }
        m_waiting = Waiting::Presentation;
        // The player's finished() goes on; the timer only guards against an animation the
        // user replaced by something else meanwhile.
        m_timer.start(int(s.seconds / std::max(s.speed, 0.25) * 1000) + 1500);
        return true;
    }
    case StepKind::Wait:
        m_waiting = Waiting::Presentation;
        m_timer.start(int(s.seconds * 1000));
        return true;
    case StepKind::Ask:
    case StepKind::Choose:
    case StepKind::Reproduce:
        m_waiting = Waiting::Answer;
        return true;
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

void LessonSession::onAnswered(const Grade& g) {
    m_asked = m_run->questionsAsked();
    m_right = m_run->questionsRight();
    db::Attempt a;
    a.at = now();
    a.lesson = title().toStdString();
    a.item = m_step.kind == StepKind::Reproduce && !m_step.name.empty() ? m_step.name : g.expected;
    a.answer = g.given;
    a.right = g.right;
    a.lettersPerSecond = m_lastShown.kind == StepKind::Spell ? m_lastLps : 0;
    m_pending = std::make_unique<db::Attempt>(std::move(a));
    emit answered(g);
    emit scoreChanged(m_right, m_asked);
    schedule();
}

// record(item, ok, lps): completes the answer just given to the same item, else is an
// answer of its own.
void LessonSession::record(const Step& s) {
    if (m_pending && scripting::sameAnswer(m_pending->item, s.name)) {
        m_pending->right = s.right;
        if (s.lettersPerSecond > 0)
            m_pending->lettersPerSecond = s.lettersPerSecond;
        flushPending();
        return;
    }
    flushPending();
    db::Attempt a;
    a.at = now();
    a.lesson = title().toStdString();
    a.item = s.name;
    a.right = s.right;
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

void LessonSession::skipPresentation() {
    if (m_waiting != Waiting::Presentation)
        return;
    m_session->pause();
    schedule();
}

void LessonSession::replay(double lettersPerSecond, double speed) {
    const Step& s = m_lastShown;
    switch (s.kind) {
    case StepKind::Spell:
        m_session->spell(qstr(s.name), std::clamp(lettersPerSecond, 0.5, 6.0));
        break;
    case StepKind::Play:
        m_session->applyText(qstr(s.code));
        m_session->setSpeed(s.speed * speed);
        break;
    case StepKind::Show:
        m_session->changePose(s.motion.still(), paperProfile(), tr("Lesson: %1").arg(qstr(s.name)));
        break;
    default:
        return;
    }
    if (m_waiting == Waiting::Presentation) // the lesson goes on when the replay has ended
        m_timer.start(int(m_session->duration() / std::max(speed, 0.25) * 1000) + 1500);
}

} // namespace hc
