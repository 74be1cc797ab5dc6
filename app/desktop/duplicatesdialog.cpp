#include "duplicatesdialog.h"

#include "librarypanel.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace hc {

namespace {

enum Column { Name, Existing, Choice, NewName };

} // namespace

DuplicatesDialog::DuplicatesDialog(QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Names already in the library"));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(
        tr("These entries of the file have names your library already holds. Choose for each "
           "whether to skip it, replace the library's entry, or import it under a new name."),
        this));
    m_table = new QTableWidget(0, 4, this);
    m_table->setHorizontalHeaderLabels(
        {tr("Name"), tr("In the library"), tr("Action"), tr("New name")});
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->hide();
    layout->addWidget(m_table, 1);
    auto* all = new QHBoxLayout;
    all->addWidget(new QLabel(tr("All:"), this));
    const struct {
        DuplicateChoice choice;
        const char* text;
    } kAll[] = {{DuplicateChoice::Skip, "Skip all"},
                {DuplicateChoice::Replace, "Replace all"},
                {DuplicateChoice::Rename, "Rename all"}};
    for (const auto& a : kAll) {
        auto* b = new QPushButton(tr(a.text), this);
        const DuplicateChoice c = a.choice;
        connect(b, &QPushButton::clicked, this, [this, c] { setAllChoices(c); });
        all->addWidget(b);
    }
    all->addStretch(1);
    layout->addLayout(all);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Import"));
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    resize(640, 360);
}

void DuplicatesDialog::setPlan(const ImportPlan& plan) {
    m_table->setRowCount(0);
    for (const Duplicate& d : plan.duplicates()) {
        const int row = m_table->rowCount();
        m_table->insertRow(row);
        auto* name = new QTableWidgetItem(QString::fromStdString(d.name));
        name->setFlags(Qt::ItemIsEnabled);
        m_table->setItem(row, Name, name);
        auto* existing = new QTableWidgetItem(
            tr("%1%2").arg(categoryTitle(d.existing.category),
                           d.existing.builtin ? tr(" (built-in)") : QString()));
        existing->setFlags(Qt::ItemIsEnabled);
        existing->setToolTip(QString::fromStdString(d.existing.code));
        m_table->setItem(row, Existing, existing);
        auto* box = new QComboBox(m_table);
        box->addItem(tr("Skip"), int(DuplicateChoice::Skip));
        box->addItem(tr("Replace"), int(DuplicateChoice::Replace));
        box->addItem(tr("Rename"), int(DuplicateChoice::Rename));
        m_table->setCellWidget(row, Choice, box);
        m_table->setItem(row, NewName,
                         new QTableWidgetItem(QString::fromStdString(plan.suggestName(d.name))));
        connect(box, &QComboBox::currentIndexChanged, this, [this, box] {
            for (int r = 0; r < m_table->rowCount(); ++r)
                if (m_table->cellWidget(r, Choice) == box && m_table->item(r, NewName))
                    m_table->item(r, NewName)->setFlags(
                        choice(r) == DuplicateChoice::Rename
                            ? Qt::ItemIsEnabled | Qt::ItemIsEditable | Qt::ItemIsSelectable
                            : Qt::ItemFlags());
        });
        setChoice(row, DuplicateChoice::Skip);
        m_table->item(row, NewName)->setFlags(Qt::ItemFlags());
    }
    m_table->resizeColumnsToContents();
}

int DuplicatesDialog::count() const {
    return m_table->rowCount();
}

void DuplicatesDialog::setChoice(int row, DuplicateChoice c) {
    if (auto* box = qobject_cast<QComboBox*>(m_table->cellWidget(row, Choice)))
        box->setCurrentIndex(box->findData(int(c)));
}

DuplicateChoice DuplicatesDialog::choice(int row) const {
    auto* box = qobject_cast<QComboBox*>(m_table->cellWidget(row, Choice));
    return box ? DuplicateChoice(box->currentData().toInt()) : DuplicateChoice::Skip;
}

void DuplicatesDialog::setNewName(int row, const QString& name) {
    if (QTableWidgetItem* item = m_table->item(row, NewName))
        item->setText(name);
}

void DuplicatesDialog::setAllChoices(DuplicateChoice c) {
    for (int row = 0; row < count(); ++row)
        setChoice(row, c);
}

std::vector<DuplicateDecision> DuplicatesDialog::decisions() const {
    std::vector<DuplicateDecision> out;
    for (int row = 0; row < count(); ++row) {
        const QTableWidgetItem* item = m_table->item(row, NewName);
        out.push_back({choice(row), item ? item->text().trimmed().toStdString() : std::string()});
    }
    return out;
}

} // namespace hc
