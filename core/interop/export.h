#pragma once
// The hand and its motion as files for other 3D packages (docs/interop.md): glTF 2.0 (.gltf
// with its .bin, or .glb) holding the skinned default hand mesh and one animation per moving
// clip, and BVH holding the skeleton and one motion.

#include "export_motion.h"

#include <optional>
#include <string>
#include <string_view>

namespace hc::interop {

enum class Format { Gltf, Glb, Bvh };

/// Why several clips cannot go into one BVH file.
inline constexpr const char* kBvhHoldsOneClip =
    "a BVH file holds one motion: export several (a category) as glTF, gltf or glb";

/// The format of a name ("gltf", "glb", "bvh"), or nullopt.
std::optional<Format> formatFromName(std::string_view name);

/// What an export wrote, for the tests and the design note.
struct ExportReport {
    std::size_t vertices = 0;
    std::size_t triangles = 0;
    /// Largest distance from 1 of a vertex's four stored weights' sum, before they were
    /// renormalised (the mesh keeps at most kMaxInfluences a vertex: nothing else is dropped).
    double maxWeightSumError = 0;
    int animations = 0;     ///< glTF animations (clips that move, or all clips of a category)
    int channels = 0;       ///< glTF animation channels over all animations
    std::size_t keys = 0;   ///< samples over all channels after thinning
    std::size_t frames = 0; ///< BVH frames
};

/// Whether `input` can be written in `format`: a BVH file holds one clip, and no clip may take
/// more than kMaxExportSamples. The writers check it too; a front end asks first to tell bad
/// input from a file it cannot write.
Status checkExport(const ExportInput& input, Format format);
/// The .glb bytes of `input`.
Result<std::string> glbBytes(const ExportInput& input, ExportReport* report = nullptr);
/// The BVH text of `input`'s one clip.
Result<std::string> bvhText(const ExportInput& input, ExportReport* report = nullptr);
/// Writes `input` to `path` in `format` (a .gltf's buffer goes to the .bin of the same stem
/// beside it). Errors say which file could not be written.
Status writeExport(const ExportInput& input, Format format, const std::string& path,
                   ExportReport* report = nullptr);

} // namespace hc::interop
