#pragma once
// Student mode's lesson player: the lesson card (what the lesson says), the word being spelled
// once it may be shown (its current letter highlighted), the question with an answer box or
// choice buttons, the feedback and the score, a speed slider with replay and slow replay, and
// Next. Widgets only: what is shown and when comes from LessonSession
// (app/session/lessonsession.h), the hand from the Session.
//
// Keys: Enter checks an answer (and, once answered, moves on from the focused Next button);
// F5 replays, Shift+F5 replays at half speed, F8 moves on (Next).

#include "lesson_step.h"

#include <QWidget>

class QAction;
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
    QPushButton* replayButton() const { return m_replay; }
    QPushButton* slowReplayButton() const { return m_slowReplay; }
    QPushButton* nextButton() const { return m_next; }
    QPushButton* stopButton() const { return m_close; }
    QSlider* lettersPerSecondSlider() const { return m_lettersPerSecondSlider; }
    /// Replay (F5), slow replay (Shift+F5) and Next (F8), for the window's menus.
    QList<QAction*> keyActions() const;
    /// The choice buttons of the current multiple-choice question.
    QList<QPushButton*> choiceButtons() const { return m_choices; }
    QString feedbackText() const;
    QString scoreText() const;
    QString captionText() const;
    QString questionText() const;
    /// The error of a lesson that failed ("" when none).
    QString errorText() const;
    /// The letters per second the slider sets (the lessons' range, fingerspelling.h).
    double lettersPerSecond() const;
    void setLettersPerSecond(double lettersPerSecond);
    /// Answers the current question from the answer box (a reproduce question with an empty
    /// box is checked on the hand).
    void submit();

signals:
    /// The student wants the lesson list back (after the end, an error, or to stop).
    void closeRequested();

private:
    void onStep(const scripting::Step& step);
    void onAnswered(const scripting::Grade& grade);
    void onFinished(int ok, int asked);
    void onFailed(const QString& message);
    void clearChoices();
    void updateCaption();
    void updateLettersPerSecondLabel();
    void updateButtons();

    Session* m_session;
    LessonSession* m_lesson;
    QLabel* m_title;
    QLabel* m_score;
    QLabel* m_say;
    QLabel* m_word;
    QSlider* m_lettersPerSecondSlider;
    QLabel* m_lettersPerSecondLabel;
    QPushButton* m_replay;
    QPushButton* m_slowReplay;
    QPushButton* m_next;
    QAction* m_replayAction;
    QAction* m_slowReplayAction;
    QAction* m_nextAction;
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
