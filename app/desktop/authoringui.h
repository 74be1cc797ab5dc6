#pragma once
// The authoring side of the main window, kept apart from its layout: the bookmarks and
// timeline docks, the File menu (bookmark files and recent files, library import/export,
// saving, editing, renaming and deleting entries), files dropped onto the window, settings
// (QSettings), autosave of the authoring state, and the prompt for unsaved changes on close.

#include "animationauthoring.h"
#include "autosave.h"
#include "entry.h"
#include "result.h"

#include <QObject>
#include <QStringList>

#include <optional>

class QMainWindow;
class QMenu;

namespace hc {

class BookmarksDock;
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

    // --- bookmark files --------------------------------------------------------------------
    /// Reads a bookmarks file into the dock; errors name the line and column.
    Status openBookmarks(const QString& path);
    /// Writes the bookmarks to a file, one code per line.
    Status saveBookmarks(const QString& path);
    /// The bookmark files opened or saved lately, newest first.
    QStringList recentFiles() const { return m_recent; }
    /// Opens a file dropped onto the window: a library export is imported, anything else is
    /// read as bookmarks.
    void openDroppedFile(const QString& path);

    // --- the library -----------------------------------------------------------------------
    /// Stores an entry (an edited built-in one becomes the user's own) and lists it.
    Status saveEntry(const db::Entry& entry);
    /// Loads an entry for editing: a pose into the session, an animation onto the timeline.
    Status openEntryForEditing(const db::Entry& entry);
    Status renameEntry(const QString& from, const QString& to);
    Status removeEntry(const QString& name);
    /// Imports a library or bookmarks file with a progress bar, asking about duplicate names;
    /// refused imports show their line-numbered problems and change nothing.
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
    void buildFileMenu();
    void buildLibraryMenu(QMenu* menu);
    void addRecent(const QString& path);
    void saveRecent();
    /// Opens a recent file; a file that is gone is said so and dropped from the list.
    void openRecent(const QString& path);
    void updateRecentMenu();
    void restoreSettings();
    void saveSettings();
    bool confirmClose();
    void refreshLibrary(const QString& select);
    void chooseOpenBookmarks();
    bool chooseSaveBookmarks();
    bool saveToLibraryDialog();
    void editSelected();
    void renameSelected();
    void removeSelected();
    void chooseImport();
    void chooseExport();
    void report(const Status& s, const QString& done);

    QMainWindow* m_window;
    Session* m_session;
    LibraryPanel* m_panel;
    AnimationAuthoring* m_authoring;
    Autosave* m_autosave;
    BookmarksDock* m_bookmarksDock;
    TimelineDock* m_timelineDock;
    QMenu* m_recentMenu = nullptr;
    QStringList m_recent;
    QString m_bookmarksPath;
    bool m_shown = false;
    bool m_promptOnClose = true;
};

} // namespace hc
