#include "lessonplayer.h"

#include "lessonsession.h"
#include "qtext.h"
#include "session.h"

#include <QAction>
#include <QFrame>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

#include "fingerspelling.h"

#include <algorithm>
#include <cmath>

namespace hc {
namespace {

using scripting::StepKind;

// The slider counts quarter letters per second over the lessons' range.
constexpr int kSliderSteps = 4;

QLabel* makeLabel(QWidget* parent, double scale, bool bold = false) {
    auto* label = new QLabel(parent);
    label->setWordWrap(true);
    QFont f = label->font();
    f.setPointSizeF(f.pointSizeF() * scale);
    f.setBold(bold);
    label->setFont(f);
    return label;
}

} // namespace

LessonPlayer::LessonPlayer(Session* session, LessonSession* lesson, QWidget* parent)
    : QWidget(parent), m_session(session), m_lesson(lesson) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(6);

    auto* head = new QHBoxLayout;
    m_title = makeLabel(this, 1.2, true);
    m_title->setObjectName(QStringLiteral("lessonTitle")); // the lesson's own, set before any item
    head->addWidget(m_title, 1);
    m_score = makeLabel(this, 1.1, true);
    m_score->setWordWrap(false);
    m_score->setObjectName(QStringLiteral("lessonScore"));
    m_score->setStyleSheet(QStringLiteral("color: #2c3e50; background: #ecf0f1; "
                                          "border-radius: 8px; padding: 3px 10px;"));
    head->addWidget(m_score, 0, Qt::AlignTop);
    layout->addLayout(head);

    // The lesson card: what the lesson says, the word once it may be shown, the question,
    // the answer and the feedback, in reading order.
    auto* card = new QFrame(this);
    card->setObjectName(QStringLiteral("lessonCard"));
    card->setStyleSheet(QStringLiteral("#lessonCard { background: #fbfcfd; border: 1px solid "
                                       "#d5dbe1; border-radius: 10px; }"));
    auto* cardLayout = new QVBoxLayout(card);
    cardLayout->setContentsMargins(12, 8, 12, 10);
    cardLayout->setSpacing(6);
    m_say = makeLabel(card, 1.15);
    m_say->setMinimumHeight(44);
    m_say->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    cardLayout->addWidget(m_say);
    m_word = makeLabel(card, 2.0, true);
    m_word->setTextFormat(Qt::RichText);
    m_word->setAlignment(Qt::AlignCenter);
    m_word->hide();
    cardLayout->addWidget(m_word);
    m_question = makeLabel(card, 1.15, true);
    cardLayout->addWidget(m_question);
    m_choiceBox = new QWidget(card);
    m_choiceRow = new QHBoxLayout(m_choiceBox);
    m_choiceRow->setContentsMargins(0, 0, 0, 0);
    cardLayout->addWidget(m_choiceBox);
    m_answerRow = new QWidget(card);
    auto* answerLayout = new QHBoxLayout(m_answerRow);
    answerLayout->setContentsMargins(0, 0, 0, 0);
    m_answer = new QLineEdit(m_answerRow);
    m_answer->setMaxLength(200);
    m_answer->setClearButtonEnabled(true);
    m_answer->setAccessibleName(tr("Your answer"));
    answerLayout->addWidget(m_answer, 1);
    m_check = new QPushButton(tr("Check"), m_answerRow);
    m_check->setToolTip(tr("Check the answer (Enter)"));
    answerLayout->addWidget(m_check);
    cardLayout->addWidget(m_answerRow);
    m_feedback = makeLabel(card, 1.1, true);
    cardLayout->addWidget(m_feedback);
    layout->addWidget(card);

