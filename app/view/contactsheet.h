#pragma once
// A printable chart of many handshapes: a titled grid of labelled renders.

#include "dof.h"
#include "result.h"
#include "viewtypes.h"

#include <QImage>
#include <QString>

#include <optional>
#include <vector>

namespace hc {

struct SheetEntry {
    QString name;
    QString code; ///< shown in small type under the name
    PoseVector pose{};
    /// For a sign that moves: the pose the motion starts from, drawn faintly behind `pose`
    /// (with one camera for both), and the cell is marked as a motion.
    std::optional<PoseVector> from;
    /// This cell's own view; unset: the sheet's (see SheetOptions::clearestViews).
    std::optional<ViewPreset> view;
    /// Draw the thumb through the fingers that hide it (and say so under the picture); unset:
    /// decided by thumbHidden() (see SheetOptions::clearestViews).
    std::optional<bool> thumbThrough;
};

/// True when, seen from the front, the end of the thumb (the centre of its pulp and the middle
/// of its last phalanx) lies behind a finger: M, N and T, whose thumb is under the fingers.
bool thumbHidden(const PoseVector& pose, ViewPreset view);

/// The view a sheet cell shows `pose` in: `preferred`, unless that is the front view and the
/// hand is foreshortened in it (pointing at the viewer, as in P and Q), then the side view.
/// Foreshortened: its joints spread over less than kSideViewGain times the area they cover
/// from the side (second moments of the joint positions across each line of sight).
ViewPreset clearestView(const PoseVector& pose, ViewPreset preferred);
inline constexpr double kSideViewGain = 1.6;

struct SheetOptions {
    QString title = QStringLiteral("Handshapes");
    int columns = 4;
    QSize cellSize{256, 256}; ///< of each hand picture
    Appearance appearance;    ///< the background is ignored: sheets are printed on white
    /// Each cell in its clearestView() (marked when it is not appearance.view), and with the
    /// thumb drawn through the fingers where thumbHidden() (marked too); else every cell in
    /// appearance.view as it is.
    bool clearestViews = true;
};

/// Lays out already rendered pictures (one per entry) on a white page with a title.
QImage composeSheet(const std::vector<SheetEntry>& entries, const std::vector<QImage>& pictures,
                    const SheetOptions& options);
/// Renders every entry and composes the sheet.
Result<QImage> renderContactSheet(const std::vector<SheetEntry>& entries,
                                  const SheetOptions& options);

} // namespace hc
