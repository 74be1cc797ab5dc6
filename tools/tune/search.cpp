#include "search.h"

#include "collision.h"
#include "criteria.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace hc::tune {

const std::vector<Parameter>& parameters() {
    using P = HandParameters;
    static const std::vector<Parameter> list = [] {
        std::vector<Parameter> v;
        const char* fan[4] = {"fan.index", "fan.middle", "fan.ring", "fan.pinky"};
        const char* conv[4] = {"convergence.index", "convergence.middle", "convergence.ring",
                               "convergence.pinky"};
        for (int f = 0; f < 4; ++f)
            v.push_back({fan[f], nullptr, &P::fan, nullptr, f, -15, 15});
        for (int f = 0; f < 4; ++f)
            v.push_back({conv[f], nullptr, &P::convergence, nullptr, f, -15, 30});
        v.push_back({"thumbAbduction", &P::thumbAbduction, nullptr, nullptr, 0, 20, 70});
        v.push_back({"thumbElevation", &P::thumbElevation, nullptr, nullptr, 0, 0, 40});
        v.push_back({"thumbTwist", &P::thumbTwist, nullptr, nullptr, 0, -90, 0});
        v.push_back({"thumbDistalTwist", &P::thumbDistalTwist, nullptr, nullptr, 0, -90, 30});
        v.push_back({"thumbIpTwist", &P::thumbIpTwist, nullptr, nullptr, 0, -30, 60});
        v.push_back({"thumbMcpObliquity", &P::thumbMcpObliquity, nullptr, nullptr, 0, -20, 40});
        v.push_back({"thumbIpObliquity", &P::thumbIpObliquity, nullptr, nullptr, 0, -20, 40});
        v.push_back({"thumbSpreadTilt", &P::thumbSpreadTilt, nullptr, nullptr, 0, 0, 60});
        v.push_back({"thumbSpreadAzimuth", &P::thumbSpreadAzimuth, nullptr, nullptr, 0, 45, 135});
        // The short ends of the anthropometric ranges up to their long ends (mm).
        v.push_back({"thumbLength.metacarpal", nullptr, nullptr, &P::thumbLength, 0, 44, 48});
        v.push_back({"thumbLength.proximal", nullptr, nullptr, &P::thumbLength, 1, 30, 34});
        v.push_back({"thumbLength.distal", nullptr, nullptr, &P::thumbLength, 2, 25, 30});
        return v;
    }();
    return list;
}

float get(const HandParameters& p, const Parameter& q) {
    if (q.field)
        return p.*q.field;
    if (q.finger)
        return (p.*q.finger)[static_cast<std::size_t>(q.index)];
    return (p.*q.thumb)[static_cast<std::size_t>(q.index)];
}

void set(HandParameters& p, const Parameter& q, float value) {
    value = std::clamp(value, q.lo, q.hi);
    if (q.field)
        p.*q.field = value;
    else if (q.finger)
        (p.*q.finger)[static_cast<std::size_t>(q.index)] = value;
    else
        (p.*q.thumb)[static_cast<std::size_t>(q.index)] = value;
}

float collisionExcess(const HandModel& model, const SearchOptions& options) {
    if (options.collisionPoses.empty())
        return 0;
    const CollisionMeasure measure(model);
    float sum = 0;
    for (const PoseVector& pose : options.collisionPoses)
        sum += std::max(0.0f, measure.worst(forwardKinematics(model, pose)).depth -
                                  options.collisionTolerance);
    return sum;
}

SearchResult search(const HandParameters& start, const SearchOptions& options) {
    const auto& params = parameters();
    const auto score = [&](HandParameters p) {
        p.bendOrder = options.order;
        // A failed criterion outweighs any amount of margin elsewhere.
        const HandModel model = HandModel::fromParameters(p);
        const auto results = evaluateShapes(model);
        return 100 * (objective(results) + collisionExcess(model, options)) +
               objective(results, options.margin);
    };
    SearchResult r;
    r.best = start;
    r.best.bendOrder = options.order;
    r.startObjective = r.bestObjective = score(start);
    std::vector<float> width(params.size());
    for (std::size_t i = 0; i < params.size(); ++i)
        width[i] = (params[i].hi - params[i].lo) / 20;
    std::mt19937 rng(options.seed);
    std::vector<std::size_t> free;
    for (std::size_t i = 0; i < params.size(); ++i)
        if (std::none_of(options.frozen.begin(), options.frozen.end(),
                         [&](std::string_view f) { return params[i].name.starts_with(f); }))
            free.push_back(i);
    if (free.empty())
        return r;
    std::uniform_int_distribution<std::size_t> pick(0, free.size() - 1);
    std::uniform_int_distribution<int> howMany(1, 3);
    std::normal_distribution<float> gauss(0, 1);
    for (int it = 0; it < options.iterations && r.bestObjective > 0; ++it) {
        HandParameters trial = r.best;
        std::vector<std::size_t> moved;
        for (int k = howMany(rng); k > 0; --k) {
            const std::size_t i = free[pick(rng)];
            set(trial, params[i], get(trial, params[i]) + width[i] * gauss(rng));
            moved.push_back(i);
        }
        const float s = score(trial);
        const bool better = s <= r.bestObjective;
        if (better) {
            r.best = trial;
            r.bestObjective = s;
            ++r.accepted;
        }
        for (std::size_t i : moved) {
            const float range = params[i].hi - params[i].lo;
            width[i] = std::clamp(width[i] * (better ? 1.3f : 0.9f), range / 1000, range / 4);
        }
    }
    return r;
}

} // namespace hc::tune
