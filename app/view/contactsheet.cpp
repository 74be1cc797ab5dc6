#include "contactsheet.h"

#include "kinematics.h"
#include "offscreenrender.h"

#include <QFont>
#include <QFontMetrics>
#include <QPainter>
#include <QPolygonF>
#include <QtMath>

#include <algorithm>
#include <cmath>

namespace hc {
namespace {

QFont font(int pixels, bool bold, bool mono = false) {
    QFont f(mono ? QStringLiteral("DejaVu Sans Mono") : QStringLiteral("DejaVu Sans"));
    f.setPixelSize(std::max(6, pixels));
    f.setBold(bold);
    return f;
}

// How strongly the start of a motion shows behind its end.
constexpr qreal kStartOpacity = 0.38;

// The end of a motion over its start, on white.
QImage motionCell(const MotionPictures& motion, QSize size) {
    QImage cell(size, QImage::Format_ARGB32_Premultiplied);
    cell.fill(Qt::white);
    QPainter p(&cell);
    p.setRenderHint(QPainter::SmoothPixmapTransform);
    p.setOpacity(kStartOpacity);
    p.drawImage(QRect(QPoint(0, 0), size), motion.first);
    p.setOpacity(1);
    p.drawImage(QRect(QPoint(0, 0), size), motion.last);
    return cell;
}

// A small circular arrow in the top right corner of a cell: this sign moves.
void drawMotionMark(QPainter& p, const QRect& cell) {
    const int d = std::max(12, cell.width() / 11);
    const QRectF ring(cell.right() - d * 1.6, cell.top() + d * 0.6, d, d);
    p.save();
    p.setPen(QPen(QColor(70, 110, 170), std::max(1.5, d / 7.0), Qt::SolidLine, Qt::RoundCap));
    p.setBrush(Qt::NoBrush);
    constexpr double kStart = 60, kSpan = 280; // degrees, counter-clockwise from 3 o'clock
    p.drawArc(ring, int(kStart * 16), int(kSpan * 16));
    // The arrow head where the arc ends, pointing the way it runs.
    const double end = qDegreesToRadians(kStart + kSpan);
    const double r = ring.width() / 2;
    const QPointF radial(std::cos(end), -std::sin(end)); // screen y points down
    const QPointF along(-std::sin(end), -std::cos(end));
    const QPointF at = ring.center() + radial * r;
    const double h = d * 0.42;
    p.setBrush(QColor(70, 110, 170));
    p.setPen(Qt::NoPen);
    p.drawPolygon(QPolygonF({at + along * h, at + radial * (h * 0.6), at - radial * (h * 0.6)}));
    p.restore();
}

// "side view" in the top left corner of a cell shown from another side than the sheet.
void drawViewNote(QPainter& p, const QRect& cell, const QString& text) {
    p.save();
    p.setPen(QColor(110, 110, 120));
    p.setFont(font(std::max(9, cell.width() / 18), false));
    p.drawText(cell.adjusted(cell.width() / 24, cell.width() / 30, 0, 0),
               Qt::AlignLeft | Qt::AlignTop, text);
    p.restore();
}

// Second moment of the joints across a line of sight: how much of the picture they cover.
double spreadAcross(const JointTransforms& joints, int axis) {
    glm::dvec3 mean(0);
    for (int j = 0; j < kJointCount; ++j)
        mean += glm::dvec3(jointPosition(joints, JointId(j)));
    mean /= double(kJointCount);
    double sum = 0;
    for (int j = 0; j < kJointCount; ++j) {
        glm::dvec3 d = glm::dvec3(jointPosition(joints, JointId(j))) - mean;
        d[axis] = 0;
        sum += glm::dot(d, d);
    }
    return sum;
}

} // namespace

bool thumbHidden(const PoseVector& pose, ViewPreset view) {
    if (view != ViewPreset::Front)
        return false;
    const HandModel model = HandModel::standard();
    const JointTransforms t = forwardKinematics(model, pose);
    const glm::vec3 tip = jointPosition(t, JointId::ThumbTip);
    const glm::vec3 ip = jointPosition(t, JointId::ThumbIp);
    // The pulp's centre (the tip point is the skin's very end, one pulp radius beyond it) and
    // the middle of the last phalanx: a thumb whose end only just shows between two fingers,
    // as M's does between the ring and little finger, still reads as hidden.
    const glm::vec3 pulp =
        tip + glm::normalize(ip - tip) * model.boneRadius(idx(JointId::ThumbTip));
    const glm::vec3 samples[2] = {pulp, 0.5f * (tip + ip)};
    // A sample is hidden when a finger segment passes in front of it (the front camera is on
    // +z) within the segment's radius across the line of sight.
    const auto covered = [&](const glm::vec3& q) {
        for (Digit d : {Digit::Index, Digit::Middle, Digit::Ring, Digit::Pinky}) {
            const DigitJoints dj = digitJoints(d);
            const JointId chain[4] = {dj.base, dj.mid, dj.end, dj.tip};
            for (int k = 0; k < 2; ++k) { // under the finger, not at its tip (O, D)
                const glm::vec3 a = jointPosition(t, chain[k]), b = jointPosition(t, chain[k + 1]);
                const glm::vec2 ab(b - a), aq(q - a);
                const float u =
                    glm::clamp(glm::dot(aq, ab) / std::max(1e-6f, glm::dot(ab, ab)), 0.0f, 1.0f);
                const glm::vec3 c = a + u * (b - a);
                const float r = model.boneRadius(idx(chain[k + 1]));
                if (glm::length(glm::vec2(q) - glm::vec2(c)) < r && c.z > q.z + 2.0f)
                    return true;
            }
        }
        return false;
    };
    return covered(samples[0]) && covered(samples[1]);
}

ViewPreset clearestView(const PoseVector& pose, ViewPreset preferred) {
    if (preferred != ViewPreset::Front)
        return preferred;
    const JointTransforms joints = forwardKinematics(HandModel::standard(), pose);
    const double front = spreadAcross(joints, 2); // the front camera looks along z
    const double side = spreadAcross(joints, 0);  // the side camera along x
    return side > kSideViewGain * front ? ViewPreset::Side : ViewPreset::Front;
}

QImage composeSheet(const std::vector<SheetEntry>& entries, const std::vector<QImage>& pictures,
                    const SheetOptions& options) {
    const int columns = std::clamp(options.columns, 1, 64);
    const int count = int(entries.size());
    const int rows = std::max(1, (count + columns - 1) / columns);
    const QSize cell = options.cellSize;
    const int margin = std::max(16, cell.width() / 8);
    const int gap = std::max(8, cell.width() / 16);
    const int nameSize = std::max(11, cell.width() / 14);
    const int codeSize = std::max(8, cell.width() / 22);
    const int captionHeight = nameSize + codeSize + nameSize / 2 + 6;
    const int titleSize = std::max(18, cell.width() / 7);
    const int titleHeight = titleSize * 2;

    const int width = 2 * margin + columns * cell.width() + (columns - 1) * gap;
    const int height =
        2 * margin + titleHeight + rows * (cell.height() + captionHeight) + (rows - 1) * gap;
    QImage page(width, height, QImage::Format_RGB32);
    page.fill(Qt::white);
    QPainter p(&page);
    p.setRenderHint(QPainter::Antialiasing);
    p.setRenderHint(QPainter::TextAntialiasing);
    p.setRenderHint(QPainter::SmoothPixmapTransform);

    p.setPen(QColor(30, 30, 34));
    p.setFont(font(titleSize, true));
    p.drawText(QRect(margin, margin, width - 2 * margin, titleHeight), Qt::AlignLeft | Qt::AlignTop,
               options.title);
    p.setPen(QPen(QColor(200, 200, 205), 2));
    p.drawLine(margin, margin + titleSize * 3 / 2, width - margin, margin + titleSize * 3 / 2);

    for (int i = 0; i < count; ++i) {
        const int x = margin + (i % columns) * (cell.width() + gap);
        const int y = margin + titleHeight + (i / columns) * (cell.height() + captionHeight + gap);
        const QRect picture(QPoint(x, y), cell);
        if (std::size_t(i) < pictures.size() && !pictures[std::size_t(i)].isNull())
            p.drawImage(picture, pictures[std::size_t(i)]);
        p.setPen(QPen(QColor(215, 215, 220), 1));
        p.setBrush(Qt::NoBrush);
        p.drawRect(picture.adjusted(0, 0, -1, -1));

        const SheetEntry& e = entries[std::size_t(i)];
        if (e.from)
            drawMotionMark(p, picture);
        if (e.thumbThrough.value_or(false))
            drawViewNote(p, picture, QStringLiteral("thumb seen through"));
        else if (e.view && *e.view != options.appearance.view)
            drawViewNote(p, picture,
                         QString::fromUtf8(viewPresetName(*e.view).data(),
                                           int(viewPresetName(*e.view).size())) +
                             QStringLiteral(" view"));
        const QRect nameBox(x, y + cell.height() + 4, cell.width(), nameSize + 4);
        p.setPen(QColor(25, 25, 30));
        p.setFont(font(nameSize, true));
        p.drawText(nameBox, Qt::AlignHCenter | Qt::AlignTop,
                   QFontMetrics(p.font()).elidedText(e.name, Qt::ElideRight, cell.width()));
        const QRect codeBox(x, nameBox.bottom() + 2, cell.width(), codeSize + 4);
        p.setPen(QColor(95, 95, 105));
        p.setFont(font(codeSize, false, true));
        p.drawText(codeBox, Qt::AlignHCenter | Qt::AlignTop,
                   QFontMetrics(p.font()).elidedText(e.code, Qt::ElideMiddle, cell.width()));
    }
    return page;
}

Result<QImage> renderContactSheet(const std::vector<SheetEntry>& entries,
                                  const SheetOptions& options) {
    if (entries.empty())
        return Error{"a sheet needs at least one NAME=CODE entry"};
    if (options.cellSize.width() < 32 || options.cellSize.height() < 32 ||
        options.cellSize.width() > 2048 || options.cellSize.height() > 2048)
        return Error{"cell size must be between 32 and 2048 pixels a side"};
    if (Status s = checkRenderingAvailable(); !s)
        return s.error();
    PoseRenderer renderer(options.cellSize);
    Appearance appearance = options.appearance;
    appearance.background = {Background::Kind::Solid, Qt::white};
    std::vector<QImage> pictures;
    std::vector<SheetEntry> shown = entries;
    for (SheetEntry& e : shown) {
        if (!e.view && options.clearestViews)
            e.view = clearestView(e.pose, options.appearance.view);
        appearance.view = e.view.value_or(options.appearance.view);
        if (!e.thumbThrough)
            e.thumbThrough = options.clearestViews && !options.appearance.joints &&
                             thumbHidden(e.pose, appearance.view);
        appearance.thumbThrough = *e.thumbThrough;
        if (e.from && *e.from != e.pose) {
            Result<MotionPictures> motion = renderer.renderMotion(*e.from, e.pose, appearance);
            if (!motion)
                return motion.error();
            pictures.push_back(motionCell(*motion, options.cellSize));
            continue;
        }
        Result<QImage> image = renderer.render(e.pose, appearance);
        if (!image)
            return image.error();
        pictures.push_back(*image);
    }
    return composeSheet(shown, pictures, options);
}

} // namespace hc
