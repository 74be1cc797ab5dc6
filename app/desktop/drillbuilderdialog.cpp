#include "drillbuilderdialog.h"

#include "librarypanel.h"
#include "qtext.h"

#include "library.h"

#include "fingerspelling.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFontDatabase>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QVBoxLayout>

namespace hc {
namespace {

constexpr int kAnimationRole = Qt::UserRole + 1;
constexpr int kCategoryRole = Qt::UserRole + 2;

} // namespace

DrillBuilderDialog::DrillBuilderDialog(db::Library* library, QWidget* parent)
    : QDialog(parent), m_library(library) {
    setWindowTitle(tr("New drill"));
    auto* layout = new QHBoxLayout(this);
    auto* left = new QVBoxLayout;
    layout->addLayout(left, 0);

    auto* what = new QGroupBox(tr("What to drill"), this);
    auto* whatLayout = new QVBoxLayout(what);
    m_items = new QLineEdit(what);
    m_items->setPlaceholderText(tr("letters, numbers or words: A S T, or CAT, ICE CREAM"));
    whatLayout->addWidget(new QLabel(tr("Type them (spelled on the hand):"), what));
    whatLayout->addWidget(m_items);
    auto* categoryRow = new QHBoxLayout;
    categoryRow->addWidget(new QLabel(tr("or tick library entries:"), what));
    m_category = new QComboBox(what);
    for (int c = 0; c < db::kCategoryCount; ++c)
        m_category->addItem(categoryTitle(db::Category(c)), c);
    categoryRow->addWidget(m_category, 1);
    whatLayout->addLayout(categoryRow);
    m_entries = new QListWidget(what);
    m_entries->setMinimumHeight(150);
    whatLayout->addWidget(m_entries, 1);
    left->addWidget(what, 1);

    auto* how = new QGroupBox(tr("How"), this);
    auto* form = new QFormLayout(how);
    m_title = new QLineEdit(how);
    m_title->setPlaceholderText(tr("Drill: the items"));
    form->addRow(tr("Title:"), m_title);
    m_lettersPerSecond = new QLineEdit(QStringLiteral("1.5, 2.5"), how);
    m_lettersPerSecond->setToolTip(tr("Letters per second of the spelled items, %1 to %2; every round "
                            "runs once at each speed")
                             .arg(kLessonMinLettersPerSecond)
                             .arg(kLessonMaxLettersPerSecond));
    form->addRow(tr("Speeds (letters/s):"), m_lettersPerSecond);
    m_rounds = new QSpinBox(how);
    m_rounds->setRange(1, kMaxDrillRounds);
    m_rounds->setValue(1);
    form->addRow(tr("Rounds:"), m_rounds);
    m_level = new QSpinBox(how);
    m_level->setRange(0, 99);
    m_level->setValue(1);
    form->addRow(tr("Level:"), m_level);
    m_type = new QRadioButton(tr("Type the answer"), how);
    m_choose = new QRadioButton(tr("Multiple choice among look-alikes"), how);
    m_reproduce = new QRadioButton(tr("Reproduce the shape with the keyboard"), how);
    m_type->setChecked(true);
    auto* questions = new QVBoxLayout;
    for (QRadioButton* b : {m_type, m_choose, m_reproduce})
        questions->addWidget(b);
    form->addRow(tr("Question:"), questions);
    m_slowReplay = new QCheckBox(tr("Replay slowly after a miss"), how);
    m_slowReplay->setChecked(true);
    m_slowReplay->setToolTip(
        tr("A missed spelled item is replayed at half speed by the player itself; this adds a "
           "slow, named replay of library shapes and of shapes to reproduce"));
    form->addRow(QString(), m_slowReplay);
    left->addWidget(how);

    auto* right = new QVBoxLayout;
    layout->addLayout(right, 1);
    right->addWidget(new QLabel(tr("The lesson it writes:"), this));
    m_preview = new QPlainTextEdit(this);
    m_preview->setReadOnly(true);
    m_preview->setLineWrapMode(QPlainTextEdit::NoWrap);
    m_preview->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    m_preview->setMinimumWidth(440);
    right->addWidget(m_preview, 1);
    m_error = new QLabel(this);
    m_error->setWordWrap(true);
    m_error->setStyleSheet(QStringLiteral("color: #c0392b; font-weight: bold;"));
    right->addWidget(m_error);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    m_ok = buttons->button(QDialogButtonBox::Ok);
    m_ok->setText(tr("Open in the lesson editor"));
    right->addWidget(buttons);

    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_category, &QComboBox::currentIndexChanged, this, &DrillBuilderDialog::listCategory);
    connect(m_entries, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
        m_checked.removeAll(item->text());
        if (item->checkState() == Qt::Checked)
            m_checked << item->text();
        update();
    });
    for (QLineEdit* e : {m_items, m_title, m_lettersPerSecond})
        connect(e, &QLineEdit::textChanged, this, &DrillBuilderDialog::update);
    for (QSpinBox* s : {m_rounds, m_level})
        connect(s, &QSpinBox::valueChanged, this, &DrillBuilderDialog::update);
    for (QAbstractButton* b :
         std::initializer_list<QAbstractButton*>{m_type, m_choose, m_reproduce, m_slowReplay})
        connect(b, &QAbstractButton::toggled, this, &DrillBuilderDialog::update);
    listCategory();
    update();
    resize(1040, 640);
}

