#include "export.h"

#include "gltf_export.h"

#include <cstdio>
#include <fstream>

namespace hc::interop {

namespace {

Status writeBytes(const std::string& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out)
        return Error{"cannot open '" + path + "' for writing"};
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out)
        return Error{"cannot write '" + path + "'"};
    return Ok{};
}

} // namespace

std::optional<Format> formatFromName(std::string_view name) {
    if (name == "gltf")
        return Format::Gltf;
    if (name == "glb")
        return Format::Glb;
    if (name == "bvh")
        return Format::Bvh;
    return std::nullopt;
}

Status checkExport(const ExportInput& input, Format format) {
    if (input.clips.empty())
        return Error{"nothing to export"};
    if (format == Format::Bvh && input.clips.size() != 1)
        return Error{kBvhHoldsOneClip};
    for (const Clip& clip : input.clips)
        if (Status s = checkSampleCount(clip, exportRate(clip, input.fps)); !s)
            return s;
    return Ok{};
}

Status writeExport(const ExportInput& input, Format format, const std::string& path,
                   ExportReport* report) {
    switch (format) {
    case Format::Gltf:
        return writeGltfFile(input, path, report);
    case Format::Glb: {
        auto bytes = glbBytes(input, report);
        return bytes ? writeBytes(path, *bytes) : Status(bytes.error());
    }
    case Format::Bvh: {
        auto text = bvhText(input, report);
        return text ? writeBytes(path, *text) : Status(text.error());
    }
    }
    return Error{"unknown format"};
}

} // namespace hc::interop
