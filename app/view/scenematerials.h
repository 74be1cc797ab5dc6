#pragma once
// Internal to HandView: the shader materials of the scene. Each material carries one technique
// for Qt 3D's RHI renderer (GLSL 450) and one for its OpenGL renderer (GLSL 150), generated from
// the same shader body, so the view works on either backend (docs/rendering.md, "Scene").

#include <Qt3DRender/QMaterial>

#include <QVariant>

namespace hc::scene {

/// Lit skin / skeleton material: per-vertex albedo + gloss, key/fill/rim lights.
/// `ghost`: drawn see-through (blended, no depth writes, back faces culled).
Qt3DRender::QMaterial* makeShadedMaterial(Qt3DCore::QNode* parent, bool ghost);
/// The lit skin material drawn over everything, half see-through: a part of the hand that
/// is hidden shows through what hides it.
Qt3DRender::QMaterial* makeXrayMaterial(Qt3DCore::QNode* parent);
/// Full-screen background: vertical gradient with a soft vignette (or a flat colour).
Qt3DRender::QMaterial* makeBackgroundMaterial(Qt3DCore::QNode* parent);
/// Camera-facing text labels sampled from `atlas`, drawn over everything.
Qt3DRender::QMaterial* makeLabelMaterial(Qt3DCore::QNode* parent,
                                         Qt3DRender::QAbstractTexture* atlas);
/// Sets (or adds) a named shader parameter of a material.
void setParameter(Qt3DRender::QMaterial* material, const char* name, const QVariant& value);
/// Sets the studio's key, fill and rim lights and its sky and ground ambient on a lit material.
void setStudioLights(Qt3DRender::QMaterial* material);

} // namespace hc::scene
