// handcode_export_expect: what a reader of an export must find, computed without the exporter:
// the world rotation and position of every joint at chosen frames, straight from core's
// forward kinematics and animation sampling (tests/interop/README.md).
//
//   handcode_export_expect (--code TEXT | --text FILE | --entry NAME | --category C)
//                          [--db FILE] [--left] [--fps N] -o EXPECTED.json
//
// --text reads a code or animation text from FILE (what `handcode-cli spell` prints).

#include "kinematics.h"
#include "library.h"
#include "motion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Clip {
    std::string name;
    hc::Motion motion;
    hc::Profile profile;
};

[[noreturn]] void die(const std::string& message) {
    std::fprintf(stderr, "handcode_export_expect: %s\n", message.c_str());
    std::exit(2);
}

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (char c : s)
        out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    return out + "\"";
}

// {"joint": {"q": [x, y, z, w], "p": [x, y, z] (mm)}, ...}
std::string joints(const hc::JointTransforms& world) {
    std::string out = "{";
    for (int j = 0; j < hc::kJointCount; ++j) {
        const glm::dquat q = glm::normalize(glm::quat_cast(glm::dmat3(world[std::size_t(j)])));
        const glm::dvec3 p(world[std::size_t(j)][3]);
        out += std::string(j ? ", " : "") + quoted(std::string(hc::jointDef(j).name)) +
               ": {\"q\": [" + num(q.x) + ", " + num(q.y) + ", " + num(q.z) + ", " + num(q.w) +
               "], \"p\": [" + num(p.x) + ", " + num(p.y) + ", " + num(p.z) + "], \"parent\": " +
               quoted(j ? std::string(hc::jointDef(hc::jointDef(j).parent).name) : "") + "}";
    }
    return out + "}";
}

Clip entryClip(const hc::db::Entry& e, const hc::AslResolver& resolver) {
    hc::MotionOptions options;
    options.resolver = &resolver;
    options.ignoreWhitespace = false;
    auto motion = hc::parseMotion(e.code, options);
    if (!motion)
        die("entry '" + e.name + "': " + motion.error().message);
    return {e.name, *motion, *hc::builtinProfile(e.profile)};
}

} // namespace

int main(int argc, char** argv) {
    std::map<std::string, std::string> opt;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--left")
            opt[a] = "1";
        else if (i + 1 < argc)
            opt[a] = argv[++i];
        else
            die("missing value after " + a);
    }
    if (!opt.count("-o"))
        die("-o EXPECTED.json is required");
    std::unique_ptr<hc::db::Library> library;
    if (opt.count("--db")) {
        auto opened = hc::db::Library::open(opt["--db"]);
        if (!opened)
            die(opened.error().describe());
        library = std::move(opened).value();
    }
    std::vector<Clip> clips;
    if (opt.count("--code") || opt.count("--text")) {
        std::string text = opt["--code"];
        if (opt.count("--text")) {
            std::ifstream in(opt["--text"]);
            std::stringstream s;
            s << in.rdbuf();
            text = s.str();
        }
        hc::AslResolver resolver = library ? library->resolver() : hc::builtinAslResolver();
        hc::MotionOptions options;
        options.resolver = &resolver;
        auto motion = hc::parseMotion(text, options);
        if (!motion)
            die(motion.error().describe());
        clips.push_back({"", *motion, hc::paperProfile()});
    } else if (library && (opt.count("--entry") || opt.count("--category"))) {
        const hc::AslResolver resolver = library->resolver();
        if (opt.count("--entry")) {
            auto e = library->find(opt["--entry"]);
            if (!e || !*e)
                die("no entry '" + opt["--entry"] + "'");
            clips.push_back(entryClip(**e, resolver));
        } else {
            auto entries = library->list(hc::db::categoryFromName(opt["--category"]));
            if (!entries)
                die(entries.error().describe());
            for (const auto& e : *entries)
                clips.push_back(entryClip(e, resolver));
        }
    } else {
        die("give --code, --text, or --db with --entry or --category");
    }

    hc::HandModel model = hc::HandModel::standard();
    if (opt.count("--left"))
        model.setHandedness(hc::Handedness::Left);
    const double fps = opt.count("--fps") ? std::stod(opt["--fps"]) : 0;
    std::string out = "{\"hand\": \"" + std::string(opt.count("--left") ? "left" : "right") +
                      "\",\n \"rest\": " + joints(hc::forwardKinematics(model, hc::JointAngles{})) +
                      ",\n \"clips\": [";
    for (std::size_t c = 0; c < clips.size(); ++c) {
        const Clip& clip = clips[c];
        const bool moves = clip.motion.isAnimation();
        const double rate = fps > 0 ? fps : moves ? clip.motion.animation().fps() : 30;
        // Frames of the sampling grid (what every reader reproduces exactly): nine spread
        // over the timeline, and the frame before each key (a stepped hold's last frame).
        const double last = moves ? std::ceil(clip.motion.animation().duration() * rate - 1e-9) : 0;
        std::vector<double> frames;
        for (int i = 0; i <= 8; ++i)
            frames.push_back(std::round(last * i / 8));
        if (moves)
            for (const hc::Keyframe& k : clip.motion.animation().keys())
                frames.push_back(
                    std::max(0.0, std::ceil(k.frame / clip.motion.animation().fps() * rate) - 1));
        std::sort(frames.begin(), frames.end());
        frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
        out += std::string(c ? "," : "") + "\n  {\"name\": " + quoted(clip.name) +
               ", \"animated\": " + (moves ? "true" : "false") + ", \"rate\": " + num(rate) +
               ", \"frames\": [";
        for (std::size_t i = 0; i < frames.size(); ++i) {
            const double t = frames[i] / rate;
            const hc::JointAngles angles =
                moves ? clip.motion.animation().sampleAtTime(t, clip.profile)
                      : hc::toAngles(clip.motion.pose(), clip.profile);
            out += std::string(i ? "," : "") + "\n   {\"frame\": " + num(frames[i]) +
                   ", \"t\": " + num(t) +
                   ", \"joints\": " + joints(hc::forwardKinematics(model, angles)) + "}";
        }
        out += "]}";
    }
    out += "]}\n";
    std::ofstream file(opt["-o"]);
    file << out;
    if (!file)
        die("cannot write '" + opt["-o"] + "'");
    return 0;
}
