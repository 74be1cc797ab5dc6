#pragma once
// The main window: the library panel, the 3D hand, a code entry, fingerspelling and the
// animation controls. It only lays out widgets and wires them to the Session
// (app/session/session.h), which holds the state; the HandView observes the session.

#include "animationplayer.h"
#include "authoring.h"
#include "handview.h"
#include "proportionsdialog.h"
#include "session.h"

#include <QMainWindow>

#include <optional>
#include <utility>
#include <vector>
#include <string>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSlider;
class QSplitter;
class QDockWidget;
class QMenu;
class QToolButton;

namespace hc {

class AuthoringUi;
class DofPanel;
class HandConfigDock;
class HotkeyFilter;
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
    /// Student mode's panel (lessons, review, progress), beside the hand in student mode.
    StudentMode* studentMode() const { return m_student; }

    // --- student mode (app/desktop/mainwindow_student.cpp) --------------------------------
    /// The student's own layout: the hand, the lesson card, speed and replay, the lesson
    /// picker, review and progress. Nothing of the workbench is on screen or reachable by a
    /// shortcut; the letter keys pose the hand only while a reproduce question waits.
    void enterStudentMode();
    /// The instructor's layout back exactly as it was (docks, panels, the pose, undo history).
    void leaveStudentMode();
    bool inStudentMode() const { return m_studentOn; }
    /// --student NAME [--lesson FILE]: student mode for that student (added when new), the
    /// lesson started at once when given. Errors are returned (and shown in the player).
    Status startStudent(const QString& name, const QString& lessonFile = {});
    /// The window state (docks, toolbars) of the instructor's layout, also while the student
    /// mode is on: what the settings keep.
    QByteArray workbenchState() const;
    /// Keeps the window inside `available` (default: the screen's available area): at most
    /// that size, moved inside it.
    void fitToScreen(const QRect& available = {});
    /// View > Reset layout: every panel shown, docked where it starts, the window's first size.
    void resetLayout();
    AnimationPlayer* player() const { return m_session->player(); }
    /// The bookmarks and timeline docks, the File menu, settings, autosave and prompts.
    AuthoringUi* authoringUi() const { return m_authoringUi; }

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

    // --- keyboard authoring (the hand-configuration dock, hotkeys, undo) ------------------
    Authoring* authoring() const { return m_authoring; }
    HandConfigDock* configDock() const { return m_configDock; }
    DofPanel* dofPanel() const { return m_dofPanel; }
    /// The widget embedding the 3D view: letters typed while it has the focus pose the hand.
    QWidget* viewContainer() const { return m_viewContainer; }
    HotkeyFilter* hotkeys() const { return m_hotkeys; }
    /// The permanent status-bar text: code, profile, joints past their range.
    QString poseStatusText() const;
    /// Rescales the hand (view and saved settings); the pose keeps its joint values.
    void setProportions(const HandProportions& proportions, bool save = true);
    const HandProportions& proportions() const { return m_proportions; }
    /// Ctrl+C: the compact code to the clipboard. Ctrl+V: executes the clipboard's code.
    void copyCode();
    bool pasteCode();

private:
    void setupAuthoringUi();
    void buildAuthoring();
    void buildEditMenu();
    void buildAuthoringMenus();
    void showPoseStatus();
    void showAuthoringMessage();
    void writePoseFile();
    void buildViewMenu(); ///< its toggles are a table of rows (app/desktop/appmenus.h)
    void buildStudentMode();
    void buildStudentMenu();
    void setWorkbenchReachable(bool on);
    void setStudentLayout(bool student);
    void updateStudentHandInput();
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
    AuthoringUi* m_authoringUi = nullptr;
    QWidget* m_viewContainer = nullptr;
    Authoring* m_authoring = nullptr;
    HotkeyFilter* m_hotkeys = nullptr;
    HandConfigDock* m_configDock = nullptr;
    DofPanel* m_dofPanel = nullptr;
    QLabel* m_poseStatus = nullptr;
    HandProportions m_proportions;
    QString m_poseFile; ///< HANDCODE_POSE_FILE: the compact code is written there (tests)
    StudentMode* m_student = nullptr;
    QSplitter* m_split = nullptr;
    QWidget* m_panelBox = nullptr;
    QWidget* m_fieldsBox = nullptr;
    QWidget* m_transportBar = nullptr;
    QWidget* m_infoBox = nullptr;
    QWidget* m_studentPane = nullptr;
    QAction* m_studentModeAction = nullptr;
    QAction* m_leaveStudentAction = nullptr;
    QList<QAction*> m_studentActions; ///< the Student menu's (reachable in student mode)
    // What student mode hides and gives back.
    bool m_studentOn = false;
    QByteArray m_workbenchState;
    QList<int> m_workbenchSplit;
    PoseVector m_workbenchPose{};
    Profile m_workbenchProfile;
    QString m_workbenchRaw;
    struct GatedAction {
        QAction* action;
        QList<QKeySequence> shortcuts;
        bool enabled;
    };
    QList<GatedAction> m_gated;
    QList<QMenu*> m_hiddenMenus;
    QMenu* m_viewMenu = nullptr;
    QList<QAction*> m_panelActions; ///< View menu: a dock each, and Reset layout
    std::vector<std::pair<QDockWidget*, Qt::DockWidgetArea>> m_defaultDocks;
};

} // namespace hc
