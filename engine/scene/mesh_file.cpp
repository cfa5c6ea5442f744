#include "scene/mesh_file.h"

#include "core/error.h"
#include "core/memory_budget.h"
#include "scene/file.h"
#include "scene/image_texture.h"
#include "scene/mesh_formats.h"
#include "scene/polygon.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
#pragma GCC diagnostic pop

#include <glm/geometric.hpp>

#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>
#include <vector>

namespace fs = std::filesystem;

namespace lantern {

namespace {

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// An OBJ file's MTL libraries, for tinyobjloader: found beside the OBJ, sized against the
// memory budget, and scanned for the materials that give a Kd (tinyobjloader makes a
// missing one black; Lantern's default albedo is 0.8).
class MtlReader : public tinyobj::MaterialReader {
  public:
    MtlReader(const std::string& obj_path, std::set<std::string>& with_kd)
        : dir_(fs::path(obj_path).parent_path()), with_kd_(with_kd) {}

    bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* names, std::string* warn, std::string* err) override {
        const fs::path path = dir_ / name;
        std::error_code ec;
        if (name.empty() || !fs::is_regular_file(path, ec)) {
            if (warn) *warn += "material library '" + name + "' not found beside the file\n";
            return false;
        }
        check_memory_budget(uint64_t(fs::file_size(path, ec)) * 4, "reading the material library",
                            path.string());
        std::ifstream in(path, std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        std::string line, current;
        while (std::getline(text, line)) {
            std::istringstream words(line);
            std::string word;
            words >> word;
            if (word == "newmtl") {
                words >> std::ws;
                std::getline(words, current);
                while (!current.empty() && std::isspace(static_cast<unsigned char>(current.back())))
                    current.pop_back();
            } else if (word == "Kd") {
                with_kd_.insert(current);
            }
        }
        text.clear();
        text.seekg(0);
        tinyobj::LoadMtl(names, materials, &text, warn, err);
        return true;
    }

  private:
    fs::path dir_;
    std::set<std::string>& with_kd_;
};

class MeshImporter {
  public:
    MeshImporter(const std::string& path, std::vector<std::string>* warnings, MeshNormals normals)
        : path_(path), warnings_(warnings), prefix_(fs::path(path).filename().string()), normals_(normals) {}

    GltfContent run() {
        std::error_code ec;
        const uintmax_t size = fs::file_size(path_, ec);
        if (ec || !fs::is_regular_file(path_, ec)) fail("", "cannot open file");
        const std::string ext = lowercase_extension(path_);
        // What the reader and this importer hold at once, per byte of the file at most:
        // tinyobjloader's 12-byte corners for a 2-byte "1 " and our copies; PLY and STL
        // keep the file, their vertices and our triangles.
        check_memory_budget(uint64_t(size) * (ext == ".obj" ? 16 : 6), "importing the mesh file", path_);
        if (ext == ".obj") {
            read_obj();
        } else {
            PolygonMesh mesh = ext == ".ply" ? read_ply(path_) : read_stl(path_);
            add_mesh(mesh, "", material(-1));
        }
        if (skipped_faces_ > 0)
            warn(std::to_string(skipped_faces_) + " face(s) with fewer than three corners are not rendered");
        if (content_.meshes.empty()) fail("", "the file contains no faces to render");
        if (fan_faces_ > 0)
            warn(std::to_string(fan_faces_) +
                 " face(s) are not simple polygons (they cross themselves or are degenerate) "
                 "and were closed by a fan of triangles");
        return std::move(content_);
    }

  private:
    const std::string& path_;
    std::vector<std::string>* warnings_;
    std::string prefix_;
    MeshNormals normals_;
    GltfContent content_;
    std::vector<tinyobj::material_t> obj_materials_;
    std::set<std::string> with_kd_;        // OBJ materials that give a Kd
    std::map<int, uint32_t> material_map_; // file material (-1 the default) -> content_.materials
    size_t fan_faces_ = 0;
    size_t skipped_faces_ = 0;
    size_t mesh_count_ = 0;

