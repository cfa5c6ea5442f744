// Bicubic Bezier patches into triangles (docs/patches.md). The plan — how many segments each
// patch edge and each patch's inside get — is made here, on the host, by the notes' adaptive
// method: a cubic is flat when its two inner control points lie within the tolerance of its
// chord, and is otherwise halved (the notes' Q and R points) and each half tested again; the
// depth reached gives 2^depth segments. An edge's count depends on its own four control
// points only (and, for a tolerance in pixels, on their distance from the camera), so two
// patches that share an edge cut it alike. The triangles themselves are made by
// shared/geometry/bezier_patch.h, on the GPU (engine/gpu/bezier_tessellator.h) or here in
// C++ (tessellate_on_cpu). Written here: the notes teach the method, and OpenSubdiv (the
// Debian library nearest to it) has no Bezier patch input.
#pragma once

#include "scene/scene.h"
#include "shared/geometry/bezier_patch.h"

#include <cstdint>
#include <vector>

namespace lantern {

// The notes' Flat test of the cubic p0..p3.
bool bezier_flat(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3, float tolerance);
// Segments for the cubic p0..p3 by the notes' recursive halving: 2^depth, where depth is the
// deepest halving needed before every piece is flat, at most max_segments.
uint32_t bezier_curve_segments(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3,
                               float tolerance, uint32_t max_segments);

struct TessellationPlan {
    std::vector<shader::GpuTessPatch> patches;
    uint64_t vertex_count = 0;
    uint64_t triangle_count = 0;
    uint64_t quad_count = 0; // interior grid quads over all patches
};

// The plan for `set`, seen by `camera` on `film` (for tolerances in pixels). InputError
// naming `source` when the triangles would not fit the memory budget or 32-bit indices.
TessellationPlan plan_tessellation(const BezierPatchSet& set, const Camera& camera,
                                   const Film& film, const std::string& source);

// The 16 control points of patch p, as the shared code takes them.
void patch_control_points(const BezierPatchSet& set, size_t p, glm::vec3 cp[16]);

// The plan carried out in C++ (all cores): the mesh with positions, normals and (u, v).
TriangleMesh tessellate_on_cpu(const BezierPatchSet& set, const TessellationPlan& plan);

// A mesh from the shared code's output (the GPU's, read back): positions, normals and
// (u, v) from each GpuTessVertex. The NURBS and implicit tessellators use it too.
TriangleMesh tessellated_mesh(const std::string& name, uint32_t material,
                              const std::vector<shader::GpuTessVertex>& vertices,
                              std::vector<uint32_t> indices);
inline TriangleMesh tessellated_mesh(const BezierPatchSet& set,
                                     const std::vector<shader::GpuTessVertex>& vertices,
                                     std::vector<uint32_t> indices) {
    return tessellated_mesh(set.name, set.material, vertices, std::move(indices));
}

// The world-space tolerance of `t` for geometry within the box lo..hi: its world tolerance,
// or its pixels × a pixel's height at the box's nearest distance from the camera.
float world_tolerance(const Tessellation& t, glm::vec3 lo, glm::vec3 hi, const Camera& camera,
                      const Film& film);

// The notes' distance from C to the chord AB: to the foot of the perpendicular, or to the
// nearer end when the foot falls outside AB.
float distance_to_chord(glm::vec3 a, glm::vec3 b, glm::vec3 c);

} // namespace lantern
