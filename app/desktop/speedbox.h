#pragma once
// The playback speed control of the desktop's transports (the main window's and the
// timeline's): AnimationPlayer::kSpeedChoices as "0.5x" items, 1x chosen.

class QComboBox;
class QString;
class QWidget;

namespace hc {

/// A combo box of the playback speeds (item data: the factor), at 1x, with `tip`.
QComboBox* makeSpeedBox(QWidget* parent, const QString& tip);

} // namespace hc
