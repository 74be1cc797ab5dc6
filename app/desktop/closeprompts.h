#pragma once
// The two questions about work at risk: unsaved changes when the window closes, and the work
// a crashed run left in its autosave file at the next start. What counts as unsaved and what a
// leftover file holds is decided in the session (app/session/autosave.h); these only ask.

#include "autosave.h"

#include <functional>

class QWidget;

namespace hc {

/// Asks whether to save `work` before closing (Save, Discard, Cancel). Save runs
/// `saveBookmarks` and `saveAnimation` for the unsaved parts; either returning false (the user
/// cancelled its dialog) keeps the window open. True when the window may close.
bool askToSaveBeforeClose(QWidget* parent, const UnsavedWork& work,
                          const std::function<bool()>& saveBookmarks,
                          const std::function<bool()>& saveAnimation);

/// Offers back what an earlier run left in `autosave`'s file: restored on Yes, removed on No;
/// an unreadable file is said so (it is kept aside by the session).
void offerAutosaveRestore(QWidget* parent, Autosave* autosave);

} // namespace hc
