// handtune: scores the default hand against the paper's codes and retunes it.
//
//   handtune                      per-shape table of the shape criteria (tools/tune/criteria.h)
//   handtune --checks             ... with every check, its measured value and bound
//   handtune --order              TipToBase vs BaseToTip: joint angles and counts per shape
//   handtune --search N [--seed S] [--base-to-tip]
//                                 bounded random search from the current parameters; prints
//                                 the best set as HandParameters fields and its table
//   --collide FILE                (repeatable) the search also keeps every entry (each key of
//                                 an animation) of a library seed/export file from going
//                                 deeper than 4 mm into itself (core/hand/collision.h)
//   --freeze PREFIX               (repeatable) hold the parameters named PREFIX... fixed
//   --set NAME=VALUE              (repeatable) start from other parameter values (names as
//                                 printed by --search)
// See docs/handmodel.md ("Tuning method").

#include "criteria.h"
#include "search.h"

#include "code.h"
#include "motion.h"
#include "paper_codes.h"
#include "seed_entries.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace {

using namespace hc;
using namespace hc::tune;

void printTable(const std::vector<ShapeResult>& results, bool checks) {
    std::printf("%-12s %7s  %-9s %s\n", "shape", "checks", "verdict", "worst check");
    int good = 0;
    for (const ShapeResult& r : results) {
        const Check* worst = nullptr;
        for (const Check& c : r.checks)
            if (!c.passes() && (!worst || c.violation() > worst->violation()))
                worst = &c;
        const bool ok = worst == nullptr;
        good += ok;
        std::printf("%-12s %3d/%-3zu  %-9s", r.name.c_str(), r.passed(), r.checks.size(),
                    ok ? "pass" : "FAIL");
        if (worst)
            std::printf(" %s = %.3g (%s %.3g)", worst->what.c_str(), worst->value,
                        worst->less ? "<" : ">", worst->bound);
        std::printf("\n");
        if (checks)
            for (const Check& c : r.checks)
                std::printf("    %-40s %8.3f %s %-8.3g %s\n", c.what.c_str(), c.value,
                            c.less ? "<" : ">", c.bound, c.passes() ? "" : "FAIL");
    }
    std::printf("%d of %zu shapes meet every criterion; violations %.4f; objective at 10%% "
                "margin %.4f\n",
                good, results.size(), objective(results), objective(results, 0.1f));
}

// Fingers whose end-joint bend is no more than 10 degrees beyond the middle joint's.
int plausibleFingers(const PosedHand& h) {
    int n = 0;
    for (Digit f : kFingers)
        n += h.bendAt(f, 2) <= h.bendAt(f, 1) + 10.0f;
    return n;
}

void printOrders(const HandParameters& base) {
    HandParameters p = base;
    p.bendOrder = BendOrder::BaseToTip;
    const HandModel baseToTip = HandModel::fromParameters(p);
    p.bendOrder = BendOrder::TipToBase;
    const HandModel tipToBase = HandModel::fromParameters(p);
    const auto b = evaluateShapes(baseToTip);
    const auto t = evaluateShapes(tipToBase);
    std::printf("index MCP/PIP/DIP bend (deg), plausible fingers (DIP <= PIP + 10), checks\n");
    std::printf("%-12s | %-13s %5s %7s | %-13s %5s %7s\n", "shape", "BaseToTip", "plaus", "checks",
                "TipToBase", "plaus", "checks");
    int plausB = 0, plausT = 0, passB = 0, passT = 0, table1 = 0;
    for (std::size_t i = 0; i < b.size(); ++i) {
        const auto pose = parseCode(b[i].code);
        if (!pose)
            continue;
        const PosedHand hb(*pose, baseToTip), ht(*pose, tipToBase);
        const int pb = plausibleFingers(hb), pt = plausibleFingers(ht);
        const bool isTable1 = i >= b.size() - 8; // the last eight shapes are Table 1
        if (isTable1) {
            plausB += pb;
            plausT += pt;
            passB += b[i].passed() == int(b[i].checks.size());
            passT += t[i].passed() == int(t[i].checks.size());
            ++table1;
        }
        std::printf("%-12s | %3.0f/%3.0f/%3.0f   %3d/4 %3d/%-3zu | %3.0f/%3.0f/%3.0f   %3d/4 "
                    "%3d/%-3zu\n",
                    b[i].name.c_str(), hb.bendAt(Digit::Index, 0), hb.bendAt(Digit::Index, 1),
                    hb.bendAt(Digit::Index, 2), pb, b[i].passed(), b[i].checks.size(),
                    ht.bendAt(Digit::Index, 0), ht.bendAt(Digit::Index, 1),
                    ht.bendAt(Digit::Index, 2), pt, t[i].passed(), t[i].checks.size());
    }
    std::printf("Table 1: plausible fingers %d/%d BaseToTip, %d/%d TipToBase; shapes meeting "
                "every criterion %d/%d BaseToTip, %d/%d TipToBase\n",
                plausB, 4 * table1, plausT, 4 * table1, passB, table1, passT, table1);
    std::printf("objective: BaseToTip %.4f, TipToBase %.4f\n", objective(b), objective(t));
}

