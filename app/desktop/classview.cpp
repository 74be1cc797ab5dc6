#include "classview.h"

#include "appmenus.h"
#include "progressview.h"
#include "qtext.h"
#include "results_csv.h"
#include "session.h"
#include "studentmode.h"
#include "studentprogress.h"

#include <QAction>
#include <QDateTime>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

namespace hc {
namespace {

const char* const kActionName = "classResults";
const char* const kViewName = "classView";

// The sort key of a cell (Qt::UserRole), so that "4/5" sorts by its share and dates by time.
constexpr int kSortRole = Qt::UserRole;
// Which student (index into ClassResults::students) a grid row shows.
constexpr int kStudentRole = Qt::UserRole + 1;

class SortItem : public QTableWidgetItem {
public:
    SortItem(const QString& text, const QVariant& key) : QTableWidgetItem(text) {
        setData(kSortRole, key);
        setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
    }
    bool operator<(const QTableWidgetItem& other) const override {
        return QVariant::compare(data(kSortRole), other.data(kSortRole)) < 0;
    }
};

// "1 run", "3 runs": `many` holds %1 for the number.
QString counted(int n, const QString& one, const QString& many) {
    return n == 1 ? one : many.arg(n);
}

// An accuracy's colour made pale enough to read black text on.
QColor paleAccuracyColor(double accuracy) {
    const QColor c = accuracyColor(accuracy);
    const auto pale = [](int v) { return v + (255 - v) * 7 / 10; };
    return QColor(pale(c.red()), pale(c.green()), pale(c.blue()));
}

QString shortDate(std::int64_t t) {
    return t ? QLocale().toString(QDateTime::fromSecsSinceEpoch(t).date(), QStringLiteral("d MMM"))
             : QString();
}

QString longDate(std::int64_t t) {
    return t ? QLocale().toString(QDateTime::fromSecsSinceEpoch(t),
                                  QStringLiteral("d MMM yyyy HH:mm"))
             : QObject::tr("never");
}

QString percentText(const ClassCell& c) {
    return c.answers ? QStringLiteral("%1%").arg(qRound(100 * c.accuracy())) : QString();
}

// A lesson's cell: the best finished run and when the lesson was last taken.
SortItem* lessonItem(const ClassCell& c) {
    if (!c.taken())
        return new SortItem(QString(), -1.0);
    const double best = c.bestAsked > 0 ? double(c.bestOk) / c.bestAsked : c.accuracy();
    const QString score =
        c.runs ? QStringLiteral("%1/%2").arg(c.bestOk).arg(c.bestAsked) : percentText(c);
    auto* item = new SortItem(score + QLatin1Char('\n') + shortDate(c.last), best);
    item->setTextAlignment(Qt::AlignCenter);
    item->setBackground(paleAccuracyColor(best));
    QString tip = c.runs ? QObject::tr("Best %1/%2 of %3")
                               .arg(c.bestOk)
                               .arg(c.bestAsked)
                               .arg(counted(c.runs, QObject::tr("1 run"), QObject::tr("%1 runs")))
                         : QObject::tr("Not finished");
    tip += QObject::tr("; last taken %1; %2 answers, %3 right; %4 items due")
               .arg(longDate(c.last))
               .arg(c.answers)
               .arg(percentText(c))
               .arg(c.due);
    item->setToolTip(tip);
    return item;
}

} // namespace

ClassView::ClassView(std::function<db::ProgressStore*()> store, QWidget* parent)
    : QDialog(parent), m_store(std::move(store)) {
    setObjectName(QLatin1String(kViewName));
    setWindowTitle(tr("Class results"));
    auto* layout = new QVBoxLayout(this);
    auto* top = new QHBoxLayout;
    m_summary = new QLabel(this);
    top->addWidget(m_summary, 1);
    auto* import = new QPushButton(tr("&Import results CSV\u2026"), this);
    import->setObjectName(QStringLiteral("importButton"));
    import->setToolTip(tr("Add the results a student exported on another machine "
                          "(Student > Export student results as CSV)"));
    auto* exportButton = new QPushButton(tr("&Export class table as CSV\u2026"), this);
    exportButton->setObjectName(QStringLiteral("exportButton"));
    top->addWidget(import);
    top->addWidget(exportButton);
    layout->addLayout(top);
    m_status = new QLabel(this);
    m_status->setWordWrap(true);
    m_status->setStyleSheet(QStringLiteral("color: #7d6608;"));
    m_status->hide();
    layout->addWidget(m_status);

    auto* split = new QSplitter(Qt::Vertical, this);
    m_grid = new QTableWidget(split);
    m_grid->setSelectionMode(QAbstractItemView::SingleSelection);
    m_grid->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_grid->verticalHeader()->hide();
    m_grid->setWordWrap(true);
    m_grid->horizontalHeader()->setDefaultAlignment(Qt::AlignCenter |
                                                    Qt::Alignment(Qt::TextWordWrap));
    auto* below = new QWidget(split);
    auto* belowLayout = new QVBoxLayout(below);
    belowLayout->setContentsMargins(0, 4, 0, 0);
    m_detail = new QLabel(below);
    m_detail->setWordWrap(true);
    m_detail->setTextFormat(Qt::RichText);
    belowLayout->addWidget(m_detail);
    m_items = new QTableWidget(below);
    m_items->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_items->setSelectionMode(QAbstractItemView::NoSelection);
    m_items->verticalHeader()->hide();
    m_items->setColumnCount(7);
    m_items->setHorizontalHeaderLabels({tr("Item"), tr("Answers"), tr("Right"), tr("Accuracy"),
                                        tr("Last answered"), tr("Box"), tr("Review")});
    m_items->horizontalHeader()->setStretchLastSection(true);
    m_items->verticalHeader()->setDefaultSectionSize(m_items->fontMetrics().lineSpacing() + 8);
    belowLayout->addWidget(m_items, 1);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    layout->addWidget(split, 1);
    auto* close = new QPushButton(tr("Close"), this);
    layout->addWidget(close, 0, Qt::AlignRight);

    connect(import, &QPushButton::clicked, this, &ClassView::importInteractively);
    connect(exportButton, &QPushButton::clicked, this, &ClassView::exportInteractively);
    connect(close, &QPushButton::clicked, this, &QDialog::close);
    connect(m_grid, &QTableWidget::currentCellChanged, this, &ClassView::showSelection);

    QSize size(1240, 700);
    if (const QScreen* s = parent ? parent->screen() : QGuiApplication::primaryScreen())
        size = size.boundedTo(s->availableGeometry().size() - QSize(20, 40));
    resize(size);
}

void ClassView::reload() {
    if (!m_lessonsRead) {
        m_lessons = classLessonTitles();
        m_lessonsRead = true;
    }
    m_results = {};
    if (db::ProgressStore* store = m_store ? m_store() : nullptr) {
        auto results = loadClassResults(*store, m_lessons, StudentProgress::now());
        if (results)
            m_results = std::move(results).value();
        else
            m_status->setText(qstr(results.error().describe())), m_status->show();
        m_summary->setToolTip(store->inMemory() ? tr("The built-in shapes are open: results "
                                                     "imported here are kept until you quit.")
                                                : QString());
        if (store->inMemory() && m_status->isHidden())
            m_status->setText(m_summary->toolTip()), m_status->show();
    }
    fillGrid();
}

void ClassView::fillGrid() {
    const QSignalBlocker block(m_grid);
    m_grid->setSortingEnabled(false);
    m_grid->clear();
    const auto& lessons = m_results.lessons;
    QStringList headers = {tr("Student"), tr("Machine"), tr("Accuracy"), tr("Due"),
                           tr("Last\ntaken")};
    for (const std::string& title : lessons)
        headers << qstr(title);
    m_grid->setColumnCount(kFixedColumns + int(lessons.size()));
    m_grid->setHorizontalHeaderLabels(headers);
    for (int l = 0; l < int(lessons.size()); ++l)
        m_grid->horizontalHeaderItem(kFixedColumns + l)->setToolTip(qstr(lessons[l]));
    m_grid->setRowCount(int(m_results.students.size()));
    int imported = 0, due = 0;
    for (int row = 0; row < int(m_results.students.size()); ++row) {
        const ClassStudent& s = m_results.students[row];
        imported += s.imported;
        due += s.total.due;
        auto* name = new SortItem(qstr(s.name), qstr(s.name).toLower());
        auto* machine =
            new SortItem(s.imported ? tr("imported") : tr("this machine"), int(s.imported));
        if (s.imported) {
            machine->setToolTip(tr("From another machine: %1").arg(qstr(s.sources)));
            machine->setForeground(QColor(0x1f, 0x6f, 0xb2));
            name->setToolTip(machine->toolTip());
        }
        auto* accuracy = new SortItem(
            s.total.answers ? tr("%1 of %2").arg(percentText(s.total)).arg(s.total.answers)
                            : QString(),
            s.total.answers ? s.total.accuracy() : -1.0);
        auto* dueItem = new SortItem(QString::number(s.total.due), s.total.due);
        auto* last = new SortItem(shortDate(s.total.last), qlonglong(s.total.last));
        QTableWidgetItem* cells[kFixedColumns] = {name, machine, accuracy, dueItem, last};
        for (int c = 0; c < kFixedColumns; ++c) {
            cells[c]->setData(kStudentRole, row);
            if (c > 1)
                cells[c]->setTextAlignment(Qt::AlignCenter);
            m_grid->setItem(row, c, cells[c]);
        }
        for (int l = 0; l < int(lessons.size()); ++l) {
            SortItem* item = lessonItem(s.lessons[l]);
            item->setData(kStudentRole, row);
            m_grid->setItem(row, kFixedColumns + l, item);
        }
    }
    m_grid->setSortingEnabled(true);
    // Ten lessons and the student's columns fit a 1366 pixel wide screen; titles wrap in
    // the header, up to four lines.
    m_grid->resizeColumnsToContents();
    const int lessonWidth = m_grid->fontMetrics().horizontalAdvance(QStringLiteral("0")) * 12;
    for (int c = kFixedColumns; c < m_grid->columnCount(); ++c)
        m_grid->setColumnWidth(c, lessonWidth);
    m_grid->resizeRowsToContents();
    m_grid->horizontalHeader()->setFixedHeight(m_grid->fontMetrics().lineSpacing() * 4 + 8);
    const int local = int(m_results.students.size()) - imported;
    m_summary->setText(
        tr("%1 on this machine, %2 imported from other machines \u00b7 %3 \u00b7 %4 due for "
           "review")
            .arg(counted(local, tr("1 student"), tr("%1 students")))
            .arg(imported)
            .arg(counted(int(lessons.size()), tr("1 lesson"), tr("%1 lessons")))
            .arg(counted(due, tr("1 item"), tr("%1 items"))));
    if (m_grid->rowCount() > 0)
        m_grid->setCurrentCell(0, 0);
    showSelection();
}

// The items of the selected student in the selected lesson (every lesson from the first
// columns), with a line that sums them up.
void ClassView::showSelection() {
    m_items->setRowCount(0);
    QTableWidgetItem* current = m_grid->currentItem();
    if (!current) {
        m_detail->setText(m_results.students.empty()
                              ? tr("No results yet: students take lessons in student mode, or "
                                   "import the results they exported on another machine.")
                              : QString());
        return;
    }
    const ClassStudent& s = m_results.students[current->data(kStudentRole).toInt()];
    const int lesson = current->column() - kFixedColumns;
    const ClassCell& c = lesson >= 0 ? s.lessons[lesson] : s.total;
    QString where =
        lesson >= 0 ? qstr(m_results.lessons[lesson]).toHtmlEscaped() : tr("all lessons");
    QString line = QStringLiteral("<b>%1</b> (%2) \u2014 %3: ")
                       .arg(qstr(s.name).toHtmlEscaped(),
                            s.imported ? tr("imported from %1").arg(qstr(s.sources).toHtmlEscaped())
                                       : tr("this machine"),
                            where);
    if (!c.taken()) {
        m_detail->setText(line + tr("not taken yet."));
        return;
    }
    if (lesson >= 0)
        line += c.runs ? tr("best %1/%2 of %3")
                             .arg(c.bestOk)
                             .arg(c.bestAsked)
                             .arg(counted(c.runs, tr("1 run"), tr("%1 runs")))
                       : tr("not finished");
    else
        line += counted(c.runs, tr("1 finished run"), tr("%1 finished runs"));
    line += tr(", last taken %1; %2, %3 right; %4 due for review.")
                .arg(longDate(c.last))
                .arg(counted(c.answers, tr("1 answer"), tr("%1 answers")))
                .arg(percentText(c))
                .arg(counted(c.due, tr("1 item"), tr("%1 items")));
    if (s.imported && c.runs)
        line += QStringLiteral(" <i>%1</i>").arg(tr("(runs read from the answers' times)"));
    m_detail->setText(line);
    m_items->setRowCount(int(c.items.size()));
    for (int r = 0; r < int(c.items.size()); ++r) {
        const ItemResult& it = c.items[r];
        const double accuracy = it.answers ? double(it.ok) / it.answers : 0;
        const QString cells[] = {qstr(it.item),
                                 QString::number(it.answers),
                                 QString::number(it.ok),
                                 QStringLiteral("%1%").arg(qRound(100 * accuracy)),
                                 longDate(it.last),
                                 it.box ? QString::number(it.box) : QString(),
                                 it.due ? tr("due now") : QString()};
        for (int col = 0; col < 7; ++col) {
            auto* item = new QTableWidgetItem(cells[col]);
            if (col == 3)
                item->setBackground(paleAccuracyColor(accuracy));
            m_items->setItem(r, col, item);
        }
    }
    m_items->resizeColumnsToContents();
}

Status ClassView::importFile(const QString& path) {
    db::ProgressStore* store = m_store ? m_store() : nullptr;
    if (!store)
        return Error{"no library is open"};
    const QString name = QFileInfo(path).fileName();
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return Error{name.toStdString() + ": " + file.errorString().toStdString()};
    // One byte more than the reader takes is enough for it to refuse the file.
    const QByteArray bytes = file.read(qint64(db::kMaxResultsCsvBytes) + 1);
    auto summary = store->importCsv(std::string_view(bytes.constData(), std::size_t(bytes.size())),
                                    name.toStdString(), StudentProgress::now());
    if (!summary)
        return Error{name.toStdString() + ": " + summary.error().describe()};
    QStringList students;
    for (const std::string& s : summary->students)
        students << qstr(s);
    reload();
    m_status->setText(
        summary->answers == 0
            ? tr("%1: no answers in the file.").arg(name)
            : tr("%1: %2 of %3; %4 new, %5 imported before.")
                  .arg(name, counted(summary->answers, tr("1 answer"), tr("%1 answers")),
                       students.join(QStringLiteral(", ")), QString::number(summary->added),
                       QString::number(summary->answers - summary->added)));
    m_status->show();
    return Ok{};
}

Status ClassView::exportFile(const QString& path) {
    const std::string csv = classCsv(m_results);
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
        file.write(csv.data(), qint64(csv.size())) != qint64(csv.size()) || !file.flush())
        return Error{path.toStdString() + ": " + file.errorString().toStdString()};
    return Ok{};
}