    [[noreturn]] void fail(const std::string& where, const std::string& message) const {
        throw InputError(path_, where, 0, 0, message);
    }

    void warn(const std::string& message) const {
        if (warnings_)
            warnings_->push_back(message);
        else
            std::fprintf(stderr, "warning: %s: %s\n", path_.c_str(), message.c_str());
    }

    // The OBJ's shapes (its objects and groups), one PolygonMesh per material a shape uses,
    // in the order the faces first use them, with a vertex for each distinct v/vt/vn corner.
    void read_obj() {
        std::ifstream in(path_, std::ios::binary);
        if (!in) fail("", "cannot open file");
        tinyobj::attrib_t attrib;
        std::vector<tinyobj::shape_t> shapes;
        std::string warnings, error;
        MtlReader mtl(path_, with_kd_);
        const bool ok = tinyobj::LoadObj(&attrib, &shapes, &obj_materials_, &warnings, &error, &in, &mtl,
                                         /*triangulate=*/false, /*default_vcols_fallback=*/false);
        // tinyobjloader's warnings, but for its note on indices out of bounds, which names the
        // line: it goes into the error the index check below gives.
        std::string bounds_line;
        std::istringstream lines(warnings);
        for (std::string line; std::getline(lines, line);) {
            if (line.find("out of bounds") != std::string::npos)
                bounds_line = line.substr(line.find("out of bounds") + 13);
            else if (!line.empty() && line.find("Failed to load material file(s)") == std::string::npos)
                warn(line);
        }
        if (!ok || !error.empty()) {
            while (!error.empty() && std::isspace(static_cast<unsigned char>(error.back())))
                error.pop_back();
            fail("", "cannot read OBJ file: " + (error.empty() ? std::string("tinyobjloader refused it") : error));
        }
        const int positions = int(attrib.vertices.size() / 3);
        const int normals = int(attrib.normals.size() / 3);
        const int uvs = int(attrib.texcoords.size() / 2);
        size_t lines_and_points = 0;
        for (size_t s = 0; s < shapes.size(); ++s) {
            const tinyobj::mesh_t& src = shapes[s].mesh;
            lines_and_points += shapes[s].lines.num_line_vertices.size() + shapes[s].points.indices.size();
            const std::string shape_where = "object " + std::to_string(s) +
                                            (shapes[s].name.empty() ? "" : " ('" + shapes[s].name + "')");
            size_t total = 0;
            for (unsigned char n : src.num_face_vertices)
                total += n;
            // tinyobjloader counts a face's corners in a byte.
            if (total != src.indices.size() || src.material_ids.size() != src.num_face_vertices.size())
                fail(shape_where, "a face has more than 255 corners");
            struct Corner {
                int v, t, n;
                bool operator==(const Corner& o) const { return v == o.v && t == o.t && n == o.n; }
            };
            struct CornerHash {
                size_t operator()(const Corner& c) const {
                    return std::hash<uint64_t>()(uint64_t(uint32_t(c.v)) * 0x9E3779B97F4A7C15ull ^
                                                 uint64_t(uint32_t(c.t)) << 21 ^ uint64_t(uint32_t(c.n)));
                }
            };
            struct Part {
                PolygonMesh mesh;
                std::unordered_map<Corner, uint32_t, CornerHash> vertices;
                size_t with_uv = 0, with_normal = 0;
                std::vector<glm::vec2> uvs;
                std::vector<glm::vec3> normals;
            };
            std::vector<Part> parts;
            std::map<int, size_t> part_of; // material -> parts
            size_t first = 0;
            for (size_t f = 0; f < src.num_face_vertices.size(); ++f) {
                const size_t n = src.num_face_vertices[f];
                int material = src.material_ids[f];
                if (material < -1 || material >= int(obj_materials_.size())) material = -1;
                auto [it, is_new] = part_of.emplace(material, parts.size());
                if (is_new) {
                    parts.emplace_back();
                    parts.back().mesh.material = material;
                    parts.back().mesh.name = shapes[s].name;
                }
                Part& part = parts[it->second];
                part.mesh.face_sizes.push_back(uint32_t(n));
                for (size_t k = first; k < first + n; ++k) {
                    const tinyobj::index_t& c = src.indices[k];
                    if (c.vertex_index < 0 || c.vertex_index >= positions)
                        fail(shape_where, "face " + std::to_string(f) + " refers to vertex " +
                                              std::to_string(int64_t(c.vertex_index) + 1) + ", but there are only " +
                                              std::to_string(positions) + bounds_line);
                    if (c.texcoord_index < -1 || c.texcoord_index >= uvs)
                        fail(shape_where, "face " + std::to_string(f) + " refers to texture coordinate " +
                                              std::to_string(int64_t(c.texcoord_index) + 1) +
                                              ", but there are only " + std::to_string(uvs));
                    if (c.normal_index < -1 || c.normal_index >= normals)
                        fail(shape_where, "face " + std::to_string(f) + " refers to normal " +
                                              std::to_string(int64_t(c.normal_index) + 1) + ", but there are only " +
                                              std::to_string(normals));
                    const Corner key{c.vertex_index, c.texcoord_index, c.normal_index};
                    auto [v, added] = part.vertices.emplace(key, uint32_t(part.mesh.positions.size()));
                    if (added) {
                        const tinyobj::real_t* p = &attrib.vertices[size_t(c.vertex_index) * 3];
                        part.mesh.positions.emplace_back(p[0], p[1], p[2]);
                        if (c.texcoord_index >= 0) {
                            const tinyobj::real_t* t = &attrib.texcoords[size_t(c.texcoord_index) * 2];
                            part.uvs.emplace_back(t[0], t[1]);
                            ++part.with_uv;
                        } else {
                            part.uvs.emplace_back(0.0f);
                        }
                        if (c.normal_index >= 0) {
                            const tinyobj::real_t* q = &attrib.normals[size_t(c.normal_index) * 3];
                            part.normals.emplace_back(q[0], q[1], q[2]);
                            ++part.with_normal;
                        } else {
                            part.normals.emplace_back(0.0f);
                        }
                    }
                    part.mesh.corners.push_back(v->second);
                }
                first += n;
            }
            for (Part& part : parts) {
                const size_t count = part.mesh.positions.size();
                const std::string where = "object " + std::to_string(s) +
                                          (part.mesh.name.empty() ? "" : " ('" + part.mesh.name + "')");
                if (part.with_uv == count)
                    part.mesh.uvs = std::move(part.uvs);
                else if (part.with_uv > 0)
                    warn(where + ": some corners have texture coordinates and some not; none are used");
                if (part.with_normal == count)
                    part.mesh.normals = std::move(part.normals);
                else if (part.with_normal > 0)
                    warn(where + ": some corners have normals and some not; the faces' own are used");
                add_mesh(part.mesh, where, material(part.mesh.material));
            }
        }
        if (lines_and_points > 0)
            warn(std::to_string(lines_and_points) + " line(s) and point(s) are not rendered");
    }

