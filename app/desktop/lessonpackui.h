#pragma once
// File → Export lesson pack… and Import lesson pack… (app/session/lessonpack.h): the export
// asks which lessons (the shipped ones, the user's lessons folder, any other file), the import
// installs into the user's lessons folder and the open library, asking about entries whose
// names the library holds (DuplicatesDialog) and before replacing the user's own lessons.

#include "result.h"

#include <QDialog>
#include <QObject>
#include <QStringList>

#include <functional>

class QListWidget;
class QMainWindow;
class QMenu;

namespace hc {

class Session;

/// Which lessons go into a pack: a checkable list.
class ExportPackDialog : public QDialog {
    Q_OBJECT
public:
    explicit ExportPackDialog(QWidget* parent = nullptr);
    /// Adds a lesson file to the list (checked or not); a file already listed is not repeated.
    void addLesson(const QString& path, bool checked);
    /// Lists the shipped lessons and those of the user's lessons folder, unchecked.
    void listKnownLessons();
    void setChecked(const QString& path, bool checked);
    /// The checked lesson files, in list order.
    QStringList chosen() const;
    /// Every listed lesson file.
    QStringList listed() const;

private:
    void chooseFile();

    QListWidget* m_list;
};

class LessonPackUi : public QObject {
    Q_OBJECT
public:
    /// Works on the library of `session`; `libraryChanged` runs after entries were installed.
    LessonPackUi(QMainWindow* window, Session* session, std::function<void()> libraryChanged);
    /// Adds "Export lesson pack…" and "Import lesson pack…" to `menu`.
    void addActions(QMenu* menu);

    /// Writes a pack of `lessons` to `path`.
    Status exportPack(const QStringList& lessons, const QString& path);
    /// Installs the pack at `path`, asking what the pack and the user's files make necessary;
    /// a refused pack is shown with its reason. True when something was installed.
    bool importPack(const QString& path);

private:
    void chooseExport();
    void chooseImport();
    void refuse(const QString& what, const Error& why);

    QMainWindow* m_window;
    Session* m_session;
    std::function<void()> m_libraryChanged;
};

} // namespace hc
