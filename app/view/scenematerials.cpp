#include "scenematerials.h"

#include <Qt3DRender/QAbstractTexture>
#include <Qt3DRender/QBlendEquation>
#include <Qt3DRender/QBlendEquationArguments>
#include <Qt3DRender/QCullFace>
#include <Qt3DRender/QDepthTest>
#include <Qt3DRender/QEffect>
#include <Qt3DRender/QFilterKey>
#include <Qt3DRender/QGraphicsApiFilter>
#include <Qt3DRender/QNoDepthMask>
#include <Qt3DRender/QParameter>
#include <Qt3DRender/QRenderPass>
#include <Qt3DRender/QShaderProgram>
#include <Qt3DRender/QTechnique>

#include <QColor>
#include <QVector3D>

#include <vector>

namespace hc::scene {
namespace {

using namespace Qt3DRender;
using Qt3DCore::QNode;

enum class Api { Rhi, OpenGL };

// The interface of one shader program; the declarations are generated per API.
struct Interface {
    std::vector<const char*> attributes; ///< "vec3 vertexPosition", in location order
    std::vector<const char*> varyings;   ///< vertex -> fragment
    std::vector<const char*> uniforms;   ///< material parameters (a std140 block under RHI)
    std::vector<const char*> samplers;   ///< sampler2D names
};

QByteArray declarations(Api api, bool vertex, const Interface& io) {
    QByteArray s = api == Api::Rhi ? "#version 450\n" : "#version 150 core\n";
    auto decl = [&](const char* qualifier, const std::vector<const char*>& list) {
        int location = 0;
        for (const char* item : list) {
            if (api == Api::Rhi)
                s += "layout(location = " + QByteArray::number(location++) + ") ";
            s += QByteArray(qualifier) + " " + item + ";\n";
        }
    };
    if (vertex) {
        decl("in", io.attributes);
        decl("out", io.varyings);
    } else {
        decl("in", io.varyings);
        decl("out", {"vec4 fragColor"});
    }
    if (api == Api::Rhi) {
        // Only the leading members of Qt 3D's standard blocks are declared: their offsets are
        // the same in every Qt 6 release, unlike those of the later members.
        s += "layout(std140, binding = 0) uniform qt3d_render_view_uniforms {\n"
             "  mat4 viewMatrix;\n  mat4 projectionMatrix;\n};\n"
             "layout(std140, binding = 1) uniform qt3d_command_uniforms {\n"
             "  mat4 modelMatrix;\n};\n";
        if (!io.uniforms.empty()) {
            s += "layout(std140, binding = 2) uniform hc_material {\n";
            for (const char* u : io.uniforms)
                s += QByteArray("  ") + u + ";\n";
            s += "};\n";
        }
        int binding = 3;
        for (const char* name : io.samplers)
            s += "layout(binding = " + QByteArray::number(binding++) + ") uniform sampler2D " +
                 name + ";\n";
    } else {
        s +=
            "uniform mat4 viewMatrix;\nuniform mat4 projectionMatrix;\nuniform mat4 modelMatrix;\n";
        for (const char* u : io.uniforms)
            s += QByteArray("uniform ") + u + ";\n";
        for (const char* name : io.samplers)
            s += QByteArray("uniform sampler2D ") + name + ";\n";
    }
    return s;
}

QTechnique* makeTechnique(Api api, const Interface& io, const char* vertexBody,
                          const char* fragmentBody, const std::vector<QRenderState*>& states) {
    auto* technique = new QTechnique;
    QGraphicsApiFilter* filter = technique->graphicsApiFilter();
    if (api == Api::Rhi) {
        filter->setApi(QGraphicsApiFilter::RHI);
        filter->setMajorVersion(1);
        filter->setMinorVersion(0);
    } else {
        filter->setApi(QGraphicsApiFilter::OpenGL);
        filter->setProfile(QGraphicsApiFilter::CoreProfile);
        filter->setMajorVersion(3);
        filter->setMinorVersion(2);
    }
    auto* program = new QShaderProgram;
    program->setVertexShaderCode(declarations(api, true, io) + vertexBody);
    program->setFragmentShaderCode(declarations(api, false, io) + fragmentBody);
    auto* pass = new QRenderPass;
    pass->setShaderProgram(program);
    for (QRenderState* state : states)
        pass->addRenderState(state);
    technique->addRenderPass(pass);
    return technique;
}

// Render states are nodes, so every technique gets its own copies.
using StateFactory = std::vector<QRenderState*> (*)();

QMaterial* makeMaterial(QNode* parent, const Interface& io, const char* vertexBody,
                        const char* fragmentBody, StateFactory states) {
    auto* material = new QMaterial(parent);
    auto* effect = new QEffect(material);
    effect->addTechnique(makeTechnique(Api::Rhi, io, vertexBody, fragmentBody, states()));
    effect->addTechnique(makeTechnique(Api::OpenGL, io, vertexBody, fragmentBody, states()));
    material->setEffect(effect);
    return material;
}

QBlendEquationArguments* alphaBlend(bool premultiplied) {
    auto* blend = new QBlendEquationArguments;
    blend->setSourceRgb(premultiplied ? QBlendEquationArguments::One
                                      : QBlendEquationArguments::SourceAlpha);
    blend->setDestinationRgb(QBlendEquationArguments::OneMinusSourceAlpha);
    blend->setSourceAlpha(QBlendEquationArguments::One);
    blend->setDestinationAlpha(QBlendEquationArguments::OneMinusSourceAlpha);
    return blend;
}

QRenderState* addBlend() {
    auto* eq = new QBlendEquation;
    eq->setBlendFunction(QBlendEquation::Add);
    return eq;
}

QDepthTest* depthTest(QDepthTest::DepthFunction f) {
    auto* t = new QDepthTest;
    t->setDepthFunction(f);
    return t;
}

std::vector<QRenderState*> opaqueStates() {
    return {depthTest(QDepthTest::Less)};
}

std::vector<QRenderState*> ghostStates() {
    auto* cull = new QCullFace;
    cull->setMode(QCullFace::Back);
    return {depthTest(QDepthTest::Less), new QNoDepthMask, cull, alphaBlend(false), addBlend()};
}

std::vector<QRenderState*> xrayStates() {
    auto* cull = new QCullFace;
    cull->setMode(QCullFace::Back);
    return {depthTest(QDepthTest::Always), new QNoDepthMask, cull, alphaBlend(false), addBlend()};
}

std::vector<QRenderState*> backgroundStates() {
    return {depthTest(QDepthTest::Always), new QNoDepthMask};
}

std::vector<QRenderState*> labelStates() {
    return {depthTest(QDepthTest::Always), new QNoDepthMask, alphaBlend(true), addBlend()};
}

// --- the shaded pass ---------------------------------------------------------------------

const Interface kShaded = {
    {"vec3 vertexPosition", "vec3 vertexNormal", "vec4 vertexColor"},
    {"vec3 viewPosition", "vec3 viewNormal", "vec4 albedoGloss"},
    {"vec3 keyDirection", "vec3 keyColor", "vec3 fillDirection", "vec3 fillColor",
     "vec3 rimDirection", "vec3 rimColor", "vec3 skyColor", "vec3 groundColor", "float opacity",
     "float exposure"},
    {},
};

const char* kShadedVertex = R"(
void main()
{
    vec4 view = viewMatrix * (modelMatrix * vec4(vertexPosition, 1.0));
    viewPosition = view.xyz;
    // The scene only uses rigid transforms, so the upper 3x3 also transforms normals.
    viewNormal = mat3(viewMatrix) * mat3(modelMatrix) * vertexNormal;
    // Albedo to linear light once per vertex rather than per pixel: the colours vary slowly
    // over the mesh, so the picture stays the same (a few pixels differ by one level).
    albedoGloss = vec4(pow(vertexColor.rgb, vec3(2.2)), vertexColor.a);
    gl_Position = projectionMatrix * view;
}
)";

// Lights are fixed to the camera, as in a photo studio where the lights move with the camera.
// Skin: a wrapped diffuse term whose red channel wraps furthest (light scattered under the
// skin reddens the shadow edge), a broad weak highlight and a Fresnel sheen; gloss (nails)
// narrows the wrap and sharpens the highlight.
const char* kShadedFragment = R"(
vec3 lit(vec3 n, vec3 v, vec3 l, vec3 color, vec3 albedo, float gloss)
{
    float ndl = dot(n, l);
    vec3 wrap = mix(vec3(0.45, 0.28, 0.22), vec3(0.08), gloss);
    vec3 diffuse = clamp((vec3(ndl) + wrap) / (1.0 + wrap), 0.0, 1.0);
    diffuse *= diffuse; // softer, energy-preserving fall-off of the wrapped term
    vec3 h = normalize(l + v);
    float shininess = mix(18.0, 60.0, gloss);
    float spec = pow(max(dot(n, h), 0.0), shininess) * (shininess + 8.0) / 25.0;
    // Integer powers as products: a software rasteriser spends most of a frame in this shader,
    // and pow() is a log and an exp per pixel there.
    float f = 1.0 - max(dot(h, v), 0.0);
    float f2 = f * f;
    float fresnel = 0.03 + 0.97 * f2 * f2 * f;
    spec *= mix(0.10, 0.28, gloss) * fresnel * 4.0 * max(ndl, 0.0);
    return color * (albedo * diffuse + vec3(spec));
}

void main()
{
    vec3 n = normalize(viewNormal);
    if (!gl_FrontFacing)
        n = -n;
    vec3 v = normalize(-viewPosition);
    vec3 albedo = albedoGloss.rgb;
    float gloss = albedoGloss.a;
    vec3 c = albedo * mix(groundColor, skyColor, 0.5 + 0.5 * n.y);
    c += lit(n, v, normalize(keyDirection), keyColor, albedo, gloss);
    c += lit(n, v, normalize(fillDirection), fillColor, albedo, gloss);
    c += lit(n, v, normalize(rimDirection), rimColor, albedo, gloss);
    // A faint sheen at grazing angles, as skin shows against a bright backdrop.
    float g = 1.0 - max(dot(n, v), 0.0);
    float grazing = g * g * g;
    c += grazing * 0.18 * rimColor * mix(albedo, vec3(1.0), 0.3);
    // Soft shoulder instead of hard clipping of the highlights.
    c = vec3(1.0) - exp(-c * exposure);
    fragColor = vec4(pow(c, vec3(1.0 / 2.2)), opacity);
}
)";

