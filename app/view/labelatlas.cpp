#include "labelatlas.h"

#include <QFont>
#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>

namespace hc::scene {
namespace {

constexpr int kRows = 16;

QFont labelFont() {
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setPixelSize(40);
    f.setBold(true);
    return f;
}

} // namespace

LabelAtlas::LabelAtlas(Qt3DCore::QNode* parent) : Qt3DRender::QPaintedTextureImage(parent) {
    setSize(QSize(kCellWidth * kColumns, kCellHeight * kRows));
}

void LabelAtlas::setEntries(std::vector<Entry> entries) {
    if (entries.size() > std::size_t(kColumns * kRows))
        entries.resize(std::size_t(kColumns * kRows));
    m_entries = std::move(entries);
    m_widths.clear();
    m_dirty = true;
}

void LabelAtlas::layOut() {
    m_dirty = false;
    const QFontMetricsF metrics(labelFont());
    m_widths.clear();
    for (const Entry& e : m_entries) {
        const double w = metrics.horizontalAdvance(e.text) + 24;
        m_widths.push_back(float(std::min(w, double(kCellWidth)) / kCellWidth));
    }
    update();
}

QRectF LabelAtlas::cell(int i) const {
    const double w = 1.0 / kColumns, h = 1.0 / kRows;
    return QRectF((i % kColumns) * w, (i / kColumns) * h, w, h);
}

float LabelAtlas::pillWidth(int i) {
    // Loading the font and painting cost tens of milliseconds at start-up, for an overlay
    // that is usually off: done when the first label is laid out.
    if (m_dirty)
        layOut();
    return i >= 0 && std::size_t(i) < m_widths.size() ? m_widths[std::size_t(i)] : 1.0f;
}

void LabelAtlas::paint(QPainter* painter) {
    painter->setCompositionMode(QPainter::CompositionMode_Source);
    painter->fillRect(QRect(QPoint(0, 0), size()), Qt::transparent);
    painter->setCompositionMode(QPainter::CompositionMode_SourceOver);
    painter->setRenderHint(QPainter::Antialiasing);
    painter->setRenderHint(QPainter::TextAntialiasing);
    painter->setFont(labelFont());
    for (std::size_t i = 0; i < m_widths.size(); ++i) { // only laid-out labels
        const int x = int(i % kColumns) * kCellWidth, y = int(i / kColumns) * kCellHeight;
        const QRectF pill(x + 2, y + 4, m_widths[i] * kCellWidth - 4, kCellHeight - 8);
        QPainterPath path;
        path.addRoundedRect(pill, pill.height() / 2, pill.height() / 2);
        QColor fill = m_entries[i].color.darker(135);
        fill.setAlpha(225);
        painter->fillPath(path, fill);
        painter->setPen(QPen(QColor(255, 255, 255, 200), 2));
        painter->drawPath(path);
        painter->setPen(Qt::white);
        painter->drawText(pill, Qt::AlignCenter, m_entries[i].text);
    }
}

void LabelAtlas::billboards(const std::vector<glm::vec3>& anchors, float height, float gap,
                            std::vector<float>& vertices, std::vector<std::uint32_t>& indices) {
    const float h = height;
    for (std::size_t i = 0; i < anchors.size(); ++i) {
        const glm::vec3 a = anchors[i];
        const QRectF uv = cell(int(i));
        const float fraction = pillWidth(int(i));
        const float w = h * float(kCellWidth) / float(kCellHeight) * fraction;
        const float u0 = float(uv.left()), u1 = float(uv.left() + uv.width() * fraction);
        const float v0 = float(uv.top()), v1 = float(uv.bottom());
        const float corners[4][4] = {{gap, -h / 2, u0, v1},
                                     {gap + w, -h / 2, u1, v1},
                                     {gap + w, h / 2, u1, v0},
                                     {gap, h / 2, u0, v0}};
        const auto base = std::uint32_t(i * 4);
        for (const auto& c : corners)
            vertices.insert(vertices.end(), {a.x, a.y, a.z, c[2], c[3], c[0], c[1]});
        indices.insert(indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
}

} // namespace hc::scene
