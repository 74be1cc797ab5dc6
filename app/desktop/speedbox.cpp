#include "speedbox.h"

#include "animationplayer.h"

#include <QComboBox>

namespace hc {

QComboBox* makeSpeedBox(QWidget* parent, const QString& tip) {
    auto* box = new QComboBox(parent);
    for (double s : AnimationPlayer::kSpeedChoices) {
        box->addItem(QStringLiteral("%1\u00d7").arg(s), s);
        if (s == 1.0)
            box->setCurrentIndex(box->count() - 1);
    }
    box->setToolTip(tip);
    return box;
}

} // namespace hc
