#pragma once
// Plain option types of the 3D view and the offscreen renderer (no Qt 3D here).

#include "dof.h"
#include "skeleton.h"

#include <QColor>
#include <QSize>

#include <optional>
#include <string_view>

namespace hc {

/// Realistic skin tones for the default hand, lightest to deepest.
enum class SkinTone { Light, Medium, Tan, Dark, Deep };
/// Preset camera positions (docs/spec.md §2.1: +z out of the neutral palm, +y toward the fingers).
enum class ViewPreset {
    Front, ///< the signer seen by the viewer: camera on +z, facing the neutral palm
    Back,  ///< the signer's own view: camera on -z, behind the hand
    Side,  ///< from +x, the thumb side
    Top,   ///< from +y, looking down onto the fingertips
};

/// Lower-case name of a tone ("light" ... "deep").
std::string_view skinToneName(SkinTone tone);
/// Tone by name (case-insensitive), or nullopt.
std::optional<SkinTone> skinToneFromName(std::string_view name);
/// The five tones in order, for menus.
constexpr SkinTone kSkinTones[] = {SkinTone::Light, SkinTone::Medium, SkinTone::Tan, SkinTone::Dark,
                                   SkinTone::Deep};
/// Albedo of a tone (sRGB).
QColor skinToneColor(SkinTone tone);
/// Albedo of the palm and finger pads for a tone (sRGB).
QColor palmColor(SkinTone tone);
/// Albedo of the nails for a tone (sRGB).
QColor nailColor(SkinTone tone);

/// Lower-case name of a view preset ("front", "back", "side", "top").
std::string_view viewPresetName(ViewPreset view);
/// View preset by name (case-insensitive), or nullopt.
std::optional<ViewPreset> viewPresetFromName(std::string_view name);

/// What lies behind the hand.
struct Background {
    enum class Kind { Studio, Solid, Transparent };
    Kind kind = Kind::Studio; ///< Studio: a soft vertical gradient with a vignette
    QColor color;             ///< Solid only
};

/// Everything that decides how a pose looks, shared by the window and the offscreen renderer.
struct Appearance {
    ViewPreset view = ViewPreset::Front;
    Background background;
    SkinTone tone = SkinTone::Medium;
    Handedness handedness = Handedness::Right;
    bool joints = false; ///< teaching overlay: skeleton and DOF letters over a see-through hand
    /// The thumb drawn faintly through whatever hides it (the fingers of M, N and T): where
    /// it is under the fingers shows on sheets (app/view/contactsheet.h).
    bool thumbThrough = false;
};

/// Options of one offscreen render.
struct RenderOptions {
    QSize size{512, 512};
    Appearance appearance;
    /// Rendered this many times larger and downscaled (anti-aliasing: Qt 3D's MSAA does not
    /// take effect in captures). 1.5 draws 2.25 times the pixels, 2 four times: under
    /// llvmpipe 2 cost ~0.18 s more CPU per 600x600 picture for edges that look the same.
    double supersample = 1.5;
};

} // namespace hc
