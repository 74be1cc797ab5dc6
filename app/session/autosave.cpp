#include "autosave.h"

#include "animation_text.h"
#include "animationauthoring.h"
#include "code.h"
#include "profile.h"
#include "qtext.h"
#include "session.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QStandardPaths>

namespace hc {

namespace {

constexpr auto kMagic = "# handcode-autosave 1";

} // namespace

QString defaultAutosavePath() {
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
           QStringLiteral("/autosave.txt");
}

UnsavedWork unsavedWork(const AnimationAuthoring& authoring) {
    UnsavedWork work;
    work.bookmarks = authoring.bookmarks()->isModified();
    work.animation = authoring.isModified() && !authoring.animation().empty();
    return work;
}

QString formatAuthoringState(const AuthoringState& state) {
    QString out = QString::fromLatin1(kMagic) + QLatin1Char('\n');
    out += QStringLiteral("pose %1 %2\n")
               .arg(QString::fromStdString(compact(state.pose)),
                    QString::fromStdString(state.profile));
    out += QStringLiteral("frame %1\n").arg(state.frame);
    if (!state.entryName.isEmpty())
        out += QStringLiteral("entry %1\n").arg(state.entryName);
    for (const Bookmark& b : state.bookmarks) {
        out += QStringLiteral("bookmark %1 %2")
                   .arg(b.checked ? 1 : 0)
                   .arg(b.code.simplified().remove(QLatin1Char(' ')));
        if (!b.name.isEmpty()) // after the code: a code has no space in it
            out += QLatin1Char(' ') + b.name.simplified();
        out += QLatin1Char('\n');
    }
    out += QStringLiteral("animation\n");
    out += QString::fromStdString(formatAnimation(state.animation));
    return out;
}

Result<AuthoringState> parseAuthoringState(const QString& text) {
    // QString lines, not text::splitLines: the lines after "animation" are joined back as
    // they were (a '\r' kept) for the animation reader.
    const QStringList lines = text.split(QLatin1Char('\n'));
    if (lines.isEmpty() || lines.front().trimmed() != QLatin1String(kMagic))
        return Error{"not a handcode autosave file", 1};
    AuthoringState state;
    for (int i = 1; i < lines.size(); ++i) {
        const int line = i + 1;
        const QString l = lines[i].trimmed();
        if (l.isEmpty())
            continue;
        const QString word = l.section(QLatin1Char(' '), 0, 0);
        const QString rest = l.section(QLatin1Char(' '), 1).trimmed();
        if (word == QLatin1String("pose")) {
            ParseOptions options;
            options.line = line;
            options.ignoreWhitespace = false;
            auto pose = parseCode(utf8(rest.section(QLatin1Char(' '), 0, 0)), options);
            if (!pose)
                return pose.error();
            state.pose = *pose;
            const QString profile = rest.section(QLatin1Char(' '), 1, 1);
            if (!profile.isEmpty()) {
                if (!builtinProfile(utf8(profile)))
                    return Error{"unknown profile '" + utf8(profile) + "'", line};
                state.profile = utf8(profile);
            }
        } else if (word == QLatin1String("frame")) {
            bool ok = false;
            state.frame = rest.toDouble(&ok);
            if (!ok || state.frame < 0 || state.frame > kMaxFrame)
                return Error{"bad frame '" + utf8(rest) + "'", line};
        } else if (word == QLatin1String("entry")) {
            state.entryName = rest;
        } else if (word == QLatin1String("bookmark")) {
            const QString flag = rest.section(QLatin1Char(' '), 0, 0);
            if (flag != QLatin1String("0") && flag != QLatin1String("1"))
                return Error{"a bookmark line starts with 0 or 1", line};
            state.bookmarks.push_back({rest.section(QLatin1Char(' '), 1, 1),
                                       flag == QLatin1String("1"),
                                       rest.section(QLatin1Char(' '), 2)});
        } else if (word == QLatin1String("animation")) {
            const QString animationText = lines.mid(i + 1).join(QLatin1Char('\n'));
            auto animation = parseAnimation(utf8(animationText));
            if (!animation) {
                Error e = animation.error();
                if (e.line > 0)
                    e.line += line;
                return e;
            }
            state.animation = std::move(animation).value();
            break;
        } else {
            return Error{"unknown line '" + utf8(word) + "'", line, 1};
        }
    }
    return state;
}

Autosave::Autosave(AnimationAuthoring* authoring, QString path, int delayMs, QObject* parent)
    : QObject(parent), m_authoring(authoring), m_path(std::move(path)) {
    m_timer.setSingleShot(true);
    m_timer.setInterval(delayMs);
    connect(&m_timer, &QTimer::timeout, this, [this] { writeNow(); });
    connect(authoring, &AnimationAuthoring::animationChanged, this, &Autosave::changed);
    connect(authoring->bookmarks(), &Bookmarks::changed, this, &Autosave::changed);
    connect(authoring->session(), &Session::poseChanged, this, &Autosave::changed);
}

void Autosave::changed() {
    // The first change of a burst starts the timer; later ones ride along, so a steady stream
    // of edits is still saved every few seconds.
    if (!m_restoring && !m_timer.isActive())
        m_timer.start();
}

AuthoringState Autosave::capture() const {
    AuthoringState s;
    const Session* session = m_authoring->session();
    s.pose = session->pose();
    s.profile = session->profile().name;
    s.bookmarks = m_authoring->bookmarks()->items();
    s.animation = m_authoring->animation();
    s.entryName = m_authoring->entryName();
    s.frame = m_authoring->currentFrame();
    return s;
}

void Autosave::restore(const AuthoringState& state) {
    m_restoring = true;
    const Profile* profile = builtinProfile(state.profile);
    m_authoring->session()->changePose(state.pose, profile ? *profile : paperProfile(),
                                       tr("Restore autosave"));
    m_authoring->bookmarks()->setItems(state.bookmarks);
    m_authoring->setAnimation(state.animation, state.entryName);
    m_authoring->setCurrentFrame(state.frame);
    m_restoring = false;
}

bool Autosave::hasLeftover() const {
    return QFileInfo::exists(m_path);
}

Result<AuthoringState> Autosave::readLeftover() const {
    QFile f(m_path);
    if (!f.open(QIODevice::ReadOnly))
        return Error{"cannot read " + utf8(m_path) + ": " + utf8(f.errorString())};
    return parseAuthoringState(QString::fromUtf8(f.readAll()));
}

Autosave::Leftover Autosave::examineLeftover() {
    Leftover leftover;
    if (!hasLeftover())
        return leftover;
    auto state = readLeftover();
    if (state) {
        leftover.kind = Leftover::Kind::Readable;
        leftover.state = std::move(state).value();
        return leftover;
    }
    leftover.kind = Leftover::Kind::Unreadable;
    leftover.error = state.error();
    const QString kept = m_path + QStringLiteral(".unreadable");
    QFile::remove(kept);
    if (QFile::rename(m_path, kept))
        leftover.keptAs = kept;
    discard();
    return leftover;
}

bool Autosave::writeNow() {
    m_timer.stop();
    QDir().mkpath(QFileInfo(m_path).absolutePath());
    QSaveFile f(m_path);
    if (!f.open(QIODevice::WriteOnly))
        return false;
    f.write(formatAuthoringState(capture()).toUtf8());
    return f.commit();
}

void Autosave::discard() {
    m_timer.stop();
    QFile::remove(m_path);
}

} // namespace hc
