// The mesh formats' own readers, below scene/mesh_file.h: each turns a file into polygon
// meshes, which mesh_file.cpp checks (indices, finiteness), triangulates (polygon.h) and
// hands on as a GltfContent.
//  - OBJ and its MTL files: tinyobjloader (libtinyobjloader-dev in Debian), compiled here
//    from its header, so the fuzzer's sanitizers see inside it.
//  - PLY and STL: read here (ply_file.cpp, stl_file.cpp). Both formats are a header and
//    rows of numbers; every byte is checked against the file before it is used. Assimp
//    read all three until fuzz_mesh found three faults in Debian's Assimp 5.2 (an endless
//    loop on a PLY header without end_header, a bus error on a face naming a vertex past
//    the vertex count, leaks on refused files) and spent 20 ms on every OBJ filling a
//    16 MiB buffer, which held the fuzzer to 50 files a second.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace lantern {

// One mesh of a file, with polygons of any size as the file gives them.
struct PolygonMesh {
    std::string name; // the OBJ object or group; empty for PLY and STL
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals; // empty or one per position, not yet unit
    std::vector<glm::vec2> uvs;     // empty or one per position; v = 0 at the image's bottom
    std::vector<uint32_t> face_sizes;
    std::vector<uint32_t> corners; // face_sizes' sum of indices into positions, unchecked
    int material = -1;             // the file's material, -1 for the grey default
    int first_line = 0;            // where the faces begin, for messages (0: unknown)
};

// A PLY file's vertex and face elements (x, y, z; nx, ny, nz; u, v or s, t or texture_u,
// texture_v; a face's vertex_indices or vertex_index list). Any other element or property
// is read and left. Refuses, naming the line (ASCII) or byte (binary): a header that is not
// PLY's or never ends, unknown types, rows that are short, long or past the end of the
// file, values that are not numbers, and faces that name vertices the file lacks.
PolygonMesh read_ply(const std::string& path);

// An STL file, binary (80-byte header, a count, 50 bytes a facet; the size must match) or
// ASCII ("solid", facets of "outer loop", three "vertex" lines, "endloop", "endfacet").
// Facet normals are not kept: the triangles' winding gives their normals.
PolygonMesh read_stl(const std::string& path);

} // namespace lantern
