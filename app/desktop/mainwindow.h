#pragma once
// The main window: the 3D hand, a code entry and the view controls.

#include "code.h"
#include "handview.h"

#include <QMainWindow>

class QLabel;
class QLineEdit;

namespace hc {

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    HandView* view() const { return m_view; }
    /// Parses `text` and poses the hand; on an error shows it and keeps the pose.
    bool applyCode(const QString& text);

private:
    void buildMenus();
    void showPose();
    void showError(const Error& error);

    HandView* m_view;
    QLineEdit* m_codeEdit;
    QLabel* m_errorLabel;
    QLabel* m_compactLabel;
    QLabel* m_vectorLabel;
};

} // namespace hc
