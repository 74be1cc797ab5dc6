#pragma once
// The fingerspelling sequencer: a word becomes a keyframe animation of manual-alphabet shapes.
//
// Timeline. With S = fps / lettersPerSecond frames per letter, H = holdFraction * S and the
// transition T = S - H, letter i (counting a word pause as one extra slot) is reached at
// frame T + i * S and held for H frames: two keys with the same pose, which flat
// interpolation eases into and out of. A motion letter (J, Z) plays its keys, time-scaled,
// over M = motionFraction * S frames instead (at least H, at most S - 1). Every transition
// keeps at least one frame, so the keys, rounded to whole frames for the text format, stay
// strictly ascending.
//
// Choices a viewer sees:
// * The hand starts at the neutral pose at frame 0 and returns to it T frames after the last
//   letter (restAtEnds), so a looping player shows where the word begins and ends.
// * The second of two equal consecutive shapes ("LL" in HELLO, or V then 2 when both have
//   the same pose) slides sideways by doubleLetterSlide wrist-x steps, as signers do; in a
//   run of three or more the slide alternates, so a run of any length stays in range.
// * Coarticulation (docs/fingerspelling.md): above kCitationLettersPerSecond the second key of
//   a static letter's hold already moves anticipation(lps) of the way toward the next key
//   (each DOF rounded to whole steps), so a digit the next letter does not change stays put
//   and the rest are on their way when the transition starts. Not across a pause, not into or
//   out of the neutral rest. The frames in `letters` are unchanged by it.
// * A transition planner (SpellOptions::planner), when given, is asked for via poses between
//   every two letters (and from/to the rest); they are keyed as through keys
//   (Keyframe::through), which flat interpolation passes without stopping: the transition is
//   one eased path from the hold's end over the vias to the next letter. Via k is keyed at
//   the whole frame nearest to where the ease 3t^2 - 2t^3 over the transition reaches its
//   distance along the path (steps, stepDistance()), each via on a frame of its own. The
//   anticipation of the hold then moves toward the first via pose. core/hand's
//   SpellingPathPlanner (core/hand/spelling_path.h) plans around finger collisions.
// * A space or hyphen (a run of them counts once; leading and trailing ones are ignored)
//   holds the last letter of the word for one more slot before the next word begins.
// * Letters A..Z match in any case; digits 0..9 use the number shapes "Zero".."Nine".
//   Any other character is an error naming its 1-based column (in UTF-8 characters).

