#pragma once
// The seed content shipped inside the binary: every db/seed/*.tsv, embedded at build time.

#include <span>
#include <string_view>

namespace hc::db {

struct SeedFile {
    std::string_view name; ///< file name, e.g. "numbers.tsv"
    std::string_view text; ///< the file's bytes (library export format)
};

/// The embedded seed files, sorted by name.
std::span<const SeedFile> seedFiles();

} // namespace hc::db
