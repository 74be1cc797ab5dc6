#include "librarypanel.h"

#include "qtext.h"

#include <QApplication>
#include <QComboBox>
#include <QFontDatabase>
#include <QFrame>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QPlainTextEdit>
#include <QStyle>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <limits>

namespace hc {

namespace {

constexpr int kEntryIndexRole = Qt::UserRole + 1;
constexpr db::Category kCategories[] = {
    db::Category::Fingerspelling, db::Category::Number,  db::Category::Handshape,
    db::Category::Manipulative,   db::Category::Gesture, db::Category::Custom,
};

// A small play mark for animated entries, and a blank of the same size so names line up.
QIcon entryIcon(bool animated, const QColor& color, const QColor& selected) {
    auto draw = [animated](const QColor& c) {
        QPixmap pixmap(28, 28);
        pixmap.setDevicePixelRatio(2);
        pixmap.fill(Qt::transparent);
        if (animated) {
            QPainter p(&pixmap);
            p.setRenderHint(QPainter::Antialiasing);
            p.setPen(Qt::NoPen);
            p.setBrush(c);
            const QPointF triangle[] = {{3.5, 2.5}, {11.5, 7}, {3.5, 11.5}};
            p.drawPolygon(triangle, 3);
        }
        return pixmap;
    };
    QIcon icon(draw(color));
    icon.addPixmap(draw(selected), QIcon::Selected); // stays visible on the highlight
    return icon;
}

} // namespace

QString categoryTitle(db::Category category) {
    switch (category) {
    case db::Category::Fingerspelling:
        return LibraryPanel::tr("Fingerspelling");
    case db::Category::Number:
        return LibraryPanel::tr("Numbers");
    case db::Category::Handshape:
        return LibraryPanel::tr("Handshapes");
    case db::Category::Manipulative:
        return LibraryPanel::tr("Manipulative");
    case db::Category::Gesture:
        return LibraryPanel::tr("Gestures");
    case db::Category::Custom:
        return LibraryPanel::tr("Custom");
    }
    return {};
}

LibraryPanel::LibraryPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(6);

    m_notice = new QLabel(this);
    m_notice->setWordWrap(true);
    m_notice->setStyleSheet(QStringLiteral("QLabel { background: #fdf2e0; color: #7a4b00; "
                                           "border: 1px solid #e8c58a; border-radius: 4px; "
                                           "padding: 6px; }"));
    m_notice->hide();
    layout->addWidget(m_notice);

    m_search = new QLineEdit(this);
    m_search->setPlaceholderText(tr("Search names, tags and notes"));
    m_search->setClearButtonEnabled(true);
    m_search->addAction(style()->standardIcon(QStyle::SP_FileDialogContentsView),
                        QLineEdit::LeadingPosition);
    layout->addWidget(m_search);

    m_category = new QComboBox(this);
    m_category->addItem(tr("All categories"));
    for (db::Category c : kCategories)
        m_category->addItem(categoryTitle(c), int(c));
    layout->addWidget(m_category);

    m_tree = new QTreeWidget(this);
    m_tree->setHeaderHidden(true);
    m_tree->setColumnCount(1);
    m_tree->setRootIsDecorated(true);
    m_tree->setUniformRowHeights(true);
    m_tree->setIconSize(QSize(14, 14));
    m_tree->setMinimumHeight(160);
    layout->addWidget(m_tree, 1);
    m_status = new QLabel(this);
    m_status->setStyleSheet(QStringLiteral("color: palette(mid);"));
    layout->addWidget(m_status);