void printParameters(const HandParameters& p) {
    for (const Parameter& q : parameters())
        std::printf("  %-24s %7.2f\n", std::string(q.name).c_str(), get(p, q));
}

int usage() {
    std::fprintf(
        stderr, "usage: handtune [--checks] [--order] [--search N] [--seed S] "
                "[--base-to-tip] [--collide FILE]... [--freeze PREFIX]... [--set NAME=VALUE]...\n");
    return 2;
}

// Every pose of every entry of a seed/export file (entries whose code does not parse are left).
bool readPoses(const char* file, std::vector<PoseVector>& out) {
    std::vector<tools::SeedEntry> entries;
    if (!tools::readSeedEntries(file, entries))
        return false;
    for (const tools::SeedEntry& e : entries)
        out.insert(out.end(), e.poses.begin(), e.poses.end());
    return true;
}

bool setParameter(HandParameters& p, std::string_view assignment) {
    const auto eq = assignment.find('=');
    if (eq == std::string_view::npos)
        return false;
    for (const Parameter& q : parameters())
        if (q.name == assignment.substr(0, eq)) {
            set(p, q, std::strtof(std::string(assignment.substr(eq + 1)).c_str(), nullptr));
            return true;
        }
    return false;
}

} // namespace

int main(int argc, char** argv) {
    bool checks = false, order = false, baseToTip = false;
    SearchOptions search;
    std::vector<std::string_view> assignments;
    int iterations = 0;
    for (int i = 1; i < argc; ++i) {
        const std::string_view a = argv[i];
        const auto number = [&](long lo, long hi) -> long {
            if (i + 1 >= argc)
                return -1;
            char* end = nullptr;
            const long v = std::strtol(argv[++i], &end, 10);
            return *end == '\0' && v >= lo && v <= hi ? v : -1;
        };
        if (a == "--checks") {
            checks = true;
        } else if (a == "--order") {
            order = true;
        } else if (a == "--base-to-tip") {
            baseToTip = true;
        } else if (a == "--search") {
            const long n = number(1, 10000000);
            if (n < 0)
                return usage();
            iterations = int(n);
        } else if (a == "--seed") {
            const long s = number(0, 0xFFFFFFFFL);
            if (s < 0)
                return usage();
            search.seed = std::uint32_t(s);
        } else if (a == "--collide" && i + 1 < argc) {
            if (!readPoses(argv[++i], search.collisionPoses))
                return usage();
        } else if (a == "--freeze" && i + 1 < argc) {
            search.frozen.push_back(argv[++i]);
        } else if (a == "--set" && i + 1 < argc) {
            assignments.push_back(argv[++i]);
        } else {
            return usage();
        }
    }
    HandParameters params;
    for (const std::string_view a : assignments)
        if (!setParameter(params, a))
            return usage();
    params.bendOrder = baseToTip ? BendOrder::BaseToTip : BendOrder::TipToBase;
    if (order) {
        printOrders(params);
        return 0;
    }
    if (iterations > 0) {
        search.iterations = iterations;
        search.order = params.bendOrder;
        const SearchResult r = tune::search(params, search);
        std::printf("search: %d iterations, seed %u, %d accepted; objective at %.0f%% margin "
                    "%.4f -> %.4f; collision excess over %zu poses %.2f mm\n",
                    iterations, search.seed, r.accepted, 100 * search.margin, r.startObjective,
                    r.bestObjective, search.collisionPoses.size(),
                    collisionExcess(HandModel::fromParameters(r.best), search));
        printParameters(r.best);
        params = r.best;
    }
    printTable(evaluateShapes(HandModel::fromParameters(params)), checks);
    return 0;
}
