#pragma once
// The photo-studio backdrop behind the hand: a soft grey vertical gradient with a vignette,
// dithered. The live view draws it on the GPU (scenematerials.cpp); offscreen pictures paint
// it on the CPU behind a frame drawn over a key colour, which spares Qt 3D a second shader
// program (docs/rendering.md, "Start-up").

#include <QColor>
#include <QImage>

namespace hc::studio {

inline const QColor kTop(236, 237, 240);
inline const QColor kBottom(178, 181, 188);
constexpr float kVignette = 0.22f;

/// The clear colour of a frame whose backdrop is painted afterwards: a grey between the
/// gradient's ends, so that a pixel a renderer blends with it at an edge (MSAA on a real GPU)
/// stays close to the backdrop, and a pixel of the hand that happens to have it is replaced
/// by almost the same grey.
inline const QColor kKey(207, 209, 214);

/// Replaces every pixel of `image` (upright; converted to ARGB32) that is exactly `key` with
/// the backdrop as the GPU draws it over the whole image.
void paintBehind(QImage& image, QRgb key);

} // namespace hc::studio
