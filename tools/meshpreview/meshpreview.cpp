// meshpreview: a developer tool that renders the default hand mesh, skinned to a code, into a
// PNG with a small z-buffer software rasteriser (no GPU, no Qt3D). Built with
// -DHANDCODE_TOOLS=ON (tools/CMakeLists.txt).
//
//   meshpreview [--code CODE] [--view front|back|side|ulnar|top|three] [--yaw D --pitch D]
//               [--size WxH] [--order tip|base] [--left] [--wire] [--flips] [--crease]
//               [--own-normals] [--skin untangled|untangled-alone|corrected|relaxed|plain]
//               [--joint NAME | --center X,Y,Z] [--span MM] [--target] -o out.png
//
// --crease applies the crease smoother (core/mesh/internal/mesh_crease.h) after the skin
// (which then goes without its own, and it prints how many vertices it moved);
// --own-normals shades with the area-weighted vertex normals of the skinned positions instead
// of the skinning's blended normals (which hide a crease).
// --target draws the offline skin target (core/mesh/fit/skin_target.h) of the
// shipped skin, shaded with its own area-weighted vertex normals; the flags of
// tools/skintarget (--sweeps N, --fit W, ...) set its options; --target-web starts from
// SkinTargetOptions::smoothWeb().
// CODE is compact or raw code text (letters with optional counts, upper case = minus).

#include "handmesh.h"
#include "kinematics.h"
#include "mesh_crease.h"
#include "skin_target.h"
#include "skin_quality.h"
#include "skinning.h"

#include <QImage>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

// A tiny stand-alone reader of code text, so the tool does not depend on the full parser.
bool readCode(const std::string& text, hc::PoseVector& v) {
    v.fill(0);
    for (std::size_t i = 0; i < text.size();) {
        const char c = text[i++];
        if (c == ' ')
            continue;
        const int dof = hc::dofIndex(c);
        if (dof < 0)
            return false;
        int count = 0;
        bool digits = false;
        while (i < text.size() && text[i] >= '0' && text[i] <= '9') {
            count = count * 10 + (text[i++] - '0');
            digits = true;
        }
        v[static_cast<std::size_t>(dof)] += (c >= 'a' ? 1 : -1) * (digits ? count : 1);
    }
    return true;
}

struct Camera {
    glm::vec3 right, up, toViewer; // orthonormal, right-handed
};

Camera cameraFor(const std::string& view, float yaw, float pitch) {
    // Base: looking at the palm (+z toward the viewer), fingers up.
    float y = 0, p = 0;
    if (view == "back")
        y = 180;
    else if (view == "side")
        y = 90; // from the thumb side (+x)
    else if (view == "ulnar")
        y = -90;
    else if (view == "top")
        p = -90; // from the fingertips down
    else if (view == "three")
        y = 35, p = 15;
    y += yaw;
    p += pitch;
    const glm::mat4 r = glm::rotate(glm::mat4(1), glm::radians(y), glm::vec3(0, 1, 0)) *
                        glm::rotate(glm::mat4(1), glm::radians(-p), glm::vec3(1, 0, 0));
    Camera c;
    c.right = glm::vec3(r * glm::vec4(1, 0, 0, 0));
    c.up = glm::vec3(r * glm::vec4(0, 1, 0, 0));
    c.toViewer = glm::vec3(r * glm::vec4(0, 0, 1, 0));
    return c;
}

struct Frame {
    int w, h;
    std::vector<float> depth;
    std::vector<glm::vec3> color;
};

// Zoom: the square of `span` mm around `center` instead of fitting the whole hand.
struct Zoom {
    bool on = false;
    glm::vec3 center{0};
    float span = 0;
};

