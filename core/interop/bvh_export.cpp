// BVH (docs/interop.md, "BVH"): the hierarchy with offsets from the neutral pose of the current
// bone lengths, every joint's frame at rest aligned with the world (the BVH convention: all
// channels zero is the neutral hand), then one line per frame in one rotation order, Z X Y.

#include "export.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace hc::interop {

namespace {

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6f", std::fabs(v) < 5e-7 ? 0.0 : v);
    return buf;
}

std::string offsetLine(const std::string& indent, const glm::dvec3& d) {
    return indent + "OFFSET " + number(d.x) + " " + number(d.y) + " " + number(d.z) + "\n";
}

glm::dvec3 position(const JointTransforms& world, int j) {
    return glm::dvec3(world[std::size_t(j)][3]);
}

// The joint and, depth first, its children; a joint without children is its parent's End Site.
void writeJoint(std::string& out, int j, const JointTransforms& rest, int depth) {
    const std::string indent(std::size_t(depth) * 2, ' ');
    const int parent = jointDef(j).parent;
    const glm::dvec3 offset =
        parent < 0 ? glm::dvec3(0) : position(rest, j) - position(rest, parent);
    std::vector<int> children;
    for (int c = 0; c < kJointCount; ++c)
        if (jointDef(c).parent == j)
            children.push_back(c);
    if (children.empty()) {
        out += indent + "End Site\n" + indent + "{\n" + offsetLine(indent + "  ", offset) + indent +
               "}\n";
        return;
    }
    out += indent + (parent < 0 ? "ROOT " : "JOINT ") + std::string(jointDef(j).name) + "\n" +
           indent + "{\n" + offsetLine(indent + "  ", offset);
    out += indent + (parent < 0 ? "  CHANNELS 6 Xposition Yposition Zposition "
                                  "Zrotation Xrotation Yrotation\n"
                                : "  CHANNELS 3 Zrotation Xrotation Yrotation\n");
    for (int c : children)
        writeJoint(out, c, rest, depth + 1);
    out += indent + "}\n";
}

// The joints that carry channels, in the hierarchy's depth-first order.
void channelOrder(int j, std::vector<int>& order) {
    bool leaf = true;
    for (int c = 0; c < kJointCount; ++c)
        leaf = leaf && jointDef(c).parent != j;
    if (leaf)
        return;
    order.push_back(j);
    for (int c = 0; c < kJointCount; ++c)
        if (jointDef(c).parent == j)
            channelOrder(c, order);
}

// A value near `previous` equal to `angle` modulo a turn (no jumps of 360 between frames).
double unwrap(double angle, double previous) {
    constexpr double kTurn = 2 * std::numbers::pi;
    return angle - kTurn * std::round((angle - previous) / kTurn);
}

} // namespace

glm::dvec3 eulerZXY(const glm::dmat3& r) {
    // r = Rz(z) Rx(x) Ry(y): r[1][2] (row 2, column 1) = sin x.
    const double x = std::asin(std::clamp(r[1][2], -1.0, 1.0));
    const double y = std::atan2(-r[0][2], r[2][2]);
    const double z = std::atan2(-r[1][0], r[1][1]);
    return {x, y, z};
}

Result<std::string> bvhText(const ExportInput& input, ExportReport* report) {
    if (input.clips.size() != 1)
        return Error{kBvhHoldsOneClip};
    const Clip& clip = input.clips[0];
    const double rate = exportRate(clip, input.fps);
    if (!(rate > 0) || rate > kMaxFps)
        return Error{"the sampling rate must be above 0 and at most 1000 frames per second"};
    if (Status s = checkSampleCount(clip, rate); !s)
        return s.error();
    std::vector<JointAngles> frames;
    if (clip.motion.isAnimation()) {
        auto all = clip.motion.animation().sampleAll(rate, clip.profile);
        if (!all)
            return all.error();
        frames = std::move(all).value();
    } else {
        frames = {toAngles(clip.motion.pose(), clip.profile)};
    }

    const JointTransforms rest = forwardKinematics(input.model, JointAngles{});
    std::string out = "HIERARCHY\n";
    writeJoint(out, idx(JointId::Forearm), rest, 0);
    char header[96];
    std::snprintf(header, sizeof header, "MOTION\nFrames: %zu\nFrame Time: %.8f\n", frames.size(),
                  1.0 / rate);
    out += header;

    std::vector<int> order;
    channelOrder(idx(JointId::Forearm), order);
    std::vector<glm::dvec3> previous(kJointCount, glm::dvec3(0));
    std::array<glm::dmat3, kJointCount> restTurn;
    for (std::size_t j = 0; j < kJointCount; ++j)
        restTurn[j] = glm::dmat3(rest[j]);
    for (const JointAngles& angles : frames) {
        const JointTransforms world = forwardKinematics(input.model, angles);
        // A joint's BVH frame: its world rotation relative to its rest one.
        std::array<glm::dmat3, kJointCount> turn;
        for (std::size_t j = 0; j < kJointCount; ++j)
            turn[j] = glm::dmat3(world[j]) * glm::transpose(restTurn[j]);
        std::string line;
        const glm::dvec3 root = position(world, idx(JointId::Forearm));
        line = number(root.x) + " " + number(root.y) + " " + number(root.z);
        for (int j : order) {
            const int parent = jointDef(j).parent;
            const glm::dmat3 local =
                parent < 0 ? turn[std::size_t(j)]
                           : glm::transpose(turn[std::size_t(parent)]) * turn[std::size_t(j)];
            glm::dvec3 e = eulerZXY(local);
            glm::dvec3& p = previous[std::size_t(j)];
            e = {unwrap(e.x, p.x), unwrap(e.y, p.y), unwrap(e.z, p.z)};
            p = e;
            const glm::dvec3 deg = glm::degrees(e);
            line += " " + number(deg.z) + " " + number(deg.x) + " " + number(deg.y);
        }
        out += line + "\n";
    }
    if (report)
        report->frames = frames.size();
    return out;
}

} // namespace hc::interop
