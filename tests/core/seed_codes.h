#pragma once
// The shipped content as the shape tests read it: the entries of the db/seed/*.tsv files
// (name and code field).

#include "text.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

namespace hc::test {

/// One entry of a seed file: name (field 1) and code or animation (field 3).
struct SeedEntry {
    std::string file, name, code;
};

/// Every entry of db/seed/<file>, in file order; `#` lines are comments.
inline std::vector<SeedEntry> readSeedEntries(const std::string& file) {
    std::vector<SeedEntry> out;
    std::ifstream in(std::string(HANDCODE_SOURCE_DIR "/db/seed/") + file, std::ios::binary);
    const std::string content{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    for (const std::string_view line : text::splitLines(content)) {
        if (line.empty() || line[0] == '#')
            continue;
        const std::vector<std::string_view> fields = text::splitTabs(line);
        if (fields.size() >= 3)
            out.push_back({file, std::string(fields[0]), std::string(fields[2])});
    }
    return out;
}

/// The names of the db/seed/*.tsv files, sorted.
inline std::vector<std::string> seedFiles() {
    std::vector<std::string> out;
    for (const auto& f : std::filesystem::directory_iterator(HANDCODE_SOURCE_DIR "/db/seed"))
        if (f.path().extension() == ".tsv")
            out.push_back(f.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

/// Name -> code (field 3) of every entry of db/seed/<file>.
inline std::map<std::string, std::string> readSeedCodes(const std::string& file) {
    std::map<std::string, std::string> out;
    for (const SeedEntry& e : readSeedEntries(file))
        out[e.name] = e.code;
    return out;
}

} // namespace hc::test
