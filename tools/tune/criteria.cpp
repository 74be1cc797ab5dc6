#include "criteria.h"

#include "code.h"
#include "paper_codes.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <string_view>

namespace hc::tune {
namespace {

// Thresholds of tests/core/paper_shapes_test.cpp (explained there).
constexpr float kTouch = 20.0f;
constexpr float kExtended = 0.95f;
constexpr float kCurled = 0.65f;

constexpr Digit T = Digit::Thumb, I = Digit::Index, M = Digit::Middle, R = Digit::Ring,
                P = Digit::Pinky;

std::string name(Digit d) {
    return std::string(digitName(d));
}

// Collects the checks of one shape.
class Checker {
public:
    explicit Checker(std::vector<Check>& out) : m_out(out) {}
    void less(std::string what, float value, float bound) {
        m_out.push_back({std::move(what), value, bound, true});
    }
    void more(std::string what, float value, float bound) {
        m_out.push_back({std::move(what), value, bound, false});
    }
    void extended(const PosedHand& h, std::initializer_list<Digit> digits) {
        for (Digit d : digits)
            more(name(d) + " straightness", h.straightness(d), kExtended);
    }
    void curled(const PosedHand& h, std::initializer_list<Digit> digits) {
        for (Digit d : digits)
            less(name(d) + " straightness", h.straightness(d), kCurled);
    }

private:
    std::vector<Check>& m_out;
};

using ShapeCheck = std::function<void(const PosedHand& h, const PosedHand& neutral, Checker&)>;

struct Shape {
    std::string_view name;
    std::string_view code;
    ShapeCheck check;
};

void twoChecks(const PosedHand& h, const PosedHand&, Checker& c) {
    c.extended(h, {I, M});
    c.curled(h, {R, P});
    c.more("index-middle chord angle", h.chordAngleBetween(I, M), 12);
    c.less("thumb tip to curled ring", h.thumbTipToFingerEnd(R), 27);
}

void tenChecks(const PosedHand& h, const PosedHand&, Checker& c) {
    c.curled(h, {I, M, R, P});
    c.extended(h, {T});
    c.less("thumb lean from +y", PosedHand::angle(h.tip(T) - h.at(JointId::ThumbCmc), {0, 1, 0}),
           45);
    c.more("thumb tip x - index MCP x", h.tip(T).x - h.at(JointId::IndexMcp).x, 0);
}

std::string_view paperCode(std::string_view shape) {
    for (const PaperCode& p : kPaperCodes)
        if (p.name == shape)
            return p.code;
    return {};
}

const std::vector<Shape>& shapes() {
    static const std::vector<Shape> list = {
        {"Zero", paperCode("Zero"),
         [](const PosedHand& h, const PosedHand& n, Checker& c) {
             c.less("index straightness", h.straightness(I), 0.92f);
             c.less("middle straightness", h.straightness(M), 0.92f);
             c.less("ring straightness", h.straightness(R), 0.98f);
             c.less("pinky straightness", h.straightness(P), 0.98f);
             c.less("thumb-index tips (mm)", h.tipDistance(T, I), 0.75f * n.tipDistance(T, I));
             c.more("index tip in front (mm)", h.tip(I).z, 25);
         }},
        {"One", paperCode("One"),
         [](const PosedHand& h, const PosedHand&, Checker& c) {
             c.extended(h, {I});
             c.curled(h, {M, R, P});
             c.less("thumb tip to curled middle", h.thumbTipToFingerEnd(M), 27);
         }},
        {"Two", paperCode("Two"), twoChecks},
        {"Victory", kPaperVictory, twoChecks},
        {"Three", paperCode("Three"),
         [](const PosedHand& h, const PosedHand&, Checker& c) {
             c.extended(h, {T, I, M});
             c.curled(h, {R, P});
             c.more("thumb-index chord angle", h.chordAngleBetween(T, I), 30);
         }},
        {"Four", paperCode("Four"),
         [](const PosedHand& h, const PosedHand&, Checker& c) {
             c.extended(h, {I, M, R, P});
             const glm::vec3 t = h.tip(T);
             c.more("thumb tip z", t.z, 0);
             c.less("thumb tip z", t.z, 40);
             c.less("thumb tip y - ring MCP y", t.y - h.at(JointId::RingMcp).y, 12);
             c.less("thumb tip x - middle MCP x", t.x - h.at(JointId::MiddleMcp).x, 5);
             c.more("thumb tip x - pinky MCP x", t.x - h.at(JointId::PinkyMcp).x, 0);
         }},
        {"Five", paperCode("Five"),
         [](const PosedHand& h, const PosedHand& n, Checker& c) {
             c.extended(h, {T, I, M, R, P});
             c.more("index-pinky chord angle", h.chordAngleBetween(I, P),
                    n.chordAngleBetween(I, P) + 20);
             c.more("thumb-index chord angle", h.chordAngleBetween(T, I), 35);
         }},
        {"Six", paperCode("Six"),
         [](const PosedHand& h, const PosedHand&, Checker& c) {
             c.less("thumb-pinky tips (mm)", h.tipDistance(T, P), kTouch);
             c.extended(h, {I, M, R});
         }},
        {"Seven", paperCode("Seven"),
         [](const PosedHand& h, const PosedHand&, Checker& c) {
             c.less("thumb-ring tips (mm)", h.tipDistance(T, R), kTouch);
             c.extended(h, {I, M, P});
         }},
        {"Eight", paperCode("Eight"),
         [](const PosedHand& h, const PosedHand&, Checker& c) {
             c.less("thumb-middle tips (mm)", h.tipDistance(T, M), kTouch);
             c.extended(h, {I, R, P});
         }},
        {"Nine", paperCode("Nine"),
         [](const PosedHand& h, const PosedHand&, Checker& c) {
             c.less("thumb-index tips (mm)", h.tipDistance(T, I), kTouch + 7);
             c.extended(h, {M, R, P});
         }},
        {"Ten u4", paperCode("Ten"), tenChecks},
        {"Ten u6", "A2D4e3f9g6Hi5j9k6m4n9o6pq5r9s6Tu6w3", tenChecks},
        {"Ten u2", "A2D4e3f9g6Hi5j9k6m4n9o6pq5r9s6Tu2w3", tenChecks},
        {"Bent", paperCode("Bent"),
         [](const PosedHand& h, const PosedHand&, Checker& c) {
             for (Digit d : kFingers) {
                 c.more(name(d) + " knuckle bend", h.bendAt(d, 0), 40);
                 c.less(name(d) + " PIP+DIP bend", h.bendAt(d, 1) + h.bendAt(d, 2), 5);
                 c.more(name(d) + " tip in front (mm)", h.tip(d).z, 30);
             }
         }},
        {"Bent L", paperCode("Bent L"),
         [](const PosedHand& h, const PosedHand&, Checker& c) {
             c.more("thumb-index chord angle", h.chordAngleBetween(T, I), 45);
             c.less("index straightness", h.straightness(I), kExtended);
             c.more("index straightness", h.straightness(I), kCurled);
             c.curled(h, {M, R, P});
         }},
        {"Bent 5", paperCode("Bent 5"),
         [](const PosedHand& h, const PosedHand&, Checker& c) {
             for (Digit d : kFingers) {
                 c.less(name(d) + " straightness", h.straightness(d), kExtended);
                 c.more(name(d) + " straightness", h.straightness(d), 0.6f);
                 c.more(name(d) + " tip in front (mm)", h.tip(d).z, 25);
             }
             for (int f = 0; f + 1 < 4; ++f)
                 c.more(name(kFingers[f]) + "-" + name(kFingers[f + 1]) + " tips (mm)",
                        h.tipDistance(kFingers[f], kFingers[f + 1]), 16);
         }},
        {"Bent V", paperCode("Bent V"),
         [](const PosedHand& h, const PosedHand&, Checker& c) {
             for (Digit d : {I, M}) {
                 c.less(name(d) + " straightness", h.straightness(d), 0.92f);
                 c.more(name(d) + " straightness", h.straightness(d), kCurled);
             }
             c.curled(h, {R, P});
             c.less("thumb tip to curled ring", h.thumbTipToFingerEnd(R), 27);
         }},
        {"Curved", paperCode("Curved"),
         [](const PosedHand& h, const PosedHand&, Checker& c) {
             for (Digit d : kFingers)
                 c.more(name(d) + " tip in front (mm)", h.tip(d).z, 25);
             c.more("thumb tip in front (mm)", h.tip(T).z, 10);
             c.more("thumb-index tips (mm)", h.tipDistance(T, I), 25);
             c.less("thumb-index tips (mm)", h.tipDistance(T, I), 85);
         }},
        {"Curved 3", paperCode("Curved 3"),
         [](const PosedHand& h, const PosedHand&, Checker& c) {
             for (Digit d : {I, M}) {
                 c.less(name(d) + " straightness", h.straightness(d), kExtended);
                 c.more(name(d) + " straightness", h.straightness(d), kCurled);
             }
             c.curled(h, {R, P});
         }},
        {"Flattened O", paperCode("Flattened O"),
         [](const PosedHand& h, const PosedHand&, Checker& c) {
             c.less("thumb-index tips (mm)", h.tipDistance(T, I), kTouch + 5);
             c.less("thumb-middle tips (mm)", h.tipDistance(T, M), 45);
         }},
        {"Open", paperCode("Open"),
         [](const PosedHand& h, const PosedHand&, Checker& c) {
             c.extended(h, {I, M, R, P});
             for (int f = 0; f + 1 < 4; ++f)
                 c.less(name(kFingers[f]) + "-" + name(kFingers[f + 1]) + " chord angle",
                        h.chordAngleBetween(kFingers[f], kFingers[f + 1]), 4);
             const glm::vec3 t = h.tip(T);
             const float indexX = h.at(JointId::IndexMcp).x;
             c.more("thumb tip radial of index MCP (mm)", t.x - indexX, 0);
             c.less("thumb tip radial of index MCP (mm)", t.x - indexX, 30);
             c.less("|thumb tip z| (mm)", std::abs(t.z), 30);
         }},
    };
    return list;
}

} // namespace

float Check::violation(float margin) const {
    const float scale = std::max(std::abs(bound), 1.0f);
    const float slack = (less ? bound - value : value - bound) / scale; // > 0: passes
    return std::max(0.0f, margin - slack);
}

int ShapeResult::passed() const {
    return static_cast<int>(
        std::count_if(checks.begin(), checks.end(), [](const Check& c) { return c.passes(); }));
}

std::vector<ShapeResult> evaluateShapes(const HandModel& model) {
    const PosedHand neutral(neutralPose(), model);
    std::vector<ShapeResult> out;
    for (const Shape& s : shapes()) {
        ShapeResult r{std::string(s.name), std::string(s.code), {}};
        const auto pose = parseCode(s.code);
        if (pose) {
            Checker checker(r.checks);
            s.check(PosedHand(*pose, model), neutral, checker);
        } else {
            r.checks.push_back({"code parses", 1, 0, true});
        }
        out.push_back(std::move(r));
    }
    return out;
}

float objective(const std::vector<ShapeResult>& results, float margin) {
    float sum = 0;
    for (const ShapeResult& r : results)
        for (const Check& c : r.checks)
            sum += c.violation(margin);
    return sum;
}

} // namespace hc::tune
