#include "fingerspelling.h"

#include "text.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace hc {
namespace {

constexpr int kU = kWristRollDof;
constexpr int kX = translationDof(0);
constexpr int kY = translationDof(1);

constexpr std::array<std::string_view, 10> kDigitNames = {"Zero", "One", "Two",   "Three", "Four",
                                                          "Five", "Six", "Seven", "Eight", "Nine"};

using text::equalsIgnoreCase;

std::string number(double v) {
    return text::formatNumber(v);
}

Error cannotSpell(const std::string& quoted, int column, std::string_view why = {}) {
    std::string message = "cannot fingerspell " + quoted;
    if (!why.empty())
        message += " (" + std::string(why) + ")";
    return Error{std::move(message), 0, column};
}

// Index of a name in the provider cache: 0..25 letters in either case, 26..35 digits.
int cacheSlot(char c) {
    if (text::isAsciiDigit(static_cast<unsigned char>(c)))
        return 26 + (c - '0');
    return (c | 0x20) - 'a';
}

bool samePoses(const Animation& a, const Animation& b) {
    return std::equal(a.keys().begin(), a.keys().end(), b.keys().begin(), b.keys().end(),
                      [](const Keyframe& x, const Keyframe& y) { return x.pose == y.pose; });
}

// One symbol of the word, resolved, before it is laid out.
struct Item {
    std::string name;
    std::size_t offset; // of the character in the word, to quote it in a message
    int column;
    const LetterShape* shape;
    bool pauseBefore;
};

// Collects keys at rounded frames. Letters never share a frame (every transition keeps a
// frame); within a letter a collapsed hold or a crowded motion lets the later key win.
class KeyWriter {
public:
    void add(double frame, const PoseVector& pose, bool through = false) {
        const double f = std::round(frame);
        if (!m_keys.empty() && f <= m_keys.back().frame)
            m_keys.back() = {m_keys.back().frame, pose, through};
        else
            m_keys.push_back({f, pose, through});
    }
    const Keyframe& last() const { return m_keys.back(); }
    void replaceLast(const PoseVector& pose) { m_keys.back().pose = pose; }
    std::vector<Keyframe> take() { return std::move(m_keys); }

private:
    std::vector<Keyframe> m_keys;
};

// Writes the transition from the last key to `pose` at `frame`: the planner's via poses (as
// many as fit between them, one whole frame each), the anticipation of the hold toward the
// first of them, then the key itself. The vias are through keys, so the hand passes them on
// one eased path from the hold to the next letter (Interpolation::Flat); each is keyed at the
// whole frame nearest to where one ease over the transition would reach it along the path,
// which keeps the speed even however unequal the pieces of the path are.
void transitionTo(KeyWriter& writer, double frame, const PoseVector& pose,
                  const TransitionPlanner& planner, double share) {
    const Keyframe from = writer.last();
    const double end = std::round(frame);
    const double gap = end - from.frame;
    std::vector<PoseVector> vias;
    if (planner && gap >= 2)
        vias = planner(from.pose, pose, static_cast<int>(gap) - 1, share);
    if (vias.size() > static_cast<std::size_t>(std::max(0.0, gap - 1)))
        vias.resize(static_cast<std::size_t>(std::max(0.0, gap - 1)));
    if (share > 0)
        writer.replaceLast(anticipated(from.pose, vias.empty() ? pose : vias.front(), share));
    if (vias.empty()) {
        writer.add(frame, pose);
        return;
    }
    // Distance along the path (from the hold's end, anticipated) at each via, and in all.
    std::vector<double> along;
    along.reserve(vias.size());
    double length = stepDistance(writer.last().pose, vias.front());
    along.push_back(length);
    for (std::size_t k = 1; k < vias.size(); ++k) {
        length += stepDistance(vias[k - 1], vias[k]);
        along.push_back(length);
    }
    length += stepDistance(vias.back(), pose);
    const std::size_t n = vias.size();
    double previous = from.frame;
    for (std::size_t k = 0; k < n; ++k) {
        // The ease 3t^2 - 2t^3 reaches the share y of the path at t = 1/2 - sin(asin(1-2y)/3);
        // a path of no length has nothing to share out and spaces the vias evenly.
        const double y = length > 0 ? along[k] / length : double(k + 1) / double(n + 1);
        const double t = 0.5 - std::sin(std::asin(std::clamp(1 - 2 * y, -1.0, 1.0)) / 3);
        // A whole frame of its own, leaving one for each via still to come.
        const double at =
            std::clamp(std::round(from.frame + t * gap), previous + 1, end - double(n - k));
        writer.add(at, vias[k], true);
        previous = at;
    }
    writer.add(frame, pose);
}

// Adds `delta` (x, y, u steps) to the start pose; nullopt when that leaves the step range.
std::optional<PoseVector> moved(const PoseVector& start, int dx, int dy, int du) {
    PoseVector delta{};
    delta[kX] = dx;
    delta[kY] = dy;
    delta[kU] = du;
    auto r = add(start, delta);
    return r ? std::optional<PoseVector>(*r) : std::nullopt;
}

} // namespace

