#pragma once
// How the desktop's file and library commands tell their outcome: done in the status bar, an
// error in the status bar and a warning box.

#include "result.h"

#include <QString>

class QMainWindow;

namespace hc {

/// Shows `done` (when not empty) for a success, or the error of `s` with a warning box.
void reportStatus(QMainWindow* window, const Status& s, const QString& done);

} // namespace hc
