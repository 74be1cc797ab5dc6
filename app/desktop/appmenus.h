#pragma once
// The menus as tables: a MenuItem is one row (text, shortcut, what it does), addMenuItems()
// makes the actions. AppMenus holds the File menu and its recent bookmark files; the window's
// View menu is a table in MainWindow::buildViewMenu (app/desktop/mainwindow.cpp).
//
// A new File action is one row in AppMenus::buildFileMenu (app/desktop/appmenus.cpp); a new
// View toggle is one row in MainWindow::buildViewMenu. Put the code it runs in a file of its
// own and call it from the row.

#include <QKeySequence>
#include <QList>
#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>

class QAction;
class QMainWindow;
class QMenu;
class QToolBar;

namespace hc {

class AuthoringUi;

/// The shortcuts of a menu row: none, a platform's standard keys, or one written out.
struct MenuKeys {
    MenuKeys() = default;
    MenuKeys(QKeySequence::StandardKey key) : keys{QKeySequence(key)} {}
    MenuKeys(const char* key) : keys{QKeySequence(QString::fromLatin1(key))} {}
    QList<QKeySequence> keys;
};

/// One row of a menu table; a row without text is a separator.
struct MenuItem {
    QString text;
    MenuKeys shortcut = {};
    std::function<void()> run = {};        ///< on trigger
    std::function<void(bool)> toggle = {}; ///< a checkable entry when set
    QString tip = {};
    QMenu** submenu = nullptr; ///< a submenu titled `text`, returned here (no action)
};

/// Adds `items` to `menu` in order, connected within `context`; the checkable ones also go
/// on `bar` when given. Returns the actions made (not the separators or submenus).
QList<QAction*> addMenuItems(QMenu* menu, QObject* context, const QList<MenuItem>& items,
                             QToolBar* bar = nullptr);

class AppMenus : public QObject {
    Q_OBJECT
public:
    /// Puts the File menu first in `window`'s menu bar, running `ui`'s commands.
    AppMenus(QMainWindow* window, AuthoringUi* ui);

    /// The bookmark files opened or saved lately, newest first.
    const QStringList& recentFiles() const { return m_recent; }
    /// Puts `path` first in the recent files (kept at once: another window, or the next run
    /// after a crash, lists the same files).
    void addRecent(const QString& path);
    /// Drops `path` from the recent files (a file that is gone).
    void removeRecent(const QString& path);

signals:
    /// A recent file was chosen (after the menu has closed).
    void recentChosen(const QString& path);

private:
    void buildFileMenu();
    void recentChanged();

    QMainWindow* m_window;
    AuthoringUi* m_ui;
    QMenu* m_recentMenu = nullptr;
    QStringList m_recent;
};

} // namespace hc