    // The details keep one height whatever is selected, so the list above does not jump.
    auto* details = new QFrame(this);
    details->setFrameShape(QFrame::StyledPanel);
    details->setObjectName(QStringLiteral("details"));
    details->setStyleSheet(QStringLiteral("QFrame#details { background: palette(base); "
                                          "border: 1px solid palette(mid); border-radius: 4px; }"));
    auto* detailLayout = new QVBoxLayout(details);
    detailLayout->setContentsMargins(10, 8, 10, 10);
    detailLayout->setSpacing(5);
    m_title = new QLabel(details);
    QFont titleFont = m_title->font();
    titleFont.setPointSizeF(titleFont.pointSizeF() * 1.25);
    titleFont.setBold(true);
    m_title->setFont(titleFont);
    m_title->setWordWrap(true);
    detailLayout->addWidget(m_title);
    m_meta = new QLabel(details);
    m_meta->setStyleSheet(QStringLiteral("color: palette(dark);"));
    m_meta->setWordWrap(true);
    detailLayout->addWidget(m_meta);
    m_notes = new QLabel(details);
    m_notes->setWordWrap(true);
    m_notes->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    m_notes->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_notes->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Minimum);
    detailLayout->addWidget(m_notes);
    m_code = new QPlainTextEdit(details);
    m_code->setReadOnly(true);
    m_code->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    m_code->setWordWrapMode(QTextOption::WrapAnywhere);
    m_code->setFrameShape(QFrame::NoFrame);
    m_code->setStyleSheet(QStringLiteral("QPlainTextEdit { background: palette(window); "
                                         "border-radius: 3px; }"));
    // Exactly four lines; longer animations scroll.
    m_code->setFixedHeight(m_code->fontMetrics().lineSpacing() * 4 +
                           int(2 * m_code->document()->documentMargin()) +
                           2 * m_code->frameWidth() + 2);
    m_code->setToolTip(tr("The entry's code, as stored in the library"));
    detailLayout->addWidget(m_code);
    detailLayout->addStretch(1);
    details->setMinimumHeight(230);
    layout->addWidget(details);

    connect(m_search, &QLineEdit::textChanged, this, &LibraryPanel::refresh);
    connect(m_category, &QComboBox::currentIndexChanged, this, &LibraryPanel::refresh);
    connect(m_tree, &QTreeWidget::itemSelectionChanged, this, &LibraryPanel::onSelectionChanged);
    showDetails(nullptr);
}

void LibraryPanel::setLibrary(db::Library* library) {
    m_library = library;
    refresh();
}

void LibraryPanel::setNotice(const QString& text) {
    m_notice->setText(text);
    m_notice->setVisible(!text.isEmpty());
}

void LibraryPanel::setCategoryFilter(std::optional<db::Category> category) {
    m_category->setCurrentIndex(category ? m_category->findData(int(*category)) : 0);
}

void LibraryPanel::refresh() {
    const std::optional<db::Entry> previous = currentEntry();
    std::optional<db::Category> category;
    if (m_category->currentIndex() > 0)
        category = db::Category(m_category->currentData().toInt());
    const QByteArray text = m_search->text().trimmed().toUtf8();

    m_entries.clear();
    QString problem;
    if (m_library) {
        // The category filters in the query, before the search limit: matches of other
        // categories never crowd out the wanted ones.
        auto found =
            text.isEmpty()
                ? m_library->list(category)
                : m_library->search(std::string_view(text.constData(), text.size()), category);
        if (found)
            m_entries = std::move(found).value();
        else
            problem = QString::fromStdString(found.error().describe());
    }
    if (text.isEmpty()) { // searches keep their relevance order
        std::stable_sort(m_entries.begin(), m_entries.end(),
                         [](const db::Entry& a, const db::Entry& b) {
                             if (a.category != b.category)
                                 return int(a.category) < int(b.category);
                             return false; // the library's order within a category
                         });
    }

    const QSignalBlocker block(m_tree);
    m_tree->clear();
    const QColor onHighlight = palette().color(QPalette::HighlightedText);
    const QIcon motion = entryIcon(true, QColor(0x2f, 0x80, 0xd1), onHighlight);
    const QIcon still = entryIcon(false, {}, {});
    QTreeWidgetItem* reselect = nullptr;
    for (db::Category c : kCategories) {
        QTreeWidgetItem* group = nullptr;
        int count = 0;
        for (std::size_t i = 0; i < m_entries.size(); ++i) {
            const db::Entry& e = m_entries[i];
            if (e.category != c)
                continue;
            if (!group) {
                group = new QTreeWidgetItem(m_tree);
                group->setFlags(Qt::ItemIsEnabled);
                QFont bold = group->font(0);
                bold.setBold(true);
                group->setFont(0, bold);
            }
            auto* item = new QTreeWidgetItem(group, QStringList{qstr(e.name)});
            item->setData(0, kEntryIndexRole, qulonglong(i));
            item->setIcon(0, e.isAnimation() ? motion : still);
            if (e.isAnimation()) {
                item->setToolTip(0, tr("Animated: plays when selected"));
            }
            if (previous && previous->name == e.name)
                reselect = item;
            ++count;
        }
        if (group)
            group->setText(0, tr("%1  (%2)").arg(categoryTitle(c)).arg(count));
    }
    m_tree->expandAll();
    if (reselect) {
        m_tree->setCurrentItem(reselect);
        m_tree->scrollToItem(reselect);
    } else {
        showDetails(nullptr);
    }

    if (!problem.isEmpty())
        m_status->setText(problem);
    else if (!m_library)
        m_status->setText(tr("No library"));
    else if (m_entries.empty())
        m_status->setText(text.isEmpty() ? tr("No entries") : tr("Nothing found"));
    else
        m_status->setText(m_entries.size() == 1 ? tr("1 entry")
                                                : tr("%1 entries").arg(m_entries.size()));
}

