#include "skeleton.h"

#include "kinematics.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace hc {
namespace {

constexpr int W = idx(JointId::Wrist);

const std::array<JointDef, kJointCount> kJoints = {{
    {"forearm", -1, Digit::Wrist, false},    {"wrist", 0, Digit::Wrist, true},
    {"index_cmc", W, Digit::Index, false},   {"middle_cmc", W, Digit::Middle, false},
    {"ring_cmc", W, Digit::Ring, false},     {"pinky_cmc", W, Digit::Pinky, false},
    {"thumb_cmc", W, Digit::Thumb, true},    {"thumb_mcp", 6, Digit::Thumb, true},
    {"thumb_ip", 7, Digit::Thumb, true},     {"thumb_tip", 8, Digit::Thumb, false},
    {"index_mcp", 2, Digit::Index, true},    {"index_pip", 10, Digit::Index, true},
    {"index_dip", 11, Digit::Index, true},   {"index_tip", 12, Digit::Index, false},
    {"middle_mcp", 3, Digit::Middle, true},  {"middle_pip", 14, Digit::Middle, true},
    {"middle_dip", 15, Digit::Middle, true}, {"middle_tip", 16, Digit::Middle, false},
    {"ring_mcp", 4, Digit::Ring, true},      {"ring_pip", 18, Digit::Ring, true},
    {"ring_dip", 19, Digit::Ring, true},     {"ring_tip", 20, Digit::Ring, false},
    {"pinky_mcp", 5, Digit::Pinky, true},    {"pinky_pip", 22, Digit::Pinky, true},
    {"pinky_dip", 23, Digit::Pinky, true},   {"pinky_tip", 24, Digit::Pinky, false},
}};

// Neutral geometry of the default right hand, in the wrist frame (mm).
// Lengths follow adult means (hand length ~188 mm, breadth ~82 mm).
struct FingerGeometry {
    glm::vec3 cmc;    // carpometacarpal joint
    glm::vec3 mcp;    // knuckle
    float phalanx[3]; // proximal, middle, distal (+ pulp) lengths
    float radius[3];  // radii of the three phalanges
};

const FingerGeometry kFingerGeometry[4] = {
    {{12, 24, 0}, {27, 86, 0}, {40, 23, 20}, {9.5f, 8.5f, 7.5f}},
    {{3, 26, 0}, {6, 90, -2}, {45, 27, 21}, {10, 9, 8}},
    {{-6, 25, 0}, {-13, 83, 8}, {42, 26, 21}, {9.5f, 8.5f, 7.5f}},
    {{-15, 22, 0}, {-31, 74, 0}, {33, 19, 19}, {8.5f, 7.5f, 6.5f}},
};

// Thumb (tuned against the paper's codes, docs/handmodel.md; the angles are HandParameters):
// the CMC sits at the base of the thenar eminence; the metacarpal points thumbAbduction
// degrees from +y toward +x and thumbElevation out of the palm toward +z (a relaxed thumb is
// never quite in the palm plane, and this is what lets 'a' bring it in front of the fingers).
// thumbTwist turns the CMC flexion axis ('a') about the metacarpal so that +a sweeps the thumb
// ulnarly and in front of the palm (opposition); thumbDistalTwist/thumbIpTwist pronate the
// MCP/IP axes ('b', 'c') so the pad curls toward the fingertips rather than straight at the
// palm.
constexpr glm::vec3 kThumbCmc{32, 11, 1};
constexpr float kThumbRadius[3] = {12.5f, 11, 10};
// The drawn forearm, wrist to its far end (the elbow's side): long enough that its direction
// reads (docs/handmodel.md, "The forearm"); it tapers from kForearmRadius to the wrist's.
constexpr float kForearmLength = 200;
constexpr float kForearmRadius = 33;

glm::vec3 obliqueAxis(float degrees) {
    const float t = glm::radians(degrees);
    return {std::cos(t), std::sin(t), 0};
}

// Rotation whose local y points along `dir` and whose local z stays as close to `up` as possible.
glm::quat frameAlong(glm::vec3 dir, glm::vec3 up) {
    glm::vec3 y = glm::normalize(dir);
    glm::vec3 x = glm::normalize(glm::cross(y, up));
    glm::vec3 z = glm::cross(x, y);
    return glm::quat_cast(glm::mat3(x, y, z));
}

} // namespace

const JointDef& jointDef(int joint) {
    return kJoints[static_cast<std::size_t>(joint)];
}

std::vector<int> rigJoints(RigSetup setup) {
    std::vector<int> out;
    for (int j = 0; j < kJointCount; ++j) {
        const JointDef& d = kJoints[static_cast<std::size_t>(j)];
        bool keep = true;
        if (setup == RigSetup::Joints16)
            keep = d.movable;
        else if (setup == RigSetup::Joints24)
            keep = j != idx(JointId::IndexCmc) && j != idx(JointId::MiddleCmc);
        if (keep)
            out.push_back(j);
    }
    return out;
}

HandModel HandModel::standard() {
    return fromParameters(HandParameters{});
}

