#include "rigged_hand.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace hc::rig {
namespace {

using Points = std::array<glm::vec3, kJointCount>;

constexpr float kMetresToMm = 1000;
// Where a finger's metacarpal starts when the rig has no node for it: this far from the wrist
// toward the knuckle, as on the default hand (docs/handmodel.md).
constexpr float kCmcFraction = 0.3f;
// Our forearm joint lies 60 mm from the wrist, two thirds of the wrist-to-knuckle distance.
constexpr float kForearmFraction = 0.67f;
// A missing fingertip: the distal bone this long relative to the middle one, when no vertex of
// the distal bone shows how far the finger reaches.
constexpr float kDistalFraction = 0.8f;
// Shorter bones (in the file's metres) give no direction to build a frame from.
constexpr float kShortestBone = 1e-5f;

// The joint the bone of movable joint `j` points at: the next joint of its digit, or for the
// wrist the middle finger's knuckle.
JointId boneChild(JointId j) {
    if (j == JointId::Wrist)
        return JointId::MiddleMcp;
    const DigitJoints d = digitJoints(jointDef(idx(j)).digit);
    for (int level = 0; level < 3; ++level)
        if (d.at(level) == j)
            return d.at(level + 1);
    return j;
}

bool movable(JointId j) {
    return jointDef(idx(j)).movable;
}

// A bone's frame: y along the bone, z as close to the palm normal as it can be, x = y × z.
glm::mat3 boneFrame(glm::vec3 direction, glm::vec3 palmNormal) {
    const glm::vec3 y = glm::normalize(direction);
    glm::vec3 x = glm::cross(y, palmNormal);
    if (glm::length(x) < 1e-4f) // a bone along the normal: any x across it will do
        x = glm::cross(y, std::abs(y.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0));
    x = glm::normalize(x);
    return glm::mat3(x, y, glm::cross(x, y));
}

glm::vec3 at(const Points& p, JointId j) {
    return p[std::size_t(idx(j))];
}

// Out of the palm: radial (index to little finger) × fingers for a right hand, the other way
// round for a left one.
glm::vec3 palmNormal(const Points& p, Handedness side) {
    const glm::vec3 radial = at(p, JointId::IndexMcp) - at(p, JointId::PinkyMcp);
    const glm::vec3 up = at(p, JointId::MiddleMcp) - at(p, JointId::Wrist);
    const glm::vec3 n = side == Handedness::Right ? glm::cross(radial, up) : glm::cross(up, radial);
    return glm::length(n) > 1e-9f ? glm::normalize(n) : glm::vec3(0, 0, 1);
}

// A right hand's thumb lies in front of the palm that radial × fingers faces, and its relaxed
// fingers curl that way; a left hand's the other way.
Handedness sideFromGeometry(const Points& p) {
    const glm::vec3 n = palmNormal(p, Handedness::Right);
    float score = glm::dot(at(p, JointId::ThumbMcp) - at(p, JointId::Wrist), n) +
                  glm::dot(at(p, JointId::ThumbIp) - at(p, JointId::Wrist), n);
    for (Digit f : kFingers)
        score += glm::dot(at(p, digitJoints(f).end) - at(p, digitJoints(f).base), n);
    return score >= 0 ? Handedness::Right : Handedness::Left;
}

glm::mat3 rotationOf(const glm::mat4& m) {
    return glm::mat3(glm::normalize(glm::vec3(m[0])), glm::normalize(glm::vec3(m[1])),
                     glm::normalize(glm::vec3(m[2])));
}

std::string directoryOf(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? "." : path.substr(0, slash);
}

bool endsWith(std::string s, std::string_view suffix) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

} // namespace

