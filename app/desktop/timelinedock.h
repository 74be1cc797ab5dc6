#pragma once
// The timeline dock: the keys of the animation being authored (TimelineWidget) and its
// controls: play/pause, loop, speed (the session's player), frame rate, interpolation,
// and keying, deleting and duplicating keys.

#include <QDockWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QToolButton;

namespace hc {

class AnimationAuthoring;
class TimelineWidget;

class TimelineDock : public QDockWidget {
    Q_OBJECT
public:
    explicit TimelineDock(AnimationAuthoring* authoring, QWidget* parent = nullptr);

    TimelineWidget* timeline() const { return m_timeline; }
    QComboBox* interpolationBox() const { return m_interpolation; }
    QDoubleSpinBox* fpsBox() const { return m_fps; }
    /// Plays the authored animation from the cursor, or pauses it.
    void togglePlaying();
    /// The last message shown ("" when none).
    QString message() const;

private:
    void updateControls();
    void showMessage(const QString& text);

    AnimationAuthoring* m_authoring;
    TimelineWidget* m_timeline;
    QToolButton* m_play;
    QCheckBox* m_loop;
    QComboBox* m_speed;
    QDoubleSpinBox* m_fps;
    QComboBox* m_interpolation;
    QSpinBox* m_frame;
    QLabel* m_message;
};

} // namespace hc
