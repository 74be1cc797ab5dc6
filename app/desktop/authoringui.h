#pragma once
// The authoring side of the main window, kept apart from its layout: the bookmarks and
// timeline docks over one AnimationAuthoring, bookmark files and files dropped onto the
// window, and the window's open and close. It composes the parts that each do one job:
//   appmenus.h        the File menu and the recent files
//   libraryactions.h  the library commands (save, edit, rename, delete, import, export)
//   appsettings.h     what is kept in QSettings between runs
//   closeprompts.h    the questions about unsaved work on close and leftover work at start
//   autosave.h        (app/session) when the work is saved on its own and what is restored

#include "animationauthoring.h"
#include "autosave.h"
#include "entry.h"
#include "result.h"

#include <QObject>
#include <QStringList>

class QDropEvent;
class QMainWindow;

namespace hc {

class AppMenus;
class BookmarksDock;
class LibraryActions;
class LibraryPanel;
class TimelineDock;

class AuthoringUi : public QObject {
    Q_OBJECT
public:
    /// Adds the docks and the File menu to `window` (its parent), working on `session`.
    AuthoringUi(QMainWindow* window, Session* session, LibraryPanel* panel);
    /// A clean exit: removes the autosave file.
    ~AuthoringUi() override;

    AnimationAuthoring* authoring() const { return m_authoring; }
    BookmarksDock* bookmarksDock() const { return m_bookmarksDock; }
    TimelineDock* timelineDock() const { return m_timelineDock; }
    Autosave* autosave() const { return m_autosave; }
    LibraryActions* libraryActions() const { return m_library; }
    AppMenus* menus() const { return m_menus; }

    // --- bookmark files --------------------------------------------------------------------
    /// Reads a bookmarks file into the dock; errors name the line and column.
    Status openBookmarks(const QString& path);
    /// Writes the bookmarks to a file, one code per line.
    Status saveBookmarks(const QString& path);
    /// The bookmark files opened or saved lately, newest first.
    QStringList recentFiles() const;
    /// Opens a file dropped onto the window: a library export is imported, anything else is
    /// read as bookmarks.
    void openDroppedFile(const QString& path);
    /// File > Open bookmarks: the file dialog, then openBookmarks().
    void chooseOpenBookmarks();
    /// File > Save bookmarks: the file dialog, then saveBookmarks(); false when cancelled or
    /// failed.
    bool chooseSaveBookmarks();

    // --- the library (app/desktop/libraryactions.h) ---------------------------------------
    Status saveEntry(const db::Entry& entry);
    Status openEntryForEditing(const db::Entry& entry);
    Status renameEntry(const QString& from, const QString& to);
    Status removeEntry(const QString& name);
    void importLibraryFile(const QString& path);

    /// Asks whether the file an earlier run left after a crash should be restored.
    void offerRestore();
    /// Unsaved bookmarks or keys.
    bool hasUnsavedChanges() const;
    /// Whether closing asks about unsaved changes (on by default; tests turn it off).
    void setPromptOnClose(bool on) { m_promptOnClose = on; }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    /// Opens a recent file; a file that is gone is said so and dropped from the list.
    void openRecent(const QString& path);
    bool confirmClose();
    void dropped(QDropEvent* event);

    QMainWindow* m_window;
    Session* m_session;
    AnimationAuthoring* m_authoring;
    Autosave* m_autosave;
    LibraryActions* m_library;
    BookmarksDock* m_bookmarksDock;
    TimelineDock* m_timelineDock;
    AppMenus* m_menus;
    QString m_bookmarksPath;
    bool m_shown = false;
    bool m_promptOnClose = true;
};

} // namespace hc
