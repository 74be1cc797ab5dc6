#include "timelinewidget.h"

#include "animationauthoring.h"

#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace hc {

namespace {

constexpr double kMargin = 14;    // pixels left and right of the ruler
constexpr double kKeyRadius = 7;  // half the width of a key's mark
constexpr double kMinFrames = 30; // the ruler always spans at least this many frames

// A tick spacing (in frames) that leaves at least `minPixels` between labels.
int tickStep(double pixelsPerFrame, double minPixels) {
    for (int step : {1, 2, 5, 10, 15, 30, 60, 120, 300, 600, 1500, 3000, 6000, 15000, 30000})
        if (step * pixelsPerFrame >= minPixels)
            return step;
    return 60000;
}

} // namespace

TimelineWidget::TimelineWidget(AnimationAuthoring* authoring, QWidget* parent)
    : QWidget(parent), m_authoring(authoring) {
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(false);
    setToolTip(tr("Click to move the cursor; drag a key to move it; Delete removes the "
                  "selected key, Ctrl+D duplicates it"));
    connect(m_authoring, &AnimationAuthoring::animationChanged, this, [this] {
        if (m_selected >= int(m_authoring->animation().size()))
            selectKey(int(m_authoring->animation().size()) - 1);
        update();
    });
    connect(m_authoring, &AnimationAuthoring::currentFrameChanged, this, [this] { update(); });
}

QSize TimelineWidget::sizeHint() const {
    return {600, 64};
}

QSize TimelineWidget::minimumSizeHint() const {
    return {200, 52};
}

void TimelineWidget::selectKey(int index) {
    if (index < -1 || index >= int(m_authoring->animation().size()))
        index = -1;
    if (index == m_selected)
        return;
    m_selected = index;
    emit selectionChanged(index);
    update();
}

double TimelineWidget::visibleFrames() const {
    const double last = std::max(m_authoring->animation().lastFrame(), m_authoring->currentFrame());
    // Room after the last key to place the next one.
    return std::max(kMinFrames, std::ceil((last * 1.25 + 10) / 10) * 10);
}

QRectF TimelineWidget::track() const {
    return QRectF(kMargin, 18, std::max(1.0, width() - 2 * kMargin), height() - 26);
}

double TimelineWidget::xOfFrame(double frame) const {
    const QRectF t = track();
    return t.left() + frame / visibleFrames() * t.width();
}

double TimelineWidget::frameAtX(double x) const {
    const QRectF t = track();
    const double f = (x - t.left()) / t.width() * visibleFrames();
    return std::clamp(std::round(f), 0.0, kMaxFrame);
}

int TimelineWidget::keyNear(double x) const {
    const auto& keys = m_authoring->animation().keys();
    int best = -1;
    double bestDistance = kKeyRadius + 2;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const double d = std::abs(xOfFrame(keys[i].frame) - x);
        if (d <= bestDistance) {
            best = int(i);
            bestDistance = d;
        }
    }
    return best;
}

bool TimelineWidget::deleteSelected() {
    if (m_selected < 0 || !m_authoring->deleteKey(std::size_t(m_selected)))
        return false;
    selectKey(std::min(m_selected, int(m_authoring->animation().size()) - 1));
    return true;
}

bool TimelineWidget::duplicateSelected() {
    if (m_selected < 0)
        return false;
    auto copy = m_authoring->duplicateKey(std::size_t(m_selected));
    if (!copy) {
        emit problem(QString::fromStdString(copy.error().describe()));
        return false;
    }
    selectKey(int(*copy));
    return true;
}

