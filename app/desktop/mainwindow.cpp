#include "mainwindow.h"

#include "appmenus.h"
#include "authoringui.h"
#include "lessonsession.h"
#include "librarypanel.h"
#include "qtext.h"
#include "speedbox.h"
#include "studentmode.h"

#include <QAction>
#include <QActionGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFontDatabase>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QSlider>
#include <QSplitter>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>
#include <QWindow>

#include <algorithm>
#include <cmath>

namespace hc {

namespace {

constexpr int kTimelineSteps = 1000;

QLabel* makeErrorLabel(QWidget* parent) {
    auto* label = new QLabel(parent);
    label->setStyleSheet(QStringLiteral("color: #c0392b; font-weight: bold;"));
    label->setWordWrap(true);
    label->hide();
    return label;
}

} // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), m_session(new Session(this)), m_view(new HandView(this)) {
    setWindowTitle(tr("Handcode"));
    auto* split = new QSplitter(Qt::Horizontal, this);
    split->setChildrenCollapsible(false);
    m_split = split;

    m_panel = new LibraryPanel(split);
    m_panel->setMinimumWidth(250);
    auto* panelBox = new QWidget(split);
    auto* panelLayout = new QVBoxLayout(panelBox);
    panelLayout->setContentsMargins(10, 10, 4, 6);
    panelLayout->addWidget(m_panel);
    split->addWidget(panelBox);
    m_panelBox = panelBox;

    auto* central = new QWidget(split);
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(6, 10, 10, 6);
    layout->setSpacing(6);

    // Code and spell fields share one grid so their labels and fields line up.
    m_fieldsBox = new QWidget(central);
    auto* fields = new QGridLayout(m_fieldsBox);
    fields->setContentsMargins(0, 0, 0, 0);
    fields->setHorizontalSpacing(8);
    fields->setVerticalSpacing(4);
    fields->addWidget(new QLabel(tr("Code:"), central), 0, 0);
    m_codeEdit = new QLineEdit(central);
    m_codeEdit->setPlaceholderText(
        tr("type a hand code, e.g. a4b3c3DhLm4n9o6pq5r9s6T or 0B0, then Enter"));
    m_codeEdit->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    m_codeEdit->setClearButtonEnabled(true);
    fields->addWidget(m_codeEdit, 0, 1, 1, 2);
    m_errorLabel = makeErrorLabel(central);
    fields->addWidget(m_errorLabel, 1, 1, 1, 2);

    fields->addWidget(new QLabel(tr("Spell:"), central), 2, 0);
    m_spellEdit = new QLineEdit(central);
    m_spellEdit->setPlaceholderText(tr("type a word, then Enter: the hand fingerspells it"));
    m_spellEdit->setClearButtonEnabled(true);
    fields->addWidget(m_spellEdit, 2, 1);
    m_lettersPerSecond = new QDoubleSpinBox(central);
    m_lettersPerSecond->setRange(kMinLettersPerSecond, kMaxLettersPerSecond);
    m_lettersPerSecond->setSingleStep(0.25);
    m_lettersPerSecond->setDecimals(2);
    m_lettersPerSecond->setValue(kDefaultLettersPerSecond);
    m_lettersPerSecond->setSuffix(tr(" letters/s"));
    m_lettersPerSecond->setToolTip(tr("Fingerspelling speed"));
    fields->addWidget(m_lettersPerSecond, 2, 2);
    m_spellError = makeErrorLabel(central);
    fields->addWidget(m_spellError, 3, 1, 1, 2);
    fields->setColumnStretch(1, 1);
    layout->addWidget(m_fieldsBox);

    m_viewContainer = QWidget::createWindowContainer(m_view->window(), central);
    m_viewContainer->setMinimumSize(360, 320);
    m_viewContainer->setFocusPolicy(Qt::StrongFocus);
    layout->addWidget(m_viewContainer, 1);
    m_transportBar = buildTransport(central);
    layout->addWidget(m_transportBar);