LetterShape LetterShape::fromPose(const PoseVector& pose) {
    LetterShape shape;
    // An out-of-range pose leaves the shape empty, which fingerspell() reports.
    (void)shape.motion.setKey(0, pose);
    return shape;
}

std::optional<std::string> letterName(char c) {
    if (c >= 'a' && c <= 'z')
        return std::string(1, char(c - 'a' + 'A'));
    if (c >= 'A' && c <= 'Z')
        return std::string(1, c);
    if (c >= '0' && c <= '9')
        return std::string(kDigitNames[static_cast<std::size_t>(c - '0')]);
    return std::nullopt;
}

std::optional<Animation> synthesizedMotion(std::string_view name, const PoseVector& start) {
    // Offsets in steps (1 cm translations, 20 degree roll) from the static start pose, one key
    // per stroke end; flat interpolation stops at each, like a pen at a corner. -x is away from
    // the thumb: the signer's right for a right hand with the palm toward the viewer.
    struct Offset {
        int dx, dy, du;
    };
    std::vector<Offset> path;
    if (equalsIgnoreCase(name, "J"))
        // Drop, then hook toward the thumb side while the palm rolls over: the pinky,
        // held out from the roll axis, draws the J's curve.
        path = {{0, 2, 0}, {0, -2, 1}, {2, -1, 3}};
    else if (equalsIgnoreCase(name, "Z"))
        // Centred on the pose: top stroke, diagonal back, bottom stroke.
        path = {{2, 2, 0}, {-2, 2, 0}, {2, -2, 0}, {-2, -2, 0}};
    else
        return std::nullopt;
    std::vector<Keyframe> keys;
    for (std::size_t i = 0; i < path.size(); ++i) {
        auto pose = moved(start, path[i].dx, path[i].dy, path[i].du);
        if (!pose)
            return std::nullopt;
        keys.push_back({static_cast<double>(i), *pose});
    }
    auto motion = Animation::fromKeys(std::move(keys));
    return motion ? std::optional<Animation>(std::move(motion).value()) : std::nullopt;
}

LetterProvider letterProviderFrom(AslResolver resolver) {
    return [resolver = std::move(resolver)](std::string_view name) -> std::optional<LetterShape> {
        if (!resolver)
            return std::nullopt;
        std::optional<PoseVector> pose = resolver(name);
        // The motion letters start from the hands they are traced with.
        if (!pose && equalsIgnoreCase(name, "J"))
            pose = resolver("I");
        if (!pose && equalsIgnoreCase(name, "Z"))
            pose = resolver("One");
        if (!pose)
            return std::nullopt;
        if (auto motion = synthesizedMotion(name, *pose))
            return LetterShape{std::move(*motion)};
        return LetterShape::fromPose(*pose);
    };
}

const LetterProvider& builtinLetterProvider() {
    static const LetterProvider provider = letterProviderFrom(builtinAslResolver());
    return provider;
}

PoseVector anticipated(const PoseVector& held, const PoseVector& next, double share) {
    PoseVector out = held;
    for (int d = 0; d < kDofCount; ++d)
        out[d] += static_cast<int>(std::lround(share * (next[d] - held[d])));
    return out;
}

PoseVector relaxedRestPose() {
    static const PoseVector rest = *parseCode("a2ce3f4g2H2i3j4k2m4n4o2p2q4r5s2t3");
    return rest;
}