void render(const hc::HandMesh& mesh, const std::vector<glm::vec3>& pos,
            const std::vector<glm::vec3>& nrm, const Camera& cam, bool wire, const Zoom& zoom,
            const std::vector<char>& flipped, Frame& fb) {
    // Fit the projected bounding box with a margin (orthographic).
    glm::vec2 lo(1e30f), hi(-1e30f);
    std::vector<glm::vec3> s(pos.size());
    for (std::size_t i = 0; i < pos.size(); ++i) {
        s[i] = {glm::dot(pos[i], cam.right), glm::dot(pos[i], cam.up),
                glm::dot(pos[i], cam.toViewer)};
        lo = glm::min(lo, glm::vec2(s[i]));
        hi = glm::max(hi, glm::vec2(s[i]));
    }
    if (zoom.on) {
        const glm::vec2 c(glm::dot(zoom.center, cam.right), glm::dot(zoom.center, cam.up));
        lo = c - glm::vec2(0.5f * zoom.span);
        hi = c + glm::vec2(0.5f * zoom.span);
    }
    const glm::vec2 size = hi - lo, mid = 0.5f * (hi + lo);
    const float scale = 0.9f * std::min(fb.w / size.x, fb.h / size.y);
    for (glm::vec3& v : s) {
        v.x = (v.x - mid.x) * scale + 0.5f * fb.w;
        v.y = 0.5f * fb.h - (v.y - mid.y) * scale; // image rows go down
    }
    const glm::vec3 light =
        glm::normalize(-0.45f * cam.right + 0.6f * cam.up + 0.75f * cam.toViewer);
    const glm::vec3 fill = glm::normalize(0.7f * cam.right - 0.2f * cam.up + 0.4f * cam.toViewer);
    const glm::vec3 skin(0.86f, 0.64f, 0.52f), nail(0.92f, 0.72f, 0.68f);

    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1],
                            i2 = mesh.indices[t + 2];
        const glm::vec3 a = s[i0], b = s[i1], c = s[i2];
        // Counter-clockwise in world = clockwise in image rows (y flipped): cull the others.
        const float area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
        // Flipped triangles (--flips) face away: drawn from both sides, in red.
        const bool red = !flipped.empty() && flipped[t / 3];
        if (area >= 0 && !red)
            continue;
        const int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, c.x}))));
        const int x1 = std::min(fb.w - 1, int(std::ceil(std::max({a.x, b.x, c.x}))));
        const int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, c.y}))));
        const int y1 = std::min(fb.h - 1, int(std::ceil(std::max({a.y, b.y, c.y}))));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const float px = x + 0.5f, py = y + 0.5f;
                const float w0 = ((b.x - px) * (c.y - py) - (c.x - px) * (b.y - py)) / area;
                const float w1 = ((c.x - px) * (a.y - py) - (a.x - px) * (c.y - py)) / area;
                const float w2 = 1 - w0 - w1;
                if (w0 < 0 || w1 < 0 || w2 < 0)
                    continue;
                const float z = w0 * a.z + w1 * b.z + w2 * c.z;
                const std::size_t id = std::size_t(y) * fb.w + x;
                if (z <= fb.depth[id])
                    continue;
                fb.depth[id] = z;
                const glm::vec3 n = glm::normalize(w0 * nrm[i0] + w1 * nrm[i1] + w2 * nrm[i2]);
                const float k = w0 * mesh.nail[i0] + w1 * mesh.nail[i1] + w2 * mesh.nail[i2];
                const glm::vec3 albedo = glm::mix(skin, nail, k);
                // Wrapped Lambert (soft, skin-like), a fill light, Blinn-Phong highlight.
                const float diff = std::max(0.0f, (glm::dot(n, light) + 0.3f) / 1.3f);
                const float diff2 = std::max(0.0f, glm::dot(n, fill));
                const glm::vec3 hv = glm::normalize(light + cam.toViewer);
                const float spec = std::pow(std::max(0.0f, glm::dot(n, hv)), 40.0f + 60.0f * k);
                const float rim = std::pow(1.0f - std::max(0.0f, glm::dot(n, cam.toViewer)), 3.0f);
                glm::vec3 col = albedo * (0.2f + 0.75f * diff + 0.2f * diff2) +
                                glm::vec3(1.0f, 0.95f, 0.9f) * ((0.12f + 0.35f * k) * spec) +
                                glm::vec3(0.9f, 0.5f, 0.4f) * (0.12f * rim);
                if (wire) {
                    const float e =
                        std::min({w0, w1, w2}) * std::abs(area) /
                        std::max({glm::length(glm::vec2(b - c)), glm::length(glm::vec2(c - a)),
                                  glm::length(glm::vec2(a - b))});
                    if (e < 0.6f)
                        col *= 0.55f;
                }
                fb.color[id] = red ? glm::vec3(0.9f, 0.1f, 0.1f) * (0.4f + 0.6f * diff) : col;
            }
    }
}