    auto* replayRow = new QHBoxLayout;
    m_replay = new QPushButton(tr("Replay"), this);
    m_slowReplay = new QPushButton(tr("Slow replay"), this);
    m_next = new QPushButton(tr("Next \u25b8"), this);
    m_next->setAutoDefault(true); // Enter on the focused button moves on
    m_replay->setToolTip(tr("Show it again at the speed below (F5)"));
    m_slowReplay->setToolTip(tr("Show it again at half that speed (Shift+F5)"));
    m_next->setToolTip(tr("Go on without waiting (F8)"));
    replayRow->addWidget(m_replay);
    replayRow->addWidget(m_slowReplay);
    replayRow->addStretch(1);
    replayRow->addWidget(m_next);
    layout->addLayout(replayRow);

    auto* lettersPerSecondRow = new QHBoxLayout;
    auto* lettersPerSecondName = new QLabel(tr("Speed:"), this);
    lettersPerSecondRow->addWidget(lettersPerSecondName);
    m_lettersPerSecondSlider = new QSlider(Qt::Horizontal, this);
    m_lettersPerSecondSlider->setRange(int(std::lround(kLessonMinLettersPerSecond * kSliderSteps)),
                                       int(std::lround(kLessonMaxLettersPerSecond * kSliderSteps)));
    m_lettersPerSecondSlider->setValue(int(std::lround(kDefaultLettersPerSecond * kSliderSteps)));
    m_lettersPerSecondSlider->setToolTip(
        tr("Fingerspelling speed of replays, %1 to %2 letters per second")
            .arg(kLessonMinLettersPerSecond)
            .arg(kLessonMaxLettersPerSecond));
    m_lettersPerSecondSlider->setAccessibleName(tr("Replay speed"));
    lettersPerSecondName->setBuddy(m_lettersPerSecondSlider);
    lettersPerSecondRow->addWidget(m_lettersPerSecondSlider, 1);
    m_lettersPerSecondLabel = new QLabel(this);
    m_lettersPerSecondLabel->setObjectName(QStringLiteral("lessonSpeedValue"));
    m_lettersPerSecondLabel->setMinimumWidth(
        m_lettersPerSecondLabel->fontMetrics().horizontalAdvance("6.00 letters/s"));
    lettersPerSecondRow->addWidget(m_lettersPerSecondLabel);
    layout->addLayout(lettersPerSecondRow);

    m_error = makeLabel(this, 1.0);
    m_error->setTextFormat(Qt::RichText);
    m_error->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_error->setStyleSheet(QStringLiteral("color: #922b21; background: #fdedec; border: 1px "
                                          "solid #e6b0aa; border-radius: 6px; padding: 8px;"));
    layout->addWidget(m_error);
    layout->addStretch(1);
    m_close = new QPushButton(tr("Stop lesson"), this);
    layout->addWidget(m_close, 0, Qt::AlignRight);

    // Keyboard alone: the answer, Check, the choices, then replay, Next, speed and Stop.
    setTabOrder(m_answer, m_check);
    setTabOrder(m_check, m_replay);
    setTabOrder(m_replay, m_slowReplay);
    setTabOrder(m_slowReplay, m_next);
    setTabOrder(m_next, m_lettersPerSecondSlider);
    setTabOrder(m_lettersPerSecondSlider, m_close);

    auto makeKey = [this](const QString& text, const QKeySequence& key, auto slot) {
        auto* a = new QAction(text, this);
        a->setShortcut(key);
        a->setShortcutContext(Qt::WindowShortcut);
        connect(a, &QAction::triggered, this, slot);
        addAction(a); // active while the player is on screen
        return a;
    };
    const auto replay = [this] { m_lesson->replay(lettersPerSecond(), 1); };
    const auto slow = [this] { m_lesson->replay(lettersPerSecond() / 2, 0.5); };
    const auto next = [this] { m_lesson->next(); };
    m_replayAction = makeKey(tr("&Replay"), QKeySequence(Qt::Key_F5), replay);
    m_slowReplayAction = makeKey(tr("&Slow replay"), QKeySequence(Qt::SHIFT | Qt::Key_F5), slow);
    m_nextAction = makeKey(tr("&Next"), QKeySequence(Qt::Key_F8), next);

