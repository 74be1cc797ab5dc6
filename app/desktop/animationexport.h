#pragma once
// File → Export animation… and Export library entry…: the hand and its motion for other 3D
// packages (docs/interop.md). The first writes the timeline's keys, else the animation the
// view plays (a spelled word, an entry), else the pose; the second the library's selected
// entry. The format is the chosen file's extension, else the file dialog's filter. The hand
// is the one drawn: its proportions and its handedness.

#include "export_motion.h"
#include "result.h"

#include <QCoreApplication>
#include <QString>

class QMainWindow;

namespace hc {

class MainWindow;

/// Asks for a file and exports: the selected library entry when `entry`, else what
/// AnimationExport::shownClip() gives (the File menu's rows, app/desktop/appmenus.cpp).
void chooseAnimationExport(QMainWindow* window, bool entry);

class AnimationExport {
    Q_DECLARE_TR_FUNCTIONS(AnimationExport)
public:
    /// Works on `window` (not owned).
    explicit AnimationExport(MainWindow* window) : m_window(window) {}

    /// What Export animation… writes.
    interop::Clip shownClip() const;
    /// The selected library entry's clip; an error when none is selected or its code is bad.
    Result<interop::Clip> entryClip() const;
    /// Writes `clip` as `path`: the format of its extension, else of `filter` (whose
    /// extension is then added). Returns the file written.
    Result<QString> write(const interop::Clip& clip, QString path, const QString& filter) const;

    /// The file dialog, then write(); a failure is shown in a message box.
    void choose(bool entry);

private:
    MainWindow* m_window;
};

} // namespace hc