Result<RiggedHand> RiggedHand::load(const std::string& path) {
    if (endsWith(path, ".gltf") || endsWith(path, ".glb")) {
        auto file = loadRigFile(path);
        if (!file)
            return file.error();
        auto hand = create(std::move(file.value()));
        if (!hand)
            return Error{path + ": " + hand.error().message};
        return hand;
    }
    auto text = readFileBytes(path, std::size_t(1) << 20);
    if (!text)
        return text.error();
    auto map =
        parseMapFile(std::string_view(reinterpret_cast<const char*>(text->data()), text->size()));
    if (!map)
        return Error{path + ": " + map.error().describe()};
    if (map->model.empty())
        return Error{path + ": a mapping file names its glTF file with a 'model = FILE' line"};
    const std::string model =
        map->model.front() == '/' ? map->model : directoryOf(path) + "/" + map->model;
    auto file = loadRigFile(model);
    if (!file)
        return file.error();
    auto hand = create(std::move(file.value()), &*map);
    if (!hand)
        return Error{path + ": " + hand.error().message};
    return hand;
}

Result<RiggedHand> RiggedHand::create(RigFile file, const MapFile* mapFile) {
    auto map = mapJoints(file, mapFile);
    if (!map)
        return map.error();
    RiggedHand h;
    h.m_map = *map;
    h.m_file = std::move(file);
    const std::vector<glm::mat4> world = h.m_file.restWorld();

    // Our joints on the rig at rest, in the file's frame; the missing ones estimated below.
    Points p{};
    for (int j = 0; j < kJointCount; ++j)
        if (const int n = h.m_map.node[std::size_t(j)]; n >= 0)
            p[std::size_t(j)] = glm::vec3(world[std::size_t(n)][3]);
    // Our forearm joint (the overlay's first bone) on the line from the knuckles through the
    // wrist, as far from the wrist as on our hand.
    p[std::size_t(idx(JointId::Forearm))] =
        at(p, JointId::Wrist) +
        kForearmFraction * (at(p, JointId::Wrist) - at(p, JointId::MiddleMcp));
    for (Digit f : kFingers) {
        const auto cmc = std::size_t(idx(fingerCmc(f)));
        if (h.m_map.node[cmc] < 0)
            p[cmc] = glm::mix(at(p, JointId::Wrist), at(p, digitJoints(f).base), kCmcFraction);
    }
    // A missing tip: as far along the distal bone's line as its skin reaches.
    std::vector<glm::vec3> rest(h.m_file.mesh.positions.size());
    for (std::size_t v = 0; v < rest.size(); ++v) {
        glm::vec4 sum(0);
        for (int k = 0; k < 4; ++k) {
            const std::size_t joint = h.m_file.mesh.joints[v][std::size_t(k)];
            sum += h.m_file.mesh.weights[v][k] *
                   (world[std::size_t(h.m_file.skinJoints[joint])] * h.m_file.inverseBind[joint] *
                    glm::vec4(h.m_file.mesh.positions[v], 1));
        }
        rest[v] = glm::vec3(sum);
    }
    for (Digit d : kDigits) {
        const DigitJoints dj = digitJoints(d);
        if (h.m_map.at(dj.tip) >= 0)
            continue;
        const glm::vec3 end = at(p, dj.end);
        const glm::vec3 along = end - at(p, dj.mid);
        const glm::vec3 dir = glm::length(along) > 0 ? glm::normalize(along) : glm::vec3(0, 1, 0);
        float reach = 0;
        const int endNode = h.m_map.at(dj.end);
        for (std::size_t v = 0; v < rest.size(); ++v) {
            const glm::vec4& w = h.m_file.mesh.weights[v];
            const int k = int(std::max_element(&w[0], &w[0] + 4) - &w[0]);
            if (h.m_file.skinJoints[h.m_file.mesh.joints[v][std::size_t(k)]] == endNode)
                reach = std::max(reach, glm::dot(rest[v] - end, dir));
        }
        if (reach <= 0)
            reach = kDistalFraction * glm::length(along);
        p[std::size_t(idx(dj.tip))] = end + dir * reach;
    }

    // Every bone the frames are built from must have a length, in finite numbers.
    for (int j = 0; j < kJointCount; ++j) {
        const glm::vec3 here = p[std::size_t(j)];
        if (!std::isfinite(here.x) || !std::isfinite(here.y) || !std::isfinite(here.z))
            return Error{std::string(jointDef(j).name) + " is not at a finite position"};
        if (!movable(JointId(j)))
            continue;
        const JointId c = boneChild(JointId(j));
        if (glm::length(p[std::size_t(idx(c))] - here) < kShortestBone)
            return Error{"the bone from " + std::string(jointDef(j).name) + " to " +
                         std::string(jointDef(idx(c)).name) + " has no length"};
    }
    if (glm::length(glm::cross(at(p, JointId::IndexMcp) - at(p, JointId::PinkyMcp),
                               at(p, JointId::MiddleMcp) - at(p, JointId::Wrist))) <
        kShortestBone * kShortestBone)
        return Error{"the knuckles and the wrist are in one line: the palm has no plane"};
    h.m_side = h.m_map.side ? *h.m_map.side : sideFromGeometry(p);
    h.m_model.setHandedness(h.m_side);
    for (Digit d : kDigits) {
        const DigitJoints dj = digitJoints(d);
        for (int level = 1; level < 4; ++level)
            h.m_model.setBoneLength(idx(dj.at(level)),
                                    kMetresToMm *
                                        glm::length(at(p, dj.at(level)) - at(p, dj.at(level - 1))));
    }

    // The rig's frame to ours: its wrist to the origin, its fingers and palm normal onto our
    // neutral hand's, millimetres.
    h.m_ourNeutral = forwardKinematics(h.m_model, JointAngles{});
    Points ours{};
    for (int j = 0; j < kJointCount; ++j)
        ours[std::size_t(j)] = glm::vec3(h.m_ourNeutral[std::size_t(j)][3]);
    const glm::mat3 rigFrame =
        boneFrame(at(p, JointId::MiddleMcp) - at(p, JointId::Wrist), palmNormal(p, h.m_side));
    const glm::mat3 ourFrame = boneFrame(at(ours, JointId::MiddleMcp) - at(ours, JointId::Wrist),
                                         palmNormal(ours, h.m_side));
    glm::mat4 toHand(ourFrame * glm::transpose(rigFrame) * kMetresToMm);
    toHand = toHand * glm::translate(glm::mat4(1), -at(p, JointId::Wrist));
    h.m_restNodes.resize(world.size());
    for (std::size_t n = 0; n < world.size(); ++n)
        h.m_restNodes[n] = toHand * world[n];
    for (int j = 0; j < kJointCount; ++j)
        h.m_restJoint[std::size_t(j)] = glm::vec3(toHand * glm::vec4(p[std::size_t(j)], 1));

    const glm::vec3 rigNormal = palmNormal(h.m_restJoint, h.m_side);
    const glm::vec3 ourNormal = palmNormal(ours, h.m_side);
    for (int j = 0; j < kJointCount; ++j) {
        if (!movable(JointId(j)))
            continue;
        const JointId c = boneChild(JointId(j));
        h.m_boneRest[std::size_t(j)] =
            boneFrame(at(h.m_restJoint, c) - h.m_restJoint[std::size_t(j)], rigNormal);
        h.m_boneOurs[std::size_t(j)] = boneFrame(at(ours, c) - ours[std::size_t(j)], ourNormal);
    }
    h.m_indices = h.m_file.mesh.indices;
    return h;
}

