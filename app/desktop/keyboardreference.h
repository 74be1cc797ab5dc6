#pragma once
// Help -> Keyboard reference: the letter binding drawn on the hand (a neutral render with the
// joints-and-letters overlay, app/view/offscreenrender.h) beside the table of what each key
// moves, grouped by digit.

#include "skeleton.h"

#include <QDialog>

namespace hc {

class KeyboardReference : public QDialog {
    Q_OBJECT
public:
    explicit KeyboardReference(BendOrder order, QWidget* parent = nullptr);
    /// True when the picture of the hand could be rendered (else only the table is shown).
    bool hasPicture() const { return m_picture; }

private:
    bool m_picture = false;
};

} // namespace hc