void ClassView::importInteractively() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Import results CSV"), QString(),
                                                      tr("CSV files (*.csv);;All files (*)"));
    if (path.isEmpty())
        return;
    if (Status s = importFile(path); !s)
        QMessageBox::warning(this, tr("Import results"),
                             tr("%1\n\nNothing was imported.").arg(qstr(s.error().message)));
}

void ClassView::exportInteractively() {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export class table as CSV"),
                                     QStringLiteral("class-results.csv"), tr("CSV files (*.csv)"));
    if (path.isEmpty())
        return;
    if (Status s = exportFile(path); !s)
        QMessageBox::warning(this, tr("Export class table"), qstr(s.error().message));
}

QAction* addClassResultsAction(QMenu* menu, QWidget* window, StudentMode* student,
                               Session* session) {
    const auto open = [window, student, session] {
        auto* view = window->findChild<ClassView*>(QLatin1String(kViewName));
        if (!view) {
            view = new ClassView([student] { return student->store(); }, window);
            // The store follows the library: StudentMode reopens it first (connected first).
            QObject::connect(session, &Session::libraryChanged, view, &ClassView::reload);
        }
        view->reload();
        view->show();
        view->raise();
        view->activateWindow();
    };
    const QList<QAction*> made =
        addMenuItems(menu, window,
                     {{QObject::tr("&Class results\u2026"),
                       {},
                       open,
                       {},
                       QObject::tr("Every student against every lesson, for the instructor")}});
    made.front()->setObjectName(QLatin1String(kActionName));
    return made.front();
}

void setClassResultsReachable(QWidget* window, bool on) {
    if (auto* action = window->findChild<QAction*>(QLatin1String(kActionName))) {
        action->setVisible(on);
        action->setEnabled(on);
    }
    if (!on)
        if (auto* view = window->findChild<ClassView*>(QLatin1String(kViewName)))
            view->close();
}

} // namespace hc
