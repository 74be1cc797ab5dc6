#include "scenemesh.h"

#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QGeometry>
#include <Qt3DRender/QGeometryRenderer>

namespace hc::scene {

using Qt3DCore::QAttribute;

DynamicMesh::DynamicMesh(Qt3DCore::QNode* parent, std::vector<AttributeSpec> layout)
    : Qt3DCore::QEntity(parent) {
    auto* geometry = new Qt3DCore::QGeometry(this);
    m_vertexBuffer = new Qt3DCore::QBuffer(geometry);
    m_vertexBuffer->setUsage(Qt3DCore::QBuffer::StreamDraw);
    m_indexBuffer = new Qt3DCore::QBuffer(geometry);
    for (const AttributeSpec& spec : layout)
        m_stride += spec.components * int(sizeof(float));
    int offset = 0;
    for (const AttributeSpec& spec : layout) {
        auto* a = new QAttribute(geometry);
        a->setName(QString::fromLatin1(spec.name));
        a->setAttributeType(QAttribute::VertexAttribute);
        a->setVertexBaseType(QAttribute::Float);
        a->setVertexSize(uint(spec.components));
        a->setByteOffset(uint(offset));
        a->setByteStride(uint(m_stride));
        a->setBuffer(m_vertexBuffer);
        geometry->addAttribute(a);
        m_attributes.push_back(a);
        offset += spec.components * int(sizeof(float));
    }
    m_indexAttribute = new QAttribute(geometry);
    m_indexAttribute->setAttributeType(QAttribute::IndexAttribute);
    m_indexAttribute->setVertexBaseType(QAttribute::UnsignedInt);
    m_indexAttribute->setBuffer(m_indexBuffer);
    geometry->addAttribute(m_indexAttribute);

    m_renderer = new Qt3DRender::QGeometryRenderer(this);
    m_renderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Triangles);
    m_renderer->setGeometry(geometry);
    // Nothing to draw until the first geometry arrives (the hand mesh is built on a worker
    // thread; the skeleton overlay only when shown). The backend warns about buffers that
    // hold no bytes, so they start with one zeroed vertex and triangle, drawn by no one.
    m_vertexBuffer->setData(QByteArray(m_stride, '\0'));
    m_indexBuffer->setData(QByteArray(3 * int(sizeof(std::uint32_t)), '\0'));
    m_renderer->setEnabled(false);
    addComponent(m_renderer);
}

void DynamicMesh::setGeometry(const void* vertices, std::size_t bytes,
                              const std::vector<std::uint32_t>& indices) {
    setVertices(vertices, bytes);
    m_indexBuffer->setData(QByteArray(reinterpret_cast<const char*>(indices.data()),
                                      qsizetype(indices.size() * sizeof(std::uint32_t))));
    m_indexAttribute->setCount(uint(indices.size()));
    m_renderer->setVertexCount(int(indices.size()));
    m_renderer->setEnabled(!indices.empty() && bytes > 0);
}

void DynamicMesh::setVertices(const void* vertices, std::size_t bytes) {
    m_vertexBuffer->setData(QByteArray(static_cast<const char*>(vertices), qsizetype(bytes)));
    const uint count = m_stride > 0 ? uint(bytes / std::size_t(m_stride)) : 0;
    for (QAttribute* a : m_attributes)
        a->setCount(count);
}

} // namespace hc::scene
