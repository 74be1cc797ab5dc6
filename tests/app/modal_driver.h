#pragma once
// Drives the modal dialogs a desktop action opens, for tests under Xvfb: while it is alive, a
// timer looks for QApplication::activeModalWidget() and answers each new dialog with the next
// of the answers given, in order (progress dialogs are left alone). Dialogs beyond the answers
// are rejected and counted, so a test never hangs on an unexpected one. Also: test-only settings,
// so that no test touches the user's QSettings.

#include "gui_fixture.h"

#ifdef HANDCODE_WIDGETS
#include "authoringui.h"
#include "mainwindow.h"

#include <QScreen>
#include <QTemporaryDir>
#include <QTest>

#include <memory>
#endif

#include <QApplication>
#include <QCoreApplication>
#include <QDialog>
#include <QDir>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QLineEdit>
#include <QMessageBox>
#include <QPointer>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QThread>
#include <QTimer>

#include <functional>
#include <utility>
#include <vector>

namespace hc::test {

/// A dialog as a test saw it.
struct SeenDialog {
    QString type;  ///< class name, e.g. "QMessageBox"
    QString title; ///< window title
    QString text;  ///< a message box's text and informative text
};

class ModalDriver {
public:
    using Answer = std::function<void(QWidget*)>;

    explicit ModalDriver(std::vector<Answer> answers) : m_answers(std::move(answers)) {
        m_timer.setInterval(20);
        QObject::connect(&m_timer, &QTimer::timeout, [this] { poll(); });
        m_timer.start();
    }
    ~ModalDriver() { m_timer.stop(); }

    const std::vector<SeenDialog>& seen() const { return m_seen; }
    /// Dialogs that came after the answers ran out (each was rejected).
    int unexpected() const { return m_unexpected; }
    /// Answers not used yet.
    std::size_t pending() const { return m_answers.size() - m_next; }

    /// Presses a message box's standard button.
    static Answer press(QMessageBox::StandardButton button) {
        return [button](QWidget* w) {
            if (auto* box = qobject_cast<QMessageBox*>(w); box && box->button(button))
                box->button(button)->click();
            else
                w->close();
        };
    }
    /// Chooses `path` in a file dialog.
    static Answer chooseFile(const QString& path) {
        return [path](QWidget* w) {
            auto* d = qobject_cast<QFileDialog*>(w);
            if (!d) {
                w->close();
                return;
            }
            // Qt's own file dialog ignores selectFile() while its file name field has the
            // focus, which it gets when the window manager activates the dialog: sometimes
            // before this answer, sometimes after. So the name is typed into that field (by
            // setting its text), in the file's folder, until the dialog's selection is it.
            d->setDirectory(QFileInfo(path).absolutePath());
            const QString wanted = QFileInfo(path).absoluteFilePath();
            auto* name = d->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
            QElapsedTimer clock;
            clock.start();
            int held = 0;
            while (held < 3 && clock.elapsed() < 10000) {
                if (name)
                    name->setText(QFileInfo(path).fileName());
                else
                    d->selectFile(QFileInfo(path).fileName());
                QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
                QThread::msleep(20);
                QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
                const QStringList chosen = d->selectedFiles();
                held = chosen.size() == 1 && QFileInfo(chosen[0]).absoluteFilePath() == wanted
                           ? held + 1
                           : 0;
            }
            static_cast<QDialog*>(d)->accept(); // QFileDialog's own accept is protected
        };
    }

private:
    void poll() {
        QWidget* w = QApplication::activeModalWidget();
        // A progress dialog goes away by itself; answering it would cancel the work.
        if (!w || !w->isVisible() || qobject_cast<QProgressDialog*>(w))
            return;
        for (const QPointer<QWidget>& done : m_done)
            if (done == w)
                return;
        m_done.emplace_back(w);
        SeenDialog s{QString::fromLatin1(w->metaObject()->className()), w->windowTitle(), {}};
        if (auto* box = qobject_cast<QMessageBox*>(w))
            s.text = box->text() + QLatin1Char('\n') + box->informativeText();
        m_seen.push_back(s);
        if (m_next < m_answers.size()) {
            Answer a = m_answers[m_next++];
            a(w);
        } else {
            ++m_unexpected;
            if (auto* d = qobject_cast<QDialog*>(w))
                d->reject();
            else
                w->close();
        }
    }