    m_infoBox = new QWidget(central);
    auto* info = new QFormLayout(m_infoBox);
    info->setContentsMargins(0, 2, 0, 0);
    m_compactLabel = new QLabel(central);
    m_vectorLabel = new QLabel(central);
    for (QLabel* l : {m_compactLabel, m_vectorLabel}) {
        l->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
        l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    }
    info->addRow(tr("Compact:"), m_compactLabel);
    info->addRow(tr("Vector:"), m_vectorLabel);
    layout->addWidget(m_infoBox);

    split->addWidget(central);
    split->setStretchFactor(0, 0);
    split->setStretchFactor(1, 1);
    split->setSizes({310, 870});
    setCentralWidget(split);

    connect(m_codeEdit, &QLineEdit::returnPressed, this, [this] { applyCode(m_codeEdit->text()); });
    connect(m_codeEdit, &QLineEdit::textEdited, this,
            [this] { m_session->clearError(SessionInput::Code); });
    connect(m_spellEdit, &QLineEdit::returnPressed, this, [this] { spell(m_spellEdit->text()); });
    connect(m_spellEdit, &QLineEdit::textEdited, this,
            [this] { m_session->clearError(SessionInput::Spell); });
    connect(m_lettersPerSecond, &QDoubleSpinBox::editingFinished, this, [this] {
        // Re-time the word being shown (a lesson's word, which has no caption, is not the
        // Spell field's to re-time).
        if (m_session->spelling() && !m_session->spelledWord().isEmpty())
            spell(m_session->spelledWord());
    });
    connect(m_panel, &LibraryPanel::entrySelected, this,
            [this](const db::Entry& entry) { m_session->showEntry(entry); });
    connectSession();
    buildAuthoring();   // the hand-configuration dock, before saved dock layouts are restored
    setupAuthoringUi(); // before the View menu: File comes first, and settings set the view
    buildEditMenu();
    buildViewMenu();
    buildStudentMode();
    buildAuthoringMenus(); // Pose, then Help last
    showPose();
    updateTransport();
    statusBar()->showMessage(
        tr("Left drag: orbit   Wheel: zoom   Right/middle drag: pan   Double-click: reset view"));
    resize(1270, 940);
    fitToScreen();
}

void MainWindow::resetLayout() {
    if (m_studentOn)
        return;
    for (const auto& [dock, area] : m_defaultDocks) {
        dock->setFloating(false);
        removeDockWidget(dock);
    }
    for (const auto& [dock, area] : m_defaultDocks) {
        addDockWidget(area, dock);
        dock->show();
    }
    for (QToolBar* bar : findChildren<QToolBar*>())
        bar->show();
    m_split->setSizes({310, std::max(400, m_split->width() - 310)});
    resize(1270, 940);
    fitToScreen();
    statusBar()->showMessage(tr("The panels are back where they start"), 4000);
}

MainWindow::~MainWindow() {
    // The child widgets outlive this object's members and may still signal while Qt tears
    // them down: nothing may reach the half-destroyed window or the closed library.
    disconnect(m_panel, nullptr, this, nullptr);
    delete m_authoringUi; // its docks and autosave observe the session
    m_authoringUi = nullptr;
    disconnect(m_session, nullptr, this, nullptr);
    disconnect(m_session, nullptr, m_view, nullptr);
    m_session->player()->clear();
    m_panel->setLibrary(nullptr);
    delete m_student; // its lesson reads the library and drives the session
    // Before Qt deletes the container: the view takes its Qt 3D window back out of it and
    // parks it, since a Qt 3D window must never be deleted (app/view/handview.h).
    delete m_view;
    m_view = nullptr;
}

// Bookmarks, timeline, the File menu, settings and autosave (app/desktop/authoringui.h).
void MainWindow::setupAuthoringUi() {
    m_authoringUi = new AuthoringUi(this, m_session, m_panel);
}

// The view and the widgets observe the session; nothing else sets what they show.
void MainWindow::connectSession() {
    connect(m_session, &Session::anglesChanged, m_view, &HandView::setJointAngles);
    connect(m_session, &Session::playingChanged, m_view, &HandView::setMoving);
    connect(m_session, &Session::anglesChanged, this, &MainWindow::showPose);
    connect(m_session, &Session::timeChanged, this, &MainWindow::showTime);
    connect(m_session, &Session::animationChanged, this, &MainWindow::updateTransport);
    connect(m_session, &Session::playingChanged, this, &MainWindow::updateTransport);
    connect(m_session, &Session::captionChanged, this, &MainWindow::updateCaption);
    connect(m_session, &Session::errorChanged, this, &MainWindow::showErrors);
    connect(m_session, &Session::inputTextChanged, this, &MainWindow::showInputText);
    connect(m_session, &Session::libraryAboutToChange, this,
            [this] { m_panel->setLibrary(nullptr); });
    connect(m_session, &Session::libraryChanged, this, &MainWindow::showLibrary);
}