Handedness RiggedHand::side() const {
    if (!m_mirrored)
        return m_side;
    return m_side == Handedness::Right ? Handedness::Left : Handedness::Right;
}

void RiggedHand::setMirrored(bool mirrored) {
    if (mirrored == m_mirrored)
        return;
    m_mirrored = mirrored;
    for (std::size_t t = 0; t + 2 < m_indices.size(); t += 3)
        std::swap(m_indices[t + 1], m_indices[t + 2]); // a mirror image turns every winding
}

glm::mat4 RiggedHand::mirror(const glm::mat4& m) const {
    if (!m_mirrored)
        return m;
    const glm::mat4 s = glm::scale(glm::mat4(1), glm::vec3(-1, 1, 1));
    return s * m * s;
}

RiggedHand::Posed RiggedHand::solve(const JointAngles& angles) const {
    const JointTransforms fk = forwardKinematics(m_model, angles);
    // Each of our joints' rigid motion from the rig's rest, parents first (JointId order).
    std::array<glm::mat4, kJointCount> motion{};
    Posed out;
    for (int j = 0; j < kJointCount; ++j) {
        const std::size_t js = std::size_t(j);
        const int parent = jointDef(j).parent;
        const glm::mat4 inherited = parent < 0 ? glm::mat4(1) : motion[std::size_t(parent)];
        if (!movable(JointId(j))) {
            motion[js] = inherited;
        } else {
            // The bone turns from its rest frame into the frame our bone has in the pose.
            const glm::mat3 turn = rotationOf(fk[js]) *
                                   glm::transpose(rotationOf(m_ourNeutral[js])) * m_boneOurs[js] *
                                   glm::transpose(m_boneRest[js]);
            const glm::vec3 rest = m_restJoint[js];
            const glm::vec3 posed = JointId(j) == JointId::Wrist
                                        ? glm::vec3(fk[js][3])
                                        : glm::vec3(inherited * glm::vec4(rest, 1));
            motion[js] = glm::translate(glm::mat4(1), posed) * glm::mat4(turn) *
                         glm::translate(glm::mat4(1), -rest);
        }
        glm::mat4 frame = motion[js] * glm::translate(glm::mat4(1), m_restJoint[js]);
        if (movable(JointId(j)))
            frame = frame * glm::mat4(m_boneRest[js]);
        out.joints[js] = mirror(frame);
    }
    // The nodes: a mapped one moves with its joint, any other keeps its place on its parent.
    std::vector<int> jointOf(m_file.nodes.size(), -1);
    for (int j = 0; j < kJointCount; ++j)
        if (const int n = m_map.node[std::size_t(j)]; n >= 0)
            jointOf[std::size_t(n)] = j;
    out.nodes.resize(m_file.nodes.size());
    for (int n : m_file.order) {
        const std::size_t ns = std::size_t(n);
        const int parent = m_file.nodes[ns].parent;
        if (jointOf[ns] >= 0)
            out.nodes[ns] = motion[std::size_t(jointOf[ns])] * m_restNodes[ns];
        else if (parent < 0)
            out.nodes[ns] = m_restNodes[ns];
        else
            out.nodes[ns] = out.nodes[std::size_t(parent)] * m_file.nodes[ns].local;
    }
    return out;
}

