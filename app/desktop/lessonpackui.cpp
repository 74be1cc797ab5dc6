#include "lessonpackui.h"

#include "duplicatesdialog.h"
#include "lesson_files.h"
#include "lessonpack.h"
#include "libraryactions.h"
#include "qtext.h"
#include "session.h"

#include <QDialogButtonBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QListWidget>
#include <QMainWindow>
#include <QMessageBox>
#include <QPushButton>
#include <QSaveFile>
#include <QStatusBar>
#include <QVBoxLayout>

namespace hc {

// --- the export dialog -----------------------------------------------------------------------

ExportPackDialog::ExportPackDialog(QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Export lesson pack"));
    auto* layout = new QVBoxLayout(this);
    auto* intro = new QLabel(tr("Choose the lessons for the pack. The modules they require "
                                "and the entries of your own library they use go with them."),
                             this);
    intro->setWordWrap(true);
    layout->addWidget(intro);
    m_list = new QListWidget(this);
    layout->addWidget(m_list, 1);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Export..."));
    QPushButton* other =
        buttons->addButton(tr("Add a lesson file..."), QDialogButtonBox::ActionRole);
    connect(other, &QPushButton::clicked, this, &ExportPackDialog::chooseFile);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    resize(560, 420);
}

void ExportPackDialog::addLesson(const QString& path, bool checked) {
    const QString full = QFileInfo(path).absoluteFilePath();
    for (int i = 0; i < m_list->count(); ++i)
        if (m_list->item(i)->data(Qt::UserRole).toString() == full) {
            m_list->item(i)->setCheckState(checked ? Qt::Checked : Qt::Unchecked);
            return;
        }
    QString label = QFileInfo(path).fileName();
    if (auto source = scripting::readLessonSource(full.toStdString()))
        if (auto info = scripting::readLessonInfo(*source, full.toStdString()))
            label = tr("%1 (level %2) - %3")
                        .arg(qstr(info->title))
                        .arg(info->level)
                        .arg(QFileInfo(path).fileName());
    auto* item = new QListWidgetItem(label, m_list);
    item->setData(Qt::UserRole, full);
    item->setToolTip(full);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(checked ? Qt::Checked : Qt::Unchecked);
}

void ExportPackDialog::listKnownLessons() {
    std::vector<std::string> dirs{scripting::shippedLessonsDir()};
    if (auto user = scripting::userLessonsDir())
        dirs.push_back(*user);
    for (const std::string& dir : dirs) {
        auto files = dir.empty() ? Result<std::vector<scripting::LessonFile>>(Error{})
                                 : scripting::listLessons(dir);
        if (!files)
            continue;
        for (const scripting::LessonFile& f : *files)
            if (f.info)
                addLesson(qstr(f.path), false);
    }
}

void ExportPackDialog::setChecked(const QString& path, bool checked) {
    addLesson(path, checked);
}

QStringList ExportPackDialog::chosen() const {
    QStringList out;
    for (int i = 0; i < m_list->count(); ++i)
        if (m_list->item(i)->checkState() == Qt::Checked)
            out << m_list->item(i)->data(Qt::UserRole).toString();
    return out;
}

QStringList ExportPackDialog::listed() const {
    QStringList out;
    for (int i = 0; i < m_list->count(); ++i)
        out << m_list->item(i)->data(Qt::UserRole).toString();
    return out;
}

void ExportPackDialog::chooseFile() {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Add a lesson"), {}, tr("Lessons (*.lua)"));
    if (!path.isEmpty())
        addLesson(path, true);
}

// --- the menu actions ------------------------------------------------------------------------

LessonPackUi::LessonPackUi(QMainWindow* window, LibraryActions* library)
    : QObject(window), m_window(window), m_library(library) {}

void LessonPackUi::chooseExport() {
    ExportPackDialog dialog(m_window);
    dialog.listKnownLessons();
    if (dialog.exec() != QDialog::Accepted || dialog.chosen().isEmpty())
        return;
    const QString path =
        QFileDialog::getSaveFileName(m_window, tr("Export lesson pack"),
                                     QStringLiteral("lessons.zip"), tr("Lesson packs (*.zip)"));
    if (path.isEmpty())
        return;
    if (Status s = exportPack(dialog.chosen(), path); !s)
        refuse(tr("The lesson pack was not written."), s.error());
}

Status LessonPackUi::exportPack(const QStringList& lessons, const QString& path) {
    std::vector<std::string> files;
    for (const QString& l : lessons)
        files.push_back(l.toStdString());
    auto pack = collectLessonPack(files, m_library->session()->library());
    if (!pack)
        return pack.error();
    auto zip = writeLessonPack(*pack);
    if (!zip)
        return zip.error();
    QSaveFile out(path);
    if (!out.open(QIODevice::WriteOnly) ||
        out.write(zip->data(), qint64(zip->size())) != qint64(zip->size()) || !out.commit())
        return Error{"cannot write " + path.toStdString() + ": " + out.errorString().toStdString()};
    m_window->statusBar()->showMessage(tr("Exported %1: %2 lessons, %3 modules")
                                           .arg(QFileInfo(path).fileName())
                                           .arg(pack->lessons.size())
                                           .arg(pack->modules.size()),
                                       10000);
    return Ok{};
}

void LessonPackUi::chooseImport() {
    const QString path = QFileDialog::getOpenFileName(m_window, tr("Import lesson pack"), {},
                                                      tr("Lesson packs (*.zip)"));
    if (!path.isEmpty())
        importPack(path);
}

void LessonPackUi::refuse(const QString& what, const Error& why) {
    QMessageBox box(QMessageBox::Warning, tr("Lesson pack"), what, QMessageBox::Ok, m_window);
    box.setInformativeText(qstr(why.message));
    box.exec();
}

bool LessonPackUi::importPack(const QString& path) {
    const QString refused =
        tr("%1 was not installed; nothing was changed.").arg(QFileInfo(path).fileName());
    const PackLimits limits;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        refuse(refused, Error{path.toStdString() + ": " + f.errorString().toStdString()});
        return false;
    }
    if (quint64(f.size()) > limits.maxPackBytes) {
        refuse(refused, Error{path.toStdString() + ": the pack is larger than " +
                              std::to_string(limits.maxPackBytes >> 20) + " MiB"});
        return false;
    }
    const QByteArray bytes = f.readAll();
    const std::string name = QFileInfo(path).fileName().toStdString();
    auto pack = readLessonPack(std::string_view(bytes.constData(), std::size_t(bytes.size())), name,
                               limits);
    auto dir = scripting::userLessonsDir();
    if (!pack || !dir) {
        refuse(refused, pack ? dir.error() : pack.error());
        return false;
    }
    auto prepared =
        PackInstall::prepare(std::move(pack).value(), name, *dir, m_library->session()->library());
    if (!prepared) {
        refuse(refused, prepared.error());
        return false;
    }
    PackInstall install = std::move(prepared).value();
    // Entries the library already has as the pack has them are skipped without asking.
    std::vector<DuplicateDecision> decisions;
    bool ask = false;
    for (const Duplicate& d : install.entries().duplicates()) {
        decisions.push_back({DuplicateChoice::Skip, {}});
        ask = ask || !install.sameAsLibrary(d);
    }
    if (ask) {
        DuplicatesDialog dialog(m_window);
        dialog.setPlan(install.entries());
        if (dialog.exec() != QDialog::Accepted)
            return false;
        decisions = dialog.decisions();
    }
    bool replaceFiles = false;
    if (!install.changedFiles().empty()) {
        QStringList names;
        for (const std::string& n : install.changedFiles())
            names << qstr(n);
        const auto answer = QMessageBox::question(
            m_window, tr("Replace your lessons?"),
            tr("Your lessons folder has other versions of %1. Replace them with the pack's?")
                .arg(names.join(QStringLiteral(", "))),
            QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Cancel);
        if (answer != QMessageBox::Yes)
            return false;
        replaceFiles = true;
    }
    auto report = install.run(decisions, replaceFiles);
    if (!report) {
        refuse(refused, report.error());
        return false;
    }
    if (report->added + report->replaced > 0)
        m_library->refreshLibrary({});
    m_window->statusBar()->showMessage(
        tr("Installed %1: %2 lessons, %3 modules (%4 unchanged); %5 entries added, %6 replaced, "
           "%7 skipped")
            .arg(QFileInfo(path).fileName())
            .arg(report->lessons)
            .arg(report->modules)
            .arg(report->unchanged)
            .arg(report->added)
            .arg(report->replaced)
            .arg(report->skipped),
        10000);
    return true;
}

} // namespace hc
