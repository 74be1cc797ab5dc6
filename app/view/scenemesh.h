#pragma once
// Internal to HandView: an entity whose triangles come from CPU memory and are replaced
// whenever the pose changes (docs/rendering.md, "CPU skinning").

#include <Qt3DCore/QEntity>

#include <cstdint>
#include <vector>

namespace Qt3DCore {
class QAttribute;
class QBuffer;
class QGeometry;
} // namespace Qt3DCore
namespace Qt3DRender {
class QGeometryRenderer;
}

namespace hc::scene {

/// One float attribute inside the interleaved vertex.
struct AttributeSpec {
    const char* name;
    int components;
};

class DynamicMesh : public Qt3DCore::QEntity {
public:
    /// `layout`: the interleaved float attributes of one vertex, in order.
    DynamicMesh(Qt3DCore::QNode* parent, std::vector<AttributeSpec> layout);
    /// Replaces the vertices (`bytes` = vertexCount * stride) and triangle indices.
    void setGeometry(const void* vertices, std::size_t bytes,
                     const std::vector<std::uint32_t>& indices);
    /// Replaces the vertices only; the count must not change.
    void setVertices(const void* vertices, std::size_t bytes);
    int stride() const { return m_stride; }

private:
    Qt3DCore::QBuffer* m_vertexBuffer;
    Qt3DCore::QBuffer* m_indexBuffer;
    Qt3DCore::QAttribute* m_indexAttribute;
    std::vector<Qt3DCore::QAttribute*> m_attributes;
    Qt3DRender::QGeometryRenderer* m_renderer;
    int m_stride = 0;
};

} // namespace hc::scene
