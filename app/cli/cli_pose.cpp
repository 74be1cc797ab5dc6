// handcode-cli pose CODE: the pose as JSON (docs/spec.md §4.2).

#include "cli_common.h"
#include "commands.h"

#include "code.h"
#include "forearm.h"
#include "joint_limits.h"
#include "kinematics.h"
#include "skeleton.h"

#include <cstdio>
#include <string>

namespace hc::cli {

const char kPoseUsage[] =
    "usage: handcode-cli pose CODE [--left] [--clamp] [--profile NAME] [--hand FILE] [--db FILE]\n"
    "\n"
    "Prints the pose of CODE as JSON: the compact code, the 26-integer vector, the joint\n"
    "values per letter (degrees, millimetres for x y z) and the world positions (mm) of the\n"
    "wrist and of base, mid, end and tip of every digit, and the point of the drawn forearm's\n"
    "axis 100 mm from the wrist (\"forearm\"). Frame: neutral right hand, origin at the\n"
    "wrist joint, +y toward the fingers, +z out of the palm, +x toward the thumb.\n"
    "\n"
    "  --left          a left hand (mirror image; the code is unchanged)\n"
    "  --hand FILE     the joints of a rigged glTF hand (.gltf, .glb or a mapping file,\n"
    "                  docs/rigs.md) retargeted to the pose; its own side unless --left\n"
    "  --clamp         clamp every joint into its anatomical range first\n"
    "  --profile NAME  quantization profile: paper (default) or fine\n"
    "  --db FILE       library used to resolve ASL references such as 0B0\n";

namespace {

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", v);
    // Trim trailing zeros so that integers print as integers.
    std::string s = buf;
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.')
        s.pop_back();
    if (s == "-0")
        s = "0";
    return s;
}

std::string point(glm::vec3 p) {
    return "[" + num(p.x) + "," + num(p.y) + "," + num(p.z) + "]";
}

std::string point(const JointTransforms& t, JointId joint) {
    return point(glm::vec3(t[static_cast<std::size_t>(idx(joint))][3]));
}

// docs/spec.md §4.4: the point of the drawn forearm's axis that `pose` reports.
constexpr float kForearmPointMm = 100;

} // namespace

int runPose(const Invocation& inv) {
    const Args& args = inv.args;
    const Profile* profile = builtinProfile(args.get("profile").value_or("paper"));
    if (!profile)
        return inv.usageError("unknown profile '" + *args.get("profile") + "'");

    auto resolver = openResolver(args);
    if (!resolver)
        return inv.fail(resolver.error(), kExitBadInput);
    ParseOptions options;
    options.line = 1;
    options.resolver = &*resolver;
    auto parsed = parseCode(args.positional[0], options);
    if (!parsed)
        return inv.fail(parsed.error(), kExitBadInput);

    auto hand = openHand(args);
    if (!hand)
        return inv.fail(hand.error(), kExitBadInput);
    HandModel model = *hand ? (*hand)->proportions() : HandModel::standard();
    const bool left = *hand ? (*hand)->side() == Handedness::Left : args.has("left");
    model.setHandedness(left ? Handedness::Left : Handedness::Right);
    PoseVector v = *parsed;
    if (args.has("clamp"))
        v = clampToLimits(v, *profile, model.bendOrder());
    const JointAngles angles = toAngles(v, *profile);
    const JointTransforms t = *hand ? (*hand)->joints(angles) : forwardKinematics(model, angles);

    std::string out = "{\n  \"code\": \"" + compact(v) + "\",\n  \"profile\": \"" + profile->name +
                      "\",\n  \"hand\": \"" + (left ? "left" : "right") +
                      "\",\n  \"vector\": " + formatVector(v) + ",\n  \"angles\": {";
    for (int i = 0; i < kDofCount; ++i)
        out += std::string(i ? ", " : "") + "\"" + dofInfo(i).letter + "\": " + num(angles[i]);
    out += "},\n  \"outside_range\": [";
    const auto violations = checkLimits(angles, model.bendOrder());
    for (std::size_t i = 0; i < violations.size(); ++i)
        out += std::string(i ? ", " : "") + "\"" + dofInfo(violations[i].dof).letter + "\"";
    out += "],\n  \"joints\": {\n    \"wrist\": " + point(t, JointId::Wrist);
    for (const Digit d : kDigits) {
        const DigitJoints j = digitJoints(d);
        const std::pair<const char*, JointId> points[] = {
            {"base", j.base}, {"mid", j.mid}, {"end", j.end}, {"tip", j.tip}};
        for (const auto& [name, joint] : points)
            out += ",\n    \"" + std::string(digitName(d)) + "_" + name + "\": " + point(t, joint);
    }
    out += "\n  },\n  \"forearm\": " + point(forearmPoint(t, kForearmPointMm)) + "\n}\n";
    std::fputs(out.c_str(), stdout);
    return kExitOk;
}

} // namespace hc::cli
