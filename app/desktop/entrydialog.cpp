#include "entrydialog.h"

#include "librarypanel.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QRadioButton>
#include <QVBoxLayout>

namespace hc {

EntryDialog::EntryDialog(QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Save to library"));
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    m_name = new QLineEdit(this);
    m_name->setMaxLength(100);
    form->addRow(tr("&Name:"), m_name);
    m_category = new QComboBox(this);
    for (int c = 0; c < db::kCategoryCount; ++c)
        m_category->addItem(categoryTitle(db::Category(c)), c);
    m_category->setCurrentIndex(m_category->findData(int(db::Category::Custom)));
    form->addRow(tr("&Category:"), m_category);
    m_notes = new QPlainTextEdit(this);
    m_notes->setTabChangesFocus(true); // Tab moves on to the next field, as in any form
    m_notes->setPlaceholderText(tr("What a student reads about this entry"));
    m_notes->setMaximumHeight(90);
    form->addRow(tr("&Description:"), m_notes);
    m_tags = new QLineEdit(this);
    m_tags->setPlaceholderText(tr("comma-separated, e.g. lesson1, greeting"));
    form->addRow(tr("&Tags:"), m_tags);
    m_pose = new QRadioButton(this);
    m_animation = new QRadioButton(this);
    form->addRow(tr("Save:"), m_pose);
    form->addRow(QString(), m_animation);
    layout->addLayout(form);
    m_error = new QLabel(this);
    m_error->setStyleSheet(QStringLiteral("color: #c0392b;"));
    m_error->hide();
    layout->addWidget(m_error);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Save | QDialogButtonBox::Cancel, this);
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &EntryDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &EntryDialog::reject);
    setContent({}, {}, false);
}

void EntryDialog::setEntry(const db::Entry& entry) {
    m_base = entry;
    m_name->setText(QString::fromStdString(entry.name));
    m_category->setCurrentIndex(m_category->findData(int(entry.category)));
    m_notes->setPlainText(QString::fromStdString(entry.notes));
    m_tags->setText(QString::fromStdString(db::joinTags(entry.tags))
                        .replace(QLatin1Char(','), QStringLiteral(", ")));
}

void EntryDialog::setContent(const QString& poseCode, const QString& animationCode,
                             bool preferAnimation) {
    m_poseCode = poseCode;
    m_animationCode = animationCode;
    m_pose->setText(tr("the pose (%1)").arg(poseCode.isEmpty() ? tr("neutral") : poseCode));
    const int keys = int(animationCode.count(QLatin1Char(':')));
    // A timed animation's code starts with its header line "# fps=F interpolation=MODE".
    const qsizetype headerEnd = animationCode.indexOf(QLatin1Char('\n'));
    const QString timing = animationCode.startsWith(QLatin1String("# ")) && headerEnd > 0
                               ? animationCode.mid(2, headerEnd - 2)
                               : QString();
    m_animation->setText(
        timing.isEmpty()
            ? tr("the animation on the timeline (%n key(s))", nullptr, keys)
            : tr("the animation on the timeline (%n key(s), %1)", nullptr, keys).arg(timing));
    m_animation->setEnabled(!animationCode.isEmpty());
    (preferAnimation && !animationCode.isEmpty() ? m_animation : m_pose)->setChecked(true);
}

bool EntryDialog::savesAnimation() const {
    return m_animation->isChecked() && m_animation->isEnabled();
}

Result<db::Entry> EntryDialog::entry() const {
    db::Entry e = m_base;
    e.name = m_name->text().trimmed().toStdString();
    if (Status s = db::validateName(e.name); !s)
        return Error{"name: " + s.error().message};
    e.category = db::Category(m_category->currentData().toInt());
    e.notes = m_notes->toPlainText().trimmed().toStdString();
    e.tags = db::parseTags(m_tags->text().toStdString());
    e.code = (savesAnimation() ? m_animationCode : m_poseCode).toStdString();
    e.profile = "paper";
    e.builtin = false; // an edited built-in entry becomes the user's own
    return e;
}

void EntryDialog::accept() {
    auto e = entry();
    if (!e) {
        m_error->setText(QString::fromStdString(e.error().describe()));
        m_error->show();
        m_name->setFocus();
        return;
    }
    QDialog::accept();
}

} // namespace hc
