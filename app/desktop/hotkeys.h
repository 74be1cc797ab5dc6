#pragma once
// The letter hotkeys of keyboard authoring. Installed as an event filter on the widgets where
// a letter poses the hand (the 3D view's container and its native window, the authoring
// docks) and nowhere else: a letter typed into a text field goes to the field. Key repeat
// counts, one step per event.

#include <QObject>

class QKeyEvent;

namespace hc {

class Authoring;

class HotkeyFilter : public QObject {
    Q_OBJECT
public:
    explicit HotkeyFilter(Authoring* authoring, QObject* parent = nullptr);
    /// Makes the letters act while `target` (or a child that ignores them) has the focus.
    void watch(QObject* target);

    /// Off: letters pass through untouched (student mode, except while a reproduce question
    /// waits). On by default.
    void setEnabled(bool on) { m_enabled = on; }
    bool isEnabled() const { return m_enabled; }

    /// The letter of a plain key press (no Ctrl/Alt/Meta), or 0.
    static char hotkeyLetter(const QKeyEvent& event);

signals:
    /// A letter was handled (after the pose changed).
    void hotkey(char letter);
    /// Return or Enter was pressed where the letters pose the hand (while enabled).
    void enterPressed();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    Authoring* m_authoring;
    bool m_enabled = true;
};

} // namespace hc
