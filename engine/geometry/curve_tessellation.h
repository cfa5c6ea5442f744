// Cubic Bezier splines as tubes (scene files' "bezier_curve" shapes, docs/patches.md): each
// cubic of a curve cut into segments by the notes' flatness test (bezier_curve_segments,
// as a patch's edge is) or a fixed count, a ring of `sides` vertices `radius` from the curve
// at every cut, on rotation-minimising frames (Wang, Jüttler, Zheng and Liu's double
// reflection, 2008: the ring turns with the curve and never twists about it), and a flat
// cap at each end, so that every tube is closed (watertight, χ = 2).
//
// Written here: no Debian library makes swept tubes. Cut on the host, in C++, for both
// backends (the same triangles reach the GPU and Embree); a curve's work is small beside
// a patch's, and there is no GPU kernel for it.
#pragma once

#include "scene/scene.h"

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace lantern {

// One frame along a curve: its point, unit tangent and unit normal (the binormal is
// tangent × normal).
struct CurveFrame {
    glm::vec3 point, tangent, normal;
};

// The frames at the cuts of curve `points` (3n + 1 control points): the first normal
// perpendicular to the first tangent, each next one by double reflection. `segments[i]`
// cuts cubic i. A zero tangent (a control point on a joint) takes the chord's direction.
std::vector<CurveFrame> curve_frames(const std::vector<glm::vec3>& points,
                                     const std::vector<uint32_t>& segments);

// The segments of each cubic of each curve of `set`, seen by `camera` on `film`.
std::vector<std::vector<uint32_t>> plan_curve_segments(const BezierCurveSet& set,
                                                       const Camera& camera, const Film& film);

// The tubes of `set` as one mesh (normals radial, (u, v) = (along the curve, around it)).
// InputError naming `source` beyond the memory budget or 32-bit indices.
TriangleMesh tessellate_curves(const BezierCurveSet& set, const Camera& camera, const Film& film,
                               const std::string& source);

} // namespace lantern