QWidget* MainWindow::buildTransport(QWidget* parent) {
    auto* bar = new QWidget(parent);
    auto* row = new QHBoxLayout(bar);
    row->setContentsMargins(0, 0, 0, 0);
    row->setSpacing(8);

    m_playButton = new QToolButton(bar);
    m_playButton->setAutoRaise(true);
    m_playButton->setIconSize(QSize(22, 22));
    m_playButton->setShortcut(QKeySequence(Qt::Key_Space));
    row->addWidget(m_playButton);

    m_timeline = new QSlider(Qt::Horizontal, bar);
    m_timeline->setRange(0, kTimelineSteps);
    m_timeline->setToolTip(tr("Drag to scrub through the animation"));
    m_timeline->setMinimumWidth(160); // never squeezed by a long caption
    row->addWidget(m_timeline, 1);

    m_timeLabel = new QLabel(bar);
    m_timeLabel->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    m_timeLabel->setMinimumWidth(
        m_timeLabel->fontMetrics().horizontalAdvance(QStringLiteral("00.00 / 00.00 s")) + 4);
    row->addWidget(m_timeLabel);

    row->addSpacing(6);
    row->addWidget(new QLabel(tr("Speed:"), bar));
    m_speed = makeSpeedBox(bar, tr("Playback speed of animations"));
    row->addWidget(m_speed);

    m_loop = new QCheckBox(tr("Loop"), bar);
    m_loop->setChecked(m_session->player()->isLooping());
    row->addWidget(m_loop);

    m_caption = new QLabel(bar);
    m_caption->setMinimumWidth(60);
    m_caption->setTextFormat(Qt::RichText);
    QFont big = m_caption->font();
    big.setPointSizeF(big.pointSizeF() * 1.3);
    m_caption->setFont(big);
    row->addWidget(m_caption);

    connect(m_playButton, &QToolButton::clicked, m_session, &Session::togglePlaying);
    connect(m_timeline, &QSlider::sliderMoved, this, [this](int value) {
        m_session->pause();
        m_session->seek(m_session->duration() * value / kTimelineSteps);
    });
    connect(m_speed, &QComboBox::currentIndexChanged, this,
            [this] { m_session->setSpeed(m_speed->currentData().toDouble()); });
    connect(m_loop, &QCheckBox::toggled, m_session, &Session::setLooping);
    return bar;
}

