#include "statusreport.h"

#include <QMainWindow>
#include <QMessageBox>
#include <QStatusBar>

namespace hc {

void reportStatus(QMainWindow* window, const Status& s, const QString& done) {
    if (s) {
        if (!done.isEmpty())
            window->statusBar()->showMessage(done, 5000);
        return;
    }
    const QString why = QString::fromStdString(s.error().describe());
    window->statusBar()->showMessage(why, 10000);
    QMessageBox::warning(window, QObject::tr("Handcode"), why);
}

} // namespace hc
