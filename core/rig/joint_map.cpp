#include "joint_map.h"

#include "text.h"

#include <algorithm>
#include <cctype>
#include <map>

namespace hc::rig {
namespace {

// How each scheme spells a joint, once its side and punctuation are gone (lower case, letters
// and digits only): WebXR "index-finger-phalanx-proximal", OpenXR "INDEX_PROXIMAL", MediaPipe
// "INDEX_FINGER_MCP", Mixamo "RightHandIndex1", VRM "rightIndexProximal".
struct Spelling {
    std::vector<std::string_view> levels[4]; // base, mid, end, tip
};
const Spelling kFingerSpelling{{{"phalanxproximal", "proximal", "mcp", "1"},
                                {"phalanxintermediate", "intermediate", "pip", "2"},
                                {"phalanxdistal", "distal", "dip", "3"},
                                {"tip", "4", "end"}}};
const Spelling kThumbSpelling{{{"metacarpal", "cmc", "1"},
                               {"phalanxproximal", "proximal", "mcp", "2"},
                               {"phalanxdistal", "distal", "ip", "3"},
                               {"tip", "4", "end"}}};
// VRM 0.x names the thumb's bones like a finger's.
const Spelling kVrm0ThumbSpelling{{{"proximal"}, {"intermediate"}, {"distal"}, {"tip", "end"}}};

std::vector<std::string_view> digitWords(Digit d) {
    switch (d) {
    case Digit::Thumb:
        return {"thumb"};
    case Digit::Index:
        return {"index"};
    case Digit::Middle:
        return {"middle"};
    case Digit::Ring:
        return {"ring"};
    default:
        return {"pinky", "little"};
    }
}

std::map<std::string, JointId> buildSpellings(bool vrm0) {
    std::map<std::string, JointId> out{{"wrist", JointId::Wrist}, {"hand", JointId::Wrist}};
    for (Digit d : kDigits) {
        const Spelling& s =
            d == Digit::Thumb ? (vrm0 ? kVrm0ThumbSpelling : kThumbSpelling) : kFingerSpelling;
        const DigitJoints joints = digitJoints(d);
        for (std::string_view word : digitWords(d))
            for (std::string_view prefix : {"", "hand"})
                for (std::string_view infix : {"", "finger"})
                    for (int level = 0; level < 4; ++level)
                        for (std::string_view suffix : s.levels[level])
                            out.emplace(std::string(prefix) + std::string(word) +
                                            std::string(infix) + std::string(suffix),
                                        joints.at(level));
        if (isFinger(d))
            for (std::string_view word : digitWords(d))
                for (std::string_view infix : {"", "finger"})
                    for (std::string_view base : {"metacarpal", "cmc"})
                        out.emplace(std::string(word) + std::string(infix) + std::string(base),
                                    fingerCmc(d));
    }
    return out;
}

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())))
        s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
        s.remove_suffix(1);
    return s;
}

std::optional<JointId> jointByName(std::string_view name) {
    for (int j = idx(JointId::Wrist); j < kJointCount; ++j)
        if (jointDef(j).name == name)
            return JointId(j);
    return std::nullopt;
}

std::optional<Handedness> sideWord(std::string_view s) {
    if (s == "left")
        return Handedness::Left;
    if (s == "right")
        return Handedness::Right;
    return std::nullopt;
}

} // namespace

bool requiredJoint(JointId j) {
    const JointDef& d = jointDef(idx(j));
    return d.movable;
}

std::optional<NameMatch> recogniseName(std::string_view name, bool vrm0Thumb) {
    // A namespace or path prefix ("mixamorig:", "Armature|") is not part of the name.
    const std::size_t cut = name.find_last_of(":|");
    if (cut != std::string_view::npos)
        name.remove_prefix(cut + 1);
    std::optional<Handedness> side;
    std::string s = lower(name);
    // Blender's and many exporters' side marks: "hand.L", "index_01_r", "l_wrist".
    const auto mark = [](char c) { return c == '.' || c == '_' || c == '-' || c == ' '; };
    if (s.size() > 2 && mark(s[s.size() - 2]) && (s.back() == 'l' || s.back() == 'r')) {
        side = s.back() == 'l' ? Handedness::Left : Handedness::Right;
        s.resize(s.size() - 2);
    } else if (s.size() > 2 && mark(s[1]) && (s[0] == 'l' || s[0] == 'r')) {
        side = s[0] == 'l' ? Handedness::Left : Handedness::Right;
        s.erase(0, 2);
    }
    std::string stem;
    for (char c : s)
        if (std::isalnum(static_cast<unsigned char>(c)))
            stem += c;
    for (const auto& [word, hand] :
         {std::pair{std::string("right"), Handedness::Right}, {"left", Handedness::Left}}) {
        const std::size_t at = stem.find(word);
        if (at != std::string::npos) {
            side = hand;
            stem.erase(at, word.size());
        }
    }
    if (stem.rfind("mixamorig", 0) == 0)
        stem.erase(0, 9);
    // OpenXR's enum spelling: XR_HAND_JOINT_INDEX_PROXIMAL_EXT.
    if (stem.rfind("xrhandjoint", 0) == 0) {
        stem.erase(0, 11);
        if (stem.size() > 3 && stem.compare(stem.size() - 3, 3, "ext") == 0)
            stem.resize(stem.size() - 3);
    }
    // Zero-padded numbers ("index_01") read as the plain digit.
    if (stem.size() >= 2 && stem[stem.size() - 2] == '0' &&
        std::isdigit(static_cast<unsigned char>(stem.back())))
        stem.erase(stem.size() - 2, 1);
    static const std::map<std::string, JointId> vrm1 = buildSpellings(false);
    static const std::map<std::string, JointId> vrm0 = buildSpellings(true);
    const auto& table = vrm0Thumb ? vrm0 : vrm1;
    const auto it = table.find(stem);
    if (it == table.end())
        return std::nullopt;
    return NameMatch{it->second, side};
}

