#include "profile.h"

#include <cmath>
#include <sstream>

namespace hc {
namespace {

Profile makeProfile(std::string name, double bend, double spread, double wrist, double mm) {
    Profile p;
    p.name = std::move(name);
    for (int i = 0; i < kDofCount; ++i) {
        switch (dofInfo(i).kind) {
        case DofKind::Bend:
            p.step[i] = bend;
            break;
        case DofKind::Spread:
            p.step[i] = spread;
            break;
        case DofKind::Translation:
            p.step[i] = mm;
            break;
        default:
            p.step[i] = wrist;
            break;
        }
    }
    return p;
}

} // namespace

const Profile& paperProfile() {
    static const Profile p = makeProfile("paper", 10, 5, 20, 10);
    return p;
}

const Profile& fineProfile() {
    // Every step divides the paper's exactly: 10/2, 5/1, 20/5, 10/2.
    static const Profile p = makeProfile("fine", 2, 1, 5, 2);
    return p;
}

const Profile* builtinProfile(std::string_view name) {
    if (name == paperProfile().name)
        return &paperProfile();
    if (name == fineProfile().name)
        return &fineProfile();
    return nullptr;
}

Status validateProfile(const Profile& p) {
    if (p.name.empty())
        return Error{"a profile needs a name"};
    for (char c : p.name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'))
            return Error{"profile name '" + p.name + "' may only use letters, digits, '-' and '_'"};
    for (int i = 0; i < kDofCount; ++i) {
        double s = p.step[i];
        if (!std::isfinite(s) || s <= 0 || s > 360)
            return Error{std::string("step of '") + dofInfo(i).letter +
                         "' must be a positive number up to 360"};
    }
    return Ok{};
}

std::array<double, kDofCount> toAngles(const PoseVector& v, const Profile& p) {
    std::array<double, kDofCount> a{};
    for (int i = 0; i < kDofCount; ++i)
        a[i] = v[i] * p.step[i];
    return a;
}

Result<Conversion> convert(const PoseVector& v, const Profile& from, const Profile& to) {
    Conversion c;
    std::ostringstream report;
    for (int i = 0; i < kDofCount; ++i) {
        const double value = v[i] * from.step[i];
        const double steps = value / to.step[i];
        const double nearest = std::round(steps);
        if (std::abs(nearest) > kMaxSteps)
            return Error{std::string("'") + dofInfo(i).letter + "' would need " +
                         std::to_string(static_cast<long long>(nearest)) + " steps of " + to.name +
                         " (limit " + std::to_string(kMaxSteps) + ")"};
        c.vector[i] = static_cast<int>(nearest);
        // Relative tolerance: steps like 2.5 are exact in binary only up to rounding.
        if (std::abs(steps - nearest) > 1e-9 * std::max(1.0, std::abs(steps))) {
            c.rounded.push_back(i);
            if (!report.str().empty())
                report << "; ";
            report << dofInfo(i).letter << ": " << value << " -> " << nearest * to.step[i];
        }
    }
    c.report = report.str();
    return c;
}

} // namespace hc
