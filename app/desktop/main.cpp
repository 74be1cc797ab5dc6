// handcode: the desktop application.
// HANDCODE_STARTUP_TIMING=1 prints the time from start to the first frame showing the hand.

#include "mainwindow.h"

#include <QApplication>
#include <QElapsedTimer>

#include <cstdio>

int main(int argc, char** argv) {
    QElapsedTimer clock;
    clock.start();
    hc::prefetchHandMesh(); // overlaps the mesh build with the start of Qt
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("handcode"));
    QApplication::setOrganizationName(QStringLiteral("Handcode"));

    hc::MainWindow window;
    const QStringList args = QApplication::arguments();
    if (args.size() > 1)
        window.applyCode(args[1]); // an initial code, as typed in the code field
    window.show();

    if (qEnvironmentVariableIntValue("HANDCODE_STARTUP_TIMING") == 1) {
        std::fprintf(stderr, "handcode: window shown after %lld ms\n",
                     static_cast<long long>(clock.elapsed()));
        window.view()->notifyFirstFrame([&clock] {
            std::fprintf(stderr, "handcode: first frame after %lld ms\n",
                         static_cast<long long>(clock.elapsed()));
        });
    }
    return app.exec();
}