    connect(m_lettersPerSecondSlider, &QSlider::valueChanged, this,
            &LessonPlayer::updateLettersPerSecondLabel);
    connect(m_replay, &QPushButton::clicked, this, replay);
    connect(m_slowReplay, &QPushButton::clicked, this, slow);
    connect(m_next, &QPushButton::clicked, this, next);
    connect(m_answer, &QLineEdit::returnPressed, this, &LessonPlayer::submit);
    connect(m_check, &QPushButton::clicked, this, &LessonPlayer::submit);
    connect(m_close, &QPushButton::clicked, this, [this] {
        m_lesson->stop();
        emit closeRequested();
    });
    connect(m_lesson, &LessonSession::stepShown, this, &LessonPlayer::onStep);
    connect(m_lesson, &LessonSession::answered, this, &LessonPlayer::onAnswered);
    connect(m_lesson, &LessonSession::finished, this, &LessonPlayer::onFinished);
    connect(m_lesson, &LessonSession::failed, this, &LessonPlayer::onFailed);
    connect(m_lesson, &LessonSession::scoreChanged, this,
            [this](int ok, int asked) { m_score->setText(tr("Score %1/%2").arg(ok).arg(asked)); });
    connect(m_lesson, &LessonSession::cardChanged, m_say, &QLabel::setText);
    connect(m_lesson, &LessonSession::feedbackChanged, this, [this](const QString& text) {
        m_feedback->setText(text);
        m_feedback->setStyleSheet(text.startsWith(QChar(0x2714))
                                      ? QStringLiteral("color: #1e8449;")
                                      : QStringLiteral("color: #c0392b;"));
    });
    // The session's caption has a word only once it may be shown (LessonSession).
    connect(m_session, &Session::captionChanged, this, &LessonPlayer::updateCaption);
    begin({});
}

QList<QAction*> LessonPlayer::keyActions() const {
    return {m_replayAction, m_slowReplayAction, m_nextAction};
}

void LessonPlayer::begin(const QString& title) {
    m_title->setText(title);
    m_score->setText(tr("Score 0/0"));
    m_say->clear();
    m_word->clear();
    m_word->hide();
    m_question->clear();
    m_question->hide();
    clearChoices();
    m_answerRow->hide();
    m_feedback->clear();
    m_error->hide();
    m_close->setText(tr("Stop lesson"));
    updateLettersPerSecondLabel();
    updateButtons();
}

double LessonPlayer::lettersPerSecond() const {
    return double(m_lettersPerSecondSlider->value()) / kSliderSteps;
}

void LessonPlayer::setLettersPerSecond(double lettersPerSecond) {
    m_lettersPerSecondSlider->setValue(
        int(std::lround(clampLessonLettersPerSecond(lettersPerSecond) * kSliderSteps)));
}

QString LessonPlayer::feedbackText() const {
    return m_feedback->text();
}
QString LessonPlayer::scoreText() const {
    return m_score->text();
}
QString LessonPlayer::captionText() const {
    return m_say->text();
}
QString LessonPlayer::questionText() const {
    return m_question->isHidden() ? QString() : m_question->text();
}
QString LessonPlayer::errorText() const {
    return m_error->isHidden() ? QString() : m_error->text();
}

void LessonPlayer::updateLettersPerSecondLabel() {
    m_lettersPerSecondLabel->setText(tr("%1 letters/s").arg(lettersPerSecond(), 0, 'f', 2));
}

void LessonPlayer::updateButtons() {
    const bool running = m_lesson->isRunning();
    for (QWidget* w : {static_cast<QWidget*>(m_replay), static_cast<QWidget*>(m_slowReplay),
                       static_cast<QWidget*>(m_next)})
        w->setEnabled(running);
}

void LessonPlayer::clearChoices() {
    qDeleteAll(m_choices);
    m_choices.clear();
    m_choiceBox->hide();
}

