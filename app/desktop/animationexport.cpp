#include "animationexport.h"

#include "authoringui.h"
#include "export.h"
#include "handview.h"
#include "librarypanel.h"
#include "mainwindow.h"
#include "session.h"
#include "statusreport.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>

namespace hc {

namespace {

// The dialog's filters, each with its format; the first is the default.
struct Filter {
    const char* text;
    const char* suffix;
    interop::Format format;
};
constexpr Filter kFilters[] = {
    {QT_TRANSLATE_NOOP("AnimationExport", "glTF binary (*.glb)"), "glb", interop::Format::Glb},
    {QT_TRANSLATE_NOOP("AnimationExport", "glTF with its .bin (*.gltf)"), "gltf",
     interop::Format::Gltf},
    {QT_TRANSLATE_NOOP("AnimationExport", "BVH motion (*.bvh)"), "bvh", interop::Format::Bvh},
};

} // namespace

void chooseAnimationExport(QMainWindow* window, bool entry) {
    if (auto* w = qobject_cast<MainWindow*>(window))
        AnimationExport(w).choose(entry);
}

interop::Clip AnimationExport::shownClip() const {
    const Session* session = m_window->session();
    const Animation& keys = m_window->authoringUi()->authoring()->animation();
    if (!keys.empty())
        return {"timeline", Motion(keys), paperProfile()};
    if (session->hasAnimation()) {
        const QString word = session->spelledWord();
        return {word.isEmpty() ? std::string("animation") : word.toStdString(),
                Motion(session->player()->animation()), session->shownProfile()};
    }
    return {"pose", Motion(session->pose()), session->profile()};
}

Result<interop::Clip> AnimationExport::entryClip() const {
    const std::optional<db::Entry> entry = m_window->libraryPanel()->currentEntry();
    if (!entry)
        return Error{tr("Select a library entry to export.").toStdString()};
    const Profile* profile = builtinProfile(entry->profile);
    if (!profile)
        return Error{entry->name + ": unknown profile '" + entry->profile + "'"};
    MotionOptions options;
    options.resolver = &m_window->session()->resolver();
    options.ignoreWhitespace = false; // stored text: a code is one token
    auto motion = parseMotion(entry->code, options);
    if (!motion)
        return Error{entry->name + ": " + motion.error().describe()};
    return interop::Clip{entry->name, std::move(motion).value(), *profile};
}

Result<QString> AnimationExport::write(const interop::Clip& clip, QString path,
                                       const QString& filter) const {
    const Filter* chosen = &kFilters[0];
    for (const Filter& f : kFilters)
        if (filter == tr(f.text))
            chosen = &f;
    bool named = false;
    for (const Filter& f : kFilters)
        if (QFileInfo(path).suffix().compare(QLatin1String(f.suffix), Qt::CaseInsensitive) == 0) {
            chosen = &f;
            named = true;
        }
    if (!named)
        path += QLatin1Char('.') + QLatin1String(chosen->suffix);
    interop::ExportInput input;
    input.clips = {clip};
    input.model = m_window->view()->handModel();
    const QByteArray file = QFile::encodeName(path);
    if (Status s = interop::writeExport(input, chosen->format, file.toStdString()); !s)
        return s.error();
    return path;
}

void AnimationExport::choose(bool entry) {
    const Result<interop::Clip> clip = entry ? entryClip() : Result<interop::Clip>(shownClip());
    if (!clip) {
        reportStatus(m_window, clip.error(), {});
        return;
    }
    QStringList filters;
    for (const Filter& f : kFilters)
        filters << tr(f.text);
    QString filter = filters.front();
    const QString path = QFileDialog::getSaveFileName(
        m_window, entry ? tr("Export library entry") : tr("Export animation"),
        QDir::homePath() + QStringLiteral("/hand.glb"), filters.join(QStringLiteral(";;")),
        &filter);
    if (path.isEmpty())
        return;
    const auto written = write(*clip, path, filter);
    reportStatus(m_window, written ? Status(Ok{}) : Status(written.error()),
                 written ? tr("Exported %1").arg(*written) : QString());
}

} // namespace hc
