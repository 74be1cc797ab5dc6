#include "handconfigdock.h"

#include "authoring.h"

#include <QAction>
#include <QFontDatabase>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QToolButton>
#include <QVBoxLayout>

namespace hc {

HandConfigDock::HandConfigDock(Authoring* authoring, QWidget* parent)
    : QDockWidget(tr("Hand configuration"), parent), m_authoring(authoring) {
    setObjectName(QStringLiteral("handConfigDock"));
    setFocusPolicy(Qt::StrongFocus); // letters act while the dock itself has the focus
    auto* box = new QWidget(this);
    box->setFocusPolicy(Qt::ClickFocus);
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(8, 4, 8, 6);
    layout->setSpacing(4);

    const QFont fixed = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    auto* fields = new QGridLayout;
    fields->setHorizontalSpacing(6);
    m_raw = new QLineEdit(box);
    m_raw->setPlaceholderText(tr("keystrokes: click the hand, type a-z (A-Z back)"));
    m_compact = new QLineEdit(box);
    m_compact->setPlaceholderText(tr("compact code (neutral), Enter executes it"));
    m_asl = new QLineEdit(box);
    m_asl->setPlaceholderText(tr("ASL shape, e.g. B or Bent B; Enter executes it"));
    for (QLineEdit* e : {m_raw, m_compact})
        e->setFont(fixed);
    fields->addWidget(new QLabel(tr("Keys:"), box), 0, 0);
    fields->addWidget(m_raw, 0, 1);
    fields->addWidget(new QLabel(tr("Code:"), box), 1, 0);
    fields->addWidget(m_compact, 1, 1);
    fields->addWidget(new QLabel(tr("ASL:"), box), 2, 0);
    fields->addWidget(m_asl, 2, 1);
    fields->setColumnStretch(1, 1);
    layout->addLayout(fields);

    buildActions();
    auto* buttons = new QGridLayout;
    buttons->setSpacing(3);
    const QAction* order[] = {m_compactAction, m_execute, m_executeAsl, m_add,
                              m_reset,         m_refine,  m_clearRaw,   m_clearCompact};
    int n = 0;
    for (const QAction* a : order) {
        auto* b = new QToolButton(box);
        b->setDefaultAction(const_cast<QAction*>(a));
        b->setToolButtonStyle(Qt::ToolButtonTextOnly);
        b->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
        b->setFocusPolicy(Qt::NoFocus); // clicking a button keeps the hotkeys where they were
        buttons->addWidget(b, n / 4, n % 4);
        ++n;
    }
    layout->addLayout(buttons);

    m_profile = new QLabel(box);
    m_message = new QLabel(box);
    m_message->setWordWrap(true);
    layout->addWidget(m_profile);
    layout->addWidget(m_message);
    box->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Maximum); // the DOF panel grows
    setWidget(box);

    connect(m_raw, &QLineEdit::textChanged, authoring, &Authoring::setRawText);
    connect(authoring, &Authoring::rawTextChanged, this, [this](const QString& text) {
        if (m_raw->text() != text)
            m_raw->setText(text);
    });
    connect(m_raw, &QLineEdit::returnPressed, m_compactAction, &QAction::trigger);
    connect(m_compact, &QLineEdit::returnPressed, m_execute, &QAction::trigger);
    connect(m_asl, &QLineEdit::returnPressed, m_executeAsl, &QAction::trigger);
    connect(authoring->session(), &Session::poseChanged, this, &HandConfigDock::showPose);
    // The code of what the hand shows, also between the keys of an animation or a spelling.
    connect(authoring->session(), &Session::anglesChanged, this, &HandConfigDock::showShownCode);
    connect(authoring, &Authoring::messageChanged, this, &HandConfigDock::showMessage);
    showPose();
    showMessage();
}

