#pragma once
// The main window as the user sees it, for screenshots: the widgets, with the 3D view's frame
// drawn into its container (a widget grab leaves the OpenGL window blank).

#include "handview.h"
#include "mainwindow.h"

#include <QImage>
#include <QPainter>

namespace hc::test {

inline QImage windowShot(MainWindow& w) {
    const QImage frame = w.view()->grabFrame();
    QImage image = w.grab().toImage().convertToFormat(QImage::Format_ARGB32);
    image.setDevicePixelRatio(1);
    QPainter p(&image);
    QWidget* container = w.viewContainer();
    p.drawImage(QRect(container->mapTo(&w, QPoint(0, 0)), container->size()), frame);
    return image;
}

} // namespace hc::test
