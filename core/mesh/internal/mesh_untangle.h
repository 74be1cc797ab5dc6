#pragma once
// Internal to the skinning: the untangling's tunables (docs/skinning.md, "Untangling the folds"),
// shared by its set-up and sweeps (untangle.cpp) and by Skinner::skin, which picks the floor
// that starts it (skinning.cpp).

namespace hc::mesh::untangling {

// The untangling (docs/skinning.md, "Untangling the folds"): where the blend turns a triangle
// inside out (its signed area along its bind normal turned by its dominant bone falls under
// kFloor of its bind area), its blended corners and kRings rings of blended vertices around
// them are moved by kSweeps Gauss-Seidel sweeps of a local Newton step on: the squared distance
// from the blended position, kEdge times the squared change of each edge from its blended
// vector, and kStiffness times the squared shortfall of each triangle's signed area under the
// floor. Every kRegrow sweeps the triangles around the moved vertices are checked again and
// new folds join. A rigidly skinned vertex never moves, nor does anything in a pose the blend
// did not fold.
constexpr float kFloor = 0.1f;
constexpr float kStiffness = 3000.0f;
constexpr float kEdge = 3.0f;
constexpr int kSweeps = 60;
// A triangle still turned over after kSweeps (where unfolding one fold pushed a neighbour over
// late; 1 of the shipped poses and 2 of 50 random ones after the correctives) gets kSweeps / 2
// more, up to kMaxSweeps in all.
constexpr int kMaxSweeps = 150;
constexpr int kRings = 2;
// After the correctives what is left to untangle is small: one ring around it is enough (0
// flips over the shipped, random and extreme poses of tests/core/skin_quality_test.cpp, with
// 30 % fewer updates than two).
constexpr int kRingsAfterCorrectives = 1;
constexpr int kRegrow = 5;
// A vertex whose update moved it less than this (mm), with neighbours that did not move either,
// has settled and is skipped: kSettled where the untangling is all there is (the skin the
// correctives are fitted from, kept converged so the fit's target is continuous in the pose:
// tests/mesh_fit/skin_target_test.cpp), kSettledAfterCorrectives after them (what they leave is
// small; a tenth of a pixel at 600 px, and a third of the updates).
constexpr float kSettled = 1e-2f;
constexpr float kSettledAfterCorrectives = 3e-2f;
// Edges are held under kMaxStretch times their bind length (bind lengths under 1 mm count as
// 1 mm), softly, or unfolding stretches the crease instead (D: 3.9x without the limit). As
// stiff as the area penalty, the two fought and left a few triangles turned over.
constexpr float kMaxStretch = 2.5f;
constexpr float kStretchStiffness = 100.0f;
// After the correctives an edge longer than this times its bind length starts an untangling
// as a fold does (the stretch bound of tests/core/skin_quality_test.cpp is 3).
constexpr float kStretchTrigger = 2.8f;
// No vertex moves more than this in one update: the Newton step of a stiff penalty can
// overshoot where several triangles fold at once.
constexpr float kMaxStep = 5.0f;

} // namespace hc::mesh::untangling