// --- the background ----------------------------------------------------------------------

const Interface kBackground = {
    {"vec3 vertexPosition"},
    {"vec2 screen"},
    {"vec3 topColor", "vec3 bottomColor", "float vignette"},
    {},
};

const char* kBackgroundVertex = R"(
void main()
{
    // The triangle is given in normalised device coordinates and covers the viewport.
    screen = vertexPosition.xy;
    gl_Position = vec4(vertexPosition.xy, 0.0, 1.0);
}
)";

const char* kBackgroundFragment = R"(
void main()
{
    float t = clamp(0.5 + 0.5 * screen.y, 0.0, 1.0);
    vec3 c = mix(bottomColor, topColor, smoothstep(0.0, 1.0, t));
    float r = length(screen * vec2(0.8, 1.0));
    c *= 1.0 - vignette * smoothstep(0.4, 1.5, r);
    // Dither by less than one step of 8 bits, so the gradient shows no bands.
    float noise = fract(sin(dot(gl_FragCoord.xy, vec2(12.9898, 78.233))) * 43758.5453);
    fragColor = vec4(c + (noise - 0.5) / 255.0, 1.0);
}
)";

// --- labels ------------------------------------------------------------------------------

const Interface kLabel = {
    {"vec3 vertexPosition", "vec2 vertexTexCoord", "vec2 vertexOffset"},
    {"vec2 texCoord"},
    {"float labelOpacity"},
    {"atlas"},
};

