#include "studiobackdrop.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace hc::studio {
namespace {

float smoothstep(float e0, float e1, float x) {
    const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3 - 2 * t);
}

// Dither in [0, 1) from the pixel position (any well-mixed hash serves).
float noise(int x, int y) {
    std::uint32_t h = std::uint32_t(x) * 0x8da6b343u ^ std::uint32_t(y) * 0xd8163841u;
    h ^= h >> 15;
    h *= 0x2c1b3c6du;
    h ^= h >> 12;
    return float(h >> 8) * (1.0f / 16777216.0f);
}

} // namespace

// The same sums as kBackgroundFragment (scenematerials.cpp), in the same coordinates: the
// image spans -1..1 both ways, +y up, pixel centres.
void paintBehind(QImage& image, QRgb key) {
    if (image.format() != QImage::Format_ARGB32 && image.format() != QImage::Format_RGB32)
        image = image.convertToFormat(QImage::Format_ARGB32);
    const int w = image.width(), h = image.height();
    const float top[3] = {float(kTop.redF()), float(kTop.greenF()), float(kTop.blueF())};
    const float bottom[3] = {float(kBottom.redF()), float(kBottom.greenF()),
                             float(kBottom.blueF())};
    std::vector<float> sx(std::size_t(std::max(w, 0)));
    for (int x = 0; x < w; ++x)
        sx[std::size_t(x)] = 0.8f * ((float(x) + 0.5f) / float(w) * 2 - 1);
    for (int y = 0; y < h; ++y) {
        auto* line = reinterpret_cast<QRgb*>(image.scanLine(y));
        const float sy = 1 - (float(y) + 0.5f) / float(h) * 2;
        const float g = smoothstep(0, 1, std::clamp(0.5f + 0.5f * sy, 0.0f, 1.0f));
        const float row[3] = {bottom[0] + (top[0] - bottom[0]) * g,
                              bottom[1] + (top[1] - bottom[1]) * g,
                              bottom[2] + (top[2] - bottom[2]) * g};
        for (int x = 0; x < w; ++x) {
            if ((line[x] | 0xff000000u) != (key | 0xff000000u))
                continue;
            const float r = std::sqrt(sx[std::size_t(x)] * sx[std::size_t(x)] + sy * sy);
            const float shade = 1 - kVignette * smoothstep(0.4f, 1.5f, r);
            const float d = noise(x, y) - 0.5f;
            auto level = [&](float c) {
                return std::clamp(int(std::lround((c * shade) * 255 + d)), 0, 255);
            };
            line[x] = qRgb(level(row[0]), level(row[1]), level(row[2]));
        }
    }
}

} // namespace hc::studio
