#include "lessonpicker.h"

#include "qtext.h"

#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace hc {
namespace {

constexpr int kPathRole = Qt::UserRole + 1;
constexpr int kTitleRole = Qt::UserRole + 2;

} // namespace

LessonPicker::LessonPicker(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    m_tree = new QTreeWidget(this);
    m_tree->setColumnCount(3);
    m_tree->setHeaderLabels({tr("Lesson"), tr("Level"), tr("Completed")});
    m_tree->setRootIsDecorated(false);
    m_tree->setAlternatingRowColors(true);
    m_tree->setUniformRowHeights(true);
    m_tree->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_tree->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    m_tree->header()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
    m_tree->header()->setStretchLastSection(false);
    layout->addWidget(m_tree, 1);
    m_notice = new QLabel(this);
    m_notice->setWordWrap(true);
    m_notice->setStyleSheet(QStringLiteral("color: #922b21;"));
    m_notice->hide();
    layout->addWidget(m_notice);

    auto* row = new QHBoxLayout;
    m_start = new QPushButton(tr("Start lesson"), this);
    m_start->setDefault(true);
    m_review = new QPushButton(tr("Review"), this);
    m_review->setToolTip(tr("A quick drill of the items you got wrong, as they come due"));
    m_progress = new QPushButton(tr("Progress"), this);
    row->addWidget(m_start);
    row->addWidget(m_review);
    row->addStretch(1);
    row->addWidget(m_progress);
    layout->addLayout(row);

    connect(m_start, &QPushButton::clicked, this, &LessonPicker::startSelected);
    connect(m_tree, &QTreeWidget::itemActivated, this, &LessonPicker::startSelected);
    connect(m_review, &QPushButton::clicked, this, &LessonPicker::reviewRequested);
    connect(m_progress, &QPushButton::clicked, this, &LessonPicker::progressRequested);
}

void LessonPicker::setFolder(const QString& dir) {
    m_tree->clear();
    m_files.clear();
    auto files = scripting::listLessons(dir.toStdString());
    if (!files) {
        m_notice->setText(tr("No lessons: %1").arg(qstr(files.error().message)));
        m_notice->show();
        return;
    }
    m_notice->hide();
    m_files = std::move(files).value();
    for (const scripting::LessonFile& f : m_files) {
        auto* item = new QTreeWidgetItem(m_tree);
        item->setData(0, kPathRole, qstr(f.path));
        if (f.info) {
            item->setText(0, qstr(f.info->title));
            item->setToolTip(0, qstr(f.info->description));
            item->setData(0, kTitleRole, qstr(f.info->title));
            item->setText(1, QString::number(f.info->level));
            item->setTextAlignment(1, Qt::AlignCenter);
        } else {
            // Listed with the error, so the author sees FILE:LINE: message.
            item->setText(0, QFileInfo(qstr(f.path)).fileName());
            item->setToolTip(0, qstr(f.info.error().message));
            item->setText(2, tr("error"));
            item->setForeground(0, QColor(0x92, 0x2b, 0x21));
            item->setForeground(2, QColor(0x92, 0x2b, 0x21));
        }
    }
    if (m_tree->topLevelItemCount() > 0)
        m_tree->setCurrentItem(m_tree->topLevelItem(0));
}

void LessonPicker::setSummaries(const std::vector<db::LessonSummary>& summaries) {
    for (int i = 0; i < m_tree->topLevelItemCount(); ++i) {
        QTreeWidgetItem* item = m_tree->topLevelItem(i);
        const QString title = item->data(0, kTitleRole).toString();
        if (title.isEmpty())
            continue;
        item->setText(2, QString());
        item->setIcon(2, {});
        for (const db::LessonSummary& s : summaries) {
            if (qstr(s.lesson) != title)
                continue;
            item->setText(2, s.bestAsked > 0 ? tr("\u2714 %1/%2").arg(s.bestOk).arg(s.bestAsked)
                                             : tr("\u2714 done"));
            item->setForeground(2, QColor(0x1e, 0x84, 0x49));
            item->setToolTip(2, tr("Finished %n time(s); best score shown", "", s.runs));
        }
    }
}

void LessonPicker::setDueCount(int due) {
    m_review->setText(due > 0 ? tr("Review (%1 due)").arg(due) : tr("Review"));
    m_review->setEnabled(due > 0);
}

QStringList LessonPicker::lessonPaths() const {
    QStringList out;
    for (const scripting::LessonFile& f : m_files)
        out << qstr(f.path);
    return out;
}

void LessonPicker::startSelected() {
    if (QTreeWidgetItem* item = m_tree->currentItem())
        emit startRequested(item->data(0, kPathRole).toString());
}

} // namespace hc
