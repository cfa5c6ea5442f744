// Patch meshing for radiosity (the notes' "subdivide every surface into patches"): every
// scene triangle is the root of a tree of 1-to-4 midpoint subdivisions, cut down until its
// patches' longest edges are at most the patch size, then refined where the solution
// changes fast (the notes' dynamic subdivision, radiosity/adaptive.h).
//
// Neighbouring patches stay consistent: triangles sharing an edge with the same material
// and a normal within a crease angle form a smooth *surface*; within one, neighbouring leaves
// differ by at most one level (balanced: a leaf is split while a neighbour is two levels
// finer), so an edge has at most one T-vertex, at its midpoint, which the coarse side's
// shading follows (shared/integrators/radiosity_display.h).
//
// Each side of a leaf that can see some other geometry is an *element*, an unknown of the
// radiosity system (sides that face only empty space are dropped, e.g. a room's outside).
#pragma once

#include "render/flat_scene.h"
#include "shared/data/radiosity_data.h"

#include <cstdint>
#include <vector>

namespace lantern::radiosity {

constexpr uint32_t kInvalid = 0xffffffffu;
// Deepest subdivision below a scene triangle (4^16 patches is far past any budget).
constexpr uint32_t kMaxLevel = 16;

struct PatchNode {
    glm::vec3 v[3];            // corners, wound like the scene triangle
    uint32_t child = kInvalid; // first of four consecutive children
    uint32_t parent = kInvalid;
    uint32_t root = 0; // index into PatchMesh::roots
    uint32_t level = 0;
    uint32_t element[2] = {kInvalid, kInvalid}; // per side, leaves only
};

struct PatchRoot {
    uint32_t prim = 0;      // global primitive id
    uint32_t surface = 0;   // index into PatchMesh::surfaces
    uint32_t node = 0;      // its tree's root node
    glm::vec3 normal{0.0f}; // unit winding normal
};

struct Surface {
    uint32_t material = 0;
    bool side[2] = {true, true}; // whether the front / back side carries elements
};

struct Element {
    uint32_t node = 0;
    uint32_t side = 0; // 0: front (the winding normal's side), 1: back
    float area = 0.0f;
    glm::vec3 normal{0.0f};      // unit, out of this side
    glm::vec3 reflectance{0.0f}; // diffuse albedo
    glm::vec3 emission{0.0f};    // radiance this side emits
};

struct PatchMesh {
    std::vector<PatchRoot> roots;
    std::vector<PatchNode> nodes;
    std::vector<Surface> surfaces;
    std::vector<Element> elements;
    std::vector<uint32_t> root_node_of_prim; // per global primitive id; kInvalid if none
    float patch_size = 0.0f;                 // as used (the automatic one resolved)
    float quantum = 0.0f;                    // position welding step

    uint32_t leaf_count() const;
    uint32_t surface_of(const Element& e) const { return roots[nodes[e.node].root].surface; }
};

// Meshes every triangle of the scene; spheres get no patches (they still block light).
// Throws InputError when the patches exceed settings.max_patches or nothing is meshed.
PatchMesh build_patch_mesh(const Scene& scene, const FlatScene& flat,
                           const RadiositySettings& settings);

// Splits the given leaves (node indices), re-balances, and renumbers the elements. Returns,
// for each new element, the element it came from (same side of the leaf it was, or of its
// nearest ancestor leaf), for warm starts.
std::vector<uint32_t> split_leaves(PatchMesh& mesh, const Scene& scene,
                                   const std::vector<uint32_t>& leaves);

// The arrays the GPU reads.
std::vector<shader::GpuElement> gpu_elements(const PatchMesh& mesh);
std::vector<shader::GpuPatchNode> gpu_patch_nodes(const PatchMesh& mesh);

// Gouraud shading data: every element's corner and midpoint vertices (shared by the leaves
// of a surface that meet there, per side), and each vertex's radiance as the area-weighted
// mean of the elements having it as a corner.
struct Shading {
    std::vector<shader::GpuElementShading> elements;
    std::vector<glm::vec4> vertex_radiance;
};
Shading make_shading(const PatchMesh& mesh, const std::vector<glm::vec3>& element_radiance);

} // namespace lantern::radiosity
