#include "lessonplayer.h"

#include "lessonsession.h"
#include "session.h"

#include <QFrame>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

#include <cmath>

namespace hc {
namespace {

using scripting::StepKind;

// The slider counts quarter letters per second: 2..24 is 0.5..6.
constexpr int kSliderSteps = 4;

QString qstr(const std::string& s) {
    return QString::fromUtf8(s.data(), qsizetype(s.size()));
}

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
    layout->setSpacing(8);

    auto* head = new QHBoxLayout;
    m_title = makeLabel(this, 1.25, true);
    head->addWidget(m_title, 1);
    m_score = makeLabel(this, 1.1, true);
    m_score->setWordWrap(false);
    m_score->setStyleSheet(QStringLiteral("color: #2c3e50; background: #ecf0f1; "
                                          "border-radius: 8px; padding: 3px 10px;"));
    head->addWidget(m_score);
    layout->addLayout(head);

    auto* card = new QFrame(this);
    card->setObjectName(QStringLiteral("captionCard"));
    card->setStyleSheet(QStringLiteral("#captionCard { background: #fbfcfd; border: 1px solid "
                                       "#d5dbe1; border-radius: 10px; }"));
    auto* cardLayout = new QVBoxLayout(card);
    cardLayout->setContentsMargins(14, 10, 14, 10);
    m_say = makeLabel(card, 1.15);
    m_say->setMinimumHeight(48);
    m_say->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    cardLayout->addWidget(m_say);
    m_word = makeLabel(card, 2.2, true);
    m_word->setTextFormat(Qt::RichText);
    m_word->setAlignment(Qt::AlignCenter);
    m_word->setMinimumHeight(44);
    cardLayout->addWidget(m_word);
    layout->addWidget(card);

    auto* speedRow = new QHBoxLayout;
    speedRow->addWidget(new QLabel(tr("Speed:"), this));
    m_speed = new QSlider(Qt::Horizontal, this);
    m_speed->setRange(2, 6 * kSliderSteps);
    m_speed->setValue(2 * kSliderSteps);
    m_speed->setToolTip(tr("Fingerspelling speed of replays, 0.5 to 6 letters per second"));
    speedRow->addWidget(m_speed, 1);
    m_speedLabel = new QLabel(this);
    m_speedLabel->setMinimumWidth(m_speedLabel->fontMetrics().horizontalAdvance("6.00 letters/s"));
    speedRow->addWidget(m_speedLabel);
    layout->addLayout(speedRow);

    auto* replayRow = new QHBoxLayout;
    m_replay = new QPushButton(tr("Replay"), this);
    m_slowReplay = new QPushButton(tr("Slow replay"), this);
    m_skip = new QPushButton(tr("Skip \u25b8"), this);
    m_replay->setToolTip(tr("Show the word or the movement again at the slider's speed"));
    m_slowReplay->setToolTip(tr("Show it again at half that speed"));
    m_skip->setToolTip(tr("Go on without waiting for the hand"));
    replayRow->addWidget(m_replay);
    replayRow->addWidget(m_slowReplay);
    replayRow->addStretch(1);
    replayRow->addWidget(m_skip);
    layout->addLayout(replayRow);

    m_question = makeLabel(this, 1.2, true);
    layout->addWidget(m_question);
    m_choiceBox = new QWidget(this);
    m_choiceRow = new QHBoxLayout(m_choiceBox);
    m_choiceRow->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_choiceBox);

    m_answerRow = new QWidget(this);
    auto* answerLayout = new QHBoxLayout(m_answerRow);
    answerLayout->setContentsMargins(0, 0, 0, 0);
    m_answer = new QLineEdit(m_answerRow);
    m_answer->setMaxLength(200);
    m_answer->setClearButtonEnabled(true);
    answerLayout->addWidget(m_answer, 1);
    m_check = new QPushButton(tr("Check"), m_answerRow);
    m_check->setDefault(true);
    answerLayout->addWidget(m_check);
    layout->addWidget(m_answerRow);

    m_feedback = makeLabel(this, 1.1, true);
    layout->addWidget(m_feedback);
    m_error = makeLabel(this, 1.0);
    m_error->setTextFormat(Qt::RichText);
    m_error->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_error->setStyleSheet(QStringLiteral("color: #922b21; background: #fdedec; border: 1px "
                                          "solid #e6b0aa; border-radius: 6px; padding: 8px;"));
    layout->addWidget(m_error);
    layout->addStretch(1);
    m_close = new QPushButton(tr("Stop lesson"), this);
    layout->addWidget(m_close, 0, Qt::AlignRight);

