// handcode: the desktop application.
//   handcode [--db FILE] [--entry NAME] [--spell WORD] [--student NAME [--lesson FILE]]
//            [--verbose] [CODE]
// HANDCODE_STARTUP_TIMING=1 prints the time from start to the first frame showing the hand.

#include "authoringui.h"
#include "handview.h"
#include "librarypanel.h"
#include "mainwindow.h"
#include "qtlog.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QMessageBox>
#include <QTimer>
#include <QWindow>

#include <cstdio>
#include <cstring>

int main(int argc, char** argv) {
    QElapsedTimer clock;
    clock.start();
    // Without a display Qt would abort: say so instead (--help still works, offscreen).
    if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
        qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        bool help = false;
        for (int i = 1; i < argc; ++i)
            help = help || !std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h") ||
                   !std::strcmp(argv[i], "--version") || !std::strcmp(argv[i], "-v");
        if (!help) {
            std::fputs("handcode: no display (set DISPLAY, or run under xvfb-run -a)\n", stderr);
            return 1;
        }
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    // Qt's chatter stays off stderr unless --verbose asks for it (before Qt can say anything).
    bool verbose = false;
    for (int i = 1; i < argc; ++i)
        verbose = verbose || !std::strcmp(argv[i], "--verbose");
    hc::quietQtLog(!verbose, "handcode");
    hc::prefetchHandMesh(); // overlaps the mesh build with the start of Qt
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("handcode"));
    QApplication::setOrganizationName(QStringLiteral("Handcode"));
    QApplication::setApplicationVersion(QStringLiteral(HANDCODE_VERSION));
    // Lets a desktop match the window to its entry and icon (app/desktop/data/).
    QGuiApplication::setDesktopFileName(QStringLiteral("io.github.handcode.Handcode"));

    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Handcode: ASL handshapes on a 3D hand, posed by letter codes."));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption db(QStringLiteral("db"),
                                QStringLiteral("The library file (default: the user's library, "
                                               "created and seeded on first use)."),
                                QStringLiteral("FILE"));
    parser.addOption(db);
    const QCommandLineOption entry(QStringLiteral("entry"),
                                   QStringLiteral("Select a library entry at start."),
                                   QStringLiteral("NAME"));
    parser.addOption(entry);
    const QCommandLineOption spell(QStringLiteral("spell"),
                                   QStringLiteral("Fingerspell a word at start."),
                                   QStringLiteral("WORD"));
    parser.addOption(spell);
    const QCommandLineOption student(
        QStringLiteral("student"),
        QStringLiteral("Open student mode for this student (added when new)."),
        QStringLiteral("NAME"));
    parser.addOption(student);
    const QCommandLineOption lesson(QStringLiteral("lesson"),
                                    QStringLiteral("With --student: start this lesson file."),
                                    QStringLiteral("FILE"));
    parser.addOption(lesson);
    const QCommandLineOption verboseOption(
        QStringLiteral("verbose"), QStringLiteral("Let Qt and the renderer report on stderr."));
    parser.addOption(verboseOption);
    parser.addPositionalArgument(QStringLiteral("code"),
                                 QStringLiteral("An initial code, as typed in the code field."),
                                 QStringLiteral("[CODE]"));
    parser.process(app);
    if (parser.isSet(lesson) && !parser.isSet(student)) {
        std::fputs("handcode: --lesson needs --student NAME\n", stderr);
        return 2;
    }

    // The window is closed and deleted (the library closed, settings and autosave written)
    // before the process ends, without Qt 3D's teardown (app/view/handview.h).
    int status = 0;
    {
        hc::MainWindow window;
        std::optional<std::string> dbPath;
        if (parser.isSet(db))
            dbPath = parser.value(db).toStdString();
        const long long builtMs = clock.elapsed();
        // Shown first: showing starts Qt 3D's render thread (graphics set-up, shaders), which then
        // works while this thread opens the library. Nothing is painted before the event loop
        // runs, so the first paint still shows the library and the start-up code.
        window.show();
        const long long shownMs = clock.elapsed();
        const hc::Status opened = window.openLibrary(dbPath);
        const long long libraryMs = clock.elapsed() - shownMs;
        if (!parser.positionalArguments().isEmpty())
            window.applyCode(parser.positionalArguments().join(QLatin1Char(' ')));
        if (parser.isSet(entry) && !window.libraryPanel()->selectEntry(parser.value(entry)))
            std::fprintf(stderr, "handcode: no library entry '%s'\n",
                         qPrintable(parser.value(entry)));
        if (parser.isSet(spell))
            window.spell(parser.value(spell));
        if (parser.isSet(student)) {
            const hc::Status s = window.startStudent(parser.value(student), parser.value(lesson));
            if (!s)
                std::fprintf(stderr, "handcode: --student: %s\n", s.error().message.c_str());
        }
        // After a crash the autosaved bookmarks, keys and pose are offered back.
        QTimer::singleShot(0, &window, [&window] { window.authoringUi()->offerRestore(); });

        if (!opened) {
            // After the first paint, so the window is there behind the message.
            const QString why = QString::fromStdString(opened.error().describe());
            QTimer::singleShot(300, &window, [&window, why] {
                QMessageBox::warning(&window, QObject::tr("Library not opened"),
                                     QObject::tr("Your library could not be opened:\n\n%1\n\n"
                                                 "Handcode continues with its built-in shapes. "
                                                 "The file has not been changed.")
                                         .arg(why));
            });
        }

        if (qEnvironmentVariableIntValue("HANDCODE_STARTUP_TIMING") == 1) {
            std::fprintf(stderr, "handcode: window built after %lld ms, shown after %lld ms\n",
                         builtMs, shownMs);
            std::fprintf(stderr,
                         "handcode: library opened in %lld ms, start-up input after %lld ms\n",
                         libraryMs, static_cast<long long>(clock.elapsed()));
            window.view()->notifyFirstFrame([&clock, &window] {
                std::fprintf(stderr, "handcode: first frame after %lld ms\n",
                             static_cast<long long>(clock.elapsed()));
                // The size bench/startup/compare.sh gives its baseline window.
                const QSize size = window.view()->window()->size();
                std::fprintf(stderr, "handcode: 3D view %dx%d\n", size.width(), size.height());
            });
        }
        status = app.exec();
    }
    hc::endProcess(status);
}
