// The `curvature` view: every mesh in false colour of its vertices' Gaussian curvature, the
// notes' angle deficit over a third of the area around the vertex, or with
// Scene::curvature_view_mean their mean curvature (the cotangent formula)
// (engine/geometry/mesh_analysis.h). It is the Whitted integrator over a scene made for it:
// each vertex gets a colour (the meshes' vertex colours, which shading interpolates and
// both backends read alike), every surface a white diffuse material, no light but the
// ambient term at full strength, so a pixel shows its colour times the ambient occlusion
// there (the scene's ao settings), which keeps the shape legible.
//
// The ramp: blue at -scale, white at 0, red at +scale, clamped beyond; scale is the 95th
// percentile of |K| (or |H|) over the interior vertices of all meshes, so a few sharp vertices do
// not wash the rest out. Boundary and unused vertices, and surfaces that are not meshes
// (spheres, SDF objects, CSG shapes), are grey. Instanced meshes are coloured by their
// curvature in their own space (a placement's scale s divides it by s²).
#pragma once

#include "scene/scene.h"

#include <glm/vec3.hpp>

namespace lantern {

// The ramp's colour (linear RGB) for curvature k at full scale `scale` (> 0); grey for NaN.
glm::vec3 curvature_colour(double k, double scale);

// Makes `scene` the curvature view (sets Scene::curvature_view_scale, > 0).
void make_curvature_view(Scene& scene);

} // namespace lantern
