// Models from files: glTF (gltf.h) and the common mesh formats — Wavefront OBJ with its
// MTL materials, PLY (ASCII and binary) and STL (ASCII and binary) — as a GltfContent, the
// model IR both a whole-model scene (`lantern render bunny.ply`) and a JSON scene's `mesh`
// shapes take. OBJ is read by tinyobjloader (libtinyobjloader-dev in Debian), PLY and STL
// by Lantern's own readers (scene/mesh_formats.h says why). Faces of any size, concave ones
// included, go through the ear clipping of polygon.h, which reports faces it cannot
// triangulate. Every index is checked against the vertex count and every position, normal
// and texture coordinate for finiteness, so a broken file is an InputError naming the file
// (and the object, face, material or line), never a crash.
#pragma once

#include "scene/gltf.h"

#include <string>
#include <vector>

namespace lantern {

// ".obj", ".ply", ".stl" (any case).
bool is_mesh_file_name(const std::string& path);
// A mesh file or a glTF file.
bool is_model_file_name(const std::string& path);
// "expected .gltf, .glb, .obj, .ply or .stl", for messages.
const char* model_file_types();

// The normals given to OBJ and PLY meshes that have none: the notes' vertex normals, each
// the sum of its faces' normals weighted by the face's angle at the vertex (the default), or
// by the face's area; or none, so that each triangle shades with its own normal. Corners at
// one position share their normal (a uv seam is not a crease). STL files keep their facets.
enum class MeshNormals { angle, area, faces };

// "angle", "area", "faces"; false for anything else.
bool parse_mesh_normals(const std::string& text, MeshNormals& out);

// Vertex normals of a triangle mesh as MeshNormals says (angle or area weighting), shared
// by the corners at one position; a vertex whose faces cancel gets the first face's normal.
std::vector<glm::vec3> vertex_normals(const std::vector<glm::vec3>& positions,
                                      const std::vector<uint32_t>& indices, MeshNormals weighting);

// A mesh file's triangles and materials. OBJ materials become `diffuse` ones: Kd the
// albedo, map_Kd its texture (sRGB, relative to the .mtl), Ke the emission; PLY and STL
// files get one grey material. Warnings (points and lines skipped, faces closed by a fan,
// material properties not used) go to stderr, or into `warnings` when given.
GltfContent import_mesh_file(const std::string& path, std::vector<std::string>* warnings = nullptr,
                             MeshNormals normals = MeshNormals::angle);

// import_gltf or import_mesh_file by the file's extension (glTF ignores `normals`: the
// format says a mesh without normals is drawn flat).
GltfContent import_model(const std::string& path, std::vector<std::string>* warnings = nullptr,
                         MeshNormals normals = MeshNormals::angle);

} // namespace lantern
