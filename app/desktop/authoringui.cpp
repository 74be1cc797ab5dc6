#include "authoringui.h"

#include "appmenus.h"
#include "appsettings.h"
#include "bookmarksdock.h"
#include "closeprompts.h"
#include "handview.h"
#include "libraryactions.h"
#include "session.h"
#include "statusreport.h"
#include "timelinedock.h"

#include <QCloseEvent>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMainWindow>
#include <QMimeData>
#include <QSaveFile>

namespace hc {

namespace {

constexpr auto kBookmarkFilter = "Bookmarks (*.txt *.hcb);;All files (*)";

Result<QString> readTextFile(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return Error{"cannot open " + path.toStdString() + ": " + f.errorString().toStdString()};
    return QString::fromUtf8(f.readAll());
}

} // namespace

AuthoringUi::AuthoringUi(QMainWindow* window, Session* session, LibraryPanel* panel)
    : QObject(window), m_window(window), m_session(session),
      m_authoring(new AnimationAuthoring(session, this)),
      m_autosave(new Autosave(m_authoring, defaultAutosavePath(), kAutosaveDelayMs, this)),
      m_library(new LibraryActions(window, session, panel, m_authoring, this)) {
    m_bookmarksDock = new BookmarksDock(m_authoring, window);
    window->addDockWidget(Qt::RightDockWidgetArea, m_bookmarksDock);
    m_timelineDock = new TimelineDock(m_authoring, window);
    window->addDockWidget(Qt::BottomDockWidgetArea, m_timelineDock);
    window->setAcceptDrops(true);
    window->installEventFilter(this);
    m_menus = new AppMenus(window, this);
    connect(m_menus, &AppMenus::recentChosen, this, &AuthoringUi::openRecent);
    appsettings::restoreAppearance(window->findChild<HandView*>());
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
    m_menus->addRecent(path);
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
    m_menus->addRecent(path);
    return Ok{};
}

QStringList AuthoringUi::recentFiles() const {
    return m_menus->recentFiles();
}

void AuthoringUi::chooseOpenBookmarks() {
    const QString path = QFileDialog::getOpenFileName(
        m_window, tr("Open bookmarks"), QFileInfo(m_bookmarksPath).path(), tr(kBookmarkFilter));
    if (!path.isEmpty())
        reportStatus(m_window, openBookmarks(path), tr("Opened %1").arg(path));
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
    reportStatus(m_window, s, tr("Saved %1").arg(path));
    return bool(s);
}

void AuthoringUi::openDroppedFile(const QString& path) {
    auto text = readTextFile(path);
    if (!text) {
        reportStatus(m_window, text.error(), {});
        return;
    }
    QString head = text->left(200).trimmed();
    if (head.startsWith(QChar(0xfeff))) // a byte-order mark, which the reader skips too
        head = head.mid(1).trimmed();
    if (head.startsWith(QLatin1String("# handcode-library")))
        importLibraryFile(path);
    else
        reportStatus(m_window, openBookmarks(path), tr("Opened %1").arg(path));
}

void AuthoringUi::openRecent(const QString& path) {
    if (!QFileInfo::exists(path)) {
        m_menus->removeRecent(path);
        reportStatus(m_window,
                     Error{QFileInfo(path).fileName().toStdString() + " no longer exists (" +
                           path.toStdString() + "); it was removed from the recent files"},
                     {});
        return;
    }
    reportStatus(m_window, openBookmarks(path), tr("Opened %1").arg(path));
}

// --- the library -----------------------------------------------------------------------------

Status AuthoringUi::saveEntry(const db::Entry& entry) {
    return m_library->saveEntry(entry);
}

Status AuthoringUi::openEntryForEditing(const db::Entry& entry) {
    return m_library->openEntryForEditing(entry);
}

Status AuthoringUi::renameEntry(const QString& from, const QString& to) {
    return m_library->renameEntry(from, to);
}

Status AuthoringUi::removeEntry(const QString& name) {
    return m_library->removeEntry(name);
}

void AuthoringUi::importLibraryFile(const QString& path) {
    m_library->importLibraryFile(path);
}

// --- open, close, restore, drops -------------------------------------------------------------

void AuthoringUi::offerRestore() {
    offerAutosaveRestore(m_window, m_autosave);
}

bool AuthoringUi::hasUnsavedChanges() const {
    return unsavedWork(*m_authoring).any();
}

bool AuthoringUi::confirmClose() {
    if (!m_promptOnClose)
        return true;
    return askToSaveBeforeClose(
        m_window, unsavedWork(*m_authoring), [this] { return chooseSaveBookmarks(); },
        [this] { return m_library->saveToLibraryDialog(); });
}

void AuthoringUi::dropped(QDropEvent* e) {
    const auto urls = e->mimeData()->urls();
    // After the drop returns: a dialog inside a drop handler blocks the drag source.
    if (!urls.isEmpty() && urls.front().isLocalFile()) {
        e->acceptProposedAction();
        const QString path = urls.front().toLocalFile();
        QMetaObject::invokeMethod(
            this, [this, path] { openDroppedFile(path); }, Qt::QueuedConnection);
        return;
    }
    e->ignore();
    const QString what =
        urls.isEmpty()
            ? tr("what was dropped is not a file")
            : tr("%1 is not a file on this computer").arg(urls.front().toDisplayString());
    QMetaObject::invokeMethod(
        this,
        [this, what] {
            reportStatus(m_window,
                         Error{what.toStdString() + " (drop a bookmarks file or a library export)"},
                         {});
        },
        Qt::QueuedConnection);
}

bool AuthoringUi::eventFilter(QObject* watched, QEvent* event) {
    if (watched != m_window)
        return QObject::eventFilter(watched, event);
    switch (event->type()) {
    case QEvent::Show:
        if (!m_shown) { // the layout of the last run, once the window has its own size
            m_shown = true;
            appsettings::restoreWindowLayout(m_window);
        }
        break;
    case QEvent::Close:
        if (!confirmClose()) {
            event->ignore();
            return true;
        }
        appsettings::saveOnClose(m_window, m_menus->recentFiles());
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
    case QEvent::Drop:
        dropped(static_cast<QDropEvent*>(event));
        return true;
    default:
        break;
    }
    return QObject::eventFilter(watched, event);
}

} // namespace hc
