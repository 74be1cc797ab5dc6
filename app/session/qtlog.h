#pragma once
// Qt's own log lines (QStandardPaths about XDG_RUNTIME_DIR, Qt 3D announcing its RHI backend,
// ...) are chatter to a user; the programs' own errors are printed directly. The desktop app
// and the CLI both keep them off stderr unless --verbose is given.

namespace hc {

/// Call before the Q(Gui)Application exists. When `quiet`, Qt's debug, info, warning and
/// critical messages are dropped (a fatal one is still printed, after `program`: and before
/// Qt aborts); otherwise Qt logs as usual.
void quietQtLog(bool quiet, const char* program);

} // namespace hc