QAction* HandConfigDock::makeAction(const QString& text, const QKeySequence& key,
                                    const QString& tip) {
    auto* a = new QAction(text, this);
    a->setShortcut(key);
    a->setShortcutContext(Qt::WindowShortcut);
    a->setToolTip(QStringLiteral("%1 (%2)").arg(tip, key.toString(QKeySequence::NativeText)));
    a->setStatusTip(tip);
    return a;
}

void HandConfigDock::buildActions() {
    Authoring* au = m_authoring;
    m_compactAction = makeAction(tr("&Compact"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C),
                                 tr("Fold the keystrokes into the code: the keys field empties"));
    connect(m_compactAction, &QAction::triggered, au, &Authoring::foldKeystrokes);
    m_execute = makeAction(tr("&Execute code"), QKeySequence(Qt::CTRL | Qt::Key_Return),
                           tr("Pose the hand with the code, starting from neutral"));
    connect(m_execute, &QAction::triggered, this, [this, au] {
        if (au->executeCode(m_compact->text()))
            au->clearRaw();
    });
    m_executeAsl =
        makeAction(tr("Execute &ASL"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Return),
                   tr("Pose the hand with the named ASL shape (0B0)"));
    connect(m_executeAsl, &QAction::triggered, this, [this, au] {
        const bool ok = m_asl->text().trimmed().isEmpty() ? au->executeCode(m_compact->text())
                                                          : au->executeAsl(m_asl->text());
        if (ok)
            au->clearRaw();
    });
    m_add = makeAction(tr("A&dd code"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_A),
                       tr("Execute the code from the current pose"));
    connect(m_add, &QAction::triggered, this, [this, au] { au->addCode(m_compact->text()); });
    m_reset = makeAction(tr("&Reset to neutral"), QKeySequence(Qt::CTRL | Qt::Key_0),
                         tr("Back to the neutral pose, paper profile"));
    connect(m_reset, &QAction::triggered, au, &Authoring::reset);
    m_refine = makeAction(tr("&Fine profile"), QKeySequence(Qt::Key_F6),
                          tr("Switch between the paper's coarse steps and fine steps"));
    m_refine->setCheckable(true);
    connect(m_refine, &QAction::triggered, this, [this, au] {
        au->toggleProfile();
        m_refine->setChecked(au->isFine());
    });
    m_clearRaw = makeAction(tr("Clear &keys"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_K),
                            tr("Clear the keystrokes field"));
    connect(m_clearRaw, &QAction::triggered, au, &Authoring::clearRaw);
    m_clearCompact = makeAction(tr("Clear c&ode"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_L),
                                tr("Clear the code field"));
    connect(m_clearCompact, &QAction::triggered, m_compact, &QLineEdit::clear);
}

QList<QAction*> HandConfigDock::poseActions() const {
    return {m_compactAction, m_execute, m_executeAsl, m_add,      nullptr,
            m_reset,         m_refine,  nullptr,      m_clearRaw, m_clearCompact};
}

QString HandConfigDock::errorText() const {
    return m_authoring->error();
}

void HandConfigDock::showShownCode() {
    // A code being typed is left alone until it is executed.
    if (m_compact->hasFocus() && m_compact->isModified())
        return;
    const QString code = QString::fromStdString(compact(m_authoring->session()->shownPose()));
    if (m_compact->text() != code)
        m_compact->setText(code);
    m_compact->setModified(false);
}

void HandConfigDock::showPose() {
    showShownCode();
    const bool fine = m_authoring->isFine();
    m_refine->setChecked(fine);
    m_profile->setText(tr("Profile: <b>%1</b> (F6 switches)")
                           .arg(QString::fromStdString(m_authoring->session()->profile().name)));
}

void HandConfigDock::showMessage() {
    const QString error = m_authoring->error();
    m_message->setStyleSheet(
        error.isEmpty() ? QString() : QStringLiteral("color: #c0392b; font-weight: bold;"));
    m_message->setText(error.isEmpty() ? m_authoring->notice() : error);
}

} // namespace hc
