#include "proportionsdialog.h"

#include "qtext.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QPushButton>
#include <QSettings>

#include <algorithm>
#include <cmath>

namespace hc {

namespace {

double clampScale(double v) {
    return std::isfinite(v) ? std::clamp(v, HandProportions::kMin, HandProportions::kMax) : 1.0;
}

QString digitKey(Digit d) {
    return QStringLiteral("hand/%1").arg(qstr(digitName(d)));
}

} // namespace

HandModel HandProportions::toModel() const {
    HandModel model = HandModel::standard();
    for (Digit d : kDigits) {
        const float f = float(clampScale(digit[std::size_t(d)]));
        const DigitJoints j = digitJoints(d);
        // The phalanges: the bones that end at the mid and end joints and at the tip.
        for (int level = 1; level <= 3; ++level)
            model.scaleBone(idx(j.at(level)), f);
    }
    model.scale(float(clampScale(overall)));
    return model;
}

bool HandProportions::isStandard() const {
    return *this == HandProportions{};
}

HandProportions HandProportions::load() {
    QSettings settings;
    HandProportions p;
    p.overall = clampScale(settings.value(QStringLiteral("hand/overall"), 1.0).toDouble());
    for (Digit d : kDigits)
        p.digit[std::size_t(d)] = clampScale(settings.value(digitKey(d), 1.0).toDouble());
    return p;
}

void HandProportions::save() const {
    QSettings settings;
    settings.setValue(QStringLiteral("hand/overall"), overall);
    for (Digit d : kDigits)
        settings.setValue(digitKey(d), digit[std::size_t(d)]);
}

ProportionsDialog::ProportionsDialog(const HandProportions& proportions, QWidget* parent)
    : QDialog(parent) {
    setWindowTitle(tr("Hand proportions"));
    auto* form = new QFormLayout(this);
    auto makeSpin = [this] {
        auto* s = new QDoubleSpinBox(this);
        s->setRange(HandProportions::kMin * 100, HandProportions::kMax * 100);
        s->setDecimals(0);
        s->setSingleStep(5);
        s->setSuffix(QStringLiteral(" %"));
        return s;
    };
    m_overall = makeSpin();
    form->addRow(tr("Overall size:"), m_overall);
    for (Digit d : kDigits) {
        QString name = qstr(digitName(d));
        name[0] = name[0].toUpper();
        m_digits[std::size_t(d)] = makeSpin();
        form->addRow(tr("%1 length:").arg(name), m_digits[std::size_t(d)]);
    }
    auto* buttons = new QDialogButtonBox(
        QDialogButtonBox::Ok | QDialogButtonBox::Cancel | QDialogButtonBox::RestoreDefaults, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(buttons->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, this,
            [this] { setValues({}); });
    form->addRow(buttons);
    setValues(proportions);
}

void ProportionsDialog::setValues(const HandProportions& p) {
    m_overall->setValue(clampScale(p.overall) * 100);
    for (Digit d : kDigits)
        m_digits[std::size_t(d)]->setValue(clampScale(p.digit[std::size_t(d)]) * 100);
}

HandProportions ProportionsDialog::proportions() const {
    HandProportions p;
    p.overall = m_overall->value() / 100;
    for (Digit d : kDigits)
        p.digit[std::size_t(d)] = m_digits[std::size_t(d)]->value() / 100;
    return p;
}

} // namespace hc
