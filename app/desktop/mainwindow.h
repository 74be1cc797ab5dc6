#pragma once
// The main window: the library panel, the 3D hand, a code entry, fingerspelling and the
// animation controls. It only lays out widgets and wires them to the Session
// (app/session/session.h), which holds the state; the HandView observes the session.

#include "animationplayer.h"
#include "handview.h"
#include "session.h"

#include <QMainWindow>

#include <optional>
#include <string>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSlider;
class QToolButton;

namespace hc {

class LibraryPanel;
class StudentMode;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// What the user works on; every control of the window drives it.
    Session* session() const { return m_session; }
    HandView* view() const { return m_view; }
    LibraryPanel* libraryPanel() const { return m_panel; }
    /// Student mode (lessons, review, progress), in a dock shown by Student > Student mode.
    StudentMode* studentMode() const { return m_student; }
    AnimationPlayer* player() const { return m_session->player(); }

    /// Opens the library at `path` (nullopt: the user's default library, created and seeded
    /// on first use). On failure the file is left untouched, the built-in shapes are shown,
    /// and the error is returned for the caller to report.
    Status openLibrary(const std::optional<std::string>& path);
    /// The open library file ("" when the built-in shapes are shown instead).
    QString libraryPath() const;

    /// Parses `text` (a code, or FRAME:CODE animation keys) and poses the hand or plays the
    /// animation; on an error shows it with its column and keeps the pose.
    bool applyCode(const QString& text);
    /// The text of the code field.
    QString codeText() const;
    /// The error shown under the code field ("" when none).
    QString codeError() const;
    /// Fingerspells `word` at the letters-per-second of the spell box; errors are shown.
    bool spell(const QString& word);
    /// The error shown for the spell box ("" when none).
    QString spellError() const;

private:
    void buildMenus();
    void buildStudentMode();
    QWidget* buildTransport(QWidget* parent);
    void connectSession();
    void showPose();
    void showErrors();
    void showInputText(SessionInput input, const QString& text);
    void showLibrary();
    void showTime(double seconds);
    void updateTransport();
    void updateCaption();

    Session* m_session;
    HandView* m_view;
    LibraryPanel* m_panel;
    QLineEdit* m_codeEdit;
    QLabel* m_errorLabel;
    QLineEdit* m_spellEdit;
    QDoubleSpinBox* m_lettersPerSecond;
    QLabel* m_spellError;
    QToolButton* m_playButton;
    QSlider* m_timeline;
    QLabel* m_timeLabel;
    QComboBox* m_speed;
    QCheckBox* m_loop;
    QLabel* m_caption;
    QLabel* m_compactLabel;
    QLabel* m_vectorLabel;
    StudentMode* m_student = nullptr;
};

} // namespace hc
