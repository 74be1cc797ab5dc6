#include "progressview.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace hc {
namespace {

const QColor kInk(0x2c, 0x3e, 0x50);
const QColor kGrid(0xe3, 0xe8, 0xed);
const QColor kMuted(0x7f, 0x8c, 0x8d);
const QColor kBlue(0x1f, 0x6f, 0xb2);

// A chart's frame: its title, and the plot rectangle inside.
QRectF drawFrame(QPainter& p, const QRectF& r, const QString& title, const QString& note) {
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(0xfb, 0xfc, 0xfd));
    p.drawRoundedRect(r, 8, 8);
    p.setPen(QColor(0xd5, 0xdb, 0xe1));
    p.setBrush(Qt::NoBrush);
    p.drawRoundedRect(r, 8, 8);
    QFont f = p.font();
    f.setBold(true);
    p.setFont(f);
    p.setPen(kInk);
    p.drawText(r.adjusted(10, 6, -10, 0), Qt::AlignLeft | Qt::AlignTop, title);
    f.setBold(false);
    p.setFont(f);
    p.setPen(kMuted);
    p.drawText(r.adjusted(10, 6, -10, 0), Qt::AlignRight | Qt::AlignTop, note);
    return r.adjusted(44, 28, -12, -22);
}

void drawGrid(QPainter& p, const QRectF& plot, double max, int lines, const QString& unit) {
    for (int i = 0; i <= lines; ++i) {
        const double y = plot.bottom() - plot.height() * i / lines;
        p.setPen(kGrid);
        p.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
        p.setPen(kMuted);
        p.drawText(QRectF(plot.left() - 44, y - 8, 38, 16), Qt::AlignRight | Qt::AlignVCenter,
                   QString::number(max * i / lines, 'g', 3) + unit);
    }
}

void drawEmpty(QPainter& p, const QRectF& plot, const QString& text) {
    p.setPen(kMuted);
    p.drawText(plot, Qt::AlignCenter | Qt::TextWordWrap, text);
}

void drawBars(QPainter& p, const QRectF& plot, const std::vector<ProgressFigures::Bar>& bars,
              double max, bool accuracy) {
    const double slot = plot.width() / std::max<std::size_t>(bars.size(), 1);
    for (std::size_t i = 0; i < bars.size(); ++i) {
        const auto& b = bars[i];
        const double h = max > 0 ? plot.height() * b.value / max : 0;
        const QRectF bar(plot.left() + slot * i + slot * 0.15, plot.bottom() - h, slot * 0.7, h);
        p.setPen(Qt::NoPen);
        p.setBrush(accuracy ? accuracyColor(b.value) : kBlue);
        p.drawRoundedRect(bar, 2, 2);
        p.setPen(kInk);
        p.drawText(QRectF(plot.left() + slot * i, plot.bottom() + 2, slot, 18), Qt::AlignCenter,
                   b.label);
        if (!accuracy && b.value > 0)
            p.drawText(QRectF(bar.left(), bar.top() - 16, bar.width(), 14), Qt::AlignCenter,
                       QString::number(int(b.value)));
    }
}

void drawLine(QPainter& p, const QRectF& plot, const std::vector<double>& ys, double max) {
    QPainterPath path;
    const double dx = ys.size() > 1 ? plot.width() / double(ys.size() - 1) : 0;
    std::vector<QPointF> points;
    for (std::size_t i = 0; i < ys.size(); ++i) {
        const QPointF pt(ys.size() > 1 ? plot.left() + dx * i : plot.center().x(),
                         plot.bottom() - plot.height() * ys[i] / max);
        points.push_back(pt);
        i == 0 ? path.moveTo(pt) : path.lineTo(pt);
    }
    p.setPen(QPen(kBlue, 2.2));
    p.setBrush(Qt::NoBrush);
    p.drawPath(path);
    p.setBrush(Qt::white);
    for (const QPointF& pt : points)
        p.drawEllipse(pt, 3.5, 3.5);
}

} // namespace

QColor accuracyColor(double a) {
    // red (0) through amber to green (1)
    return a >= 0.8   ? QColor(0x27, 0xae, 0x60)
           : a >= 0.5 ? QColor(0xf3, 0x9c, 0x12)
                      : QColor(0xc0, 0x39, 0x2b);
}

ProgressView::ProgressView(QWidget* parent) : QWidget(parent) {
    setMinimumSize(320, 480);
}

void ProgressView::setFigures(ProgressFigures figures, const QString& student) {
    m_figures = std::move(figures);
    m_student = student;
    update();
}

void ProgressView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF all = QRectF(rect()).adjusted(2, 2, -2, -2);
    const double gap = 10;
    const double h = (all.height() - 2 * gap) / 3;
    const ProgressFigures& f = m_figures;

    // 1. accuracy per letter
    QRectF r(all.left(), all.top(), all.width(), h);
    QString note =
        f.answers > 0
            ? tr("%1 answers, %2% right").arg(f.answers).arg(int(100.0 * f.ok / f.answers + 0.5))
            : QString();
    QRectF plot = drawFrame(p, r, tr("Accuracy per letter"), note);
    if (f.letterAccuracy.empty()) {
        drawEmpty(p, plot, tr("Answer questions about letters to see how often you are right."));
    } else {
        drawGrid(p, plot, 100, 4, "%");
        drawBars(p, plot, f.letterAccuracy, 1.0, true); // values 0..1, the grid in %
    }

    // 2. speed reached over time
    r.translate(0, h + gap);
    const double best = f.lettersPerSecond.empty() ? 0 : *std::max_element(f.lettersPerSecond.begin(), f.lettersPerSecond.end());
    plot = drawFrame(p, r, tr("Fingerspelling speed read right"),
                     f.lettersPerSecond.empty() ? QString() : tr("best %1 letters/s").arg(best, 0, 'g', 3));
    if (f.lettersPerSecond.empty()) {
        drawEmpty(p, plot, tr("Read spelled words right to see your speed grow."));
    } else {
        const double max = std::max(2.0, std::ceil(best));
        drawGrid(p, plot, max, int(max), "");
        drawLine(p, plot, f.lettersPerSecond, max);
    }

    // 3. the review queue
    r.translate(0, h + gap);
    plot = drawFrame(p, r, tr("Review queue by Leitner box"), tr("%n item(s) due now", "", f.due));
    plot.setBottom(plot.bottom() - 16); // room for the intervals under the box numbers
    double maxBox = 1;
    for (const auto& b : f.boxes)
        maxBox = std::max(maxBox, b.value);
    // Whole-number grid lines: at most four, the top one at or above the tallest bar.
    const int lines = int(std::min(4.0, maxBox));
    const double top = std::ceil(maxBox * 1.1 / lines) * lines;
    drawGrid(p, plot, top, lines, "");
    drawBars(p, plot, f.boxes, top, false);
    const char* intervals[db::kLeitnerBoxes] = {"now", "1 day", "3 days", "7 days", "21 days"};
    const double slot = plot.width() / db::kLeitnerBoxes;
    p.setPen(kMuted);
    for (int b = 0; b < db::kLeitnerBoxes; ++b)
        p.drawText(QRectF(plot.left() + slot * b, plot.bottom() + 18, slot, 16), Qt::AlignCenter,
                   tr(intervals[b]));
}

} // namespace hc
