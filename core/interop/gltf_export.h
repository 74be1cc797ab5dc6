#pragma once
// The glTF writer behind export.h: the model is built as a tinygltf::Model and written with
// TinyGLTF's writer (docs/interop.md, "glTF").

#include "export.h"

namespace hc::interop {

/// Writes `input` as `path` (a .gltf) and its buffer as the .bin of the same stem beside it.
Status writeGltfFile(const ExportInput& input, const std::string& path, ExportReport* report);

} // namespace hc::interop
