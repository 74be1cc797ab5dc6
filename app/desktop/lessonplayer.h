#pragma once
// Student mode's lesson player: captions, the word being spelled with its current letter
// highlighted, a speed slider with replay and slow replay, the question with an answer box or
// choice buttons, immediate feedback and the score. Widgets only: the lesson is driven by
// LessonSession (app/session/lessonsession.h) and the hand by the Session.

#include "lesson_step.h"

#include <QWidget>

class QLabel;
class QLineEdit;
class QPushButton;
class QSlider;
class QHBoxLayout;

namespace hc {

class LessonSession;
class Session;

class LessonPlayer : public QWidget {
    Q_OBJECT
public:
    LessonPlayer(Session* session, LessonSession* lesson, QWidget* parent = nullptr);

    /// Clears the screen for a new lesson called `title`.
    void begin(const QString& title);
    /// The typed answer (or code) box and its button.
    QLineEdit* answerBox() const { return m_answer; }
    QPushButton* checkButton() const { return m_check; }
    /// The choice buttons of the current multiple-choice question.
    QList<QPushButton*> choiceButtons() const { return m_choices; }
    QString feedbackText() const;
    QString scoreText() const;
    QString captionText() const;
    /// The error of a lesson that failed ("" when none).
    QString errorText() const;
    /// The speed the slider sets, in letters per second (0.5 to 6).
    double lettersPerSecond() const;
    void setLettersPerSecond(double lps);

signals:
    /// The student wants the lesson list back (after the end, an error, or to stop).
    void closeRequested();

private:
    void onStep(const scripting::Step& step);
    void onAnswered(const scripting::Grade& grade);
    void onFinished(int right, int asked);
    void onFailed(const QString& message);
    void submit();
    void clearChoices();
    void updateCaption();
    void updateSpeedLabel();

    Session* m_session;
    LessonSession* m_lesson;
    QLabel* m_title;
    QLabel* m_score;
    QLabel* m_say;
    QLabel* m_word;
    QSlider* m_speed;
    QLabel* m_speedLabel;
    QPushButton* m_replay;
    QPushButton* m_slowReplay;
    QPushButton* m_skip;
    QLabel* m_question;
    QWidget* m_choiceBox;
    QHBoxLayout* m_choiceRow;
    QList<QPushButton*> m_choices;
    QWidget* m_answerRow;
    QLineEdit* m_answer;
    QPushButton* m_check;
    QLabel* m_feedback;
    QLabel* m_error;
    QPushButton* m_close;
};

} // namespace hc
