#pragma once
// The DOF panel: the 26 letters grouped by digit, what each key moves, its value in steps and
// degrees (or mm), and its anatomical range (core/hand/joint_limits.h); values past the range
// are shown in red.

#include "dof.h"
#include "skeleton.h"

#include <QDockWidget>

#include <array>

class QTreeWidget;
class QTreeWidgetItem;

namespace hc {

class Session;

class DofPanel : public QDockWidget {
    Q_OBJECT
public:
    explicit DofPanel(Session* session, BendOrder order, QWidget* parent = nullptr);

    /// The tree; letters typed while it has the focus pose the hand (see HotkeyFilter).
    QTreeWidget* tree() const { return m_tree; }
    /// The text of the value column of DOF `dof` (for tests).
    QString valueText(int dof) const;
    /// True when DOF `dof` is shown as past its range.
    bool isMarkedOutOfRange(int dof) const;

private:
    void showValues();

    Session* m_session;
    BendOrder m_order;
    QTreeWidget* m_tree;
    std::array<QTreeWidgetItem*, kDofCount> m_items{};
    // What each row shows: a key moves one DOF, so only its row is touched (each item change
    // makes the tree repaint and re-measure).
    struct Shown {
        int steps = 0;
        double angle = 0;
        bool out = false;
        bool valid = false;
    };
    std::array<Shown, kDofCount> m_shown{};
    int m_valueRoom = 0; ///< the widest value text (pixels) the value column has room for
};

/// What letter `dof` moves, in words: the joint its bend drives under `order`
/// ("index DIP flexion"), else its dofInfo name ("wrist roll").
QString dofMotion(int dof, BendOrder order);
/// Its anatomical range as text ("-10..90°", "free" when unbounded).
QString dofRangeText(int dof, BendOrder order);

} // namespace hc
