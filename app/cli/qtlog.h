#pragma once
// Qt's own log lines (QStandardPaths about XDG_RUNTIME_DIR, Qt 3D announcing its RHI backend,
// ...) are chatter to a command-line user; the CLI's own errors are printed directly.

namespace hc::cli {

/// Call before the QGuiApplication exists. When `quiet`, Qt's debug, info, warning and
/// critical messages are dropped (fatal ones are still printed); otherwise Qt logs as usual.
void quietQtLog(bool quiet);

} // namespace hc::cli
