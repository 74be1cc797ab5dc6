#include "viewtypes.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace hc {
namespace {

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) ==
                      std::tolower(static_cast<unsigned char>(y));
           });
}

struct ToneDef {
    SkinTone tone;
    std::string_view name;
    QColor skin;
    QColor palm;
    QColor nail;
};

// Albedos after photographs of the five tones under neutral light. Palms and finger pads
// carry less pigment than the back of the hand, markedly so on darker skin; the nail plate
// is paler and pinker than the skin around it.
const ToneDef kTones[] = {
    {SkinTone::Light, "light", QColor(230, 186, 160), QColor(232, 180, 160), QColor(236, 178, 170)},
    {SkinTone::Medium, "medium", QColor(212, 158, 122), QColor(220, 164, 134),
     QColor(224, 164, 148)},
    {SkinTone::Tan, "tan", QColor(182, 126, 88), QColor(204, 148, 114), QColor(204, 146, 124)},
    {SkinTone::Dark, "dark", QColor(128, 82, 56), QColor(172, 120, 92), QColor(176, 124, 104)},
    {SkinTone::Deep, "deep", QColor(84, 54, 38), QColor(140, 96, 74), QColor(150, 104, 88)},
};

const ToneDef& tone(SkinTone t) {
    for (const auto& d : kTones)
        if (d.tone == t)
            return d;
    return kTones[1];
}

constexpr std::pair<ViewPreset, std::string_view> kViews[] = {
    {ViewPreset::Front, "front"},
    {ViewPreset::Back, "back"},
    {ViewPreset::Side, "side"},
    {ViewPreset::Top, "top"},
};

} // namespace

std::string_view skinToneName(SkinTone t) {
    return tone(t).name;
}

std::optional<SkinTone> skinToneFromName(std::string_view name) {
    for (const auto& d : kTones)
        if (equalsIgnoreCase(d.name, name))
            return d.tone;
    return std::nullopt;
}

QColor skinToneColor(SkinTone t) {
    return tone(t).skin;
}
QColor palmColor(SkinTone t) {
    return tone(t).palm;
}
QColor nailColor(SkinTone t) {
    return tone(t).nail;
}

std::string_view viewPresetName(ViewPreset view) {
    for (const auto& [v, name] : kViews)
        if (v == view)
            return name;
    return "front";
}

std::optional<ViewPreset> viewPresetFromName(std::string_view name) {
    for (const auto& [v, n] : kViews)
        if (equalsIgnoreCase(n, name))
            return v;
    return std::nullopt;
}

} // namespace hc
