#pragma once
// Where a user's own files live: one rule for the library, the lessons and anything else the
// programs keep per user.

#include "result.h"

#include <string>

namespace hc {

/// `$XDG_DATA_HOME/handcode` when XDG_DATA_HOME is an absolute path, else
/// `~/.local/share/handcode`; an error when neither XDG_DATA_HOME nor HOME is usable. Only
/// composed: nothing is created.
Result<std::string> userDataFolder();

} // namespace hc