    // A polygon mesh checked (indices, finiteness), its faces triangulated, and its normals
    // made unit, as a TriangleMesh of the content.
    void add_mesh(PolygonMesh& src, const std::string& where, uint32_t material) {
        const size_t index = mesh_count_++;
        TriangleMesh mesh;
        mesh.name = prefix_ + "/" + (src.name.empty() ? "mesh" + std::to_string(index) : src.name);
        for (size_t v = 0; v < src.positions.size(); ++v)
            if (!finite(src.positions[v])) fail(where, "vertex " + std::to_string(v) + " is not finite");
        mesh.positions = std::move(src.positions);
        if (!src.normals.empty()) {
            bool usable = true;
            for (size_t v = 0; v < src.normals.size() && usable; ++v) {
                const glm::vec3 n = src.normals[v];
                const float length = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
                usable = finite(n) && std::isfinite(length) && length > 0.0f;
                if (usable) mesh.normals.push_back(n / length);
            }
            if (!usable) {
                warn((where.empty() ? std::string() : where + ": ") +
                     "normals that are zero or not finite; the faces' own are used");
                mesh.normals.clear();
            }
        }
        for (size_t v = 0; v < src.uvs.size(); ++v) {
            const glm::vec2 t = src.uvs[v];
            if (!std::isfinite(t.x) || !std::isfinite(t.y))
                fail(where, "texture coordinate " + std::to_string(v) + " is not finite");
            // OBJ and PLY put v = 0 at the bottom of the image; Lantern (as glTF) at the top.
            mesh.uvs.emplace_back(t.x, 1.0f - t.y);
        }
        std::vector<uint32_t> corners;
        size_t first = 0;
        for (size_t f = 0; f < src.face_sizes.size(); ++f) {
            const size_t n = src.face_sizes[f];
            if (n > src.corners.size() - first) fail(where, "face " + std::to_string(f) + " is cut short");
            corners.assign(src.corners.begin() + ptrdiff_t(first), src.corners.begin() + ptrdiff_t(first + n));
            first += n;
            if (n < 3) {
                ++skipped_faces_;
                continue;
            }
            for (uint32_t c : corners)
                if (c >= mesh.positions.size())
                    fail(where, "face " + std::to_string(f) + " refers to vertex " + std::to_string(c) +
                                    ", but there are only " + std::to_string(mesh.positions.size()));
            PolygonTriangulation t = triangulate_polygon(mesh.positions, corners);
            if (t.fan_corners) ++fan_faces_;
            mesh.indices.insert(mesh.indices.end(), t.indices.begin(), t.indices.end());
            // The face itself, for subdivision surfaces (scene/subdivision.h).
            mesh.face_sizes.push_back(uint32_t(n));
            mesh.face_corners.insert(mesh.face_corners.end(), corners.begin(), corners.end());
        }
        if (mesh.indices.empty()) return;
        // STL stores facets (its normals are theirs); OBJ and PLY without normals get the
        // notes' vertex normals unless asked for the faces' own.
        if (mesh.normals.empty() && normals_ != MeshNormals::faces && lowercase_extension(path_) != ".stl")
            mesh.normals = vertex_normals(mesh.positions, mesh.indices, normals_);
        mesh.material = material;
        content_.meshes.push_back(std::move(mesh));
    }

