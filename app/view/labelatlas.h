#pragma once
// Internal to HandView: the texture holding every joint label, one cell per label.

#include <Qt3DRender/QPaintedTextureImage>

#include <QColor>
#include <QRectF>
#include <QString>

#include <vector>

namespace hc::scene {

class LabelAtlas : public Qt3DRender::QPaintedTextureImage {
public:
    struct Entry {
        QString text;
        QColor color;
    };
    static constexpr int kCellWidth = 192;
    static constexpr int kCellHeight = 64;
    static constexpr int kColumns = 2;

    explicit LabelAtlas(Qt3DCore::QNode* parent = nullptr);
    /// Repaints the atlas with these labels (cell i holds entry i).
    void setEntries(std::vector<Entry> entries);
    /// Texture coordinates (0..1, v down) of cell i.
    QRectF cell(int i) const;
    /// Width of the painted pill of label i relative to the cell width (0..1).
    float pillWidth(int i) const;

protected:
    void paint(QPainter* painter) override;

private:
    std::vector<Entry> m_entries;
    std::vector<float> m_widths;
};

} // namespace hc::scene
