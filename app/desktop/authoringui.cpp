#include "authoringui.h"
#include "animationexport.h"
#include "mainwindow.h"

#include "bookmarksdock.h"
#include "handview.h"
#include "session.h"
#include "timelinedock.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QSaveFile>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>

namespace hc {

namespace {

constexpr int kMaxRecent = 8;
constexpr auto kBookmarkFilter = "Bookmarks (*.txt *.hcb);;All files (*)";

QString autosavePath() {
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
           QStringLiteral("/autosave.txt");
}

Result<QString> readTextFile(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return Error{"cannot open " + path.toStdString() + ": " + f.errorString().toStdString()};
    return QString::fromUtf8(f.readAll());
}

} // namespace

AuthoringUi::AuthoringUi(QMainWindow* window, Session* session, LibraryPanel* panel)
    : QObject(window), m_window(window), m_session(session), m_panel(panel),
      m_authoring(new AnimationAuthoring(session, this)),
      m_autosave(new Autosave(m_authoring, autosavePath(), 3000, this)) {
    m_bookmarksDock = new BookmarksDock(m_authoring, window);
    window->addDockWidget(Qt::RightDockWidgetArea, m_bookmarksDock);
    m_timelineDock = new TimelineDock(m_authoring, window);
    window->addDockWidget(Qt::BottomDockWidgetArea, m_timelineDock);
    window->setAcceptDrops(true);
    window->installEventFilter(this);
    buildFileMenu();
    restoreSettings();
}

AuthoringUi::~AuthoringUi() {
    m_autosave->discard();
    // The docks are the window's children but show this object's model: they go first.
    delete m_timelineDock;
    delete m_bookmarksDock;
}

// --- bookmark files --------------------------------------------------------------------------

Status AuthoringUi::openBookmarks(const QString& path) {
    auto text = readTextFile(path);
    if (!text)
        return text.error();
    if (Status s = m_authoring->bookmarks()->loadText(*text, &m_session->resolver()); !s)
        return Error{QFileInfo(path).fileName().toStdString() + ": " + s.error().describe()};
    m_authoring->bookmarks()->markSaved();
    m_bookmarksPath = path;
    addRecent(path);
    return Ok{};
}

Status AuthoringUi::saveBookmarks(const QString& path) {
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return Error{"cannot write " + path.toStdString() + ": " + f.errorString().toStdString()};
    f.write(m_authoring->bookmarks()->toText().toUtf8());
    if (!f.commit())
        return Error{"cannot write " + path.toStdString() + ": " + f.errorString().toStdString()};
    m_authoring->bookmarks()->markSaved();
    m_bookmarksPath = path;
    addRecent(path);
    return Ok{};
}

void AuthoringUi::chooseOpenBookmarks() {
    const QString path = QFileDialog::getOpenFileName(m_window, tr("Open bookmarks"),
                                                      QFileInfo(m_bookmarksPath).path(),
                                                      tr(kBookmarkFilter));
    if (!path.isEmpty())
        report(openBookmarks(path), tr("Opened %1").arg(path));
}

bool AuthoringUi::chooseSaveBookmarks() {
    const QString path = QFileDialog::getSaveFileName(
        m_window, tr("Save bookmarks"),
        m_bookmarksPath.isEmpty() ? QDir::homePath() + QStringLiteral("/bookmarks.txt")
                                  : m_bookmarksPath,
        tr(kBookmarkFilter));
    if (path.isEmpty())
        return false;
    const Status s = saveBookmarks(path);
    report(s, tr("Saved %1").arg(path));
    return bool(s);
}

void AuthoringUi::openDroppedFile(const QString& path) {
    auto text = readTextFile(path);
    if (!text) {
        report(text.error(), {});
        return;
    }
    QString head = text->left(200).trimmed();
    if (head.startsWith(QChar(0xfeff))) // a byte-order mark, which the reader skips too
        head = head.mid(1).trimmed();
    if (head.startsWith(QLatin1String("# handcode-library")))
        importLibraryFile(path);
    else
        report(openBookmarks(path), tr("Opened %1").arg(path));
}

void AuthoringUi::addRecent(const QString& path) {
    const QString full = QFileInfo(path).absoluteFilePath();
    m_recent.removeAll(full);
    m_recent.prepend(full);
    while (m_recent.size() > kMaxRecent)
        m_recent.removeLast();
    saveRecent();
    updateRecentMenu();
}

void AuthoringUi::saveRecent() {
    // At once, not only on a clean exit: another window (or the next run after a crash)
    // lists the same files.
    QSettings().setValue(QStringLiteral("files/recentBookmarks"), m_recent);
}

void AuthoringUi::openRecent(const QString& path) {
    if (!QFileInfo::exists(path)) {
        m_recent.removeAll(path);
        saveRecent();
        updateRecentMenu();
        report(Error{QFileInfo(path).fileName().toStdString() + " no longer exists (" +
                     path.toStdString() + "); it was removed from the recent files"},
               {});
        return;
    }
    report(openBookmarks(path), tr("Opened %1").arg(path));
}

void AuthoringUi::updateRecentMenu() {
    if (!m_recentMenu)
        return;
    m_recentMenu->clear();
    for (const QString& path : m_recent) {
        QAction* a = m_recentMenu->addAction(QFileInfo(path).fileName());
        a->setToolTip(path);
        // Queued: opening rebuilds this menu, which must not delete the action it runs from.
        connect(a, &QAction::triggered, this, [this, path] {
            QMetaObject::invokeMethod(
                this, [this, path] { openRecent(path); }, Qt::QueuedConnection);
        });
    }
    m_recentMenu->setEnabled(!m_recent.isEmpty());
}

// --- the menu --------------------------------------------------------------------------------

void AuthoringUi::buildFileMenu() {
    // The File menu comes first in the menu bar, before the window's own menus.
    QMenuBar* bar = m_window->menuBar();
    QMenu* menu = new QMenu(tr("&File"), bar);
    QAction* before = bar->actions().isEmpty() ? nullptr : bar->actions().front();
    bar->insertMenu(before, menu);

    QAction* open = menu->addAction(tr("&Open bookmarks..."), this,
                                    &AuthoringUi::chooseOpenBookmarks);
    open->setShortcut(QKeySequence::Open);
    m_recentMenu = menu->addMenu(tr("Open &recent"));
    QAction* save = menu->addAction(tr("&Save bookmarks..."), this,
                                    [this] { chooseSaveBookmarks(); });
    save->setShortcut(QKeySequence(QStringLiteral("Ctrl+Shift+S"))); // Ctrl+S saves the pose
    menu->addSeparator();
    buildLibraryMenu(menu);
    menu->addSeparator();
    if (auto* w = qobject_cast<MainWindow*>(m_window))
        new AnimationExport(w, menu); // Export animation, Export library entry (glTF, BVH)
    menu->addSeparator();
    QAction* quit = menu->addAction(tr("&Quit"), m_window, &QMainWindow::close);
    quit->setShortcut(QKeySequence::Quit);
    updateRecentMenu();
}

void AuthoringUi::report(const Status& s, const QString& done) {
    if (s) {
        if (!done.isEmpty())
            m_window->statusBar()->showMessage(done, 5000);
        return;
    }
    const QString why = QString::fromStdString(s.error().describe());
    m_window->statusBar()->showMessage(why, 10000);
    QMessageBox::warning(m_window, tr("Handcode"), why);
}

// --- settings, autosave, close, drops --------------------------------------------------------

void AuthoringUi::restoreSettings() {
    QSettings settings;
    m_recent = settings.value(QStringLiteral("files/recentBookmarks")).toStringList();
    updateRecentMenu();
    if (auto* view = m_window->findChild<HandView*>()) {
        Appearance a = view->appearance();
        const int tone = settings.value(QStringLiteral("view/skinTone"), int(a.tone)).toInt();
        const int preset = settings.value(QStringLiteral("view/preset"), int(a.view)).toInt();
        for (SkinTone t : kSkinTones)
            if (int(t) == tone)
                a.tone = t;
        if (preset >= int(ViewPreset::Front) && preset <= int(ViewPreset::Top))
            a.view = ViewPreset(preset);
        view->setAppearance(a);
    }
}

void AuthoringUi::saveSettings() {
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), m_window->saveGeometry());
    // The instructor's layout, also when the window closes in student mode.
    const auto* main = qobject_cast<const MainWindow*>(m_window);
    settings.setValue(QStringLiteral("window/state"),
                      main ? main->workbenchState() : m_window->saveState());
    settings.setValue(QStringLiteral("files/recentBookmarks"), m_recent);
    if (auto* view = m_window->findChild<HandView*>()) {
        settings.setValue(QStringLiteral("view/skinTone"), int(view->appearance().tone));
        settings.setValue(QStringLiteral("view/preset"), int(view->appearance().view));
    }
}

