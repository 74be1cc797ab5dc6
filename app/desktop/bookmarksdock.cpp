#include "bookmarksdock.h"

#include "animationauthoring.h"
#include "session.h"

#include <QAbstractItemModel>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QInputDialog>
#include <QPushButton>
#include <QStyledItemDelegate>
#include <QVBoxLayout>

#include <algorithm>

namespace hc {

namespace {

constexpr int kNameRole = Qt::UserRole + 1;

// Shows a named bookmark as "name  code" while the item's data, edited in place, stays the code.
class NamedCodeDelegate : public QStyledItemDelegate {
public:
    using QStyledItemDelegate::QStyledItemDelegate;

protected:
    void initStyleOption(QStyleOptionViewItem* option, const QModelIndex& index) const override {
        QStyledItemDelegate::initStyleOption(option, index);
        const QString name = index.data(kNameRole).toString();
        if (!name.isEmpty())
            option->text = name + QStringLiteral("   ") + option->text;
    }
};

} // namespace


BookmarksDock::BookmarksDock(AnimationAuthoring* authoring, QWidget* parent)
    : QDockWidget(tr("Bookmarks"), parent), m_authoring(authoring) {
    setObjectName(QStringLiteral("bookmarksDock"));
    auto* box = new QWidget(this);
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(6, 4, 6, 6);

    m_list = new QListWidget(box);
    m_list->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    m_list->setDragDropMode(QAbstractItemView::InternalMove);
    m_list->setDefaultDropAction(Qt::MoveAction);
    m_list->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_list->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    m_list->setToolTip(tr("Check the codes to execute or key; drag to reorder; double-click "
                          "to edit the code, Name\u2026 to name it"));
    m_list->setItemDelegate(new NamedCodeDelegate(m_list));
    layout->addWidget(m_list, 1);

    auto* edits = new QHBoxLayout;
    auto* add = new QPushButton(tr("Add"), box);
    add->setToolTip(tr("Bookmark the pose shown"));
    auto* remove = new QPushButton(tr("Delete"), box);
    auto* name = new QPushButton(tr("Name\u2026"), box);
    name->setToolTip(tr("Name the selected bookmark (kept in the file as a comment line)"));
    edits->addWidget(add);
    edits->addWidget(name);
    edits->addWidget(remove);
    layout->addLayout(edits);
    auto* actions = new QHBoxLayout;
    m_execute = new QPushButton(tr("Execute checked"), box);
    m_execute->setToolTip(tr("Pose the hand with the checked codes added top to bottom"));
    m_key = new QPushButton(tr("Set keyframe"), box);
    m_key->setToolTip(tr("Key the checked codes at the timeline's current frame"));
    actions->addWidget(m_execute);
    actions->addWidget(m_key);
    layout->addLayout(actions);
    m_message = new QLabel(box);
    m_message->setWordWrap(true);
    m_message->hide();
    layout->addWidget(m_message);
    setWidget(box);

    connect(add, &QPushButton::clicked, this, &BookmarksDock::addCurrentPose);
    connect(remove, &QPushButton::clicked, this, &BookmarksDock::deleteSelected);
    connect(name, &QPushButton::clicked, this, &BookmarksDock::nameSelectedInteractively);
    connect(m_execute, &QPushButton::clicked, this, &BookmarksDock::executeChecked);
    connect(m_key, &QPushButton::clicked, this, &BookmarksDock::setKeyframe);
    connect(m_list, &QListWidget::itemChanged, this, &BookmarksDock::syncFromList);
    // A drag inside the list moves its rows; the model follows once the move is done.
    connect(m_list->model(), &QAbstractItemModel::rowsMoved, this, &BookmarksDock::syncFromList);
    connect(m_authoring->bookmarks(), &Bookmarks::changed, this, &BookmarksDock::rebuild);
    rebuild();
}

void BookmarksDock::rebuild() {
    if (m_syncing)
        return;
    const QSignalBlocker block(m_list);
    m_list->clear();
    const Bookmarks* bookmarks = m_authoring->bookmarks();
    const AslResolver* resolver = &m_authoring->session()->resolver();
    for (int row = 0; row < bookmarks->count(); ++row) {
        const Bookmark& b = bookmarks->at(row);
        auto* item = new QListWidgetItem(b.code, m_list);
        item->setData(kNameRole, b.name);
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable |
                       Qt::ItemIsUserCheckable | Qt::ItemIsDragEnabled);
        item->setCheckState(b.checked ? Qt::Checked : Qt::Unchecked);
        if (auto problem = bookmarks->problem(row, resolver)) {
            item->setForeground(QColor(0xc0, 0x39, 0x2b));
            item->setToolTip(QString::fromStdString(problem->describe()));
        }
    }
    const bool any = bookmarks->anyChecked();
    m_execute->setEnabled(any);
    m_key->setEnabled(any);
}

