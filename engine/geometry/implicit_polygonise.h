// Implicit surfaces polygonised (docs/patches.md; the method is the notes' octree, in
// shared/geometry/implicit.h): the cube around the surface, the octree's levels, the
// leaves sorted so that the triangles come out in the same order on every run and backend,
// and the C++ twin of kernels/implicit_polygonise.comp (engine/gpu/implicit_polygoniser.h).
// Written here: the notes teach the method, and no Debian library runs it on a GPU.
#pragma once

#include "scene/scene.h"
#include "scene/sdf_tree.h"
#include "shared/geometry/implicit_data.h"

#include <cstdint>
#include <vector>

namespace lantern {

struct ImplicitPlan {
    shader::ImplicitShape shape{};
    uint32_t depth = 0; // levels below the whole cube: 2^depth = resolution
    std::vector<glm::vec4> balls;
    std::vector<float> radii;
};

// The cube around implicit_bounds' box (scene/scene.h).
ImplicitPlan plan_implicit(const ImplicitSurface& surface);

// The field at p, for tests.
float implicit_field_at(const ImplicitPlan& plan, glm::vec3 p);

// Cells sorted (z, y, x): the octree's leaves in the order both backends emit them.
std::vector<glm::uvec4> sort_cells(std::vector<glm::uvec4> cells);

// The polygonisation in C++: three vertices per triangle (positions and gradient normals;
// shared edges give bitwise-equal points, so the mesh welds watertight), InputError naming
// `source` beyond the memory budget.
TriangleMesh polygonise_on_cpu(const ImplicitSurface& surface, const ImplicitPlan& plan,
                               const std::string& source);

// An SDF tree's surface (d = 0; CSG shapes as SDF trees, docs/csg.md) polygonised by the
// same octree and cells, in C++: a cube of `resolution` cells a side around the object's
// box, the octree pruned by the field's Lipschitz bound, normals from its gradient, each
// triangle of the material of the node nearest its centre. InputError naming `source`
// beyond the memory budget.
TriangleMesh polygonise_sdf_on_cpu(const SdfObject& object, uint32_t resolution,
                                   const std::string& source);

// The mesh from the shared code's vertices (three per triangle).
TriangleMesh implicit_mesh(const ImplicitSurface& surface,
                           std::vector<shader::GpuTessVertex> vertices);

} // namespace lantern
