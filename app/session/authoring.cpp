#include "authoring.h"

#include "code.h"
#include "qtext.h"
#include <cstdlib>

namespace hc {

Authoring::Authoring(Session* session, QObject* parent)
    : QObject(parent), m_session(session), m_history(new PoseHistory(session, this)) {}

bool Authoring::keystroke(char letter) {
    const int dof = dofIndex(letter);
    if (dof < 0) {
        setMessage(tr("'%1' is not a hotkey: the letters a-z move the hand").arg(QChar(letter)));
        return false;
    }
    // While an animation shows, the key continues from the frame on screen.
    const bool animated = m_session->hasAnimation();
    PoseVector pose = animated ? m_session->shownPose() : m_session->pose();
    const Profile profile = animated ? m_session->shownProfile() : m_session->profile();
    const int delta = letter >= 'a' ? 1 : -1;
    if (std::abs(pose[std::size_t(dof)] + delta) > kMaxSteps) {
        setMessage(tr("'%1' is at its limit of %2 steps").arg(QChar(letter)).arg(kMaxSteps));
        return false;
    }
    pose[std::size_t(dof)] += delta;
    m_history->setNextKey(letter);
    m_session->changePose(pose, profile, QStringLiteral("'%1'").arg(QChar(letter)));
    m_raw += QChar(letter);
    emit rawTextChanged(m_raw);
    setMessage({});
    return true;
}

void Authoring::setRawText(const QString& text) {
    if (text == m_raw)
        return;
    m_raw = text;
    emit rawTextChanged(m_raw);
}

void Authoring::clearRaw() {
    setRawText({});
}

void Authoring::foldKeystrokes() {
    if (m_raw.isEmpty()) {
        setMessage({}, tr("No keystrokes to compact: the code is the pose's"));
        return;
    }
    const qsizetype keys = m_raw.size();
    const QString code = compactCode();
    clearRaw();
    setMessage({}, code.isEmpty()
                       ? tr("Compacted %1 keystrokes: they cancel out (the neutral pose)").arg(keys)
                       : tr("Compacted %1 keystrokes into %2 (%3 characters)")
                             .arg(keys)
                             .arg(code)
                             .arg(code.size()));
}

QString Authoring::compactCode() const {
    return qstr(compact(m_session->pose()));
}

std::optional<PoseVector> Authoring::parse(const QString& text) {
    const Profile& active = m_session->profile();
    // 0NAME0 names a paper-profile pose: re-express it in the active profile.
    const AslResolver& library = m_session->resolver();
    AslResolver resolver = [&library, &active](std::string_view name) -> std::optional<PoseVector> {
        auto pose = library(name);
        if (!pose || active.name == paperProfile().name)
            return pose;
        auto converted = convert(*pose, paperProfile(), active);
        return converted ? std::optional(converted->vector) : std::nullopt;
    };
    ParseOptions options; // white space typed in a field is ignored
    options.resolver = &resolver;
    const QByteArray utf8 = text.toUtf8();
    auto pose = parseCode(std::string_view(utf8.constData(), std::size_t(utf8.size())), options);
    if (!pose) {
        setMessage(qstr(pose.error().describe()));
        return std::nullopt;
    }
    return *pose;
}

std::optional<QString> Authoring::compactText(const QString& text) {
    auto pose = parse(text);
    if (!pose)
        return std::nullopt;
    setMessage({});
    return qstr(compact(*pose));
}

bool Authoring::executeCode(const QString& text) {
    auto pose = parse(text);
    if (!pose)
        return false;
    setMessage({});
    const QString code = qstr(compact(*pose));
    m_session->changePose(*pose, tr("execute %1").arg(code.isEmpty() ? tr("neutral") : code));
    return true;
}

bool Authoring::executeAsl(const QString& name) {
    const QString trimmed = name.trimmed();
    if (trimmed.isEmpty()) {
        setMessage(tr("type the name of an ASL shape, e.g. B"));
        return false;
    }
    if (trimmed.contains(QLatin1Char('0'))) {
        setMessage(tr("a shape name has no '0' in it"));
        return false;
    }
    // Said in the user's terms: the name they typed, not the 0NAME0 reference it becomes.
    const QByteArray utf8 = trimmed.toUtf8();
    if (!m_session->resolver()(std::string_view(utf8.constData(), std::size_t(utf8.size())))) {
        setMessage(tr("no ASL shape is named \u201c%1\u201d (the library's letters, numbers and "
                      "handshapes are)")
                       .arg(trimmed));
        return false;
    }
    return executeCode(QLatin1Char('0') + trimmed + QLatin1Char('0'));
}

bool Authoring::addCode(const QString& text) {
    auto code = parse(text);
    if (!code)
        return false;
    auto sum = add(m_session->pose(), *code);
    if (!sum) {
        setMessage(qstr(sum.error().describe()));
        return false;
    }
    setMessage({});
    m_session->changePose(*sum, tr("add %1").arg(qstr(compact(*code))));
    return true;
}

void Authoring::reset() {
    m_session->reset();
    clearRaw();
    setMessage({});
}

bool Authoring::isFine() const {
    return m_session->profile().name == fineProfile().name;
}

bool Authoring::toggleProfile() {
    const Profile& from = m_session->profile();
    const Profile& to = isFine() ? paperProfile() : fineProfile();
    auto converted = convert(m_session->pose(), from, to);
    if (!converted) {
        setMessage(qstr(converted.error().describe()));
        return false;
    }
    m_session->changePose(converted->vector, to,
                          tr("%1 profile").arg(QString::fromStdString(to.name)));
    // The keystrokes counted steps of the old profile.
    clearRaw();
    setMessage(
        {}, converted->exact()
                ? QString()
                : tr("rounded to the %1 profile: %2").arg(qstr(to.name), qstr(converted->report)));
    return true;
}

void Authoring::setMessage(const QString& error, const QString& notice) {
    if (error == m_error && notice == m_notice)
        return;
    m_error = error;
    m_notice = notice;
    emit messageChanged();
}

} // namespace hc
