#pragma once
// The developer tools' reader of library seed and export files (db/seed/*.tsv: name, category,
// code or animation text, ...): every entry with its pose, or each key's pose.

#include "motion.h"
#include "profile.h"

#include <cstdio>
#include <fstream>
#include <sstream>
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
    std::ifstream in(file);
    if (!in)
        return false;
    std::string text;
    for (int line = 1; std::getline(in, text); ++line) {
        if (text.empty() || text[0] == '#')
            continue;
        std::stringstream fields(text);
        SeedEntry e;
        e.line = line;
        std::string code;
        std::getline(fields, e.name, '\t');
        std::getline(fields, e.category, '\t');
        std::getline(fields, code, '\t');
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
