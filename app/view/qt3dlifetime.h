#pragma once
// Internal to app/view: how a process survives Qt 3D 6.4's teardown (docs/rendering.md,
// "Teardown"). Its RHI renderer cannot be shut down safely: Renderer::shutdown() deletes its
// QRhi first and its resource managers after, whose destructors then call
// QRhiResource::deleteLater() on the freed QRhi (valgrind shows it on every teardown; it
// crashes, or corrupts the heap, when the block has been handed out again). So no Qt 3D window
// is ever deleted: a view that goes parks its window, the next view takes it back, and the
// process ends with endProcess() (handview.h), which skips the teardown.

namespace Qt3DCore {
class QEntity;
}
namespace Qt3DExtras {
class Qt3DWindow;
}
namespace Qt3DRender {
class QFrameGraphNode;
}

namespace hc::qt3d {

/// A window for a new view: one that a view that went has parked, else a new one (render
/// policy OnDemand).
Qt3DExtras::Qt3DWindow* takeWindow();
/// Makes `graph` the window's frame graph and deletes the one the view before left in it.
void replaceFrameGraph(Qt3DExtras::Qt3DWindow* window, Qt3DRender::QFrameGraphNode* graph);
/// Parks the window of a view that goes: hides it, takes it out of any embedding container,
/// deletes the view's scene `root` while the window's QRhi lives, and keeps the window for
/// the next view. The frame graph stays until the next view replaces it.
void parkWindow(Qt3DExtras::Qt3DWindow* window, Qt3DCore::QEntity* root);

} // namespace hc::qt3d