void LessonPlayer::onStep(const scripting::Step& s) {
    if (m_title->text().isEmpty() || m_title->text() != m_lesson->title())
        m_title->setText(m_lesson->title());
    updateButtons();
    switch (s.kind) {
    case StepKind::Spell:
        setLettersPerSecond(s.lettersPerSecond);
        [[fallthrough]];
    case StepKind::Show:
    case StepKind::Play:
        m_question->hide();
        return;
    case StepKind::Ask:
    case StepKind::Choose:
    case StepKind::Reproduce:
        break;
    default:
        return;
    }
    // A question: the answer box (typed, or a code for reproduce), or choice buttons.
    const QString text = qstr(s.text);
    clearChoices();
    m_question->setText(
        s.kind == StepKind::Reproduce
            ? tr("Make %1 on the hand with the letter keys, then press Enter (or type its "
                 "code in the box).%2")
                  .arg(qstr(s.subject), text.isEmpty() ? QString() : "\n" + text)
            : text);
    m_question->show();
    m_answer->clear();
    m_answer->setPlaceholderText(s.kind == StepKind::Reproduce
                                     ? tr("empty: check the hand; or type a code")
                                     : tr("type your answer, then Enter"));
    m_answerRow->show();
    if (s.kind == StepKind::Choose) {
        QWidget* previous = m_check;
        for (std::size_t i = 0; i < s.choices.size(); ++i) {
            auto* b = new QPushButton(QStringLiteral("%1  %2").arg(i + 1).arg(qstr(s.choices[i])),
                                      m_choiceBox);
            b->setMinimumHeight(30);
            b->setAutoDefault(true);
            const QString choice = qstr(s.choices[i]);
            connect(b, &QPushButton::clicked, this, [this, choice] {
                m_answer->setText(choice);
                submit();
            });
            m_choiceRow->addWidget(b);
            m_choices.push_back(b);
            setTabOrder(previous, b);
            previous = b;
        }
        setTabOrder(previous, m_replay);
        m_choiceBox->show();
    }
    if (s.kind != StepKind::Reproduce) // a reproduce question's keys go to the hand
        m_answer->setFocus();
}

void LessonPlayer::submit() {
    if (!m_lesson->awaitingAnswer())
        return;
    const QString typed = m_answer->text().trimmed();
    if (m_lesson->step().kind == StepKind::Reproduce && typed.isEmpty())
        m_lesson->checkPose();
    else
        m_lesson->answer(typed);
}

void LessonPlayer::onAnswered(const scripting::Grade&) {
    m_question->hide();
    m_answerRow->hide();
    clearChoices();
    m_next->setFocus(); // Enter moves on
}

void LessonPlayer::onFinished(int, int) {
    m_question->hide();
    m_answerRow->hide();
    clearChoices();
    m_close->setText(tr("Back to lessons"));
    updateButtons();
    m_close->setFocus();
}

void LessonPlayer::onFailed(const QString& message) {
    m_question->hide();
    m_answerRow->hide();
    clearChoices();
    m_error->setText(tr("<b>This lesson stopped with an error.</b> Your answers so far are "
                        "saved.<pre>%1</pre>")
                         .arg(message.toHtmlEscaped()));
    m_error->show();
    m_close->setText(tr("Back to lessons"));
    updateButtons();
}

// The word being spelled, its current letter large and underlined: only while the session
// has a caption, which a lesson gives it only after the word was asked about.
void LessonPlayer::updateCaption() {
    const Caption caption = m_session->caption();
    QString html;
    for (qsizetype i = 0; i < caption.word.size(); ++i) {
        const QString c = QString(caption.word.at(i).toUpper()).toHtmlEscaped();
        html += i == caption.current
                    ? QStringLiteral("<span style='color:#1f6fb2'><u>%1</u></span>").arg(c)
                    : QStringLiteral("<span style='color:#aab4be'>%1</span>").arg(c);
    }
    m_word->setText(html);
    m_word->setVisible(!html.isEmpty());
}

} // namespace hc
