#include "closeprompts.h"

#include <QMessageBox>

namespace hc {

bool askToSaveBeforeClose(QWidget* parent, const UnsavedWork& work,
                          const std::function<bool()>& saveBookmarks,
                          const std::function<bool()>& saveAnimation) {
    if (!work.any())
        return true;
    const auto answer = QMessageBox::question(
        parent, QObject::tr("Unsaved changes"),
        QObject::tr("The bookmarks or the keys on the timeline have unsaved changes. Save them?"),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel)
        return false;
    if (answer == QMessageBox::Discard)
        return true;
    if (work.bookmarks && !saveBookmarks())
        return false;
    if (work.animation && !saveAnimation())
        return false;
    return true;
}

void offerAutosaveRestore(QWidget* parent, Autosave* autosave) {
    const Autosave::Leftover leftover = autosave->examineLeftover();
    switch (leftover.kind) {
    case Autosave::Leftover::Kind::None:
        return;
    case Autosave::Leftover::Kind::Unreadable:
        QMessageBox::warning(
            parent, QObject::tr("Autosave not restored"),
            QObject::tr("The work saved automatically last time could not be read:\n\n%1\n\n%2")
                .arg(QString::fromStdString(leftover.error.describe()),
                     leftover.keptAs.isEmpty()
                         ? QObject::tr("The file was removed.")
                         : QObject::tr("The file was kept as %1.").arg(leftover.keptAs)));
        return;
    case Autosave::Leftover::Kind::Readable:
        break;
    }
    const auto answer = QMessageBox::question(
        parent, QObject::tr("Restore unsaved work?"),
        QObject::tr("Handcode did not exit cleanly last time. Restore the bookmarks, keys and "
                    "pose it was working on?"),
        QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
    if (answer == QMessageBox::Yes)
        autosave->restore(leftover.state);
    else
        autosave->discard();
}

} // namespace hc
