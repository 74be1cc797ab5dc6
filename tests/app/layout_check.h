#pragma once
// Shared by the layout tests (tests/app/*_layout_test.cpp), which tests/CMakeLists.txt runs on
// Xvfb screens of laptop sizes: the screen a test is for, and the check that a window's
// controls are all on it, whole and not squeezed.

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QGuiApplication>
#include <QLineEdit>
#include <QScreen>
#include <QWidget>

#include <gtest/gtest.h>

#include <functional>

namespace hc::test {

/// Skips the test unless HANDCODE_LAYOUT_SCREEN (WxH) is set, and fails unless the display's
/// screen has that size; `screen` receives its available area.
#define HC_REQUIRE_LAYOUT_SCREEN(screen)                                                           \
    do {                                                                                           \
        const QString want = qEnvironmentVariable("HANDCODE_LAYOUT_SCREEN");                       \
        if (want.isEmpty())                                                                        \
            GTEST_SKIP() << "run by tests/CMakeLists.txt on a screen of HANDCODE_LAYOUT_SCREEN";   \
        HC_REQUIRE_RENDERING();                                                                    \
        const QScreen* primary = QGuiApplication::primaryScreen();                                 \
        ASSERT_TRUE(primary);                                                                      \
        (screen) = primary->availableGeometry();                                                   \
        ASSERT_EQ(QStringLiteral("%1x%2").arg((screen).width()).arg((screen).height()), want)      \
            << "the display is not the screen this test is for";                                   \
    } while (0)

inline QRect onScreen(const QWidget* w) {
    return QRect(w->mapToGlobal(QPoint(0, 0)), w->size());
}

/// The ancestor that cuts part of `w` off, or nullptr.
inline const QWidget* cutOffBy(const QWidget* w) {
    const QRect r = onScreen(w);
    for (const QWidget* a = w->parentWidget(); a; a = a->parentWidget())
        if (!onScreen(a).contains(r))
            return a;
    return nullptr;
}

/// Checks every visible control among `widgets` (buttons, fields, boxes, sliders, lists, and
/// what `isControl` adds): inside `screen`, cut off by no ancestor, not squeezed. Parts of a
/// control (a field's clear button, a list's scroll bars, a dock's title buttons) are left
/// out. Returns how many were checked.
inline int expectControlsOnScreen(const QList<QWidget*>& widgets, const QRect& screen,
                                  const QString& page,
                                  const std::function<bool(const QWidget*)>& isControl = {}) {
    int controls = 0;
    for (QWidget* c : widgets) {
        const QWidget* parent = c->parentWidget();
        const bool control = qobject_cast<QAbstractButton*>(c) || qobject_cast<QLineEdit*>(c) ||
                             qobject_cast<QComboBox*>(c) || qobject_cast<QAbstractSpinBox*>(c) ||
                             qobject_cast<QAbstractSlider*>(c) ||
                             qobject_cast<QAbstractItemView*>(c) || (isControl && isControl(c));
        const bool part =
            parent && (qobject_cast<const QLineEdit*>(parent) ||
                       qobject_cast<const QAbstractSpinBox*>(parent) ||
                       qobject_cast<const QAbstractSlider*>(parent) ||
                       parent->inherits("QDockWidget") ||
                       (parent->parentWidget() &&
                        qobject_cast<const QAbstractItemView*>(parent->parentWidget())));
        if (!control || part || !c->isVisible())
            continue;
        ++controls;
        const QRect r = onScreen(c);
        const auto* button = qobject_cast<QAbstractButton*>(c);
        const std::string name = (QString::fromLatin1(c->metaObject()->className()) + " '" +
                                  (button ? button->text() : c->accessibleName()) + "'")
                                     .toStdString();
        EXPECT_TRUE(screen.contains(r)) << page.toStdString() << ": " << name << " at " << r.x()
                                        << "," << r.y() << " " << r.width() << "x" << r.height()
                                        << " is not inside the screen";
        if (const QWidget* by = cutOffBy(c))
            ADD_FAILURE() << page.toStdString() << ": " << name << " is cut off by "
                          << by->metaObject()->className();
        EXPECT_GE(c->width(), std::min(24, c->minimumSizeHint().width()))
            << page.toStdString() << ": " << name << " is squeezed to " << c->width() << " px";
    }
    return controls;
}

} // namespace hc::test