HandModel HandModel::fromParameters(const HandParameters& p) {
    HandModel m;
    m.m_bendOrder = p.bendOrder;
    auto set = [&m](int j, glm::vec3 dir, float len, glm::quat rot, float radius) {
        m.m_direction[j] = glm::normalize(dir);
        m.m_length[j] = len;
        m.m_rotation[j] = rot;
        m.m_radius[j] = radius;
    };
    const glm::quat id(1, 0, 0, 0);
    const glm::vec3 up(0, 1, 0);
    m.m_flexAxis.fill(glm::vec3(1, 0, 0));
    set(idx(JointId::Forearm), up, 0, id, kForearmRadius);
    set(idx(JointId::Wrist), up, kForearmLength, id, 28);

    for (int f = 0; f < 4; ++f) {
        const FingerGeometry& g = kFingerGeometry[f];
        const DigitJoints joints = digitJoints(kFingers[f]);
        const int cmc = idx(fingerCmc(kFingers[f]));
        const int mcp = idx(joints.base);
        // The CMC frame points along the metacarpal; the MCP frame along the neutral finger.
        const glm::quat metacarpal = frameAlong(g.mcp - g.cmc, glm::vec3(0, 0, 1));
        set(cmc, g.cmc, glm::length(g.cmc), metacarpal, g.radius[0]);
        const float fan = glm::radians(p.fan[f]);
        const glm::quat finger = frameAlong(glm::vec3(std::sin(fan), std::cos(fan), 0), {0, 0, 1});
        set(mcp, up, glm::length(g.mcp - g.cmc), glm::inverse(metacarpal) * finger, g.radius[0]);
        // The bone ending at PIP is the proximal phalanx, and so on.
        for (int level = 0; level < kBendLevels; ++level) {
            set(idx(joints.at(level + 1)), up, g.phalanx[level], id, g.radius[level]);
            m.m_flexAxis[idx(joints.at(level))] = obliqueAxis(p.convergence[f]);
        }
    }

    const DigitJoints thumbJoints = digitJoints(Digit::Thumb);
    const int cmc = idx(thumbJoints.base);
    const int mcp = idx(thumbJoints.mid);
    const int ip = idx(thumbJoints.end);
    const float ab = glm::radians(p.thumbAbduction);
    const float el = glm::radians(p.thumbElevation);
    const glm::vec3 thumbDir(std::sin(ab) * std::cos(el), std::cos(ab) * std::cos(el),
                             std::sin(el));
    const glm::quat thumb = frameAlong(thumbDir, {0, 0, 1}) *
                            glm::angleAxis(glm::radians(p.thumbTwist), glm::vec3(0, 1, 0));
    set(cmc, kThumbCmc, glm::length(kThumbCmc), thumb, kThumbRadius[0]);
    set(mcp, up, p.thumbLength[0],
        glm::angleAxis(glm::radians(p.thumbDistalTwist), glm::vec3(0, 1, 0)), kThumbRadius[0]);
    set(ip, up, p.thumbLength[1], glm::angleAxis(glm::radians(p.thumbIpTwist), glm::vec3(0, 1, 0)),
        kThumbRadius[1]);
    set(idx(thumbJoints.tip), up, p.thumbLength[2], id, kThumbRadius[2]);
    m.m_flexAxis[mcp] = obliqueAxis(p.thumbMcpObliquity);
    m.m_flexAxis[ip] = obliqueAxis(p.thumbIpObliquity);
    const float tilt = glm::radians(p.thumbSpreadTilt);
    const float azimuth = glm::radians(p.thumbSpreadAzimuth);
    m.m_thumbSpreadAxis = glm::vec3(std::sin(tilt) * std::cos(azimuth),
                                    std::sin(tilt) * std::sin(azimuth), std::cos(tilt));
    return m;
}

void HandModel::setBoneLength(int joint, float mm) {
    if (joint > 0 && joint < kJointCount && std::isfinite(mm) && mm >= 0)
        m_length[static_cast<std::size_t>(joint)] = mm;
}

void HandModel::scaleBone(int joint, float factor) {
    if (joint > 0 && joint < kJointCount && std::isfinite(factor) && factor > 0)
        m_length[static_cast<std::size_t>(joint)] *= factor;
}

void HandModel::scale(float factor) {
    if (!std::isfinite(factor) || factor <= 0)
        return;
    for (float& l : m_length)
        l *= factor;
    m_scale *= factor;
}

std::string jointName(JointId joint) {
    // "index_dip" -> "index DIP": the anatomical abbreviations in capitals, "tip" as a word.
    std::string name(jointDef(idx(joint)).name);
    const std::size_t sep = name.find('_');
    if (sep == std::string::npos)
        return name;
    name[sep] = ' ';
    if (name.compare(sep + 1, std::string::npos, "tip") != 0)
        for (std::size_t i = sep + 1; i < name.size(); ++i)
            name[i] = static_cast<char>(std::toupper(static_cast<unsigned char>(name[i])));
    return name;
}

std::string jointNameOfDof(int dof, BendOrder order) {
    return jointName(dofJoint(dof, order));
}

std::string jointNameOfDof(const HandModel& model, int dof) {
    return jointNameOfDof(dof, model.bendOrder());
}

} // namespace hc
