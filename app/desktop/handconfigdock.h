#pragma once
// The hand-configuration dock (the paper's first window): the raw keystrokes as typed, the
// compact code, an ASL shape name, and the authoring actions, each a button here, an entry of
// the Pose menu and a shortcut. The state lives in Authoring (app/session/authoring.h).

#include <QDockWidget>
#include <QList>

class QAction;
class QLabel;
class QLineEdit;

namespace hc {

class Authoring;

class HandConfigDock : public QDockWidget {
    Q_OBJECT
public:
    explicit HandConfigDock(Authoring* authoring, QWidget* parent = nullptr);

    /// The authoring actions, in menu order (nullptr marks a separator).
    QList<QAction*> poseActions() const;

    QLineEdit* rawField() const { return m_raw; }
    QLineEdit* compactField() const { return m_compact; }
    QLineEdit* aslField() const { return m_asl; }
    /// The error shown in the dock ("" when none).
    QString errorText() const;

    QAction* compactAction() const { return m_compactAction; }
    QAction* executeAction() const { return m_execute; }
    QAction* executeAslAction() const { return m_executeAsl; }
    QAction* addAction() const { return m_add; }
    QAction* resetAction() const { return m_reset; }
    QAction* clearRawAction() const { return m_clearRaw; }
    QAction* clearCompactAction() const { return m_clearCompact; }
    QAction* refineAction() const { return m_refine; }

private:
    QAction* makeAction(const QString& text, const QKeySequence& key, const QString& tip);
    void buildActions();
    void showShownCode();
    void showPose();
    void showMessage();

    Authoring* m_authoring;
    QLineEdit* m_raw;
    QLineEdit* m_compact;
    QLineEdit* m_asl;
    QLabel* m_profile;
    QLabel* m_message;
    QAction* m_compactAction = nullptr;
    QAction* m_execute = nullptr;
    QAction* m_executeAsl = nullptr;
    QAction* m_add = nullptr;
    QAction* m_reset = nullptr;
    QAction* m_clearRaw = nullptr;
    QAction* m_clearCompact = nullptr;
    QAction* m_refine = nullptr;
};

} // namespace hc
