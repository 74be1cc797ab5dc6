#include "mainwindow.h"

#include <QAction>
#include <QActionGroup>
#include <QFontDatabase>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QStatusBar>
#include <QToolBar>
#include <QVBoxLayout>
#include <QWindow>

namespace hc {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), m_view(new HandView(this)) {
    setWindowTitle(tr("Handcode"));
    auto* central = new QWidget(this);
    auto* layout = new QVBoxLayout(central);

    auto* entry = new QHBoxLayout;
    entry->addWidget(new QLabel(tr("Code:"), central));
    m_codeEdit = new QLineEdit(central);
    m_codeEdit->setPlaceholderText(
        tr("type a hand code, e.g. a4b3c3DhLm4n9o6pq5r9s6T, then Enter"));
    m_codeEdit->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    m_codeEdit->setClearButtonEnabled(true);
    entry->addWidget(m_codeEdit, 1);
    layout->addLayout(entry);
    m_errorLabel = new QLabel(central);
    m_errorLabel->setStyleSheet(QStringLiteral("color: #c0392b; font-weight: bold;"));
    m_errorLabel->hide();
    layout->addWidget(m_errorLabel);

    QWidget* container = QWidget::createWindowContainer(m_view->window(), central);
    container->setMinimumSize(320, 320);
    container->setFocusPolicy(Qt::StrongFocus);
    layout->addWidget(container, 1);

    auto* info = new QFormLayout;
    m_compactLabel = new QLabel(central);
    m_vectorLabel = new QLabel(central);
    for (QLabel* l : {m_compactLabel, m_vectorLabel}) {
        l->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
        l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    }
    info->addRow(tr("Compact:"), m_compactLabel);
    info->addRow(tr("Vector:"), m_vectorLabel);
    layout->addLayout(info);
    setCentralWidget(central);

    connect(m_codeEdit, &QLineEdit::returnPressed, this, [this] { applyCode(m_codeEdit->text()); });
    connect(m_codeEdit, &QLineEdit::textEdited, this, [this] { m_errorLabel->hide(); });
    buildMenus();
    showPose();
    statusBar()->showMessage(
        tr("Left drag: orbit   Wheel: zoom   Right/middle drag: pan   Double-click: reset view"));
    resize(960, 860);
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
        QString name =
            QString::fromLatin1(skinToneName(tone).data(), qsizetype(skinToneName(tone).size()));
        name[0] = name[0].toUpper();
        QAction* a = toneMenu->addAction(name);
        a->setCheckable(true);
        a->setChecked(tone == m_view->appearance().tone);
        tones->addAction(a);
        bar->addAction(a);
        connect(a, &QAction::triggered, this, [this, tone] { m_view->setSkinTone(tone); });
    }
}

bool MainWindow::applyCode(const QString& text) {
    ParseOptions options; // white space typed in the UI is ignored
    options.line = 0;
    const QByteArray utf8 = text.toUtf8();
    auto pose = parseCode(std::string_view(utf8.constData(), std::size_t(utf8.size())), options);
    if (!pose) {
        showError(pose.error());
        return false;
    }
    m_errorLabel->hide();
    if (m_codeEdit->text() != text)
        m_codeEdit->setText(text);
    m_view->setPose(*pose);
    showPose();
    return true;
}

void MainWindow::showError(const Error& error) {
    const QString message = QString::fromStdString(error.describe());
    m_errorLabel->setText(message);
    m_errorLabel->show();
    statusBar()->showMessage(message, 8000);
    if (error.column > 0) {
        m_codeEdit->setFocus();
        m_codeEdit->setSelection(error.column - 1, 1);
    }
}

void MainWindow::showPose() {
    const PoseVector& v = m_view->pose();
    const std::string code = compact(v);
    m_compactLabel->setText(code.empty() ? tr("(neutral)") : QString::fromStdString(code));
    m_vectorLabel->setText(QString::fromStdString(formatVector(v)));
}

} // namespace hc