void MainWindow::buildViewMenu() {
    QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
    QToolBar* bar = addToolBar(tr("View"));
    bar->setObjectName(QStringLiteral("viewToolBar")); // saved and restored with the layout
    bar->setMovable(false);

    auto* presets = new QActionGroup(this);
    const struct {
        ViewPreset view;
        const char* text;
        const char* key;
        const char* tip;
    } kPresets[] = {
        {ViewPreset::Front, "&Front", "Ctrl+1", "The signer as the viewer sees them (palm side)"},
        {ViewPreset::Back, "&Back", "Ctrl+2", "The signer's own view"},
        {ViewPreset::Side, "&Side", "Ctrl+3", "From the thumb side"},
        {ViewPreset::Top, "&Top", "Ctrl+4", "From above"},
    };
    for (const auto& p : kPresets) {
        QAction* a = viewMenu->addAction(tr(p.text));
        a->setCheckable(true);
        a->setChecked(p.view == m_view->appearance().view);
        a->setShortcut(QKeySequence(QString::fromLatin1(p.key)));
        a->setToolTip(tr(p.tip));
        presets->addAction(a);
        bar->addAction(a);
        const ViewPreset v = p.view;
        connect(a, &QAction::triggered, this, [this, v] { m_view->setViewPreset(v); });
    }
    viewMenu->addSeparator();
    bar->addSeparator();

    // The View menu's toggles, also on the toolbar: a new one is one row.
    addMenuItems(viewMenu, this,
                 {
                     {.text = tr("&Mirror (left hand)"),
                      .shortcut = "Ctrl+M", // letters are pose hotkeys
                      .toggle = [this](bool on) {
                          m_view->setHandedness(on ? Handedness::Left : Handedness::Right);
                      }},
                     {.text = tr("&Joints and letters"),
                      .shortcut = "Ctrl+J",
                      .toggle = [this](bool on) { m_view->setJointsOverlay(on); },
                      .tip = tr("Show the skeleton and the letter of each degree of freedom")},
                 },
                 bar);
    bar->addSeparator();

    m_viewMenu = viewMenu;
    QMenu* toneMenu = viewMenu->addMenu(tr("Skin &tone"));
    auto* tones = new QActionGroup(this);
    for (SkinTone tone : kSkinTones) {
        QString name = qstr(skinToneName(tone));
        name[0] = name[0].toUpper();
        QAction* a = toneMenu->addAction(name);
        a->setCheckable(true);
        a->setChecked(tone == m_view->appearance().tone);
        tones->addAction(a);
        bar->addAction(a);
        connect(a, &QAction::triggered, this, [this, tone] { m_view->setSkinTone(tone); });
    }

    // Every panel, checked while shown (a closed one comes back from here), and the default
    // arrangement back.
    viewMenu->addSeparator();
    for (QDockWidget* dock : findChildren<QDockWidget*>()) {
        QAction* a = dock->toggleViewAction();
        a->setToolTip(tr("Show or hide the %1 panel").arg(dock->windowTitle()));
        viewMenu->addAction(a);
        m_panelActions << a;
        m_defaultDocks.push_back({dock, dockWidgetArea(dock)});
    }
    m_panelActions << viewMenu->addAction(tr("&Reset layout"), this, &MainWindow::resetLayout);
}

Status MainWindow::openLibrary(const std::optional<std::string>& path) {
    return m_session->openLibrary(path);
}

void MainWindow::showLibrary() {
    m_panel->setLibrary(m_session->library());
    if (const auto& error = m_session->libraryError()) {
        const QString why = QString::fromStdString(error->describe());
        m_panel->setNotice(tr("<b>Your library could not be opened.</b> The built-in shapes are "
                              "shown instead; the file was not changed.<br>%1")
                               .arg(why.toHtmlEscaped()));
        statusBar()->showMessage(tr("Library not opened: %1").arg(why));
    } else {
        m_panel->setNotice({});
        if (m_session->library())
            statusBar()->showMessage(
                tr("Library: %1  (%2)").arg(m_session->libraryPath(), m_panel->statusText()));
    }
    updateTransport();
}

QString MainWindow::libraryPath() const {
    return m_session->libraryPath();
}

bool MainWindow::applyCode(const QString& text) {
    return m_session->applyText(text);
}

QString MainWindow::codeText() const {
    return m_codeEdit->text();
}

QString MainWindow::codeError() const {
    return m_errorLabel->isHidden() ? QString() : m_errorLabel->text();
}

bool MainWindow::spell(const QString& word) {
    // A long paste is cut where the field's limit is, and the user told where.
    QString text = word;
    QString notice;
    if (text.size() > kMaxTypedSpellCharacters) {
        text = word.left(kMaxTypedSpellCharacters);
        notice = tr("Cut to its first %1 characters (of %2): the hand spells up to "
                    "\u201c\u2026%3\u201d.")
                     .arg(kMaxTypedSpellCharacters)
                     .arg(word.size())
                     .arg(text.right(12));
    }
    const bool ok = m_session->spell(text, m_lettersPerSecond->value());
    if (ok && !notice.isEmpty()) {
        m_spellError->setStyleSheet(QStringLiteral("color: #7d6608;"));
        m_spellError->setText(notice);
        m_spellError->show();
        statusBar()->showMessage(notice, 8000);
    }
    return ok;
}

QString MainWindow::spellError() const {
    return m_spellError->isHidden() ? QString() : m_spellError->text();
}