double clampLessonLettersPerSecond(double lettersPerSecond) {
    if (!(lettersPerSecond == lettersPerSecond))
        return kDefaultLettersPerSecond;
    return std::clamp(lettersPerSecond, kLessonMinLettersPerSecond, kLessonMaxLettersPerSecond);
}

double anticipation(double lettersPerSecond) {
    const double t = (lettersPerSecond - kCitationLettersPerSecond) /
                     (kFluentMaxLettersPerSecond - kCitationLettersPerSecond);
    return kMaxAnticipation * std::clamp(t, 0.0, 1.0);
}

Status checkSpellOptions(const SpellOptions& o) {
    if (!(o.lettersPerSecond >= kMinLettersPerSecond && o.lettersPerSecond <= kMaxLettersPerSecond))
        return Error{"letters per second must be between " + number(kMinLettersPerSecond) +
                     " and " + number(kMaxLettersPerSecond) + " (got " +
                     number(o.lettersPerSecond) + ")"};
    if (!(o.fps > 0 && o.fps <= kMaxFps))
        return Error{"fps must be above 0 and at most " + number(kMaxFps) + " (got " +
                     number(o.fps) + ")"};
    if (!(o.endHoldSeconds >= 0 && o.endHoldSeconds <= 5))
        return Error{"the end hold must be between 0 and 5 seconds (got " +
                     number(o.endHoldSeconds) + ")"};
    if (!(o.holdFraction >= 0 && o.holdFraction <= 0.5))
        return Error{"the hold fraction must be between 0 and 0.5 (got " + number(o.holdFraction) +
                     ")"};
    if (!(o.motionFraction >= 0 && o.motionFraction <= 1))
        return Error{"the motion fraction must be between 0 and 1 (got " +
                     number(o.motionFraction) + ")"};
    if (o.doubleLetterSlide < -kMaxSteps || o.doubleLetterSlide > kMaxSteps)
        return Error{"the double-letter slide must be within ±" + std::to_string(kMaxSteps) +
                     " steps"};
    if (!(o.coarticulation >= 0 && o.coarticulation <= 1))
        return Error{"the coarticulation must be between 0 and 1 (got " +
                     number(o.coarticulation) + ")"};
    if (o.fps / o.lettersPerSecond < kMinFramesPerLetter)
        return Error{"at " + number(o.lettersPerSecond) + " letters per second, " + number(o.fps) +
                     " fps leaves fewer than " + number(kMinFramesPerLetter) +
                     " frames per letter (use at least " +
                     number(kMinFramesPerLetter * o.lettersPerSecond) + " fps)"};
    return Ok{};
}