int usage() {
    std::fprintf(stderr,
                 "usage: meshpreview [--code CODE] [--view front|back|side|ulnar|top|three] "
                 "[--yaw D] [--pitch D] [--size WxH] [--order tip|base] [--left] [--wire] "
                 "[--flips] [--crease] [--own-normals] "
                 "[--skin untangled|untangled-alone|corrected|relaxed|plain] "
                 "[--joint NAME | --center X,Y,Z] [--span MM] [--target] -o out.png\n");
    return 2;
}

} // namespace

int main(int argc, char** argv) {
    std::string code, view = "front", out;
    int width = 800, height = 1000;
    float yaw = 0, pitch = 0;
    bool left = false, wire = false, baseToTip = false, flips = false, target = false;
    bool crease = false, ownNormals = false;
    hc::mesh::SkinTargetOptions targetOptions;
    // The skinning up to this correction: the shipped one (untangled) by default, "corrected"
    // as a view in motion draws it.
    hc::SkinCorrection correction = hc::SkinCorrection::Untangle;
    bool alone = false; // the untangling without the correctives (what they are fitted from)
    Zoom zoom;
    std::string zoomJoint;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
        if (a == "--code")
            code = next();
        else if (a == "--view")
            view = next();
        else if (a == "--yaw")
            yaw = std::strtof(next().c_str(), nullptr);
        else if (a == "--pitch")
            pitch = std::strtof(next().c_str(), nullptr);
        else if (a == "--size") {
            const std::string s = next();
            if (std::sscanf(s.c_str(), "%dx%d", &width, &height) != 2 || width < 16 ||
                height < 16 || width > 8000 || height > 8000)
                return usage();
        } else if (a == "--order")
            baseToTip = next() == "base";
        else if (a == "--left")
            left = true;
        else if (a == "--wire")
            wire = true;
        else if (a == "--flips")
            flips = true;
        else if (a == "--crease")
            crease = true;
        else if (a == "--own-normals")
            ownNormals = true;
        else if (a == "--skin") {
            const std::string k = next();
            if (k == "untangled")
                correction = hc::SkinCorrection::Untangle;
            else if (k == "untangled-alone")
                correction = hc::SkinCorrection::Untangle, alone = true;
            else if (k == "corrected")
                correction = hc::SkinCorrection::Corrected;
            else if (k == "relaxed")
                correction = hc::SkinCorrection::Relax;
            else if (k == "plain")
                correction = hc::SkinCorrection::None;
            else
                return usage();
        } else if (a == "--target")
            target = true;
        else if (a == "--target-web") {
            target = true;
            targetOptions = hc::mesh::SkinTargetOptions::smoothWeb();
        } else if (a.rfind("--", 0) == 0 && i + 1 < argc &&
                   hc::mesh::setSkinTargetOption(targetOptions, a,
                                                 std::strtof(argv[i + 1], nullptr)))
            ++i;
        else if (a == "--center") {
            zoom.on = std::sscanf(next().c_str(), "%f,%f,%f", &zoom.center.x, &zoom.center.y,
                                  &zoom.center.z) == 3;
        } else if (a == "--joint")
            zoomJoint = next();
        else if (a == "--span")
            zoom.span = std::strtof(next().c_str(), nullptr);
        else if (a == "-o")
            out = next();
        else
            return usage();
    }
    hc::PoseVector pose{};
    if (out.empty() || !readCode(code, pose))
        return usage();

    hc::HandModel model = hc::HandModel::standard();
    model.setHandedness(left ? hc::Handedness::Left : hc::Handedness::Right);
    model.setBendOrder(baseToTip ? hc::BendOrder::BaseToTip : hc::BendOrder::TipToBase);

    const auto t0 = Clock::now();
    const hc::HandMesh mesh = hc::buildHandMesh(model);
    const auto t1 = Clock::now();
    hc::Skinner skinner(model, mesh);
    if (alone)
        skinner.setCorrectives(nullptr);
    skinner.setSmoothsCreases(!crease); // (--crease applies it below, once)
    std::vector<glm::vec3> pos, nrm;
    const hc::JointTransforms fk = hc::forwardKinematics(model, pose);
    skinner.skin(fk, pos, nrm, correction);
    if (crease)
        std::printf("crease smoother moved %zu vertices\n",
                    hc::mesh::CreaseSmoother(model, mesh).apply(fk, pos));
    if (target)
        hc::mesh::SkinTargetSolver(model, mesh, targetOptions).solve(fk, pos);
    if (target || ownNormals) {
        nrm.assign(pos.size(), glm::vec3(0));
        for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
            const std::uint32_t a = mesh.indices[i], b = mesh.indices[i + 1],
                                c = mesh.indices[i + 2];
            const glm::vec3 n = glm::cross(pos[b] - pos[a], pos[c] - pos[a]);
            nrm[a] += n, nrm[b] += n, nrm[c] += n;
        }
        for (glm::vec3& n : nrm)
            n = glm::length(n) > 0 ? glm::normalize(n) : glm::vec3(0, 0, 1);
    }
    for (int j = 0; j < hc::kJointCount; ++j)
        if (hc::jointDef(j).name == zoomJoint) {
            zoom.on = true;
            zoom.center = glm::vec3(fk[static_cast<std::size_t>(j)][3]);
        }
    if (zoom.on && zoom.span <= 0)
        zoom.span = 60;
    const auto t2 = Clock::now();
    std::printf("vertices %zu, triangles %zu, build %.0f ms, FK+skin %.3f ms\n",
                mesh.positions.size(), mesh.indices.size() / 3,
                std::chrono::duration<double, std::milli>(t1 - t0).count(),
                std::chrono::duration<double, std::milli>(t2 - t1).count());

    // 2x supersampling, averaged down.
    Frame fb{2 * width, 2 * height, {}, {}};
    fb.depth.assign(std::size_t(fb.w) * fb.h, -1e30f);
    fb.color.assign(std::size_t(fb.w) * fb.h, glm::vec3(0));
    for (int y = 0; y < fb.h; ++y)
        for (int x = 0; x < fb.w; ++x)
            fb.color[std::size_t(y) * fb.w + x] = glm::mix(
                glm::vec3(0.80f, 0.84f, 0.88f), glm::vec3(0.55f, 0.60f, 0.68f), float(y) / fb.h);
    std::vector<char> flipped;
    if (flips) {
        const std::vector<std::uint32_t> list = hc::SkinMeasure(model, mesh).flipped(fk, pos);
        flipped.assign(mesh.indices.size() / 3, 0);
        for (std::uint32_t t : list)
            flipped[t] = 1;
        std::printf("%zu flipped triangles (red)\n", list.size());
    }
    render(mesh, pos, nrm, cameraFor(view, yaw, pitch), wire, zoom, flipped, fb);
    QImage img(width, height, QImage::Format_RGB32);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            glm::vec3 c(0);
            for (int k = 0; k < 4; ++k)
                c += fb.color[std::size_t(2 * y + (k >> 1)) * fb.w + 2 * x + (k & 1)];
            c = glm::clamp(c * 0.25f, 0.0f, 1.0f);
            // A mild gamma lift for a natural skin tone.
            c = glm::pow(c, glm::vec3(1 / 1.2f));
            img.setPixel(x, y, qRgb(int(c.r * 255), int(c.g * 255), int(c.b * 255)));
        }
    if (!img.save(QString::fromStdString(out))) {
        std::fprintf(stderr, "cannot write %s\n", out.c_str());
        return 1;
    }
    return 0;
}
