#pragma once
// Student mode's progress charts, drawn with QPainter: accuracy per letter (bars), the
// fingerspelling speed reached over time (letters per second of word drills answered right,
// a line), and the review queue by Leitner box with the items due now.

#include "progress.h"

#include <QWidget>

#include <vector>

namespace hc {

/// What the charts show, computed from a student's answers and review queue.
struct ProgressFigures {
    struct Bar {
        QString label;
        double value = 0; ///< accuracy 0..1, or a count
        int count = 0;    ///< answers behind an accuracy
    };
    std::vector<Bar> letterAccuracy; ///< A..Z, letters answered at least once
    std::vector<double> speeds;      ///< letters/s of word drills answered right, in order
    std::vector<Bar> boxes;          ///< items per Leitner box
    int due = 0;                     ///< items due now
    int answers = 0;
    int right = 0;
};

ProgressFigures progressFigures(const std::vector<db::Attempt>& attempts,
                                const std::vector<db::ReviewItem>& queue, std::int64_t now);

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
