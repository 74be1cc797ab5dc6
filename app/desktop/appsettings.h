#pragma once
// The desktop app's settings (QSettings): every key it keeps, read and written here only. The
// hand's proportions keep theirs beside their dialog (app/desktop/proportionsdialog.h).

#include <QStringList>

class QMainWindow;

namespace hc {

class HandView;

namespace appsettings {

/// The bookmark files opened or saved lately, newest first.
QStringList recentBookmarks();
void setRecentBookmarks(const QStringList& files);

/// The skin tone and view preset of the last run, applied to `view` (values out of range are
/// ignored).
void restoreAppearance(HandView* view);
/// The window's geometry and the instructor's layout of the last run, fitted to this screen.
void restoreWindowLayout(QMainWindow* window);
/// Keeps the window's geometry and layout (the instructor's, also in student mode), the
/// recent files and the view's appearance for the next run.
void saveOnClose(const QMainWindow* window, const QStringList& recentFiles);

} // namespace appsettings
} // namespace hc