bool LibraryPanel::selectEntry(const QString& name) {
    const std::string wanted = db::foldCase(name.toStdString());
    for (int g = 0; g < m_tree->topLevelItemCount(); ++g) {
        QTreeWidgetItem* group = m_tree->topLevelItem(g);
        for (int i = 0; i < group->childCount(); ++i) {
            QTreeWidgetItem* item = group->child(i);
            const auto index = item->data(0, kEntryIndexRole).toULongLong();
            if (db::foldCase(m_entries[index].name) == wanted) {
                m_tree->setCurrentItem(item);
                m_tree->scrollToItem(item);
                return true;
            }
        }
    }
    return false;
}

std::optional<db::Entry> LibraryPanel::currentEntry() const {
    const QTreeWidgetItem* item = m_tree->currentItem();
    if (!item || !item->data(0, kEntryIndexRole).isValid() || !item->isSelected())
        return std::nullopt;
    const auto index = item->data(0, kEntryIndexRole).toULongLong();
    if (index >= m_entries.size())
        return std::nullopt;
    return m_entries[index];
}

QStringList LibraryPanel::listedNames() const {
    QStringList names;
    for (int g = 0; g < m_tree->topLevelItemCount(); ++g) {
        const QTreeWidgetItem* group = m_tree->topLevelItem(g);
        for (int i = 0; i < group->childCount(); ++i)
            names << group->child(i)->text(0);
    }
    return names;
}

std::vector<db::Category> LibraryPanel::listedCategories() const {
    std::vector<db::Category> out;
    for (int g = 0; g < m_tree->topLevelItemCount(); ++g) {
        const QTreeWidgetItem* group = m_tree->topLevelItem(g);
        if (group->childCount() > 0) {
            const auto index = group->child(0)->data(0, kEntryIndexRole).toULongLong();
            out.push_back(m_entries[index].category);
        }
    }
    return out;
}

QString LibraryPanel::statusText() const {
    return m_status->text();
}

void LibraryPanel::onSelectionChanged() {
    const std::optional<db::Entry> entry = currentEntry();
    showDetails(entry ? &*entry : nullptr);
    if (entry)
        emit entrySelected(*entry);
}

void LibraryPanel::showDetails(const db::Entry* entry) {
    if (!entry) {
        m_title->setText(tr("No entry selected"));
        m_meta->setText(tr("Pick an entry above to pose the hand or play its animation."));
        m_notes->clear();
        m_notes->hide();
        m_code->clear();
        m_code->hide();
        return;
    }
    m_title->setText(qstr(entry->name));
    QStringList meta{categoryTitle(entry->category)};
    if (entry->isAnimation() &&
        std::find(entry->tags.begin(), entry->tags.end(), "animated") == entry->tags.end())
        meta << tr("animated");
    if (!entry->tags.empty())
        meta << qstr(db::joinTags(entry->tags)).replace(QLatin1Char(','), QStringLiteral(", "));
    m_meta->setText(meta.join(QStringLiteral("  \u00b7  ")));
    m_notes->setText(entry->notes.empty() ? tr("(no description)") : qstr(entry->notes));
    m_notes->show();
    m_code->setPlainText(qstr(entry->code));
    m_code->show();
}

} // namespace hc
