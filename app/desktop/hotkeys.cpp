#include "hotkeys.h"

#include "authoring.h"

#include <QKeyEvent>

namespace hc {

HotkeyFilter::HotkeyFilter(Authoring* authoring, QObject* parent)
    : QObject(parent), m_authoring(authoring) {}

void HotkeyFilter::watch(QObject* target) {
    target->installEventFilter(this);
}

char HotkeyFilter::hotkeyLetter(const QKeyEvent& event) {
    constexpr auto kCommandModifiers = Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier;
    if (event.modifiers() & kCommandModifiers)
        return 0;
    const QString text = event.text();
    if (text.size() != 1)
        return 0;
    const char16_t c = text.at(0).unicode();
    const bool letter = (c >= u'a' && c <= u'z') || (c >= u'A' && c <= u'Z');
    return letter ? char(c) : 0;
}

bool HotkeyFilter::eventFilter(QObject* watched, QEvent* event) {
    if (!m_enabled) {
        // Off, the letters do nothing here: not a pose, and not an action's shortcut.
        if (event->type() == QEvent::KeyPress || event->type() == QEvent::ShortcutOverride)
            if (hotkeyLetter(*static_cast<QKeyEvent*>(event)))
                return event->type() == QEvent::KeyPress;
        return QObject::eventFilter(watched, event);
    }
    if (event->type() == QEvent::KeyPress) {
        const int k = static_cast<QKeyEvent*>(event)->key();
        if ((k == Qt::Key_Return || k == Qt::Key_Enter) &&
            !(static_cast<QKeyEvent*>(event)->modifiers() & Qt::ControlModifier)) {
            emit enterPressed();
            return QObject::eventFilter(watched, event);
        }
    }
    if (event->type() == QEvent::ShortcutOverride) {
        // A letter is ours here, even if some action were bound to it.
        auto* key = static_cast<QKeyEvent*>(event);
        if (hotkeyLetter(*key)) {
            key->accept();
            return true;
        }
    }
    if (event->type() != QEvent::KeyPress)
        return QObject::eventFilter(watched, event);
    auto* key = static_cast<QKeyEvent*>(event);
    const char letter = hotkeyLetter(*key);
    if (!letter)
        return QObject::eventFilter(watched, event);
    m_authoring->keystroke(letter); // at a limit it says so and the key is still consumed
    emit hotkey(letter);
    return true;
}

} // namespace hc
