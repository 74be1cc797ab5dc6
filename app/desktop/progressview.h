#pragma once
// Student mode's progress charts, drawn with QPainter: accuracy per letter (bars), the
// fingerspelling speed reached over time (letters per second of word drills answered right,
// a line), and the review queue by Leitner box with the items due now.

#include "studentprogress.h"

#include <QWidget>

#include <vector>

namespace hc {

/// The colour of an accuracy 0..1: red below one half, amber, green from 0.8.
QColor accuracyColor(double accuracy);

class ProgressView : public QWidget {
    Q_OBJECT
public:
    explicit ProgressView(QWidget* parent = nullptr);
    void setFigures(ProgressFigures figures, const QString& student);
    const ProgressFigures& figures() const { return m_figures; }
    QSize sizeHint() const override { return {420, 620}; }

signals:
    void closeRequested();

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    ProgressFigures m_figures;
    QString m_student;
};

} // namespace hc
