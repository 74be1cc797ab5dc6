#include "keyboardreference.h"

#include "dofpanel.h"
#include "offscreenrender.h"
#include "qtext.h"

#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPixmap>
#include <QVBoxLayout>

namespace hc {

KeyboardReference::KeyboardReference(BendOrder order, QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Keyboard reference"));
    auto* layout = new QVBoxLayout(this);
    auto* row = new QHBoxLayout;
    layout->addLayout(row);

    RenderOptions options;
    options.size = QSize(460, 520);
    options.appearance.joints = true;
    auto* picture = new QLabel(this);
    if (auto image = renderPoseToImage(PoseVector{}, options)) {
        picture->setPixmap(QPixmap::fromImage(*image));
        m_picture = true;
    } else {
        picture->setText(tr("(the hand could not be drawn: %1)")
                             .arg(QString::fromStdString(image.error().describe())));
    }
    row->addWidget(picture);

    QString html = tr("<p>Click the hand (or a Hand configuration / DOF panel) and type: a "
                      "lower-case letter moves its joint one step, the capital moves it back. "
                      "Keys repeat while held.</p><table cellspacing='0' cellpadding='2'>");
    Digit group = Digit::Wrist;
    for (int i = 0; i < kDofCount; ++i) {
        const DofInfo& info = dofInfo(i);
        if (i == 0 || info.digit != group) {
            group = info.digit;
            QString name = qstr(digitName(group));
            name[0] = name[0].toUpper();
            html += QStringLiteral("<tr><td colspan='3'><b>%1</b></td></tr>").arg(name);
        }
        html +=
            QStringLiteral("<tr><td><tt><b>%1</b>/%2</tt></td><td>%3</td><td>%4</td></tr>")
                .arg(QString(QLatin1Char(info.letter)), QString(QChar(info.letter).toUpper()),
                     dofMotion(i, order).toHtmlEscaped(), dofRangeText(i, order).toHtmlEscaped());
    }
    html += tr("</table><p>Ctrl+Z undoes a step, Ctrl+C copies the code, Ctrl+V executes a "
               "pasted code, F6 switches to fine steps.</p>");
    auto* table = new QLabel(html, this);
    table->setTextFormat(Qt::RichText);
    table->setWordWrap(true);
    table->setMinimumWidth(340);
    table->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    row->addWidget(table, 1);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
}

} // namespace hc
