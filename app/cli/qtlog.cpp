#include "qtlog.h"

#include <QByteArray>
#include <QMessageLogContext>
#include <QString>
#include <QtGlobal>

#include <cstdio>

namespace hc::cli {
namespace {

void fatalOnly(QtMsgType type, const QMessageLogContext&, const QString& message) {
    // Qt aborts after a fatal message: say why before it does.
    if (type == QtFatalMsg)
        std::fprintf(stderr, "handcode-cli: %s\n", message.toLocal8Bit().constData());
}

} // namespace

void quietQtLog(bool quiet) {
    qInstallMessageHandler(quiet ? fatalOnly : nullptr);
}

} // namespace hc::cli