void AuthoringUi::offerRestore() {
    if (!m_autosave->hasLeftover())
        return;
    auto state = m_autosave->readLeftover();
    if (!state) {
        // Kept beside it under another name, so that nothing is lost by saying so.
        const QString kept = m_autosave->path() + QStringLiteral(".unreadable");
        QFile::remove(kept);
        const bool moved = QFile::rename(m_autosave->path(), kept);
        m_autosave->discard();
        QMessageBox::warning(
            m_window, tr("Autosave not restored"),
            tr("The work saved automatically last time could not be read:\n\n%1\n\n%2")
                .arg(QString::fromStdString(state.error().describe()),
                     moved ? tr("The file was kept as %1.").arg(kept)
                           : tr("The file was removed.")));
        return;
    }
    const auto answer = QMessageBox::question(
        m_window, tr("Restore unsaved work?"),
        tr("Handcode did not exit cleanly last time. Restore the bookmarks, keys and pose it "
           "was working on?"),
        QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
    if (answer == QMessageBox::Yes)
        m_autosave->restore(*state);
    else
        m_autosave->discard();
}

bool AuthoringUi::hasUnsavedChanges() const {
    return m_authoring->bookmarks()->isModified() ||
           (m_authoring->isModified() && !m_authoring->animation().empty());
}

bool AuthoringUi::confirmClose() {
    if (!m_promptOnClose || !hasUnsavedChanges())
        return true;
    const auto answer = QMessageBox::question(
        m_window, tr("Unsaved changes"),
        tr("The bookmarks or the keys on the timeline have unsaved changes. Save them?"),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel)
        return false;
    if (answer == QMessageBox::Discard)
        return true;
    if (m_authoring->bookmarks()->isModified() && !chooseSaveBookmarks())
        return false;
    if (m_authoring->isModified() && !m_authoring->animation().empty() && !saveToLibraryDialog())
        return false;
    return true;
}

bool AuthoringUi::eventFilter(QObject* watched, QEvent* event) {
    if (watched != m_window)
        return QObject::eventFilter(watched, event);
    switch (event->type()) {
    case QEvent::Show:
        if (!m_shown) { // the layout of the last run, once the window has its own size
            m_shown = true;
            QSettings settings;
            m_window->restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
            m_window->restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
            // A layout saved on a bigger screen is fitted to this one.
            if (auto* main = qobject_cast<MainWindow*>(m_window))
                main->fitToScreen();
        }
        break;
    case QEvent::Close:
        if (!confirmClose()) {
            event->ignore();
            return true;
        }
        saveSettings();
        m_autosave->discard();
        break;
    case QEvent::DragEnter: {
        auto* e = static_cast<QDragEnterEvent*>(event);
        // Any URL is taken, so that dropping one that is not a file says why nothing opens.
        if (e->mimeData()->hasUrls()) {
            e->acceptProposedAction();
            return true;
        }
        break;
    }
    case QEvent::Drop: {
        auto* e = static_cast<QDropEvent*>(event);
        const auto urls = e->mimeData()->urls();
        // After the drop returns: a dialog inside a drop handler blocks the drag source.
        if (!urls.isEmpty() && urls.front().isLocalFile()) {
            e->acceptProposedAction();
            const QString path = urls.front().toLocalFile();
            QMetaObject::invokeMethod(this, [this, path] { openDroppedFile(path); },
                                      Qt::QueuedConnection);
        } else {
            e->ignore();
            const QString what =
                urls.isEmpty()
                    ? tr("what was dropped is not a file")
                    : tr("%1 is not a file on this computer").arg(urls.front().toDisplayString());
            QMetaObject::invokeMethod(
                this,
                [this, what] {
                    report(
                        Error{what.toStdString() + " (drop a bookmarks file or a library export)"},
                        {});
                },
                Qt::QueuedConnection);
        }
        return true;
    }
    default:
        break;
    }
    return QObject::eventFilter(watched, event);
}

} // namespace hc
