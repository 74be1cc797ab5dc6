#pragma once
// Bone rescaling: the hand's overall size and the length of each digit, saved in QSettings.
// The view is given the scaled HandModel (HandView::setHandModel); codes are joint values,
// so the same code gives the same handshape on the rescaled hand.

#include "skeleton.h"

#include <QDialog>

#include <array>

class QDoubleSpinBox;

namespace hc {

/// Scale factors of the hand, 1 = the standard hand.
struct HandProportions {
    double overall = 1;
    std::array<double, kDigitCount> digit{1, 1, 1, 1, 1}; ///< phalanges of thumb..pinky

    static constexpr double kMin = 0.5;
    static constexpr double kMax = 1.6;

    /// The standard hand scaled by these factors (values clamped into kMin..kMax).
    HandModel toModel() const;
    bool isStandard() const;
    /// From QSettings ("hand/..."); the standard hand when nothing was saved.
    static HandProportions load();
    void save() const;
    bool operator==(const HandProportions&) const = default;
};

class ProportionsDialog : public QDialog {
    Q_OBJECT
public:
    explicit ProportionsDialog(const HandProportions& proportions, QWidget* parent = nullptr);
    HandProportions proportions() const;

private:
    void setValues(const HandProportions& p);

    QDoubleSpinBox* m_overall;
    std::array<QDoubleSpinBox*, kDigitCount> m_digits{};
};

} // namespace hc
