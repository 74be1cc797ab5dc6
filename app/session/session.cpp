#include "session.h"

#include "motion.h"
#include "qtext.h"
#include "spelling_path.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace hc {

namespace {

const Profile& profileOf(const db::Entry& entry) {
    const Profile* p = builtinProfile(entry.profile);
    return p ? *p : paperProfile();
}

// Index in `text` (UTF-16) of the character at a 1-based column counted in code points, as
// core's errors count them; -1 when the column is not in the text.
int indexOfColumn(const QString& text, int column) {
    int index = 0;
    for (int c = 1; c < column; ++c) {
        if (index >= text.size())
            return -1;
        index += text.at(index).isHighSurrogate() && index + 1 < text.size() ? 2 : 1;
    }
    return index < text.size() ? index : -1;
}

} // namespace

Session::Session(QObject* parent)
    : QObject(parent), m_player(new AnimationPlayer(this)), m_profile(paperProfile()),
      m_shownProfile(paperProfile()) {
    m_angles = toAngles(m_pose, m_profile);
    connect(m_player, &AnimationPlayer::frame, this, &Session::onFrame);
    connect(m_player, &AnimationPlayer::playingChanged, this, &Session::playingChanged);
}

Session::~Session() {
    // Nothing may reach a half-destroyed session from the player's last signals.
    disconnect(m_player, nullptr, this, nullptr);
    m_player->clear();
}

// --- the library ---------------------------------------------------------------------------

Status Session::openLibrary(const std::optional<std::string>& path) {
    stopAnimation();
    setSpelling(std::nullopt, {});
    emit libraryAboutToChange();
    const Status opened = m_library.open(path);
    emit libraryChanged();
    return opened;
}

QString Session::libraryPath() const {
    return qstr(m_library.path());
}

// --- the pose ------------------------------------------------------------------------------

PoseVector Session::shownPose() const {
    PoseVector v{};
    for (std::size_t i = 0; i < v.size(); ++i) {
        const double steps = std::round(m_angles[i] / m_shownProfile.step[i]);
        v[i] = std::isfinite(steps) ? int(std::clamp(steps, double(-kMaxSteps), double(kMaxSteps)))
                                    : 0;
    }
    return v;
}

void Session::changePose(const PoseVector& pose, const Profile& profile,
                         const QString& description) {
    stopAnimation();
    setSpelling(std::nullopt, {});
    m_pose = pose;
    m_profile = profile;
    m_shownProfile = profile;
    m_angles = toAngles(pose, profile);
    emit poseChanged(m_pose, description);
    emit anglesChanged(m_angles);
}

void Session::changePose(const PoseVector& pose, const QString& description) {
    changePose(pose, m_profile, description);
}

void Session::setPose(const PoseVector& pose) {
    changePose(pose, tr("Set pose"));
}

void Session::reset() {
    clearAnyError();
    changePose(neutralPose(), paperProfile(), tr("Reset"));
}

// --- user text -----------------------------------------------------------------------------

bool Session::applyText(const QString& text) {
    setInputText(SessionInput::Code, text);
    const QByteArray utf8 = text.toUtf8();
    MotionOptions options; // white space typed in the UI is ignored
    options.resolver = &m_library.resolver();
    auto motion =
        parseMotion(std::string_view(utf8.constData(), std::size_t(utf8.size())), options);
    if (!motion) {
        setError(motion.error(), SessionInput::Code);
        return false;
    }
    clearAnyError();
    if (motion->isAnimation()) {
        setSpelling(std::nullopt, {});
        playAnimation(std::move(motion).value().animation(), paperProfile());
    } else {
        changePose(motion->pose(), paperProfile(), tr("Code %1").arg(text.simplified()));
    }
    return true;
}

bool Session::spell(const QString& word, double lettersPerSecond) {
    setInputText(SessionInput::Spell, word);
    const QByteArray utf8 = word.toUtf8();
    SpellOptions options;
    options.lettersPerSecond = lettersPerSecond;
    options.planner = builtinTransitionPlanner(); // transitions around finger collisions
    auto spelling = fingerspell(std::string_view(utf8.constData(), std::size_t(utf8.size())),
                                m_library.letters(), options);
    if (!spelling) {
        setError(spelling.error(), SessionInput::Spell);
        return false;
    }
    clearAnyError();
    Animation animation = spelling->animation;
    playAnimation(std::move(animation), paperProfile());
    setSpelling(std::move(spelling).value(), word);
    setInputText(SessionInput::Code, {});
    return true;
}

