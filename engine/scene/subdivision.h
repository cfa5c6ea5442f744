// Subdivision surfaces (the notes' "Subdivision Surfaces": Catmull–Clark for quad and mixed
// meshes, Loop for triangle meshes), with creases (a sharpness per edge) and corners, and
// the vertices pushed to their limit positions with limit normals. The refinement is
// Pixar's OpenSubdiv (libosd-dev in Debian: Far's topology refiner and primvar
// interpolation), the well-kept library DESIGN decision 12 names; what is written here is
// the topology it is given (the mesh file's own polygons, welded by position), the checks
// that make bad input an error rather than a surprise, and the triangles it becomes. The
// hand-written Loop scheme of scene/subdivide.h stays as its test twin (and the bench's
// mesh maker). Doo–Sabin, which OpenSubdiv lacks, is scene/doo_sabin.h's, on closed meshes
// without creases, to a number of levels, its vertices those of the refined cage.
#pragma once

#include "scene/scene.h"

#include <string>
#include <vector>

namespace lantern {

enum class SubdivisionScheme { catmull_clark, loop, doo_sabin };

// An edge or vertex named by position, in the mesh file's own coordinates (before the
// shape's transform), with where the scene file named it, for errors.
struct SubdivisionCrease {
    glm::vec3 a{0.0f}, b{0.0f};
    float sharpness = 0.0f; // 0: smooth; 10 and more: infinitely sharp
    SourcePlace place;
};
struct SubdivisionCorner {
    glm::vec3 vertex{0.0f};
    float sharpness = 0.0f;
    SourcePlace place;
};

struct SubdivisionSettings {
    SubdivisionScheme scheme = SubdivisionScheme::catmull_clark;
    uint32_t levels = 3;
    // > 0: choose the level instead, the first (up to kMaxSubdivisionLevels) at which every
    // vertex of the refined cage lies within this distance of its limit position, in the
    // mesh file's units (subdivide_polygons reports the level it chose).
    float tolerance = 0.0f;
    bool limit = true; // vertices at their limit positions, with limit normals
    std::vector<SubdivisionCrease> creases;
    std::vector<SubdivisionCorner> corners;
    SourcePlace place; // the "subdivision" block
};
constexpr uint32_t kMaxSubdivisionLevels = 8;

// The refined surface as polygons (quads for Catmull–Clark, triangles for Loop), for the
// tests of its limit points: positions of the last level (at their limits when
// settings.limit), limit normals (empty without limit), faces. With limit normals, a vertex
// on a crease or a corner has a copy per side (sector) of it, each with that side's normal,
// appended after the last level's vertices, and the faces there use the copies.
struct SubdivisionResult {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<uint32_t> face_sizes;
    std::vector<uint32_t> face_corners;
    // Where the mesh has texture coordinates or colours: per face corner, its face-varying
    // value (an index into uvs, uvs1 and colors, those the mesh has; at their limits with
    // settings.limit), refined smoothly with the corners of their charts kept.
    std::vector<uint32_t> face_values;
    std::vector<glm::vec2> uvs, uvs1;
    std::vector<glm::vec4> colors;
    uint32_t base_vertices = 0; // the welded input's: the first base_vertices of `positions`
                                // descend from them (OpenSubdiv orders vertices' children
                                // first; 0 for Doo–Sabin, whose vertices are all new)
    std::vector<uint32_t> welded; // per input position, its welded vertex (UINT32_MAX: unused)
    uint32_t levels = 0;          // the level refined to (settings.levels, or tolerance's choice)
    float cage_to_limit = 0.0f;   // at that level: the farthest any cage vertex is from its limit
                                  // (-1 for Doo–Sabin: not evaluated)
};

// The mesh's faces (its polygons when it has them, else its triangles), welded by exact
// position, refined. InputError naming `file` and the settings' places for: a mesh whose
// edges have three or more faces, faces wound inconsistently across an edge, Loop on faces
// that are not triangles, a crease or corner that names no edge or vertex of the mesh, a
// result beyond the memory budget.
SubdivisionResult subdivide_polygons(const TriangleMesh& mesh, const SubdivisionSettings& settings,
                                     const std::string& file);

// The same as a triangle mesh (each quad split along a diagonal) with mesh's name and
// material, its texture coordinates and vertex colours (a vertex where they have a seam
// becomes one per side).
TriangleMesh subdivide_surface(const TriangleMesh& mesh, const SubdivisionSettings& settings,
                               const std::string& file);

} // namespace lantern
