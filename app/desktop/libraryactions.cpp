#include "libraryactions.h"

#include "animationauthoring.h"
#include "duplicatesdialog.h"
#include "entrydialog.h"
#include "librarypanel.h"
#include "motion.h"
#include "qtext.h"
#include "session.h"
#include "statusreport.h"

#include <QApplication>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMainWindow>
#include <QMessageBox>
#include <QProgressDialog>
#include <QSaveFile>
#include <QStatusBar>

namespace hc {

LibraryActions::LibraryActions(QMainWindow* window, Session* session, LibraryPanel* panel,
                               AnimationAuthoring* authoring, QObject* parent)
    : QObject(parent), m_window(window), m_session(session), m_panel(panel),
      m_authoring(authoring) {}

void LibraryActions::refreshLibrary(const QString& select) {
    // The session's resolver caches what it looked up: reopening the file renews it (the
    // built-in stand-in lives in memory only, so it is kept as it is).
    if (!m_session->libraryIsFallback())
        (void)m_session->openLibrary(m_session->libraryPath().toStdString());
    else
        m_panel->refresh();
    if (!select.isEmpty())
        m_panel->selectEntry(select);
}

Status LibraryActions::saveEntry(const db::Entry& entry) {
    db::Library* library = m_session->library();
    if (!library)
        return Error{"no library is open"};
    db::Entry e = entry;
    e.builtin = false; // an edited built-in entry becomes the user's own
    if (Status s = library->save(e); !s)
        return s;
    if (e.isAnimation())
        m_authoring->markSaved();
    m_authoring->setEntryName(qstr(e.name));
    refreshLibrary(qstr(e.name));
    return Ok{};
}

Status LibraryActions::openEntryForEditing(const db::Entry& entry) {
    MotionOptions options;
    options.resolver = &m_session->resolver();
    options.ignoreWhitespace = false;
    auto motion = parseMotion(entry.code, options);
    if (!motion)
        return Error{entry.name + ": " + motion.error().describe()};
    if (motion->isAnimation()) {
        m_authoring->setAnimation(motion->animation(), qstr(entry.name));
    } else {
        m_session->showEntry(entry);
        m_authoring->setEntryName(qstr(entry.name));
    }
    return Ok{};
}

Status LibraryActions::renameEntry(const QString& from, const QString& to) {
    db::Library* library = m_session->library();
    if (!library)
        return Error{"no library is open"};
    if (Status s = library->rename(from.toStdString(), to.trimmed().toStdString()); !s)
        return s;
    if (m_authoring->entryName().compare(from, Qt::CaseInsensitive) == 0)
        m_authoring->setEntryName(to.trimmed());
    refreshLibrary(to.trimmed());
    return Ok{};
}

Status LibraryActions::removeEntry(const QString& name) {
    db::Library* library = m_session->library();
    if (!library)
        return Error{"no library is open"};
    if (Status s = library->remove(name.toStdString()); !s)
        return s;
    if (m_authoring->entryName().compare(name, Qt::CaseInsensitive) == 0)
        m_authoring->setEntryName({});
    refreshLibrary({});
    return Ok{};
}

bool LibraryActions::saveToLibraryDialog() {
    EntryDialog dialog(m_window);
    const QString name = m_authoring->entryName();
    db::Entry base;
    if (!name.isEmpty() && m_session->library())
        if (auto found = m_session->library()->find(name.toStdString()); found && *found)
            base = **found;
    if (base.name.empty())
        base.name = name.toStdString();
    dialog.setEntry(base);
    const Animation& a = m_authoring->animation();
    dialog.setContent(qstr(compact(m_session->pose())),
                      a.empty() ? QString() : qstr(AnimationAuthoring::libraryCode(a)), !a.empty());
    if (dialog.exec() != QDialog::Accepted)
        return false;
    auto entry = dialog.entry();
    if (!entry)
        return false;
    const Status s = saveEntry(*entry);
    reportStatus(m_window, s, tr("Saved %1 to the library").arg(qstr(entry->name)));
    return bool(s);
}

void LibraryActions::editSelected() {
    if (auto entry = m_panel->currentEntry())
        reportStatus(m_window, openEntryForEditing(*entry),
                     tr("Editing %1").arg(qstr(entry->name)));
    else
        m_window->statusBar()->showMessage(tr("Select an entry in the library first"), 5000);
}

void LibraryActions::renameSelected() {
    auto entry = m_panel->currentEntry();
    if (!entry)
        return;
    bool ok = false;
    const QString to = QInputDialog::getText(m_window, tr("Rename entry"), tr("New name:"),
                                             QLineEdit::Normal, qstr(entry->name), &ok);
    if (ok && !to.trimmed().isEmpty())
        reportStatus(m_window, renameEntry(qstr(entry->name), to),
                     tr("Renamed to %1").arg(to.trimmed()));
}

void LibraryActions::removeSelected() {
    auto entry = m_panel->currentEntry();
    if (!entry)
        return;
    if (QMessageBox::question(m_window, tr("Delete entry"),
                              tr("Delete \"%1\" from the library?").arg(qstr(entry->name))) !=
        QMessageBox::Yes)
        return;
    reportStatus(m_window, removeEntry(qstr(entry->name)), tr("Deleted %1").arg(qstr(entry->name)));
}

void LibraryActions::chooseImport() {
    const QString path =
        QFileDialog::getOpenFileName(m_window, tr("Import into library"), {},
                                     tr("Library or bookmarks (*.tsv *.txt);;All files (*)"));
    if (!path.isEmpty())
        importLibraryFile(path);
}

void LibraryActions::importLibraryFile(const QString& path) {
    db::Library* library = m_session->library();
    if (!library) {
        reportStatus(m_window, Error{"no library is open"}, {});
        return;
    }
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        reportStatus(
            m_window,
            Error{"cannot open " + path.toStdString() + ": " + f.errorString().toStdString()}, {});
        return;
    }
    QProgressDialog progress(tr("Reading %1...").arg(QFileInfo(path).fileName()), tr("Cancel"), 0,
                             100, m_window);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(400); // short files never show it
    const QByteArray bytes = f.readAll();
    progress.setLabelText(tr("Checking the entries..."));
    const ImportPlan plan = ImportPlan::prepare(
        *library, bytes.toStdString(), QFileInfo(path).fileName().toStdString(),
        [&progress](std::size_t done, std::size_t total) {
            progress.setMaximum(int(std::min<std::size_t>(total, 1'000'000'000)) + 1);
            progress.setValue(int(done));
            QApplication::processEvents();
            return !progress.wasCanceled();
        });
    if (plan.cancelled())
        return;
    std::vector<DuplicateDecision> decisions;
    if (plan.problems().empty() && !plan.duplicates().empty()) {
        progress.hide();
        DuplicatesDialog dialog(m_window);
        dialog.setPlan(plan);
        if (dialog.exec() != QDialog::Accepted)
            return;
        decisions = dialog.decisions();
        progress.show();
    }
    progress.setLabelText(tr("Importing..."));
    progress.setMaximum(0); // one transaction: busy until it is done
    QApplication::processEvents();
    int skipped = 0;
    const db::ImportReport result = plan.run(*library, decisions, &skipped);
    progress.reset();
    if (!result.ok()) {
        QStringList lines;
        for (const Error& e : result.problems)
            lines << qstr(e.describe());
        QMessageBox box(
            QMessageBox::Warning, tr("Import refused"),
            tr("%1 was not imported; the library was not changed.").arg(QFileInfo(path).fileName()),
            QMessageBox::Ok, m_window);
        box.setDetailedText(lines.join(QLatin1Char('\n')));
        box.setInformativeText(lines.mid(0, 5).join(QLatin1Char('\n')));
        box.exec();
        return;
    }
    refreshLibrary({});
    m_window->statusBar()->showMessage(tr("Imported %1: %2 added, %3 replaced, %4 skipped")
                                           .arg(QFileInfo(path).fileName())
                                           .arg(result.added)
                                           .arg(result.replaced)
                                           .arg(skipped),
                                       10000);
}

void LibraryActions::chooseExport() {
    db::Library* library = m_session->library();
    if (!library)
        return;
    const QString path =
        QFileDialog::getSaveFileName(m_window, tr("Export library"), QStringLiteral("library.tsv"),
                                     tr("Library export (*.tsv)"));
    if (path.isEmpty())
        return;
    auto text = library->exportText();
    if (!text) {
        reportStatus(m_window, text.error(), {});
        return;
    }
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(text->data(), qint64(text->size())) < 0 ||
        !f.commit()) {
        reportStatus(
            m_window,
            Error{"cannot write " + path.toStdString() + ": " + f.errorString().toStdString()}, {});
        return;
    }
    m_window->statusBar()->showMessage(tr("Exported the library to %1").arg(path), 8000);
}

} // namespace hc
