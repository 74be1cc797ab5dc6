#pragma once
// Internal to HandView: the texture holding every joint label, one cell per label.

#include <Qt3DRender/QPaintedTextureImage>

#include <QColor>
#include <QRectF>
#include <QString>

#include <glm/glm.hpp>

#include <cstdint>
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
    /// The labels to paint (cell i holds entry i). Measuring and painting them waits for the
    /// first pillWidth() call: without the overlay no font is loaded and nothing is painted.
    void setEntries(std::vector<Entry> entries);
    /// Texture coordinates (0..1, v down) of cell i.
    QRectF cell(int i) const;
    /// Width of the painted pill of label i relative to the cell width (0..1); paints the
    /// atlas first if the labels changed since it was last painted.
    float pillWidth(int i);
    /// Camera-facing quads, label i at anchors[i] (world, mm), `height` mm high and `gap` mm
    /// beside it: per corner the anchor (3), texture coordinate (2) and view-space offset in
    /// mm (2) into `vertices`, two triangles per label into `indices`.
    void billboards(const std::vector<glm::vec3>& anchors, float height, float gap,
                    std::vector<float>& vertices, std::vector<std::uint32_t>& indices);

protected:
    void paint(QPainter* painter) override;

private:
    void layOut();

    std::vector<Entry> m_entries;
    std::vector<float> m_widths;
    bool m_dirty = false; ///< m_entries not yet measured and painted
};

} // namespace hc::scene