JointTransforms RiggedHand::joints(const JointAngles& angles) const {
    return solve(angles).joints;
}

void RiggedHand::skin(const JointAngles& angles, std::vector<glm::vec3>& positions,
                      std::vector<glm::vec3>& normals) const {
    const Posed posed = solve(angles);
    const glm::mat4 flip = glm::scale(glm::mat4(1), glm::vec3(m_mirrored ? -1 : 1, 1, 1));
    std::vector<glm::mat4> palette(m_file.skinJoints.size());
    for (std::size_t k = 0; k < palette.size(); ++k)
        palette[k] = flip * posed.nodes[std::size_t(m_file.skinJoints[k])] * m_file.inverseBind[k];
    const RigMesh& mesh = m_file.mesh;
    positions.resize(mesh.positions.size());
    normals.resize(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        glm::mat4 m(0);
        for (int k = 0; k < 4; ++k)
            if (const float w = mesh.weights[v][k]; w > 0)
                m += w * palette[mesh.joints[v][std::size_t(k)]];
        positions[v] = glm::vec3(m * glm::vec4(mesh.positions[v], 1));
        const glm::vec3 n = glm::transpose(glm::inverse(glm::mat3(m))) * mesh.normals[v];
        normals[v] = glm::length(n) > 1e-12f ? glm::normalize(n) : glm::vec3(0, 0, 1);
    }
}

} // namespace hc::rig
