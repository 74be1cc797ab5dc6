#pragma once
// The main window as the user sees it, for screenshots: the widgets, with the 3D view's frame
// drawn into its container (a widget grab leaves the OpenGL window blank).

#include "handview.h"
#include "mainwindow.h"

#include <QImage>
#include <QPainter>

namespace hc::test {

/// Shows `w` filling a 1366x768 laptop screen, whatever size an earlier run saved.
inline void showOnALaptopScreen(MainWindow& w) {
    w.resize(1366, 768);
    w.show();
    w.fitToScreen(QRect(0, 0, 1366, 768));
}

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