Result<Spelling> fingerspell(std::string_view word, const LetterProvider& provider,
                             const SpellOptions& options) {
    if (Status s = checkSpellOptions(options); !s)
        return s.error();
    const double slot = options.fps / options.lettersPerSecond;
    const double hold = options.holdFraction * slot;
    const double transition = slot - hold;
    const double motionSpan = std::clamp(options.motionFraction * slot, hold, slot - 1.0);
    const double lead = options.restAtEnds ? transition : 0.0;
    // Slots (letters plus pauses) that fit below kMaxFrame: checked while reading, so a huge
    // input fails early instead of allocating a timeline for it.
    const double maxSlots =
        std::floor((kMaxFrame - 2 * transition - options.endHoldSeconds * options.fps) / slot);

    // Read the word: resolve each symbol once per name (a library lookup may be slow).
    std::array<std::optional<std::optional<LetterShape>>, 36> cache;
    std::vector<Item> items;
    bool pause = false;
    double slots = 0;
    int column = 0;
    const auto quoteAt = [word](std::size_t offset) {
        return text::quoteCharacterAt(word, offset);
    };
    for (std::size_t pos = 0; pos < word.size();) {
        // A byte that starts no valid UTF-8 character counts as one column, as in the other
        // text formats.
        const std::size_t n = std::max<std::size_t>(1, text::utf8SequenceLength(word, pos));
        const std::size_t at = pos;
        const std::string_view ch = word.substr(pos, n);
        pos += n;
        ++column;
        if (ch == " " || ch == "\t" || ch == "-") {
            pause = !items.empty();
            continue;
        }
        const std::optional<std::string> name = n == 1 ? letterName(ch[0]) : std::nullopt;
        if (!name)
            return cannotSpell(quoteAt(at), column);
        auto& cached = cache[static_cast<std::size_t>(cacheSlot(ch[0]))];
        if (!cached)
            cached = provider ? provider(*name) : std::nullopt;
        if (!*cached)
            return cannotSpell(quoteAt(at), column, "no shape named '" + *name + "'");
        if ((*cached)->motion.empty())
            return cannotSpell(quoteAt(at), column, "the shape '" + *name + "' has no keys");
        slots += pause ? 2 : 1;
        if (slots > maxSlots)
            return Error{"too long to fingerspell at " + number(options.lettersPerSecond) +
                             " letters per second: the animation would pass frame " +
                             number(kMaxFrame),
                         0, column};
        items.push_back({*name, at, column, &**cached, pause});
        pause = false;
    }
    if (items.empty())
        return Error{"nothing to fingerspell: the word has no letters or digits"};

    const double ahead = options.coarticulation * anticipation(options.lettersPerSecond);
    Spelling out;
    out.letters.reserve(items.size());
    KeyWriter writer;
    if (options.restAtEnds)
        writer.add(0, options.rest);
    double slotIndex = 0;
    double previousEnd = 0;
    // True while the last key written is the second key of a static letter's hold, which the
    // next transition may move toward the next key.
    bool canAnticipate = false;
    int repeat = 0;
    PoseVector slide{};
    slide[kX] = options.doubleLetterSlide;
    for (std::size_t i = 0; i < items.size(); ++i) {
        const Item& item = items[i];
        const Animation& motion = item.shape->motion;
        if (item.pauseBefore) {
            // Hold the last letter of the word through the pause, then move on.
            writer.add(previousEnd + slot, writer.last().pose);
            slotIndex += 1;
            canAnticipate = false;
        }
        const bool again =
            i > 0 && !item.pauseBefore && samePoses(motion, items[i - 1].shape->motion);
        repeat = again ? repeat + 1 : 0;
        const bool slid = repeat % 2 == 1;

        const double start = lead + slotIndex * slot;
        const double span = item.shape->isMotion() ? motionSpan : hold;
        SpelledLetter letter{item.name, item.column, 0, 0, item.shape->isMotion(), slid};
        const double first = motion.firstFrame();
        const double length = motion.lastFrame() - first;
        std::vector<PoseVector> poses;
        poses.reserve(motion.size());
        for (const Keyframe& key : motion.keys()) {
            auto pose = slid ? add(key.pose, slide) : Result<PoseVector>(key.pose);
            if (!pose)
                return cannotSpell(text::quoteCharacterAt(word, item.offset), item.column,
                                   "sliding the repeat: " + pose.error().message);
            poses.push_back(*pose);
        }
        if (i > 0 || options.restAtEnds)
            transitionTo(writer, start, poses.front(), options.planner,
                         canAnticipate && !item.pauseBefore ? ahead : 0.0);
        for (std::size_t k = 0; k < poses.size(); ++k) {
            const double at = length > 0 ? (motion.keys()[k].frame - first) / length : 0.0;
            writer.add(start + at * span, poses[k]);
            if (k == 0)
                letter.firstFrame = static_cast<int>(writer.last().frame);
        }
        canAnticipate = false;
        if (!item.shape->isMotion()) {
            writer.add(start + span, writer.last().pose);
            // A hold that rounded to one frame has no second key to move.
            canAnticipate = writer.last().frame > letter.firstFrame;
        }
        letter.lastFrame = static_cast<int>(writer.last().frame);
        out.letters.push_back(std::move(letter));
        previousEnd = start + span;
        slotIndex += 1;
    }
    if (options.restAtEnds) {
        if (options.endHoldSeconds > 0) {
            previousEnd += options.endHoldSeconds * options.fps;
            writer.add(previousEnd, writer.last().pose);
        }
        transitionTo(writer, previousEnd + transition, options.rest, options.planner, 0.0);
    }

    auto animation = Animation::fromKeys(writer.take(), options.fps, Interpolation::Flat);
    if (!animation)
        return animation.error();
    out.animation = std::move(animation).value();
    return out;
}

int Spelling::letterAt(double seconds) const {
    const double frame = seconds * animation.fps();
    int current = -1;
    for (std::size_t i = 0; i < letters.size(); ++i)
        if (letters[i].firstFrame <= frame + 1e-6)
            current = int(i);
    return current;
}

} // namespace hc