    // A file material as a Lantern one, once: OBJ's Kd the albedo (0.8 without one), map_Kd
    // its texture (sRGB, relative to the OBJ), Ke the emission; -1, and PLY and STL, the
    // grey default.
    uint32_t material(int index) {
        auto known = material_map_.find(index);
        if (known != material_map_.end()) return known->second;
        Material m;
        m.type = MaterialType::diffuse;
        m.albedo = glm::vec3(0.8f);
        std::string name = "default";
        if (index >= 0) {
            const tinyobj::material_t& src = obj_materials_[size_t(index)];
            name = src.name;
            const std::string where = "material '" + name + "'";
            if (with_kd_.count(src.name))
                m.albedo = glm::clamp(glm::vec3(src.diffuse[0], src.diffuse[1], src.diffuse[2]), glm::vec3(0.0f),
                                      glm::vec3(1.0f));
            m.emission = glm::max(glm::vec3(src.emission[0], src.emission[1], src.emission[2]), glm::vec3(0.0f));
            if (!std::isfinite(m.albedo.x + m.albedo.y + m.albedo.z) ||
                !std::isfinite(m.emission.x + m.emission.y + m.emission.z))
                fail(where, "colours are not finite");
            if (!src.diffuse_texname.empty()) {
                const fs::path image = fs::path(path_).parent_path() / src.diffuse_texname;
                try {
                    content_.textures.push_back(load_image_texture(image.string(), true));
                } catch (const InputError& e) {
                    fail(where + ".map_Kd", std::string("cannot read its texture: ") + e.what());
                }
                m.base_color_texture = uint32_t(content_.textures.size() - 1);
            }
            if (src.dissolve < 1.0f)
                warn(where + ": opacity " + std::to_string(src.dissolve) + " is not rendered (the surface is opaque)");
        }
        m.name = prefix_ + "/" + name;
        const uint32_t mapped = uint32_t(content_.materials.size());
        content_.materials.push_back(m);
        material_map_.emplace(index, mapped);
        return mapped;
    }
};

} // namespace

bool is_mesh_file_name(const std::string& path) {
    const std::string ext = lowercase_extension(path);
    return ext == ".obj" || ext == ".ply" || ext == ".stl";
}

bool is_model_file_name(const std::string& path) {
    const std::string ext = lowercase_extension(path);
    return ext == ".gltf" || ext == ".glb" || is_mesh_file_name(path);
}

const char* model_file_types() {
    return ".gltf, .glb, .obj, .ply or .stl";
}

bool parse_mesh_normals(const std::string& text, MeshNormals& out) {
    if (text == "angle") out = MeshNormals::angle;
    else if (text == "area") out = MeshNormals::area;
    else if (text == "faces") out = MeshNormals::faces;
    else return false;
    return true;
}

std::vector<glm::vec3> vertex_normals(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices,
                                      MeshNormals weighting) {
    // Corners at one position share a normal: number the distinct positions.
    std::map<std::array<float, 3>, uint32_t> ids;
    std::vector<uint32_t> id_of(positions.size());
    for (size_t v = 0; v < positions.size(); ++v)
        id_of[v] = ids.emplace(std::array<float, 3>{positions[v].x + 0.0f, positions[v].y + 0.0f,
                                                    positions[v].z + 0.0f},
                               uint32_t(ids.size()))
                       .first->second;
    std::vector<glm::dvec3> sum(ids.size(), glm::dvec3(0.0));
    std::vector<glm::dvec3> fallback(ids.size(), glm::dvec3(0.0));
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        const glm::dvec3 p[3] = {positions[indices[t]], positions[indices[t + 1]], positions[indices[t + 2]]};
        const glm::dvec3 cross = glm::cross(p[1] - p[0], p[2] - p[0]); // |cross| = twice the area
        const double length = glm::length(cross);
        if (!(length > 0.0)) continue;
        const glm::dvec3 unit = cross / length;
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
            const double angle = std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
            const uint32_t id = id_of[indices[t + size_t(k)]];
            sum[id] += weighting == MeshNormals::area ? cross : angle * unit;
            if (fallback[id] == glm::dvec3(0.0)) fallback[id] = unit;
        }
    }
    std::vector<glm::vec3> normals(positions.size());
    for (size_t v = 0; v < positions.size(); ++v) {
        const glm::dvec3 s = sum[id_of[v]];
        const double length = glm::length(s);
        glm::dvec3 n = length > 1e-12 ? s / length : fallback[id_of[v]];
        if (n == glm::dvec3(0.0)) n = glm::dvec3(0.0, 0.0, 1.0); // a vertex of degenerate faces only
        normals[v] = glm::vec3(n);
    }
    return normals;
}

GltfContent import_mesh_file(const std::string& path, std::vector<std::string>* warnings, MeshNormals normals) {
    return MeshImporter(path, warnings, normals).run();
}

GltfContent import_model(const std::string& path, std::vector<std::string>* warnings, MeshNormals normals) {
    return is_mesh_file_name(path) ? import_mesh_file(path, warnings, normals) : import_gltf(path, warnings);
}

} // namespace lantern
