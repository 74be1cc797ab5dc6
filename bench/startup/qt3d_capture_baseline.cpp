// The smallest Qt 3D program that shows one mesh and captures one frame to PNG: the yardstick
// for the start-up of handcode-cli render and of the desktop app (bench/startup/compare.sh).
// Usage: qt3d_capture_baseline OUTPUT.png [WIDTHxHEIGHT]
// Prints "first frame after N ms" (from the start of main) to stderr, as the app does with
// HANDCODE_STARTUP_TIMING=1.

#include <QElapsedTimer>
#include <QGuiApplication>
#include <QImage>
#include <QTimer>
#include <Qt3DCore/QEntity>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QPhongMaterial>
#include <Qt3DExtras/QSphereMesh>
#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QCameraSelector>
#include <Qt3DRender/QClearBuffers>
#include <Qt3DRender/QRenderCapture>
#include <Qt3DRender/QRenderSurfaceSelector>
#include <Qt3DRender/QViewport>

#include <cstdio>

// True when the image is not a single colour (the mesh is drawn, not only the clear colour).
static bool showsSomething(const QImage& image) {
    if (image.isNull())
        return false;
    const QRgb first = image.pixel(0, 0);
    for (int y = 0; y < image.height(); y += 7)
        for (int x = 0; x < image.width(); x += 7)
            if (image.pixel(x, y) != first)
                return true;
    return false;
}

int main(int argc, char** argv) {
    QElapsedTimer clock;
    clock.start();
    QGuiApplication app(argc, argv);
    if (argc < 2) {
        std::fprintf(stderr, "usage: qt3d_capture_baseline OUTPUT.png [WIDTHxHEIGHT]\n");
        return 2;
    }
    const QString out = QString::fromLocal8Bit(argv[1]);
    int width = 600, height = 600;
    if (argc > 2 && std::sscanf(argv[2], "%dx%d", &width, &height) != 2) {
        std::fprintf(stderr, "bad size: %s\n", argv[2]);
        return 2;
    }

    Qt3DExtras::Qt3DWindow window;
    window.resize(width, height);
    auto* root = new Qt3DCore::QEntity;
    // One mesh of about the hand's size (some 13k vertices), lit.
    auto* mesh = new Qt3DExtras::QSphereMesh(root);
    mesh->setRings(80);
    mesh->setSlices(160);
    mesh->setRadius(1);
    auto* material = new Qt3DExtras::QPhongMaterial(root);
    material->setDiffuse(QColor(224, 172, 140));
    auto* entity = new Qt3DCore::QEntity(root);
    entity->addComponent(mesh);
    entity->addComponent(material);
    entity->addComponent(new Qt3DCore::QTransform(root));
    window.camera()->lens()->setPerspectiveProjection(35, float(width) / float(height), 0.1f, 100);
    window.camera()->setPosition(QVector3D(0, 0, 5));
    window.camera()->setViewCenter(QVector3D(0, 0, 0));
    // Frame graph with one leaf and a capture node above it (app/view/handview.cpp puts its
    // capture above the last of its leaves: two leaves below one capture node race in Qt 3D).
    auto* capture = new Qt3DRender::QRenderCapture;
    auto* surface = new Qt3DRender::QRenderSurfaceSelector(capture);
    surface->setSurface(&window);
    auto* viewport = new Qt3DRender::QViewport(surface);
    viewport->setNormalizedRect(QRectF(0, 0, 1, 1));
    auto* cameraSelector = new Qt3DRender::QCameraSelector(viewport);
    cameraSelector->setCamera(window.camera());
    auto* clear = new Qt3DRender::QClearBuffers(cameraSelector);
    clear->setBuffers(Qt3DRender::QClearBuffers::ColorDepthBuffer);
    clear->setClearColor(QColor(220, 222, 226));
    window.setActiveFrameGraph(capture);
    window.setRootEntity(root);
    window.show();

    int status = 1;
    // A capture asked for before the window has its framebuffer is never answered, so ask
    // again every few milliseconds until one frame comes back (the app's view does the same).
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, &app, [&] {
        Qt3DRender::QRenderCaptureReply* reply = capture->requestCapture();
        QObject::connect(reply, &Qt3DRender::QRenderCaptureReply::completed, &app, [&, reply] {
            reply->deleteLater();
            // The first frame that shows the mesh, as the app's notifyFirstFrame() counts it.
            if (status == 0 || !showsSomething(reply->image()))
                return;
            std::fprintf(stderr, "first frame after %lld ms\n",
                         static_cast<long long>(clock.elapsed()));
            status = reply->image().save(out) ? 0 : 1;
            app.quit();
        });
    });
    poll.start(10);
    QTimer::singleShot(20000, &app, [&] { app.quit(); }); // no frame: give up, status 1
    app.exec();
    return status;
}