    std::vector<Answer> m_answers;
    std::size_t m_next = 0;
    std::vector<QPointer<QWidget>> m_done;
    std::vector<SeenDialog> m_seen;
    int m_unexpected = 0;
    QTimer m_timer;
};

/// Points QSettings and the application-data folder (autosave) of this test process at a
/// folder of its own under the system temp folder, with a test-only organisation.
inline void useTestSettings() {
    static const bool done = [] {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("handcode-tests"));
        QCoreApplication::setApplicationName(QStringLiteral("app_tests"));
        const QString dir = QDir::tempPath() + QStringLiteral("/handcode-test-settings-") +
                            QString::number(QCoreApplication::applicationPid());
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir);
        atTearDown([dir] { QDir(dir).removeRecursively(); });
        return true;
    }();
    (void)done;
}

#ifdef HANDCODE_WIDGETS
/// Opens `window`: a main window on a new library in `dir`, shown and exposed. Without
/// `promptOnClose` it closes without asking about unsaved work. Call it with
/// ASSERT_NO_FATAL_FAILURE.
inline void openMainWindow(const QTemporaryDir& dir, std::unique_ptr<MainWindow>& window,
                           bool promptOnClose) {
    window.reset();
    window = std::make_unique<MainWindow>();
    const Status s = window->openLibrary(dir.filePath(QStringLiteral("lib.sqlite")).toStdString());
    ASSERT_TRUE(s) << s.error().describe();
    window->authoringUi()->setPromptOnClose(promptOnClose);
    window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
}

/// A test with a main window on a new library in its own folder: SetUp skips without OpenGL
/// rendering, uses the tests' settings and opens the window (openMainWindow). A fixture that
/// does more calls WindowTest::SetUp() first and returns when it skipped or failed.
class WindowTest : public ::testing::Test {
protected:
    explicit WindowTest(bool promptOnClose = false) : m_promptOnClose(promptOnClose) {}
    void SetUp() override {
        HC_REQUIRE_RENDERING();
        useTestSettings();
        ASSERT_TRUE(m_dir.isValid());
        ASSERT_NO_FATAL_FAILURE(openMainWindow(m_dir, m_window, m_promptOnClose));
    }
    /// SetUp() ran to its end: the window is open.
    bool windowOpen() const { return m_window && !IsSkipped() && !HasFatalFailure(); }
    AuthoringUi* ui() const { return m_window->authoringUi(); }
    /// A file in the test's folder.
    QString file(const char* name) const { return m_dir.filePath(QString::fromLatin1(name)); }

    QTemporaryDir m_dir;
    std::unique_ptr<MainWindow> m_window;

private:
    bool m_promptOnClose;
};

/// Saves a screenshot of `window` (with its frame and the 3D view in it) as `name` in the
/// folder HANDCODE_SCREENSHOT_DIR names, after letting the view render for a few seconds.
/// Does nothing without the variable.
inline void saveScreenshot(QWidget& window, const QString& name) {
    const QString out = qEnvironmentVariable("HANDCODE_SCREENSHOT_DIR");
    if (out.isEmpty())
        return;
    QElapsedTimer clock;
    clock.start();
    while (clock.elapsed() < 3000)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    const QPixmap shot = window.screen()->grabWindow(
        0, window.geometry().x(), window.geometry().y(), window.frameGeometry().width(),
        window.frameGeometry().height());
    ASSERT_TRUE(shot.save(QDir(out).filePath(name))) << name.toStdString();
}
#endif

} // namespace hc::test