const char* kLabelVertex = R"(
void main()
{
    // A billboard: the corner offset (mm) is applied in view space, so it faces the camera.
    vec4 view = viewMatrix * (modelMatrix * vec4(vertexPosition, 1.0));
    view.xy += vertexOffset;
    texCoord = vertexTexCoord;
    gl_Position = projectionMatrix * view;
}
)";

const char* kLabelFragment = R"(
void main()
{
    // The painted atlas holds straight (not premultiplied) alpha.
    vec4 t = texture(atlas, texCoord);
    fragColor = vec4(t.rgb * t.a, t.a) * labelOpacity;
}
)";

} // namespace

void setParameter(QMaterial* material, const char* name, const QVariant& value) {
    for (QParameter* p : material->parameters())
        if (p->name() == QLatin1String(name)) {
            p->setValue(value);
            return;
        }
    material->addParameter(new QParameter(QString::fromLatin1(name), value));
}

// Key, fill and rim light in view space (directions toward the light) and their colours
// (linear, warm key, cool fill, bright neutral rim from behind).
void setStudioLights(QMaterial* m) {
    setParameter(m, "keyDirection", QVector3D(-0.50f, 0.62f, 0.60f));
    setParameter(m, "keyColor", QVector3D(2.05f, 1.92f, 1.76f));
    setParameter(m, "fillDirection", QVector3D(0.80f, -0.05f, 0.45f));
    setParameter(m, "fillColor", QVector3D(0.30f, 0.34f, 0.42f));
    setParameter(m, "rimDirection", QVector3D(0.35f, 0.50f, -0.80f));
    setParameter(m, "rimColor", QVector3D(1.7f, 1.7f, 1.8f));
    setParameter(m, "skyColor", QVector3D(0.17f, 0.18f, 0.20f));
    setParameter(m, "groundColor", QVector3D(0.08f, 0.07f, 0.06f));
}

