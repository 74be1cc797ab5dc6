// buildHandMesh(): the default mesh is generated once, at build time, by
// core/mesh/generator/meshgen.cpp (a CMake custom command that reruns whenever the generator's
// sources change) and embedded here, so no process spends its start-up building it.

#include "handmesh.h"
#include "mesh_blob.h"

namespace hc {
namespace {

#include "default_mesh.inc" // kDefaultMeshKey, kDefaultMeshVertices/Indices, kDefaultMeshWords

} // namespace

HandMesh buildHandMesh(const HandModel& model) {
    if (handMeshKey(model) != kDefaultMeshKey)
        return generateHandMesh(model);
    HandMesh mesh = mesh::unpackMesh(kDefaultMeshWords, std::size(kDefaultMeshWords),
                                     kDefaultMeshVertices, kDefaultMeshIndices);
    if (mesh.positions.empty())
        return generateHandMesh(model);
    if (model.handedness() == Handedness::Left)
        mirrorHandMesh(mesh);
    return mesh;
}

} // namespace hc
