#pragma once
// The developer tools' reader of library seed and export files (db/seed/*.tsv: name, category,
// code or animation text, ...): every entry with its pose, or each key's pose.

#include "motion.h"
#include "profile.h"
#include "text.h"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace hc::tools {

struct SeedEntry {
    std::string name, category;
    int line = 0;
    std::string error; ///< the code's parse error (with its position), empty if it parsed
    std::vector<PoseVector> poses; ///< the pose, or each key's pose
    std::vector<int> frames;       ///< each key's frame, -1 for a pose
};

/// The entries of `file`; false if it cannot be read.
inline bool readSeedEntries(const std::string& file, std::vector<SeedEntry>& out,
                            const MotionOptions& options = {}) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
        return false;
    const std::string content{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    int line = 0;
    for (const std::string_view text : text::splitLines(content)) {
        ++line;
        if (text.empty() || text[0] == '#')
            continue;
        const std::vector<std::string_view> fields = text::splitTabs(text);
        SeedEntry e;
        e.line = line;
        e.name = std::string(fields[0]);
        e.category = fields.size() > 1 ? std::string(fields[1]) : std::string();
        const std::string code = fields.size() > 2 ? std::string(fields[2]) : std::string();
        const Result<Motion> motion = parseMotion(code, options);
        if (!motion)
            e.error = motion.error().describe();
        else if (!motion->isAnimation()) {
            e.poses.push_back(motion->pose());
            e.frames.push_back(-1);
        } else
            for (const Keyframe& k : motion->animation().keys()) {
                e.poses.push_back(k.pose);
                e.frames.push_back(int(k.frame));
            }
        out.push_back(std::move(e));
    }
    return true;
}

/// A pose of a file's entry: "S", or an animation's key "Ten @10".
struct NamedPose {
    std::string name;
    PoseVector pose;
};

/// Every pose of every entry of `files` as stored (whitespace kept), in file order. A file
/// that cannot be read, and each entry that does not parse (file:line: name: error), are
/// reported on stderr under `tool`'s name and skipped.
inline std::vector<NamedPose> readNamedPoses(const std::vector<std::string>& files,
                                             const char* tool) {
    std::vector<NamedPose> out;
    MotionOptions stored;
    stored.ignoreWhitespace = false;
    for (const std::string& file : files) {
        std::vector<SeedEntry> entries;
        if (!readSeedEntries(file, entries, stored))
            std::fprintf(stderr, "%s: cannot read %s\n", tool, file.c_str());
        for (const SeedEntry& e : entries) {
            if (!e.error.empty())
                std::fprintf(stderr, "%s:%d: %s: %s\n", file.c_str(), e.line, e.name.c_str(),
                             e.error.c_str());
            for (std::size_t k = 0; k < e.poses.size(); ++k)
                out.push_back(
                    {e.frames[k] < 0 ? e.name : e.name + " @" + std::to_string(e.frames[k]),
                     e.poses[k]});
        }
    }
    return out;
}

/// The same as joint angles under the paper profile.
struct NamedAngles {
    std::string name;
    JointAngles angles;
};
inline std::vector<NamedAngles> readNamedAngles(const std::vector<std::string>& files,
                                                const char* tool) {
    std::vector<NamedAngles> out;
    for (const NamedPose& p : readNamedPoses(files, tool))
        out.push_back({p.name, toAngles(p.pose, paperProfile())});
    return out;
}

} // namespace hc::tools