QMaterial* makeShadedMaterial(QNode* parent, bool ghost) {
    QMaterial* m = makeMaterial(parent, kShaded, kShadedVertex, kShadedFragment,
                                ghost ? ghostStates : opaqueStates);
    setParameter(m, "opacity", ghost ? 0.32f : 1.0f);
    setParameter(m, "exposure", 1.0f);
    return m;
}

QMaterial* makeXrayMaterial(QNode* parent) {
    QMaterial* m = makeMaterial(parent, kShaded, kShadedVertex, kShadedFragment, xrayStates);
    setParameter(m, "opacity", 0.5f);
    setParameter(m, "exposure", 1.0f);
    return m;
}

QMaterial* makeBackgroundMaterial(QNode* parent) {
    QMaterial* m =
        makeMaterial(parent, kBackground, kBackgroundVertex, kBackgroundFragment, backgroundStates);
    setParameter(m, "topColor", QVector3D(0.8f, 0.8f, 0.8f));
    setParameter(m, "bottomColor", QVector3D(0.5f, 0.5f, 0.5f));
    setParameter(m, "vignette", 0.0f);
    return m;
}

QMaterial* makeLabelMaterial(QNode* parent, QAbstractTexture* atlas) {
    QMaterial* m = makeMaterial(parent, kLabel, kLabelVertex, kLabelFragment, labelStates);
    setParameter(m, "labelOpacity", 1.0f);
    m->addParameter(new QParameter(QStringLiteral("atlas"), atlas));
    return m;
}

} // namespace hc::scene
