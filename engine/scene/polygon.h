// Triangulation of one planar polygon face (the faces of OBJ and PLY files may have any
// number of sides, convex or not) by ear clipping: project the polygon onto the plane its
// Newell normal is most aligned with, then repeatedly cut off an "ear" — three consecutive
// corners turning the polygon's way whose triangle holds no other corner — until a
// triangle is left. Written here rather than taken from a library because it is a few
// dozen lines, and the mesh importer must report what it could not triangulate.
#pragma once

#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lantern {

struct PolygonTriangulation {
    std::vector<uint32_t> indices; // (n - 2) triangles, three vertex indices each
    // Corners left when no ear could be found (a self-intersecting or degenerate polygon),
    // closed by a fan instead; 0 for every simple polygon.
    size_t fan_corners = 0;
};

// `corners` are indices into `positions`, in the order the face lists them; the triangles
// keep that winding.
PolygonTriangulation triangulate_polygon(const std::vector<glm::vec3>& positions,
                                         const std::vector<uint32_t>& corners);

} // namespace lantern
