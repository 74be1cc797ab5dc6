#pragma once
// The File menu's library commands: saving the pose or animation as an entry, editing,
// renaming and deleting the selected entry, importing and exporting the library. The
// operations return their outcome; the commands (dialogs) report it on the window.

#include "entry.h"
#include "result.h"

#include <QObject>

class QMainWindow;

namespace hc {

class AnimationAuthoring;
class LibraryPanel;
class Session;

class LibraryActions : public QObject {
    Q_OBJECT
public:
    LibraryActions(QMainWindow* window, Session* session, LibraryPanel* panel,
                   AnimationAuthoring* authoring, QObject* parent = nullptr);

    /// Stores an entry (an edited built-in one becomes the user's own) and lists it.
    Status saveEntry(const db::Entry& entry);
    /// Loads an entry for editing: a pose into the session, an animation onto the timeline.
    Status openEntryForEditing(const db::Entry& entry);
    Status renameEntry(const QString& from, const QString& to);
    Status removeEntry(const QString& name);
    /// Imports a library or bookmarks file with a progress bar, asking about duplicate names;
    /// refused imports show their line-numbered problems and change nothing.
    void importLibraryFile(const QString& path);

    // --- the commands of the File menu ---------------------------------------------------
    /// The save-to-library dialog for what the user works on; false when cancelled or failed.
    bool saveToLibraryDialog();
    void editSelected();
    void renameSelected();
    void removeSelected();
    void chooseImport();
    void chooseExport();

    Session* session() const { return m_session; }
    /// Lists the library anew after it changed (selecting `select` when given).
    void refreshLibrary(const QString& select);

private:

    QMainWindow* m_window;
    Session* m_session;
    LibraryPanel* m_panel;
    AnimationAuthoring* m_authoring;
};

} // namespace hc
