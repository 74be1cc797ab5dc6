#pragma once
// The timeline of the animation being authored: a frame ruler, the keys as marks at their
// frames, and the current-frame cursor. Click or drag on the ruler to scrub; click a key to
// select it, drag it to move it; Delete removes the selected key, Ctrl+D duplicates it.

#include <QWidget>

namespace hc {

class AnimationAuthoring;

class TimelineWidget : public QWidget {
    Q_OBJECT
public:
    explicit TimelineWidget(AnimationAuthoring* authoring, QWidget* parent = nullptr);

    /// Index of the selected key, or -1.
    int selectedKey() const { return m_selected; }
    void selectKey(int index);
    /// The x coordinate of a frame and the (whole) frame under an x coordinate.
    double xOfFrame(double frame) const;
    double frameAtX(double x) const;
    /// Frames the ruler spans (0 .. visibleFrames()).
    double visibleFrames() const;
    /// Deletes the selected key; false when none.
    bool deleteSelected();
    /// Duplicates the selected key after the last one and selects the copy.
    bool duplicateSelected();

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

signals:
    void selectionChanged(int index);
    /// An edit failed (e.g. a key dropped onto another): what to tell the user.
    void problem(const QString& message);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    int keyNear(double x) const;
    QRectF track() const;

    AnimationAuthoring* m_authoring;
    int m_selected = -1;
    int m_dragging = -1;     ///< key being dragged, or -1
    double m_dragFrame = -1; ///< where the dragged key would land
    bool m_scrubbing = false;
};

} // namespace hc
