// NURBS surfaces into triangles (docs/patches.md). The host plans the grid: every knot of
// the domain is a grid line, and each knot span is cut into 2^d segments by the notes'
// halving, d the depth at which every piece is flat (the surface at a piece's quarter, half
// and three-quarter parameters within the tolerance of the piece's chord, along the
// isoparametric lines through the other direction's knots and span middles). It also finds
// the seams where the surface closes on itself and the poles where a side collapses to a
// point, so that the grid is welded there. The vertices and triangles are made by
// shared/geometry/nurbs.h and nurbs_data.h, on the GPU (engine/gpu/nurbs_tessellator.h) or
// here in C++. Written here: the notes teach the Cox–de Boor basis, and no Debian library
// tessellates NURBS on a GPU (OpenSubdiv does not read them).
#pragma once

#include "scene/scene.h"
#include "shared/geometry/nurbs_data.h"

#include <cstdint>
#include <vector>

namespace lantern {

struct NurbsPlan {
    shader::NurbsTessParams params{}; // shape (offsets into the knot and control arrays
                                      // below), flags, grid_u, grid_v
    std::vector<float> knots;         // knots_u then knots_v
    std::vector<float> grid;          // the grid's u parameters, then its v parameters
    uint64_t vertex_count = 0;
    uint64_t quad_count = 0;
};

// InputError naming `source` beyond the memory budget or 32-bit indices.
NurbsPlan plan_nurbs(const NurbsSurface& surface, const Camera& camera, const Film& film,
                     const std::string& source);

// The plan carried out in C++; and a mesh from the shared code's output (degenerate
// triangles, which the seams and poles' welding makes, are left out).
TriangleMesh tessellate_nurbs_on_cpu(const NurbsSurface& surface, const NurbsPlan& plan);
TriangleMesh nurbs_mesh(const NurbsSurface& surface,
                        const std::vector<shader::GpuTessVertex>& vertices,
                        const std::vector<uint32_t>& indices);

// The shared code's surface point and basis, for tests.
glm::vec3 nurbs_surface_point(const NurbsSurface& surface, float u, float v);
// The degree + 1 non-zero basis functions at t (N_span-degree .. N_span) and their
// derivatives, over `knots` with `count` control points.
uint32_t nurbs_basis_at(const std::vector<float>& knots, uint32_t count, uint32_t degree,
                        float t, float basis[NURBS_MAX_ORDER], float derivative[NURBS_MAX_ORDER]);

} // namespace lantern