void TimelineWidget::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QPalette pal = palette();
    p.fillRect(rect(), pal.base());
    const QRectF t = track();
    p.fillRect(t, pal.alternateBase());

    // Ruler: ticks and frame numbers along the top.
    const double frames = visibleFrames();
    const int step = tickStep(t.width() / frames, 44);
    QFont small = font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    p.setFont(small);
    p.setPen(pal.color(QPalette::Mid));
    for (int f = 0; f <= frames; f += step) {
        const double x = xOfFrame(f);
        p.drawLine(QPointF(x, t.top()), QPointF(x, t.bottom()));
        p.drawText(QRectF(x - 30, 2, 60, 14), Qt::AlignCenter, QString::number(f));
    }

    // The animated span, then the keys as diamonds.
    const auto& keys = m_authoring->animation().keys();
    if (keys.size() > 1) {
        const QRectF span(QPointF(xOfFrame(keys.front().frame), t.center().y() - 2),
                          QPointF(xOfFrame(keys.back().frame), t.center().y() + 2));
        p.fillRect(span, pal.color(QPalette::Mid));
    }
    for (std::size_t i = 0; i < keys.size(); ++i) {
        double frame = keys[i].frame;
        if (int(i) == m_dragging && m_dragFrame >= 0)
            frame = m_dragFrame;
        const QPointF c(xOfFrame(frame), t.center().y());
        QPainterPath diamond;
        diamond.moveTo(c.x(), c.y() - kKeyRadius);
        diamond.lineTo(c.x() + kKeyRadius, c.y());
        diamond.lineTo(c.x(), c.y() + kKeyRadius);
        diamond.lineTo(c.x() - kKeyRadius, c.y());
        diamond.closeSubpath();
        const bool selected = int(i) == m_selected;
        p.setPen(QPen(selected ? pal.color(QPalette::Highlight).darker(150) : QColor(60, 60, 60),
                      1.2));
        p.setBrush(selected ? pal.color(QPalette::Highlight) : QColor(0xf0, 0xb4, 0x29));
        p.drawPath(diamond);
    }

    // The current-frame cursor.
    const double cx = xOfFrame(m_authoring->currentFrame());
    p.setPen(QPen(QColor(0xc0, 0x39, 0x2b), 2));
    p.drawLine(QPointF(cx, t.top() - 2), QPointF(cx, t.bottom()));
    p.setBrush(QColor(0xc0, 0x39, 0x2b));
    p.drawPolygon(QPolygonF({QPointF(cx - 5, t.top() - 7), QPointF(cx + 5, t.top() - 7),
                             QPointF(cx, t.top() - 1)}));
}

void TimelineWidget::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton)
        return;
    const double x = event->position().x();
    const int key = keyNear(x);
    selectKey(key);
    if (key >= 0) {
        m_dragging = key;
        m_dragFrame = m_authoring->animation().keys()[std::size_t(key)].frame;
    } else {
        m_scrubbing = true;
        m_authoring->setCurrentFrame(frameAtX(x));
    }
}

void TimelineWidget::mouseMoveEvent(QMouseEvent* event) {
    const double frame = frameAtX(event->position().x());
    if (m_dragging >= 0) {
        m_dragFrame = frame;
        update();
    } else if (m_scrubbing) {
        m_authoring->setCurrentFrame(frame);
    }
}

void TimelineWidget::mouseReleaseEvent(QMouseEvent*) {
    if (m_dragging >= 0) {
        const std::size_t key = std::size_t(m_dragging);
        const double to = m_dragFrame;
        m_dragging = -1;
        m_dragFrame = -1;
        if (key < m_authoring->animation().size() &&
            to != m_authoring->animation().keys()[key].frame) {
            if (Status s = m_authoring->moveKey(key, to); !s)
                emit problem(QString::fromStdString(s.error().describe()));
            else
                selectKey(m_authoring->keyAt(to));
        } else {
            m_authoring->setCurrentFrame(to); // a click on a key moves the cursor to it
        }
        update();
    }
    m_scrubbing = false;
}

void TimelineWidget::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) {
        deleteSelected();
    } else if (event->key() == Qt::Key_D && event->modifiers() & Qt::ControlModifier) {
        duplicateSelected();
    } else if (event->key() == Qt::Key_Left || event->key() == Qt::Key_Right) {
        const double d = event->key() == Qt::Key_Left ? -1 : 1;
        m_authoring->setCurrentFrame(std::max(0.0, m_authoring->currentFrame() + d));
    } else {
        QWidget::keyPressEvent(event);
    }
}

void TimelineWidget::contextMenuEvent(QContextMenuEvent* event) {
    const int key = keyNear(event->pos().x());
    if (key >= 0)
        selectKey(key);
    QMenu menu(this);
    QAction* set = menu.addAction(tr("Key the pose here"));
    QAction* duplicate = menu.addAction(tr("Duplicate key"));
    QAction* remove = menu.addAction(tr("Delete key"));
    duplicate->setEnabled(m_selected >= 0);
    remove->setEnabled(m_selected >= 0);
    QAction* chosen = menu.exec(event->globalPos());
    if (chosen == set) {
        m_authoring->setCurrentFrame(frameAtX(event->pos().x()));
        if (Status s = m_authoring->keyCurrentPose(); !s)
            emit problem(QString::fromStdString(s.error().describe()));
    } else if (chosen == duplicate) {
        duplicateSelected();
    } else if (chosen == remove) {
        deleteSelected();
    }
}

} // namespace hc