#include "animation.h"
#include "code.h"
#include "dof.h"
#include "result.h"

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hc {

/// The shape of one fingerspelled symbol: a static pose is a one-key animation; a motion
/// letter has several keys whose frames give only their relative timing.
struct LetterShape {
    Animation motion;

    /// A static pose as a one-key shape.
    static LetterShape fromPose(const PoseVector& pose);
    /// True when the shape moves (more than one key).
    bool isMotion() const { return motion.size() > 1; }
};

/// Looks up the shape of a symbol name ("A".."Z", "Zero".."Nine"; any case); nullopt if unknown.
using LetterProvider = std::function<std::optional<LetterShape>(std::string_view name)>;

// Letters per second: the one place their limits are set.
constexpr double kDefaultLettersPerSecond = 2.0;
/// What the sequencer accepts (the command line, the workbench's Spell field).
constexpr double kMinLettersPerSecond = 0.25;
constexpr double kMaxLettersPerSecond = 10.0;
/// What a lesson may spell at, and what a student's letters-per-second slider and replays
/// offer: from a slow, letter-by-letter 0.5 to fluent adult fingerspelling
/// (kFluentMaxLettersPerSecond).
/// The Lua API, the lesson session, the student's slider and recorded results share it.
constexpr double kLessonMinLettersPerSecond = 0.5;
constexpr double kLessonMaxLettersPerSecond = 6.0;
/// The most characters a Spell field spells at once; longer text is cut there, and the user is
/// told (a 10,000-letter paste is not a word to watch).
constexpr int kMaxTypedSpellCharacters = 200;
/// `lettersPerSecond` brought into the lessons' range (NaN gives the default).
double clampLessonLettersPerSecond(double lettersPerSecond);
/// Fewest frames a letter's slot may have (a hold and a transition of at least one frame).
constexpr double kMinFramesPerLetter = 2.0;

/// Letters per second up to which holds are exact (the citation forms a student copies).
constexpr double kCitationLettersPerSecond = 2.0;
/// Letters per second from which the anticipation is at its largest.
constexpr double kFluentMaxLettersPerSecond = 6.0;
/// The largest share of the way to the next key that a hold's second key anticipates.
constexpr double kMaxAnticipation = 0.5;

/// Via poses for the transition `from` -> `to`, at most `maxVias` of them (0 or more; more are
/// ignored), in the order the hand passes them. Empty: the straight interpolation is fine.
/// `share` is the anticipation the sequencer will then apply: the hold's second key (`from`)
/// becomes anticipated(from, first via or `to`, share), so the planner can check that path.
using TransitionPlanner = std::function<std::vector<PoseVector>(
    const PoseVector& from, const PoseVector& to, int maxVias, double share)>;

/// `held` moved `share` of the way toward `next`, each DOF rounded to whole steps (half away
/// from zero); a DOF that does not change stays put.
PoseVector anticipated(const PoseVector& held, const PoseVector& next, double share);

struct SpellOptions {
    double lettersPerSecond = kDefaultLettersPerSecond; ///< 0.25..10
    double fps = kDefaultFps;                           ///< frame rate of the animation
    double holdFraction = 0.4;   ///< share of a slot a static letter is held (0..0.5)
    double motionFraction = 0.7; ///< share of a slot a motion letter moves (0..1)
    int doubleLetterSlide = -2;  ///< wrist-x steps of a repeated letter (-x: away from the thumb)
    bool restAtEnds = true; ///< start and end at `rest` (false: first key is the first letter)
    /// The pose at both ends (with restAtEnds): the neutral, flat hand of the codes by default;
    /// lessons use relaxedRestPose().
    PoseVector rest = neutralPose();
    /// Seconds the last letter is held beyond its slot before the hand goes to rest (0..5), so
    /// that a viewer sees where the word ended.
    double endHoldSeconds = 0;
    /// Scale of the anticipation that grows with the letters per second, 0..1 (0: every hold
    /// exact at every rate).
    double coarticulation = 1.0;
    /// Optional: via poses for transitions (none: straight interpolation).
    TransitionPlanner planner;
};

/// Share of the way to the next key a hold's second key moves at `lettersPerSecond` (before
/// SpellOptions::coarticulation scales it): 0 up to kCitationLettersPerSecond, growing
/// linearly to kMaxAnticipation at kFluentMaxLettersPerSecond and constant above.
double anticipation(double lettersPerSecond);

/// Where one symbol of the word sits on the timeline (whole frames).
struct SpelledLetter {
    std::string name;   ///< the shape name looked up: "H", "Zero"
    int column = 0;     ///< 1-based column of the character in the word
    int firstFrame = 0; ///< frame the shape is reached
    int lastFrame = 0;  ///< frame its hold or motion ends and the next transition begins
    bool motion = false;
    bool slid = false; ///< shifted sideways as the repeat of the previous letter
};

/// A fingerspelled word: the animation and the timeline of its letters (for captions, tests).
struct Spelling {
    Animation animation;
    std::vector<SpelledLetter> letters;

    /// Index in `letters` of the letter being signed at `seconds` (the last one whose shape
    /// has been reached), or -1 before the first is reached.
    int letterAt(double seconds) const;
};

/// The shape name of a character: "A".."Z" for a letter in either case, "Zero".."Nine" for
/// a digit, nullopt for anything else.
std::optional<std::string> letterName(char c);

/// The core's stand-in motion of J or Z from a static start pose (J: I hand whose wrist drops,
/// then rolls and moves to the thumb side so the pinky hooks; Z: index hand whose wrist
/// translates in x/y along the three strokes of a Z); nullopt for any other name or when the
/// motion would leave the step range.
std::optional<Animation> synthesizedMotion(std::string_view name, const PoseVector& start);

/// A provider over an ASL resolver: static poses, and synthesized motion for J and Z (a
/// resolver holds poses only; J falls back to the pose of I when "J" is unknown).
LetterProvider letterProviderFrom(AslResolver resolver);
/// letterProviderFrom(builtinAslResolver()).
const LetterProvider& builtinLetterProvider();

/// A hand at rest between spelled words: the fingers curled a little and drawn together, the
/// thumb a little in, as a signer's hand relaxes (`a2ce3f4g2H2i3j4k2m4n4o2p2q4r5s2t3`); not the
/// neutral of the codes, whose straight, spread fingers read as the sign for 5.
PoseVector relaxedRestPose();

/// Checks the rates and fractions of options (errors have no position).
Status checkSpellOptions(const SpellOptions& options);

/// Builds the animation that fingerspells `word`; errors name the column of a bad character.
Result<Spelling> fingerspell(std::string_view word, const LetterProvider& provider,
                             const SpellOptions& options = {});

} // namespace hc
