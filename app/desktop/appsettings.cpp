#include "appsettings.h"

#include "handview.h"
#include "mainwindow.h"

#include <QMainWindow>
#include <QSettings>

namespace hc::appsettings {

namespace {

const QString kRecentBookmarks = QStringLiteral("files/recentBookmarks");
const QString kGeometry = QStringLiteral("window/geometry");
const QString kState = QStringLiteral("window/state");
const QString kSkinTone = QStringLiteral("view/skinTone");
const QString kPreset = QStringLiteral("view/preset");

} // namespace

QStringList recentBookmarks() {
    return QSettings().value(kRecentBookmarks).toStringList();
}

void setRecentBookmarks(const QStringList& files) {
    QSettings().setValue(kRecentBookmarks, files);
}

void restoreAppearance(HandView* view) {
    if (!view)
        return;
    QSettings settings;
    Appearance a = view->appearance();
    const int tone = settings.value(kSkinTone, int(a.tone)).toInt();
    const int preset = settings.value(kPreset, int(a.view)).toInt();
    for (SkinTone t : kSkinTones)
        if (int(t) == tone)
            a.tone = t;
    if (preset >= int(ViewPreset::Front) && preset <= int(ViewPreset::Top))
        a.view = ViewPreset(preset);
    view->setAppearance(a);
}

void restoreWindowLayout(QMainWindow* window) {
    QSettings settings;
    window->restoreGeometry(settings.value(kGeometry).toByteArray());
    window->restoreState(settings.value(kState).toByteArray());
    // A layout saved on a bigger screen is fitted to this one.
    if (auto* main = qobject_cast<MainWindow*>(window))
        main->fitToScreen();
}

void saveOnClose(const QMainWindow* window, const QStringList& recentFiles) {
    QSettings settings;
    settings.setValue(kGeometry, window->saveGeometry());
    // The instructor's layout, also when the window closes in student mode.
    const auto* main = qobject_cast<const MainWindow*>(window);
    settings.setValue(kState, main ? main->workbenchState() : window->saveState());
    settings.setValue(kRecentBookmarks, recentFiles);
    if (const auto* view = window->findChild<HandView*>()) {
        settings.setValue(kSkinTone, int(view->appearance().tone));
        settings.setValue(kPreset, int(view->appearance().view));
    }
}

} // namespace hc::appsettings