Result<MapFile> parseMapFile(std::string_view text) {
    MapFile out;
    int line = 0;
    for (std::string_view raw : text::splitLines(text)) {
        ++line;
        const std::string_view l = trim(raw);
        if (l.empty() || l.front() == '#')
            continue;
        const int column = int(l.data() - raw.data()) + 1;
        const std::size_t eq = l.find('=');
        if (eq == std::string_view::npos)
            return Error{"expected 'our_joint = their_node'", line, column};
        const std::string key(trim(l.substr(0, eq)));
        const std::string_view value = trim(l.substr(eq + 1));
        const int valueColumn = int(value.data() - raw.data()) + 1;
        if (value.empty())
            return Error{"'" + key + "' has no value", line, column};
        if (key == "model") {
            out.model = std::string(value);
        } else if (key == "side") {
            out.side = sideWord(lower(value));
            if (!out.side)
                return Error{"side is 'left' or 'right', not '" + std::string(value) + "'", line,
                             valueColumn};
        } else if (auto joint = jointByName(key)) {
            for (const auto& [j, node] : out.joints)
                if (j == *joint)
                    return Error{"'" + key + "' is mapped twice", line, column};
            out.joints.emplace_back(*joint, std::string(value));
        } else {
            return Error{"unknown joint '" + key +
                             "' (joints are named as in docs/rigs.md: "
                             "wrist, thumb_cmc, index_mcp, ...)",
                         line, column};
        }
    }
    return out;
}

Result<JointMap> mapJoints(const RigFile& rig, const MapFile* file) {
    // Only VRM 0.x names a thumb bone "Intermediate" (its MCP, in VRM 0.x's table alone).
    bool vrm0 = false;
    for (const RigNode& n : rig.nodes)
        if (auto m = recogniseName(n.name, true); m && m->joint == JointId::ThumbMcp)
            vrm0 = true;
    // Candidates per side (0 right, 1 left, 2 none): a full-body rig has both hands.
    std::array<JointMap, 3> groups;
    for (std::size_t i = 0; i < rig.nodes.size(); ++i) {
        const auto m = recogniseName(rig.nodes[i].name, vrm0);
        if (!m)
            continue;
        const int g = !m->side ? 2 : *m->side == Handedness::Right ? 0 : 1;
        int& slot = groups[std::size_t(g)].node[std::size_t(idx(m->joint))];
        if (slot < 0)
            slot = int(i);
    }
    const auto found = [](const JointMap& map) {
        int n = 0;
        for (int j = 0; j < kJointCount; ++j)
            n += map.node[std::size_t(j)] >= 0 && requiredJoint(JointId(j));
        return n;
    };
    JointMap out = found(groups[1]) > found(groups[0]) ? groups[1] : groups[0];
    if (found(groups[0]) > 0 || found(groups[1]) > 0)
        out.side = found(groups[1]) > found(groups[0]) ? Handedness::Left : Handedness::Right;
    for (int j = 0; j < kJointCount; ++j)
        if (out.node[std::size_t(j)] < 0)
            out.node[std::size_t(j)] = groups[2].node[std::size_t(j)];
    if (file) {
        for (const auto& [joint, name] : file->joints) {
            const int n = rig.findNode(name);
            if (n < 0)
                return Error{"the mapping file maps " + std::string(jointDef(idx(joint)).name) +
                             " to '" + name + "', but the rig has no node of that name"};
            out.node[std::size_t(idx(joint))] = n;
        }
        if (file->side)
            out.side = file->side;
    }
    std::string missing;
    for (int j = 0; j < kJointCount; ++j) {
        if (!requiredJoint(JointId(j)))
            continue;
        const int n = out.node[std::size_t(j)];
        if (n < 0) {
            missing += std::string(missing.empty() ? "" : ", ") + std::string(jointDef(j).name);
        } else if (std::find(rig.skinJoints.begin(), rig.skinJoints.end(), n) ==
                   rig.skinJoints.end()) {
            return Error{std::string(jointDef(j).name) + " is node '" +
                         rig.nodes[std::size_t(n)].name + "', which is not a joint of the skin"};
        }
    }
    if (!missing.empty())
        return Error{"the skin's joints cannot be mapped: no node for " + missing +
                     " (names of WebXR, OpenXR, MediaPipe, Mixamo or VRM hands are recognised; "
                     "another rig needs a mapping file, docs/rigs.md)"};
    for (int a = 0; a < kJointCount; ++a)
        for (int b = a + 1; b < kJointCount; ++b)
            if (out.node[std::size_t(a)] >= 0 &&
                out.node[std::size_t(a)] == out.node[std::size_t(b)])
                return Error{std::string(jointDef(a).name) + " and " +
                             std::string(jointDef(b).name) + " are both node '" +
                             rig.nodes[std::size_t(out.node[std::size_t(a)])].name + "'"};
    return out;
}

} // namespace hc::rig
