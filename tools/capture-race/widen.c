// LD_PRELOAD shim that widens a race in Qt 3D 6.4 (docs/rendering.md, "The capture race").
// Each frame-graph leaf below a QRenderCapture has a render-view job (Qt 3D's thread pool)
// that asks the backend node RenderCapture::wasCaptureRequested() and, when it says yes,
// takes the request with takeCaptureRequest(), which is not locked. Two leaves can both see
// the one request and both take it: the second takeFirst() on an empty QList. Sleeping
// between the check and the take makes that happen on almost every capture.
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdbool.h>
#include <unistd.h>

typedef bool (*WasRequested)(const void*);

// Qt3DRender::Render::RenderCapture::wasCaptureRequested() const
bool _ZNK10Qt3DRender6Render13RenderCapture19wasCaptureRequestedEv(const void* self) {
    static WasRequested real;
    if (!real)
        real = (WasRequested)dlsym(RTLD_NEXT,
                                   "_ZNK10Qt3DRender6Render13RenderCapture19wasCaptureRequestedEv");
    const bool requested = real(self);
    if (requested)
        usleep(3000);
    return requested;
}
