#include "qt3dlifetime.h"

#include "handview.h"

#include <Qt3DCore/QEntity>
#include <Qt3DExtras/QForwardRenderer>
#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DRender/QFrameGraphNode>
#include <Qt3DRender/QRenderSettings>

#include <QPointer>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace hc {
namespace {

// The Qt 3D windows of views that went, never deleted: the next view takes one back. Only
// touched from the GUI thread.
std::vector<QPointer<Qt3DExtras::Qt3DWindow>>& parkedWindows() {
    static std::vector<QPointer<Qt3DExtras::Qt3DWindow>> windows;
    return windows;
}

} // namespace

int parkedWindowCount() {
    const auto& parked = parkedWindows();
    return int(
        std::count_if(parked.begin(), parked.end(), [](const auto& w) { return !w.isNull(); }));
}

void endProcess(int status) {
    std::fflush(nullptr);
    std::_Exit(status);
}

namespace qt3d {

Qt3DExtras::Qt3DWindow* takeWindow() {
    auto& parked = parkedWindows();
    while (!parked.empty()) {
        QPointer<Qt3DExtras::Qt3DWindow> w = parked.back();
        parked.pop_back();
        if (w) {
            w->setFlags(Qt::Window); // a picture renderer may have made it a tool window
            return w;
        }
    }
    auto* window = new Qt3DExtras::Qt3DWindow;
    window->renderSettings()->setRenderPolicy(Qt3DRender::QRenderSettings::OnDemand);
    return window;
}

void replaceFrameGraph(Qt3DExtras::Qt3DWindow* window, Qt3DRender::QFrameGraphNode* graph) {
    Qt3DRender::QFrameGraphNode* previous = window->activeFrameGraph();
    window->setActiveFrameGraph(graph);
    // A new window's own forward renderer belongs to the window.
    if (previous != window->defaultFrameGraph())
        delete previous;
}

void parkWindow(Qt3DExtras::Qt3DWindow* window, Qt3DCore::QEntity* root) {
    window->hide();
    // QWindowContainer deletes its window with it, and lets go of one whose parent changes.
    window->setParent(nullptr);
    window->setRootEntity(nullptr);
    delete root; // the scene: meshes, materials, textures, layers, camera
    parkedWindows().emplace_back(window);
}

} // namespace qt3d
} // namespace hc
