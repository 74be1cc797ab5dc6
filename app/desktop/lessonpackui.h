#pragma once
// File → Export lesson pack… and Import lesson pack… (app/session/lessonpack.h): the export
// asks which lessons (the shipped ones, the user's lessons folder, any other file), the import
// installs into the user's lessons folder and the open library, asking about entries whose
// names the library holds (DuplicatesDialog) and before replacing the user's own lessons.

#include "result.h"

#include <QDialog>
#include <QObject>
#include <QStringList>

class QListWidget;
class QMainWindow;

namespace hc {

class LibraryActions;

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
    /// Works on the library of `library`'s session, listing it anew after an import.
    LessonPackUi(QMainWindow* window, LibraryActions* library);

    /// File → Export lesson pack…: which lessons, then where.
    void chooseExport();
    /// File → Import lesson pack…: which pack, then importPack().
    void chooseImport();

    /// Writes a pack of `lessons` to `path`.
    Status exportPack(const QStringList& lessons, const QString& path);
    /// Installs the pack at `path`, asking what the pack and the user's files make necessary;
    /// a refused pack is shown with its reason. True when something was installed.
    bool importPack(const QString& path);

private:
    void refuse(const QString& what, const Error& why);

    QMainWindow* m_window;
    LibraryActions* m_library;
};

} // namespace hc