QRadioButton* DrillBuilderDialog::questionButton(DrillQuestion q) const {
    return q == DrillQuestion::Type ? m_type : q == DrillQuestion::Choose ? m_choose : m_reproduce;
}

void DrillBuilderDialog::listCategory() {
    const QSignalBlocker block(m_entries);
    m_entries->clear();
    if (!m_library)
        return;
    const auto category = db::Category(m_category->currentData().toInt());
    auto entries = m_library->list(category);
    if (!entries)
        return;
    for (const db::Entry& e : *entries) {
        auto* item = new QListWidgetItem(qstr(e.name), m_entries);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(m_checked.contains(item->text()) ? Qt::Checked : Qt::Unchecked);
        item->setData(kAnimationRole, e.isAnimation());
        item->setData(kCategoryRole, int(e.category));
        if (e.isAnimation())
            item->setToolTip(tr("an animation: played"));
    }
}

DrillSpec DrillBuilderDialog::spec() const {
    DrillSpec spec;
    spec.title = m_title->text().trimmed().toStdString();
    spec.level = m_level->value();
    spec.items = parseDrillItems(m_items->text().toStdString());
    for (const QString& name : m_checked) {
        std::optional<db::Entry> e;
        if (m_library)
            if (auto found = m_library->find(name.toStdString()); found && *found)
                e = **found;
        // A fingerspelled letter is spelled (its speed applies, J and Z move); any other
        // entry is shown, or played when it is an animation.
        DrillDisplay display = DrillDisplay::Show;
        if (e && e->isAnimation())
            display = DrillDisplay::Play;
        if (e && e->category == db::Category::Fingerspelling && isSpellable(e->name) &&
            e->name.size() == 1)
            display = DrillDisplay::Spell;
        spec.items.push_back({name.toStdString(), display});
    }
    spec.lettersPerSecond.clear();
    for (const QString& s : m_lettersPerSecond->text().split(QRegularExpression(QStringLiteral("[,;\\s]+")),
                                                   Qt::SkipEmptyParts)) {
        bool ok = false;
        const double v = s.toDouble(&ok);
        spec.lettersPerSecond.push_back(ok ? v : -1);
    }
    spec.rounds = m_rounds->value();
    spec.question = m_choose->isChecked()      ? DrillQuestion::Choose
                    : m_reproduce->isChecked() ? DrillQuestion::Reproduce
                                               : DrillQuestion::Type;
    spec.slowReplay = m_slowReplay->isChecked();
    return spec;
}

Result<std::string> DrillBuilderDialog::lesson() const {
    return drillLesson(spec());
}

QString DrillBuilderDialog::errorText() const {
    return m_error->text();
}

void DrillBuilderDialog::update() {
    m_lettersPerSecond->setEnabled(!m_reproduce->isChecked());
    const auto lua = lesson();
    if (lua) {
        m_preview->setPlainText(qstr(*lua));
        m_error->clear();
    } else {
        m_error->setText(qstr(lua.error().message));
    }
    m_ok->setEnabled(lua.ok());
}

} // namespace hc
