#pragma once
// View -> Hand model: a third-party rigged hand (a .glb, .gltf or mapping file, docs/rigs.md)
// drawn in place of the default hand, and back to the default hand.

#include "result.h"

#include <QString>

class QMenu;
class QStatusBar;
class QWidget;

namespace hc {

class HandView;

/// Loads the rigged hand at `path` into `view`; on failure the view keeps its hand.
Status loadHandModel(HandView& view, const QString& path);

/// Adds "Hand model…" (a file dialog; a refused file is shown with its reason) and "Default
/// hand" to `menu`; what happened is shown in `status`.
void addHandModelActions(QMenu* menu, HandView* view, QStatusBar* status, QWidget* parent);

} // namespace hc