void BookmarksDock::syncFromList() {
    std::vector<Bookmark> items;
    for (int row = 0; row < m_list->count(); ++row) {
        const QListWidgetItem* item = m_list->item(row);
        items.push_back({item->text().trimmed(), item->checkState() == Qt::Checked,
                         item->data(kNameRole).toString()});
    }
    m_syncing = true;
    m_authoring->bookmarks()->setItems(std::move(items));
    m_syncing = false;
    rebuild(); // problems and enabled buttons follow the edit
}

bool BookmarksDock::nameSelected(const QString& name) {
    const int row = m_list->currentRow();
    if (row < 0 || row >= m_authoring->bookmarks()->count())
        return false;
    m_authoring->bookmarks()->setName(row, name);
    m_list->setCurrentRow(row);
    return true;
}

void BookmarksDock::nameSelectedInteractively() {
    const int row = m_list->currentRow();
    if (row < 0) {
        showStatus(tr("Select a bookmark to name"), true);
        return;
    }
    bool ok = false;
    const QString name = QInputDialog::getText(
        this, tr("Name the bookmark"),
        tr("Name for %1:").arg(m_authoring->bookmarks()->at(row).code), QLineEdit::Normal,
        m_authoring->bookmarks()->at(row).name, &ok);
    if (ok)
        nameSelected(name);
}

void BookmarksDock::addCurrentPose() {
    const QString code = QString::fromStdString(compact(m_authoring->session()->shownPose()));
    int row = m_list->currentRow();
    row = m_authoring->bookmarks()->insert(row < 0 ? -1 : row + 1, {code, false});
    m_list->setCurrentRow(row);
    if (QListWidgetItem* item = m_list->item(row); item && code.isEmpty())
        m_list->editItem(item); // a neutral pose has no code: let the user type one
}

void BookmarksDock::deleteSelected() {
    std::vector<int> rows;
    for (const QListWidgetItem* item : m_list->selectedItems())
        rows.push_back(m_list->row(item));
    std::sort(rows.rbegin(), rows.rend());
    for (int row : rows)
        m_authoring->bookmarks()->remove(row);
}

bool BookmarksDock::executeChecked() {
    const Status s = m_authoring->executeChecked();
    showStatus(s ? QString() : tr("Bookmark %1").arg(QString::fromStdString(s.error().describe())),
               !s);
    return bool(s);
}

bool BookmarksDock::setKeyframe() {
    const Status s = m_authoring->keyChecked();
    showStatus(s ? tr("Keyed at frame %1").arg(m_authoring->currentFrame())
                 : QString::fromStdString(s.error().describe()),
               !s);
    return bool(s);
}

QString BookmarksDock::message() const {
    return m_message->isHidden() ? QString() : m_message->text();
}

void BookmarksDock::showStatus(const QString& text, bool error) {
    m_message->setStyleSheet(error ? QStringLiteral("color: #c0392b; font-weight: bold;")
                                   : QString());
    m_message->setText(text);
    m_message->setVisible(!text.isEmpty());
}

} // namespace hc
