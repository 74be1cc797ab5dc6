#include "mainwindow.h"

#include "animation_text.h"
#include "librarypanel.h"

#include <QAction>
#include <QActionGroup>
#include <QCheckBox>
#include <QComboBox>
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

#include <cmath>

namespace hc {

namespace {

constexpr int kTimelineSteps = 1000;
constexpr double kSpeeds[] = {0.25, 0.5, 0.75, 1.0, 1.5, 2.0};

QString qstr(std::string_view s) {
    return QString::fromUtf8(s.data(), qsizetype(s.size()));
}

const Profile& profileOf(const db::Entry& entry) {
    const Profile* p = builtinProfile(entry.profile);
    return p ? *p : paperProfile();
}

QLabel* makeErrorLabel(QWidget* parent) {
    auto* label = new QLabel(parent);
    label->setStyleSheet(QStringLiteral("color: #c0392b; font-weight: bold;"));
    label->setWordWrap(true);
    label->hide();
    return label;
}

} // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), m_view(new HandView(this)), m_player(new AnimationPlayer(this)),
      m_resolver(builtinAslResolver()), m_letters(builtinLetterProvider()) {
    setWindowTitle(tr("Handcode"));
    auto* split = new QSplitter(Qt::Horizontal, this);
    split->setChildrenCollapsible(false);

    m_panel = new LibraryPanel(split);
    m_panel->setMinimumWidth(250);
    auto* panelBox = new QWidget(split);
    auto* panelLayout = new QVBoxLayout(panelBox);
    panelLayout->setContentsMargins(10, 10, 4, 6);
    panelLayout->addWidget(m_panel);
    split->addWidget(panelBox);

    auto* central = new QWidget(split);
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(6, 10, 10, 6);
    layout->setSpacing(6);

    // Code and spell fields share one grid so their labels and fields line up.
    auto* fields = new QGridLayout;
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
    m_spellEdit->setMaxLength(200);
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
    layout->addLayout(fields);

    QWidget* container = QWidget::createWindowContainer(m_view->window(), central);
    container->setMinimumSize(360, 320);
    container->setFocusPolicy(Qt::StrongFocus);
    layout->addWidget(container, 1);
    layout->addWidget(buildTransport(central));

    auto* info = new QFormLayout;
    info->setContentsMargins(0, 2, 0, 0);
    m_compactLabel = new QLabel(central);
    m_vectorLabel = new QLabel(central);
    for (QLabel* l : {m_compactLabel, m_vectorLabel}) {
        l->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
        l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    }
    info->addRow(tr("Compact:"), m_compactLabel);
    info->addRow(tr("Vector:"), m_vectorLabel);
    layout->addLayout(info);

    split->addWidget(central);
    split->setStretchFactor(0, 0);
    split->setStretchFactor(1, 1);
    split->setSizes({310, 870});
    setCentralWidget(split);

    connect(m_codeEdit, &QLineEdit::returnPressed, this, [this] { applyCode(m_codeEdit->text()); });
    connect(m_codeEdit, &QLineEdit::textEdited, this, [this] { m_errorLabel->hide(); });
    connect(m_spellEdit, &QLineEdit::returnPressed, this, [this] { spell(m_spellEdit->text()); });
    connect(m_spellEdit, &QLineEdit::textEdited, this, [this] { m_spellError->hide(); });
    connect(m_lettersPerSecond, &QDoubleSpinBox::editingFinished, this, [this] {
        if (m_spelling) // re-time the word being shown
            spell(m_spelledWord);
    });
    connect(m_panel, &LibraryPanel::entrySelected, this, &MainWindow::showEntry);
    connect(m_player, &AnimationPlayer::frame, this, &MainWindow::onFrame);
    connect(m_player, &AnimationPlayer::playingChanged, this, &MainWindow::updateTransport);
    buildMenus();
    showPose();
    updateTransport();
    statusBar()->showMessage(
        tr("Left drag: orbit   Wheel: zoom   Right/middle drag: pan   Double-click: reset view"));
    resize(1180, 860);
}

MainWindow::~MainWindow() {
    // The child widgets outlive this object's members and may still signal while Qt tears
    // them down: nothing may reach the half-destroyed window or the closed library.
    disconnect(m_panel, nullptr, this, nullptr);
    disconnect(m_player, nullptr, this, nullptr);
    m_player->clear();
    m_panel->setLibrary(nullptr);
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
    row->addWidget(m_timeline, 1);

    m_timeLabel = new QLabel(bar);
    m_timeLabel->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    m_timeLabel->setMinimumWidth(
        m_timeLabel->fontMetrics().horizontalAdvance(QStringLiteral("00.00 / 00.00 s")) + 4);
    row->addWidget(m_timeLabel);

    row->addSpacing(6);
    row->addWidget(new QLabel(tr("Speed:"), bar));
    m_speed = new QComboBox(bar);
    for (double s : kSpeeds)
        m_speed->addItem(QStringLiteral("%1\u00d7").arg(s), s);
    m_speed->setCurrentIndex(3);
    m_speed->setToolTip(tr("Playback speed of animations"));
    row->addWidget(m_speed);

    m_loop = new QCheckBox(tr("Loop"), bar);
    m_loop->setChecked(m_player->isLooping());
    row->addWidget(m_loop);

    m_caption = new QLabel(bar);
    m_caption->setMinimumWidth(60);
    m_caption->setTextFormat(Qt::RichText);
    QFont big = m_caption->font();
    big.setPointSizeF(big.pointSizeF() * 1.3);
    m_caption->setFont(big);
    row->addWidget(m_caption);

    connect(m_playButton, &QToolButton::clicked, m_player, &AnimationPlayer::togglePlaying);
    connect(m_timeline, &QSlider::sliderMoved, this, [this](int value) {
        m_player->pause();
        m_player->seek(m_player->duration() * value / kTimelineSteps);
    });
    connect(m_speed, &QComboBox::currentIndexChanged, this,
            [this] { m_player->setSpeed(m_speed->currentData().toDouble()); });
    connect(m_loop, &QCheckBox::toggled, m_player, &AnimationPlayer::setLooping);
    return bar;
}

void MainWindow::buildMenus() {
    QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
    QToolBar* bar = addToolBar(tr("View"));
    bar->setMovable(false);

    auto* presets = new QActionGroup(this);
    const struct {
        ViewPreset view;
        const char* text;
        const char* key;
        const char* tip;
    } kPresets[] = {
        {ViewPreset::Front, "&Front", "1", "The signer as the viewer sees them (palm side)"},
        {ViewPreset::Back, "&Back", "2", "The signer's own view"},
        {ViewPreset::Side, "&Side", "3", "From the thumb side"},
        {ViewPreset::Top, "&Top", "4", "From above"},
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

    QAction* mirror = viewMenu->addAction(tr("&Mirror (left hand)"));
    mirror->setCheckable(true);
    mirror->setShortcut(QKeySequence(QStringLiteral("M")));
    connect(mirror, &QAction::toggled, this,
            [this](bool on) { m_view->setHandedness(on ? Handedness::Left : Handedness::Right); });
    bar->addAction(mirror);

    QAction* joints = viewMenu->addAction(tr("&Joints and letters"));
    joints->setCheckable(true);
    joints->setShortcut(QKeySequence(QStringLiteral("J")));
    joints->setToolTip(tr("Show the skeleton and the letter of each degree of freedom"));
    connect(joints, &QAction::toggled, m_view, &HandView::setJointsOverlay);
    bar->addAction(joints);
    bar->addSeparator();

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
}

Status MainWindow::openLibrary(const std::optional<std::string>& path) {
    auto opened = db::openLibrary(path);
    if (opened) {
        m_libraryIsFallback = false;
        useLibrary(std::move(opened).value());
        m_panel->setNotice({});
        return Ok{};
    }
    const Error error = opened.error();
    // The shipped content, in memory: the user's file is never touched.
    auto builtin = db::Library::open(":memory:");
    m_libraryIsFallback = true;
    useLibrary(builtin ? std::move(builtin).value() : nullptr);
    const QString why = QString::fromStdString(error.describe());
    m_panel->setNotice(tr("<b>Your library could not be opened.</b> The built-in shapes are "
                          "shown instead; the file was not changed.<br>%1")
                           .arg(why.toHtmlEscaped()));
    statusBar()->showMessage(tr("Library not opened: %1").arg(why));
    return error;
}

void MainWindow::useLibrary(std::unique_ptr<db::Library> library) {
    // The old resolver points into the old library: drop it before the library goes.
    m_player->clear();
    m_spelling.reset();
    m_panel->setLibrary(nullptr);
    m_resolver = builtinAslResolver();
    m_letters = builtinLetterProvider();
    m_library = std::move(library);
    if (m_library) {
        m_resolver = m_library->resolver();
        m_letters = letterProviderFrom(m_resolver);
    }
    m_panel->setLibrary(m_library.get());
    if (m_library && !m_libraryIsFallback) {
        statusBar()->showMessage(
            tr("Library: %1  (%2)").arg(qstr(m_library->path()), m_panel->statusText()));
    }
    updateTransport();
}

QString MainWindow::libraryPath() const {
    return m_library && !m_libraryIsFallback ? qstr(m_library->path()) : QString();
}

bool MainWindow::applyCode(const QString& text) {
    const QByteArray utf8 = text.toUtf8();
    const std::string_view code(utf8.constData(), std::size_t(utf8.size()));
    if (db::Entry::isAnimationText(code)) {
        auto animation = parseAnimation(code, &m_resolver);
        if (!animation) {
            Error e = animation.error();
            if (!text.contains(QLatin1Char('\n')))
                e.line = 0; // one line in the field: the column says it all
            if (m_codeEdit->text() != text)
                m_codeEdit->setText(text);
            showError(m_errorLabel, m_codeEdit, e);
            return false;
        }
        m_errorLabel->hide();
        if (m_codeEdit->text() != text)
            m_codeEdit->setText(text);
        m_spelling.reset();
        playAnimation(std::move(animation).value(), paperProfile());
        return true;
    }
    ParseOptions options; // white space typed in the UI is ignored
    options.line = 0;
    options.resolver = &m_resolver;
    auto pose = parseCode(code, options);
    if (!pose) {
        if (m_codeEdit->text() != text)
            m_codeEdit->setText(text);
        showError(m_errorLabel, m_codeEdit, pose.error());
        return false;
    }
    m_errorLabel->hide();
    if (m_codeEdit->text() != text)
        m_codeEdit->setText(text);
    m_spelling.reset();
    m_player->clear();
    updateTransport();
    m_view->setPose(*pose);
    showPose();
    return true;
}

QString MainWindow::codeText() const {
    return m_codeEdit->text();
}

QString MainWindow::codeError() const {
    return m_errorLabel->isHidden() ? QString() : m_errorLabel->text();
}

bool MainWindow::spell(const QString& word) {
    const QByteArray utf8 = word.toUtf8();
    SpellOptions options;
    options.lettersPerSecond = m_lettersPerSecond->value();
    auto spelling = fingerspell(std::string_view(utf8.constData(), std::size_t(utf8.size())),
                                m_letters, options);
    if (!spelling) {
        if (m_spellEdit->text() != word)
            m_spellEdit->setText(word);
        showError(m_spellError, m_spellEdit, spelling.error());
        return false;
    }
    m_spellError->hide();
    if (m_spellEdit->text() != word)
        m_spellEdit->setText(word);
    Animation animation = spelling->animation;
    m_spelling = std::move(spelling).value();
    m_spelledWord = word;
    playAnimation(std::move(animation), paperProfile());
    m_codeEdit->clear();
    return true;
}

QString MainWindow::spellError() const {
    return m_spellError->isHidden() ? QString() : m_spellError->text();
}

void MainWindow::showEntry(const db::Entry& entry) {
    const QString code = qstr(entry.code);
    m_codeEdit->setText(code);
    m_codeEdit->setCursorPosition(0);
    m_spelling.reset();
    if (entry.isAnimation()) {
        auto animation = parseAnimation(entry.code, &m_resolver);
        if (!animation) {
            showError(m_errorLabel, m_codeEdit, animation.error());
            return;
        }
        m_errorLabel->hide();
        playAnimation(std::move(animation).value(), profileOf(entry));
        return;
    }
    ParseOptions options;
    options.resolver = &m_resolver;
    auto pose = parseCode(entry.code, options);
    if (!pose) {
        showError(m_errorLabel, m_codeEdit, pose.error());
        return;
    }
    m_errorLabel->hide();
    m_player->clear();
    updateTransport();
    m_view->setJointAngles(toAngles(*pose, profileOf(entry)));
    showPose();
}

void MainWindow::playAnimation(Animation animation, const Profile& profile) {
    m_player->setAnimation(std::move(animation), profile);
    m_player->play();
    updateTransport();
}

void MainWindow::onFrame(const JointAngles& angles, double seconds) {
    m_view->setJointAngles(angles);
    showPose();
    const double duration = m_player->duration();
    if (!m_timeline->isSliderDown()) {
        const QSignalBlocker block(m_timeline);
        m_timeline->setValue(duration > 0 ? int(std::lround(seconds / duration * kTimelineSteps))
                                          : 0);
    }
    m_timeLabel->setText(
        QStringLiteral("%1 / %2 s").arg(seconds, 5, 'f', 2).arg(duration, 5, 'f', 2));
    updateCaption(seconds);
}

void MainWindow::updateTransport() {
    const bool any = m_player->hasAnimation();
    const bool playing = m_player->isPlaying();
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
        m_caption->clear();
    }
}

// The word being spelled, with the letter the hand is showing in bold.
void MainWindow::updateCaption(double seconds) {
    if (!m_spelling) {
        m_caption->clear();
        return;
    }
    const double frame = seconds * m_spelling->animation.fps();
    int current = -1;
    for (std::size_t i = 0; i < m_spelling->letters.size(); ++i)
        if (m_spelling->letters[i].firstFrame <= frame + 1e-6)
            current = int(i);
    const QString word = m_spelledWord;
    QString html;
    int column = 1;
    for (const QChar ch : word) {
        const bool on = current >= 0 && m_spelling->letters[std::size_t(current)].column == column;
        const QString c = QString(ch.toUpper()).toHtmlEscaped();
        html += on ? QStringLiteral("<b><u>%1</u></b>").arg(c)
                   : QStringLiteral("<span style='color:#888'>%1</span>").arg(c);
        ++column;
    }
    m_caption->setText(html);
}

void MainWindow::showError(QLabel* label, QLineEdit* field, const Error& error) {
    const QString message = QString::fromStdString(error.describe());
    label->setText(message);
    label->show();
    statusBar()->showMessage(message, 8000);
    if (error.column > 0 && error.column <= field->text().size()) {
        field->setFocus();
        field->setSelection(error.column - 1, 1);
    }
}

void MainWindow::showPose() {
    const PoseVector& v = m_view->pose();
    const std::string code = compact(v);
    m_compactLabel->setText(code.empty() ? tr("(neutral)") : QString::fromStdString(code));
    m_vectorLabel->setText(QString::fromStdString(formatVector(v)));
}

} // namespace hc
