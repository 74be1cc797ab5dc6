#include "dofpanel.h"

#include "joint_limits.h"
#include "qtext.h"
#include "session.h"

#include <QFontDatabase>
#include <QHeaderView>
#include <QTreeWidget>

#include <cmath>

namespace hc {

namespace {

enum Column { Key, MotionColumn, Value, Range, ColumnCount };

QString unit(int dof) {
    return isTranslation(dof) ? QStringLiteral(" mm") : QStringLiteral("\u00b0");
}

QString number(double v) {
    return QString::number(v, 'g', 4);
}

} // namespace

QString dofMotion(int dof, BendOrder order) {
    // A bend names the joint it drives under the hand's order; the rest are order-free.
    const DofInfo& info = dofInfo(dof);
    const std::string_view name =
        info.kind == DofKind::Bend ? dofRange(dof, order).joint : info.name;
    return qstr(name);
}

QString dofRangeText(int dof, BendOrder order) {
    const DofRange r = dofRange(dof, order);
    if (!std::isfinite(r.min) || !std::isfinite(r.max))
        return QObject::tr("free");
    return QStringLiteral("%1..%2%3").arg(number(r.min), number(r.max), unit(dof));
}

DofPanel::DofPanel(Session* session, BendOrder order, QWidget* parent)
    : QDockWidget(tr("Degrees of freedom"), parent), m_session(session), m_order(order),
      m_tree(new QTreeWidget(this)) {
    setObjectName(QStringLiteral("dofPanel"));
    m_tree->setColumnCount(ColumnCount);
    m_tree->setHeaderLabels({tr("Key"), tr("Moves"), tr("Value"), tr("Range")});
    m_tree->setRootIsDecorated(false);
    m_tree->setUniformRowHeights(true);
    m_tree->setSelectionMode(QAbstractItemView::NoSelection);
    m_tree->setFont(QFontDatabase::systemFont(QFontDatabase::GeneralFont));
    // Sized to the contents once (below), not by the header on every change: a header that
    // resizes to its contents measures every row again whenever a value changes, on each key.
    m_tree->header()->setSectionResizeMode(QHeaderView::Interactive);
    m_tree->header()->setStretchLastSection(false);

    QTreeWidgetItem* group = nullptr;
    Digit current = Digit::Wrist;
    for (int i = 0; i < kDofCount; ++i) {
        const DofInfo& info = dofInfo(i);
        if (!group || info.digit != current) {
            current = info.digit;
            QString name = qstr(digitName(current));
            name[0] = name[0].toUpper();
            group = new QTreeWidgetItem(m_tree, {name});
            group->setFirstColumnSpanned(true);
            QFont bold = group->font(Key);
            bold.setBold(true);
            group->setFont(Key, bold);
            group->setFlags(Qt::ItemIsEnabled);
        }
        const QChar letter = QLatin1Char(info.letter);
        auto* item = new QTreeWidgetItem(group);
        item->setText(Key, QStringLiteral("%1 / %2").arg(letter, letter.toUpper()));
        item->setText(MotionColumn, dofMotion(i, order));
        item->setToolTip(
            MotionColumn, tr("'%1' moves it one step, '%2' one step back (%3)")
                        .arg(letter, letter.toUpper(),
                             qstr(info.name)));
        item->setText(Range, dofRangeText(i, order));
        item->setTextAlignment(Value, Qt::AlignRight | Qt::AlignVCenter);
        item->setFont(Key, QFontDatabase::systemFont(QFontDatabase::FixedFont));
        item->setFlags(Qt::ItemIsEnabled);
        m_items[std::size_t(i)] = item;
    }
    m_tree->expandAll();
    setWidget(m_tree);
    // The value column gets room for a wide value up front; showValues() widens it further
    // if a value ever needs more.
    const QString wide = QStringLiteral("-%1  (-888.8 mm)").arg(kMaxSteps);
    m_items[0]->setText(Value, wide);
    for (int c = 0; c < ColumnCount; ++c)
        m_tree->resizeColumnToContents(c);
    m_valueRoom = m_tree->fontMetrics().horizontalAdvance(wide);
    connect(session, &Session::anglesChanged, this, &DofPanel::showValues);
    showValues();
}

void DofPanel::showValues() {
    const PoseVector steps = m_session->shownPose();
    const JointAngles& angles = m_session->angles();
    for (int i = 0; i < kDofCount; ++i) {
        QTreeWidgetItem* item = m_items[std::size_t(i)];
        Shown& shown = m_shown[std::size_t(i)];
        const int s = steps[std::size_t(i)];
        const double angle = angles[std::size_t(i)];
        const DofRange r = dofRange(i, m_order);
        const bool out = angle < r.min || angle > r.max;
        if (!shown.valid || s != shown.steps || (s != 0 && angle != shown.angle)) {
            const QString text = s == 0 ? QStringLiteral("0")
                                        : QStringLiteral("%1%2  (%3%4)")
                                              .arg(s > 0 ? QStringLiteral("+") : QString())
                                              .arg(s)
                                              .arg(number(angle), unit(i));
            item->setText(Value, text);
            const int width = m_tree->fontMetrics().horizontalAdvance(text);
            if (width > m_valueRoom) {
                m_tree->resizeColumnToContents(Value);
                m_valueRoom = width;
            }
        }
        if (!shown.valid || out != shown.out) {
            const QBrush brush = out ? QBrush(QColor(0xc0, 0x39, 0x2b)) : QBrush();
            for (int c = 0; c < ColumnCount; ++c)
                item->setForeground(c, brush);
            item->setData(Value, Qt::UserRole, out);
        }
        shown = {s, angle, out, true};
    }
}

QString DofPanel::valueText(int dof) const {
    return m_items[std::size_t(dof)]->text(Value);
}

bool DofPanel::isMarkedOutOfRange(int dof) const {
    return m_items[std::size_t(dof)]->data(Value, Qt::UserRole).toBool();
}

} // namespace hc