void MainWindow::showInputText(SessionInput input, const QString& text) {
    QLineEdit* field = input == SessionInput::Code ? m_codeEdit : m_spellEdit;
    if (field->text() != text) {
        field->setText(text);
        field->setCursorPosition(0); // a long entry code shows its start
    }
}

// The one place errors are shown: under the input they belong to, in the status bar, and
// by selecting the offending character.
void MainWindow::showErrors() {
    const struct {
        SessionInput input;
        QLineEdit* field;
        QLabel* label;
    } inputs[] = {{SessionInput::Code, m_codeEdit, m_errorLabel},
                  {SessionInput::Spell, m_spellEdit, m_spellError}};
    for (const auto& in : inputs) {
        const QString message = m_session->errorMessage(in.input);
        in.label->setStyleSheet(QStringLiteral("color: #c0392b; font-weight: bold;"));
        in.label->setText(message);
        in.label->setVisible(!message.isEmpty());
        if (message.isEmpty())
            continue;
        statusBar()->showMessage(message, 8000);
        const int at = m_session->errorIndex();
        if (at >= 0 && in.field->text() == m_session->inputText(in.input)) {
            in.field->setFocus();
            in.field->setSelection(at, 1);
        }
    }
}

void MainWindow::showTime(double seconds) {
    const double duration = m_session->duration();
    if (!m_timeline->isSliderDown()) {
        const QSignalBlocker block(m_timeline);
        m_timeline->setValue(duration > 0 ? int(std::lround(seconds / duration * kTimelineSteps))
                                          : 0);
    }
    m_timeLabel->setText(
        QStringLiteral("%1 / %2 s").arg(seconds, 5, 'f', 2).arg(duration, 5, 'f', 2));
}

void MainWindow::updateTransport() {
    const bool any = m_session->hasAnimation();
    const bool playing = m_session->isPlaying();
    m_playButton->setEnabled(any);
    m_playButton->setIcon(
        style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    m_playButton->setToolTip(playing ? tr("Pause (Space)") : tr("Play (Space)"));
    m_timeline->setEnabled(any);
    m_timeLabel->setEnabled(any);
    if (!any) {
        const QSignalBlocker block(m_timeline);
        m_timeline->setValue(0);
        m_timeLabel->setText(QStringLiteral(" 0.00 /  0.00 s"));
    }
}

// The word being spelled, with the letter the hand is showing in bold; a long word shows the
// letters around that one, elided at both ends, so the label never squeezes the transport.
void MainWindow::updateCaption() {
    constexpr qsizetype kShown = 16;
    const Caption caption = m_session->caption();
    const qsizetype n = caption.word.size();
    qsizetype from = 0, to = n;
    if (n > kShown) {
        from = std::clamp<qsizetype>(caption.current - kShown / 2, 0, n - kShown);
        to = from + kShown;
    }
    QString html = from > 0 ? QStringLiteral("<span style='color:#888'>\u2026</span>") : QString();
    for (qsizetype i = from; i < to; ++i) {
        const QString c = QString(caption.word.at(i).toUpper()).toHtmlEscaped();
        html += i == caption.current ? QStringLiteral("<b><u>%1</u></b>").arg(c)
                                     : QStringLiteral("<span style='color:#888'>%1</span>").arg(c);
    }
    if (to < n)
        html += QStringLiteral("<span style='color:#888'>\u2026</span>");
    m_caption->setText(html);
    m_caption->setToolTip(caption.word);
}

void MainWindow::showPose() {
    const PoseVector v = m_session->shownPose();
    const std::string code = compact(v);
    // One current code: the field shows what the hand shows, except while the user types in
    // it (or has left an error in it to fix).
    const bool editing = (m_codeEdit->hasFocus() && m_codeEdit->isModified()) ||
                         !m_session->errorMessage(SessionInput::Code).isEmpty();
    if (!editing && m_codeEdit->text() != QString::fromStdString(code)) {
        m_codeEdit->setText(QString::fromStdString(code));
        m_codeEdit->setCursorPosition(0);
    }
    m_compactLabel->setText(code.empty() ? tr("(neutral)") : QString::fromStdString(code));
    m_vectorLabel->setText(QString::fromStdString(formatVector(v)));
}

} // namespace hc
