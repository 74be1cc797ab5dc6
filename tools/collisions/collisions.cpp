// handcollisions: the worst bone-capsule interpenetration (core/hand/collision.h) of every entry
// of library seed or export files, at every key of an animation, one line per entry:
//   build/tools/handcollisions db/seed/*.tsv | sort -k2 -t$'\t' -g -r
// Built with -DHANDCODE_TOOLS=ON.
#include "collision.h"
#include "motion.h"
#include "profile.h"
#include <cstdio>
#include <fstream>
#include <sstream>
#include <iostream>
int main(int argc, char** argv) {
    hc::CollisionMeasure m(hc::HandModel::standard());
    for (int f = 1; f < argc; ++f) {
        std::ifstream in(argv[f]);
        std::string line;
        while (std::getline(in, line)) {
            if (line.empty() || line[0] == '#') continue;
            std::stringstream ss(line);
            std::string name, cat, code;
            std::getline(ss, name, '\t'); std::getline(ss, cat, '\t'); std::getline(ss, code, '\t');
            auto mo = hc::parseMotion(code);
            if (!mo) { std::printf("%s: ERR %s\n", name.c_str(), mo.error().describe().c_str()); continue; }
            std::vector<hc::PoseVector> poses;
            if (mo->isAnimation()) for (auto& k : mo->animation().keys()) poses.push_back(k.pose);
            else poses.push_back(mo->pose());
            float worst = 0; std::string d;
            for (auto& p : poses) {
                auto r = m.worst(hc::forwardKinematics(m.model(), p));
                if (r.depth > worst) { worst = r.depth; d = r.describe(); }
            }
            std::printf("%s\t%.1f\t%s\t%s\n", name.c_str(), double(worst), cat.c_str(), d.c_str());
        }
    }
}