bool Session::showEntry(const db::Entry& entry) {
    setInputText(SessionInput::Code, qstr(entry.code));
    MotionOptions options; // a stored code is one token
    options.resolver = &m_library.resolver();
    options.ignoreWhitespace = false;
    auto motion = parseMotion(entry.code, options);
    if (!motion) {
        setError(motion.error(), SessionInput::Code);
        return false;
    }
    clearAnyError();
    if (motion->isAnimation()) {
        setSpelling(std::nullopt, {});
        playAnimation(std::move(motion).value().animation(), profileOf(entry));
    } else {
        changePose(motion->pose(), profileOf(entry), tr("Entry %1").arg(qstr(entry.name)));
    }
    return true;
}

void Session::showMotion(const Motion& motion, const QString& description) {
    clearAnyError();
    if (motion.isAnimation()) {
        setSpelling(std::nullopt, {});
        playAnimation(motion.animation(), paperProfile());
    } else {
        changePose(motion.still(), paperProfile(), description);
    }
}

void Session::playSpelling(Spelling spelling, const QString& word, bool captioned) {
    clearAnyError();
    Animation animation = spelling.animation;
    playAnimation(std::move(animation), paperProfile());
    setSpelling(std::move(spelling), word, captioned);
}

QString Session::inputText(SessionInput input) const {
    return input == SessionInput::Code ? m_codeText : m_spellText;
}

void Session::setInputText(SessionInput input, const QString& text) {
    (input == SessionInput::Code ? m_codeText : m_spellText) = text;
    // Also when unchanged: the field may have been edited since it was last set.
    emit inputTextChanged(input, text);
}

// --- the animation -------------------------------------------------------------------------

void Session::playAnimation(Animation animation, const Profile& profile) {
    m_shownProfile = profile;
    m_player->setAnimation(std::move(animation), profile); // shows the first frame
    emit animationChanged();
    m_player->play();
}

void Session::showAnimation(Animation animation, const Profile& profile, double seconds,
                            bool play) {
    setSpelling(std::nullopt, {});
    m_shownProfile = profile;
    m_player->setAnimation(std::move(animation), profile);
    emit animationChanged();
    m_player->seek(seconds);
    if (play)
        m_player->play();
}

void Session::stopAnimation() {
    if (!m_player->hasAnimation())
        return;
    m_player->clear();
    m_time = 0;
    emit animationChanged();
    emit playingChanged(false);
    emit timeChanged(m_time);
}

void Session::onFrame(const JointAngles& angles, double seconds) {
    m_angles = angles;
    m_time = seconds;
    emit anglesChanged(m_angles);
    emit timeChanged(m_time);
    if (m_spelling) {
        const int current = m_spelling->letterAt(seconds);
        if (current != m_currentLetter) {
            m_currentLetter = current;
            emit captionChanged();
        }
    }
}

// --- the spelling --------------------------------------------------------------------------

void Session::setSpelling(std::optional<Spelling> spelling, const QString& word, bool captioned) {
    if (!spelling && !m_spelling)
        return;
    m_captioned = captioned;
    m_spelling = std::move(spelling);
    m_spelledWord = m_spelling && captioned ? word : QString();
    m_currentLetter = m_spelling ? m_spelling->letterAt(m_time) : -1;
    emit spellingChanged();
    emit captionChanged();
}

Caption Session::caption() const {
    Caption c;
    c.word = m_spelledWord;
    if (m_spelling && m_currentLetter >= 0 &&
        std::size_t(m_currentLetter) < m_spelling->letters.size())
        c.current =
            indexOfColumn(m_spelledWord, m_spelling->letters[std::size_t(m_currentLetter)].column);
    return c;
}

// --- errors --------------------------------------------------------------------------------

void Session::setError(const Error& error, SessionInput input) {
    m_error = error;
    m_errorInput = input;
    emit errorChanged();
}

void Session::clearAnyError() {
    if (!m_error)
        return;
    m_error.reset();
    emit errorChanged();
}

QString Session::errorMessage(SessionInput input) const {
    return m_error && m_errorInput == input ? QString::fromStdString(m_error->describe())
                                            : QString();
}

void Session::clearError(SessionInput input) {
    if (m_error && m_errorInput == input)
        clearAnyError();
}

int Session::errorIndex() const {
    if (!m_error || m_error->column <= 0)
        return -1;
    return indexOfColumn(inputText(m_errorInput), m_error->column);
}

} // namespace hc