    connect(m_speed, &QSlider::valueChanged, this, &LessonPlayer::updateSpeedLabel);
    connect(m_replay, &QPushButton::clicked, this,
            [this] { m_lesson->replay(lettersPerSecond(), 1); });
    connect(m_slowReplay, &QPushButton::clicked, this,
            [this] { m_lesson->replay(std::max(0.5, lettersPerSecond() / 2), 0.5); });
    connect(m_skip, &QPushButton::clicked, m_lesson, &LessonSession::skipPresentation);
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
    connect(m_lesson, &LessonSession::scoreChanged, this, [this](int right, int asked) {
        m_score->setText(tr("Score %1/%2").arg(right).arg(asked));
    });
    connect(m_session, &Session::captionChanged, this, &LessonPlayer::updateCaption);
    begin({});
}

void LessonPlayer::begin(const QString& title) {
    m_title->setText(title);
    m_score->setText(tr("Score 0/0"));
    m_say->clear();
    m_word->clear();
    m_question->clear();
    m_question->hide();
    clearChoices();
    m_answerRow->hide();
    m_feedback->clear();
    m_error->hide();
    m_close->setText(tr("Stop lesson"));
    updateSpeedLabel();
}

double LessonPlayer::lettersPerSecond() const {
    return double(m_speed->value()) / kSliderSteps;
}

void LessonPlayer::setLettersPerSecond(double lps) {
    m_speed->setValue(int(std::lround(lps * kSliderSteps)));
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
QString LessonPlayer::errorText() const {
    return m_error->isHidden() ? QString() : m_error->text();
}

void LessonPlayer::updateSpeedLabel() {
    m_speedLabel->setText(tr("%1 letters/s").arg(lettersPerSecond(), 0, 'f', 2));
}

void LessonPlayer::clearChoices() {
    qDeleteAll(m_choices);
    m_choices.clear();
    m_choiceBox->hide();
}

void LessonPlayer::onStep(const scripting::Step& s) {
    if (m_title->text().isEmpty() || m_title->text() != m_lesson->title())
        m_title->setText(m_lesson->title());
    const QString text = qstr(s.text);
    switch (s.kind) {
    case StepKind::Say:
        m_say->setText(text);
        return;
    case StepKind::Show:
    case StepKind::Play:
        m_say->setText(text.isEmpty() ? qstr(s.name) : text);
        return;
    case StepKind::Spell:
        setLettersPerSecond(s.lettersPerSecond);
        if (!text.isEmpty())
            m_say->setText(text);
        return;
    case StepKind::Ask:
    case StepKind::Choose:
    case StepKind::Reproduce:
        break;
    default:
        return;
    }
    // A question: the answer box (typed, or a code for reproduce), or choice buttons.
    clearChoices();
    m_question->setText(s.kind == StepKind::Reproduce
                            ? tr("Make %1 with the letter keys, then press Check (or type its "
                                 "code).%2")
                                  .arg(qstr(s.name), text.isEmpty() ? "" : "\n" + text)
                            : text);
    m_question->show();
    m_answer->clear();
    m_answer->setPlaceholderText(s.kind == StepKind::Reproduce
                                     ? tr("leave empty to check the hand, or type a code")
                                     : tr("type your answer, then Enter"));
    m_answerRow->show();
    if (s.kind == StepKind::Choose) {
        for (std::size_t i = 0; i < s.choices.size(); ++i) {
            auto* b = new QPushButton(QStringLiteral("%1  %2").arg(i + 1).arg(qstr(s.choices[i])),
                                      m_choiceBox);
            b->setMinimumHeight(34);
            const QString choice = qstr(s.choices[i]);
            connect(b, &QPushButton::clicked, this, [this, choice] {
                m_answer->setText(choice);
                submit();
            });
            m_choiceRow->addWidget(b);
            m_choices.push_back(b);
        }
        m_choiceBox->show();
    }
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

void LessonPlayer::onAnswered(const scripting::Grade& g) {
    m_question->hide();
    m_answerRow->hide();
    clearChoices();
    if (g.right) {
        m_feedback->setStyleSheet(QStringLiteral("color: #1e8449;"));
        m_feedback->setText(tr("\u2714 Right: %1").arg(qstr(g.given)));
    } else {
        m_feedback->setStyleSheet(QStringLiteral("color: #c0392b;"));
        QString line = g.skipped ? tr("\u2718 Skipped") : tr("\u2718 Not quite");
        line += tr(" \u2014 the answer was %1").arg(qstr(g.expected));
        if (!g.hint.empty())
            line += QStringLiteral(" (%1)").arg(qstr(g.hint));
        m_feedback->setText(line);
    }
}

void LessonPlayer::onFinished(int right, int asked) {
    m_question->hide();
    m_answerRow->hide();
    clearChoices();
    m_say->setText(asked > 0
                       ? tr("Lesson complete. You answered %1 of %2 right.").arg(right).arg(asked)
                       : tr("Lesson complete."));
    m_close->setText(tr("Back to lessons"));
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
}

// The word being spelled, its current letter large and underlined.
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
}

} // namespace hc
