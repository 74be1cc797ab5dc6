#include "qtlog.h"

#include <QByteArray>
#include <QMessageLogContext>
#include <QString>
#include <QtGlobal>

#include <cstdio>

namespace hc {
namespace {

const char* g_program = "handcode";

void fatalOnly(QtMsgType type, const QMessageLogContext&, const QString& message) {
    // Qt aborts after a fatal message: say why before it does.
    if (type == QtFatalMsg)
        std::fprintf(stderr, "%s: %s\n", g_program, message.toLocal8Bit().constData());
}

} // namespace

void quietQtLog(bool quiet, const char* program) {
    g_program = program;
    qInstallMessageHandler(quiet ? fatalOnly : nullptr);
}

} // namespace hc
