#include "appmenus.h"

#include "animationauthoring.h"
#include "animationexport.h"
#include "appsettings.h"
#include "authoringui.h"
#include "lessonpackui.h"
#include "libraryactions.h"

#include <QAction>
#include <QFileInfo>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QToolBar>

namespace hc {

namespace {

constexpr int kMaxRecent = 8;

} // namespace

QList<QAction*> addMenuItems(QMenu* menu, QObject* context, const QList<MenuItem>& items,
                             QToolBar* bar) {
    QList<QAction*> made;
    for (const MenuItem& item : items) {
        if (item.text.isEmpty()) {
            menu->addSeparator();
            continue;
        }
        if (item.submenu) {
            *item.submenu = menu->addMenu(item.text);
            continue;
        }
        QAction* a = menu->addAction(item.text);
        if (!item.shortcut.keys.isEmpty())
            a->setShortcuts(item.shortcut.keys);
        if (!item.tip.isEmpty())
            a->setToolTip(item.tip);
        if (item.run)
            QObject::connect(a, &QAction::triggered, context, [run = item.run] { run(); });
        if (item.toggle) {
            a->setCheckable(true);
            QObject::connect(a, &QAction::toggled, context, item.toggle);
            if (bar)
                bar->addAction(a);
        }
        made << a;
    }
    return made;
}

AppMenus::AppMenus(QMainWindow* window, AuthoringUi* ui)
    : QObject(ui), m_window(window), m_ui(ui), m_recent(appsettings::recentBookmarks()) {
    buildFileMenu();
}

void AppMenus::buildFileMenu() {
    // The File menu comes first in the menu bar, before the window's own menus.
    QMenuBar* bar = m_window->menuBar();
    QMenu* menu = new QMenu(tr("&File"), bar);
    QAction* before = bar->actions().isEmpty() ? nullptr : bar->actions().front();
    bar->insertMenu(before, menu);

    AuthoringUi* ui = m_ui;
    LibraryActions* library = ui->libraryActions();
    AnimationAuthoring* authoring = ui->authoring();
    QMainWindow* window = m_window;
    auto* packs = new LessonPackUi(window, library); // lesson packs (lessonpackui.h)
    // The File menu, top to bottom: a new action is one row.
    addMenuItems(
        menu, this,
        {
            {tr("&Open bookmarks..."), QKeySequence::Open, [ui] { ui->chooseOpenBookmarks(); }},
            {.text = tr("Open &recent"), .submenu = &m_recentMenu},
            // Ctrl+S saves what the user works on, the pose or animation.
            {tr("&Save bookmarks..."), "Ctrl+Shift+S", [ui] { ui->chooseSaveBookmarks(); }},
            {},
            {tr("Save to &library..."), QKeySequence::Save,
             [library] { library->saveToLibraryDialog(); }},
            {tr("&Edit selected entry"), {}, [library] { library->editSelected(); }},
            {tr("Re&name selected entry..."), {}, [library] { library->renameSelected(); }},
            {tr("&Delete selected entry..."), {}, [library] { library->removeSelected(); }},
            {tr("New &animation"), {}, [authoring] { authoring->newAnimation(); }},
            {},
            {tr("&Import into library..."), {}, [library] { library->chooseImport(); }},
            {tr("E&xport library..."), {}, [library] { library->chooseExport(); }},
            {tr("Export lesson &pack..."), {}, [packs] { packs->chooseExport(); }},
            {tr("Import lesson pac&k..."), {}, [packs] { packs->chooseImport(); }},
            {},
            // glTF and BVH for other 3D packages (app/desktop/animationexport.h)
            {tr("Ex&port animation..."), {}, [window] { chooseAnimationExport(window, false); }},
            {tr("Export librar&y entry..."), {}, [window] { chooseAnimationExport(window, true); }},
            {},
            {tr("&Quit"), QKeySequence::Quit, [window] { window->close(); }},
        });
    recentChanged();
}

void AppMenus::addRecent(const QString& path) {
    const QString full = QFileInfo(path).absoluteFilePath();
    m_recent.removeAll(full);
    m_recent.prepend(full);
    while (m_recent.size() > kMaxRecent)
        m_recent.removeLast();
    appsettings::setRecentBookmarks(m_recent);
    recentChanged();
}

void AppMenus::removeRecent(const QString& path) {
    m_recent.removeAll(path);
    appsettings::setRecentBookmarks(m_recent);
    recentChanged();
}

void AppMenus::recentChanged() {
    m_recentMenu->clear();
    for (const QString& path : m_recent) {
        QAction* a = m_recentMenu->addAction(QFileInfo(path).fileName());
        a->setToolTip(path);
        // Queued: opening rebuilds this menu, which must not delete the action it runs from.
        connect(a, &QAction::triggered, this, [this, path] {
            QMetaObject::invokeMethod(
                this, [this, path] { emit recentChosen(path); }, Qt::QueuedConnection);
        });
    }
    m_recentMenu->setEnabled(!m_recent.isEmpty());
}

} // namespace hc
