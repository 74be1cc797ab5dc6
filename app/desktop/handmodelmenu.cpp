#include "handmodelmenu.h"

#include "handview.h"
#include "qtext.h"
#include "rigged_hand.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QStatusBar>

namespace hc {

Status loadHandModel(HandView& view, const QString& path) {
    auto hand = rig::RiggedHand::load(utf8(path));
    if (!hand)
        return hand.error();
    view.setRiggedHand(std::make_shared<const rig::RiggedHand>(std::move(hand.value())));
    return Ok{};
}

void addHandModelActions(QMenu* menu, HandView* view, QStatusBar* status, QWidget* parent) {
    QAction* load = menu->addAction(QObject::tr("Hand &model…"));
    load->setToolTip(QObject::tr("Draw a rigged glTF hand (.glb, .gltf or a mapping file) "
                                 "instead of the default hand"));
    QAction* standard = menu->addAction(QObject::tr("&Default hand"));
    standard->setEnabled(false);
    QObject::connect(load, &QAction::triggered, parent, [=] {
        const QString path = QFileDialog::getOpenFileName(
            parent, QObject::tr("Hand model"), QString(),
            QObject::tr("Rigged hands (*.glb *.gltf *.handmap);;All files (*)"));
        if (path.isEmpty())
            return;
        if (Status s = loadHandModel(*view, path); !s) {
            QMessageBox::warning(
                parent, QObject::tr("Hand model"),
                QObject::tr("This hand cannot be used:\n%1").arg(qstr(s.error().message)));
            return;
        }
        standard->setEnabled(true);
        status->showMessage(QObject::tr("Hand model: %1").arg(QFileInfo(path).fileName()), 4000);
    });
    QObject::connect(standard, &QAction::triggered, parent, [=] {
        view->setRiggedHand(nullptr);
        standard->setEnabled(false);
        status->showMessage(QObject::tr("The default hand"), 4000);
    });
}

} // namespace hc
