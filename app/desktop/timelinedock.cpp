#include "timelinedock.h"

#include "animationauthoring.h"
#include "session.h"
#include "speedbox.h"
#include "timelinewidget.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSpinBox>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>

namespace hc {

namespace {

constexpr Interpolation kModes[] = {Interpolation::Flat, Interpolation::Linear,
                                    Interpolation::Stepped, Interpolation::Smooth};

QString interpolationLabel(Interpolation mode) {
    switch (mode) {
    case Interpolation::Flat:
        return TimelineDock::tr("Ease in and out");
    case Interpolation::Linear:
        return TimelineDock::tr("Linear");
    case Interpolation::Stepped:
        return TimelineDock::tr("Stepped (no motion)");
    case Interpolation::Smooth:
        return TimelineDock::tr("Smooth curve");
    }
    return {};
}

QString interpolationTip(Interpolation mode) {
    switch (mode) {
    case Interpolation::Flat:
        return TimelineDock::tr("The hand moves smoothly from key to key, slowing into each key "
                                "and starting gently from it (\u201cflat\u201d in files)");
    case Interpolation::Linear:
        return TimelineDock::tr("Constant speed between keys, turning sharply at each key");
    case Interpolation::Stepped:
        return TimelineDock::tr("Holds each key until the next: the hand jumps, no motion between");
    case Interpolation::Smooth:
        return TimelineDock::tr("One smooth curve through the keys, without stopping at them");
    }
    return {};
}

QToolButton* toolButton(const QString& text, const QString& tip, QWidget* parent) {
    auto* b = new QToolButton(parent);
    b->setText(text);
    b->setToolTip(tip);
    b->setToolButtonStyle(Qt::ToolButtonTextOnly);
    return b;
}

} // namespace

TimelineDock::TimelineDock(AnimationAuthoring* authoring, QWidget* parent)
    : QDockWidget(tr("Timeline"), parent), m_authoring(authoring) {
    setObjectName(QStringLiteral("timelineDock"));
    auto* box = new QWidget(this);
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(6, 2, 6, 4);
    layout->setSpacing(3);

    auto* row = new QHBoxLayout;
    row->setSpacing(6);
    m_play = new QToolButton(box);
    m_play->setAutoRaise(true);
    row->addWidget(m_play);
    row->addWidget(new QLabel(tr("Frame:"), box));
    m_frame = new QSpinBox(box);
    m_frame->setRange(0, int(kMaxFrame));
    row->addWidget(m_frame);
    auto* key = toolButton(tr("Key pose"), tr("Key the pose shown at the current frame"), box);
    auto* duplicate = toolButton(tr("Duplicate"), tr("Copy the selected key after the last one"), box);
    auto* remove = toolButton(tr("Delete"), tr("Delete the selected key"), box);
    auto* clear = toolButton(tr("New"), tr("Start a new animation"), box);
    for (QToolButton* b : {key, duplicate, remove, clear})
        row->addWidget(b);
    row->addStretch(1);
    row->addWidget(new QLabel(tr("Interpolation:"), box));
    m_interpolation = new QComboBox(box);
    // The file format's names (flat, linear, ...) stay in files; the labels say what moves.
    for (Interpolation mode : kModes) {
        m_interpolation->addItem(interpolationLabel(mode), int(mode));
        m_interpolation->setItemData(m_interpolation->count() - 1, interpolationTip(mode),
                                     Qt::ToolTipRole);
    }
    m_interpolation->setToolTip(tr("How the hand moves between keys"));
    row->addWidget(m_interpolation);
    m_fps = new QDoubleSpinBox(box);
    m_fps->setRange(1, kMaxFps);
    m_fps->setDecimals(2);
    m_fps->setSuffix(tr(" fps"));
    row->addWidget(m_fps);
    m_speed = makeSpeedBox(box, tr("Playback speed"));
    row->addWidget(m_speed);
    m_loop = new QCheckBox(tr("Loop"), box);
    m_loop->setChecked(m_authoring->session()->player()->isLooping());
    row->addWidget(m_loop);
    layout->addLayout(row);

    m_timeline = new TimelineWidget(authoring, box);
    layout->addWidget(m_timeline);
    m_message = new QLabel(box);
    m_message->setStyleSheet(QStringLiteral("color: #c0392b;"));
    m_message->hide();
    layout->addWidget(m_message);
    setWidget(box);

    Session* session = m_authoring->session();
    connect(m_play, &QToolButton::clicked, this, &TimelineDock::togglePlaying);
    connect(key, &QToolButton::clicked, this, [this] {
        const Status s = m_authoring->keyCurrentPose();
        showMessage(s ? QString() : QString::fromStdString(s.error().describe()));
        if (s)
            m_timeline->selectKey(m_authoring->keyAt(m_authoring->currentFrame()));
    });
    connect(duplicate, &QToolButton::clicked, m_timeline, &TimelineWidget::duplicateSelected);
    connect(remove, &QToolButton::clicked, m_timeline, &TimelineWidget::deleteSelected);
    connect(clear, &QToolButton::clicked, m_authoring, &AnimationAuthoring::newAnimation);
    connect(m_timeline, &TimelineWidget::problem, this, &TimelineDock::showMessage);
    connect(m_frame, &QSpinBox::valueChanged, this,
            [this](int frame) { m_authoring->setCurrentFrame(frame); });
    connect(m_interpolation, &QComboBox::currentIndexChanged, this, [this] {
        m_authoring->setInterpolation(Interpolation(m_interpolation->currentData().toInt()));
    });
    connect(m_fps, &QDoubleSpinBox::editingFinished, this, [this] {
        const Status s = m_authoring->setFps(m_fps->value());
        showMessage(s ? QString() : QString::fromStdString(s.error().describe()));
    });
    connect(m_speed, &QComboBox::currentIndexChanged, this,
            [this, session] { session->setSpeed(m_speed->currentData().toDouble()); });
    connect(m_loop, &QCheckBox::toggled, session, &Session::setLooping);
    connect(session, &Session::playingChanged, this, &TimelineDock::updateControls);
    connect(session, &Session::animationChanged, this, &TimelineDock::updateControls);
    connect(m_authoring, &AnimationAuthoring::animationChanged, this, &TimelineDock::updateControls);
    connect(m_authoring, &AnimationAuthoring::currentFrameChanged, this, &TimelineDock::updateControls);
    updateControls();
}

void TimelineDock::togglePlaying() {
    Session* session = m_authoring->session();
    if (m_authoring->isPreviewing() && session->isPlaying())
        session->pause();
    else
        m_authoring->preview(true);
}

void TimelineDock::updateControls() {
    const Animation& a = m_authoring->animation();
    const bool playing = m_authoring->isPreviewing() && m_authoring->session()->isPlaying();
    m_play->setEnabled(a.size() > 1);
    m_play->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    m_play->setToolTip(playing ? tr("Pause the animation being authored")
                               : tr("Play the animation being authored"));
    const QSignalBlocker b1(m_frame), b2(m_fps), b3(m_interpolation);
    m_frame->setValue(int(m_authoring->currentFrame()));
    m_fps->setValue(a.fps());
    m_interpolation->setCurrentIndex(m_interpolation->findData(int(a.interpolation())));
    // What is being edited: a new animation, or the library entry opened for editing.
    const QString keys = a.size() == 1 ? tr("1 key") : tr("%1 keys").arg(a.size());
    setWindowTitle(m_authoring->entryName().isEmpty()
                       ? tr("Timeline \u2014 new animation, %1").arg(keys)
                       : tr("Timeline \u2014 editing \u201c%1\u201d, %2")
                             .arg(m_authoring->entryName(), keys));
}

QString TimelineDock::message() const {
    return m_message->isHidden() ? QString() : m_message->text();
}

void TimelineDock::showMessage(const QString& text) {
    m_message->setText(text);
    m_message->setVisible(!text.isEmpty());
}

} // namespace hc
