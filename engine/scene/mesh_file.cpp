#include "scene/mesh_file.h"

#include "core/error.h"
#include "core/memory_budget.h"
#include "scene/file.h"
#include "scene/image_texture.h"
#include "scene/polygon.h"

#include <assimp/Importer.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cctype>
#include <cstdlib>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <vector>

namespace fs = std::filesystem;

namespace lantern {

namespace {

bool finite(const aiVector3D& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// A PLY file checked before Assimp sees it. The header: "ply", then only format, comment,
// obj_info, element and property lines up to "end_header", within the first 64 KiB (Debian's
// Assimp 5.2 loops for ever on a header that never ends: found by fuzz_mesh, a 182-byte
// file). The body: every element row there (a file that declares 10^9 vertices in 2 KB is
// refused here), and every index of a face's vertex list below the vertex count (Assimp's
// PLY reader copies the vertices that faces name without checking the names). ASCII and
// both binary byte orders; what Assimp refuses anyway is left to it.
class PlyCheck {
  public:
    explicit PlyCheck(const std::string& path) : path_(path) {}

    void run() {
        std::FILE* f = std::fopen(path_.c_str(), "rb");
        if (!f) return; // the importer reports it
        std::string head(65536, '\0');
        head.resize(std::fread(head.data(), 1, head.size(), f));
        size_t pos = 0;
        int line = 1;
        for (;; ++line) {
            const size_t end = head.find('\n', pos);
            if (end == std::string::npos) {
                std::fclose(f);
                throw InputError(path_, "", line, 0,
                                 "the PLY header has no end_header line (within its first 64 KiB)");
            }
            std::string text = head.substr(pos, end - pos);
            if (!text.empty() && text.back() == '\r') text.pop_back();
            pos = end + 1;
            const std::string word = text.substr(0, text.find(' '));
            if (line == 1) {
                if (text != "ply") fail(1, "a PLY file must begin with 'ply'");
            } else if (word == "end_header") {
                break;
            } else if (word == "format" || word == "element" || word == "property") {
                header_line(text, line);
            } else if (word != "comment" && word != "obj_info") {
                fail(line, "unexpected PLY header line '" + text.substr(0, 40) +
                               "' (expected format, comment, obj_info, element, property or "
                               "end_header)");
            }
        }
        // The body: the rest of the file.
        std::string body = head.substr(pos);
        char buffer[65536];
        for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;)
            body.append(buffer, n);
        std::fclose(f);
        if (format_.empty()) return; // Assimp refuses a file without a format
        body_line_ = line + 1;
        if (format_ == "ascii")
            check_ascii(body);
        else if (format_ == "binary_little_endian" || format_ == "binary_big_endian")
            check_binary(body, format_ == "binary_big_endian");
    }

  private:
    struct Property {
        std::string name;
        int size = 0;       // bytes of a scalar, or of a list's items
        int count_size = 0; // > 0: a list, whose length has this many bytes
        bool is_float = false;
        bool is_signed = false;
    };
    struct Element {
        std::string name;
        uint64_t count = 0;
        std::vector<Property> properties;
    };

    [[noreturn]] void fail(int line, const std::string& message) const {
        throw InputError(path_, "", line, 0, message);
    }

    static bool type_of(const std::string& t, Property& p, bool count) {
        static const std::map<std::string, std::pair<int, int>> types = {
            // bytes, kind (0 unsigned, 1 signed, 2 float)
            {"char", {1, 1}},   {"int8", {1, 1}},     {"uchar", {1, 0}},  {"uint8", {1, 0}},
            {"short", {2, 1}},  {"int16", {2, 1}},    {"ushort", {2, 0}}, {"uint16", {2, 0}},
            {"int", {4, 1}},    {"int32", {4, 1}},    {"uint", {4, 0}},   {"uint32", {4, 0}},
            {"float", {4, 2}},  {"float32", {4, 2}},  {"double", {8, 2}}, {"float64", {8, 2}}};
        auto it = types.find(t);
        if (it == types.end()) return false;
        if (count) {
            p.count_size = it->second.first;
        } else {
            p.size = it->second.first;
            p.is_float = it->second.second == 2;
            p.is_signed = it->second.second == 1;
        }
        return true;
    }

    void header_line(const std::string& text, int line) {
        std::vector<std::string> w;
        for (size_t i = 0; i < text.size();) {
            size_t j = text.find(' ', i);
            if (j == std::string::npos) j = text.size();
            if (j > i) w.push_back(text.substr(i, j - i));
            i = j + 1;
        }
        if (w[0] == "format") {
            if (w.size() >= 2) format_ = w[1];
        } else if (w[0] == "element") {
            if (w.size() != 3) fail(line, "expected 'element NAME COUNT'");
            Element e;
            e.name = w[1];
            char* end = nullptr;
            e.count = std::strtoull(w[2].c_str(), &end, 10);
            if (w[2].empty() || *end != '\0' || w[2][0] == '-')
                fail(line, "element '" + w[1] + "' has no count");
            elements_.push_back(e);
        } else { // property
            if (elements_.empty()) fail(line, "a property before any element");
            Property p;
            bool ok = w.size() == 3 ? type_of(w[1], p, false)
                      : w.size() == 5 && w[1] == "list"
                          ? type_of(w[2], p, true) && type_of(w[3], p, false) && !p.is_float
                          : false;
            if (!ok) fail(line, "unknown PLY property '" + text.substr(0, 60) + "'");
            p.name = w.back();
            if (p.count_size > 0 && p.is_float) fail(line, "a list's length must be an integer");
            elements_.back().properties.push_back(p);
        }
    }

    uint64_t vertex_count() const {
        for (const Element& e : elements_)
            if (e.name == "vertex") return e.count;
        return 0;
    }

    static bool is_index_list(const Element& e, const Property& p) {
        return e.name == "face" && p.count_size > 0 &&
               (p.name == "vertex_indices" || p.name == "vertex_index");
    }

    void check_index(double index, const Element& e, uint64_t row, int line) const {
        if (!(index >= 0.0) || index >= double(vertex_count()))
            fail(line, "PLY " + e.name + " " + std::to_string(row) + " names vertex " +
                           std::to_string(int64_t(index)) + ", but there are " +
                           std::to_string(vertex_count()) + " vertices");
    }

    // One row a line, as Assimp reads them, with exactly the values its properties need.
    void check_ascii(const std::string& body) const {
        size_t pos = 0;
        int line = body_line_ - 1;
        for (const Element& e : elements_)
            for (uint64_t row = 0; row < e.count; ++row) {
                std::vector<std::string> values;
                while (values.empty()) { // (blank lines hold no row)
                    if (pos >= body.size())
                        fail(line, "the PLY body ends in " + e.name + " " + std::to_string(row) +
                                       " of the " + std::to_string(e.count) +
                                       " its header declares");
                    size_t end = body.find('\n', pos);
                    if (end == std::string::npos) end = body.size();
                    ++line;
                    for (size_t i = pos; i < end;) {
                        while (i < end && std::isspace(static_cast<unsigned char>(body[i]))) ++i;
                        size_t j = i;
                        while (j < end && !std::isspace(static_cast<unsigned char>(body[j]))) ++j;
                        if (j > i) values.push_back(body.substr(i, j - i));
                        i = j;
                    }
                    pos = end + 1;
                }
                size_t k = 0;
                auto next = [&]() -> const std::string& {
                    if (k >= values.size())
                        fail(line, "PLY " + e.name + " " + std::to_string(row) + " has " +
                                       std::to_string(values.size()) +
                                       " values, fewer than its properties need");
                    return values[k++];
                };
                for (const Property& p : e.properties) {
                    if (p.count_size == 0) {
                        next();
                        continue;
                    }
                    const double n = std::strtod(next().c_str(), nullptr);
                    if (!(n >= 0.0) || n > double(values.size()))
                        fail(line, "PLY " + e.name + " " + std::to_string(row) +
                                       " has a list of " + next_count(n) + " items in a line of " +
                                       std::to_string(values.size()) + " values");
                    for (int64_t i = 0; i < int64_t(n); ++i) {
                        const double v = std::strtod(next().c_str(), nullptr);
                        if (is_index_list(e, p)) check_index(v, e, row, line);
                    }
                }
                if (k != values.size())
                    fail(line, "PLY " + e.name + " " + std::to_string(row) + " has " +
                                   std::to_string(values.size()) + " values where its properties need " +
                                   std::to_string(k));
            }
    }

    static std::string next_count(double n) {
        return std::isfinite(n) ? std::to_string(int64_t(n)) : std::string("non-finite");
    }

    void check_binary(const std::string& body, bool big_endian) const {
        size_t pos = 0;
        auto read = [&](const Element& e, uint64_t row, int size, bool is_float,
                        bool is_signed) -> double {
            if (body.size() - pos < size_t(size))
                throw InputError(path_, "", 0, 0,
                                 "the PLY body ends in " + e.name + " " + std::to_string(row) +
                                     " of the " + std::to_string(e.count) +
                                     " its header declares (at byte " + std::to_string(pos) + " of the body)");
            unsigned char b[8];
            for (int k = 0; k < size; ++k)
                b[k] = static_cast<unsigned char>(body[pos + size_t(big_endian ? size - 1 - k : k)]);
            pos += size_t(size);
            uint64_t u = 0;
            for (int k = size - 1; k >= 0; --k)
                u = (u << 8) | b[k];
            if (is_float) {
                if (size == 4) {
                    float x;
                    uint32_t v = uint32_t(u);
                    std::memcpy(&x, &v, 4);
                    return x;
                }
                double x;
                std::memcpy(&x, &u, 8);
                return x;
            }
            if (is_signed && size < 8 && (u >> (8 * size - 1)) != 0) return double(int64_t(u) - (int64_t(1) << (8 * size)));
            return double(u);
        };
        for (const Element& e : elements_)
            for (uint64_t row = 0; row < e.count; ++row)
                for (const Property& p : e.properties) {
                    if (p.count_size == 0) {
                        read(e, row, p.size, p.is_float, p.is_signed);
                        continue;
                    }
                    const double n = read(e, row, p.count_size, false, false);
                    for (int64_t k = 0; k < int64_t(n); ++k) {
                        const double index = read(e, row, p.size, p.is_float, p.is_signed);
                        if (is_index_list(e, p)) check_index(index, e, row, 0);
                    }
                }
    }

    const std::string& path_;
    std::string format_;
    std::vector<Element> elements_;
    int body_line_ = 0;
};

void check_ply(const std::string& path) { PlyCheck(path).run(); }

class MeshImporter {
  public:
    MeshImporter(const std::string& path, std::vector<std::string>* warnings)
        : path_(path), warnings_(warnings), prefix_(fs::path(path).filename().string()) {}

    GltfContent run() {
        std::error_code ec;
        const uintmax_t size = fs::file_size(path_, ec);
        if (ec || !fs::is_regular_file(path_, ec)) fail("", "cannot open file");
        // Assimp holds the file, its own arrays and ours at once: a few times the file.
        check_memory_budget(uint64_t(size) * 4, "importing the mesh file", path_);
        std::string ext = fs::path(path_).extension().string();
        for (char& c : ext)
            c = char(std::tolower(static_cast<unsigned char>(c)));
        if (ext == ".ply") check_ply(path_);
        Assimp::Importer importer;
        // No post-processing: Assimp's steps (ValidateDataStructure, SortByPType) read the
        // vertices that faces name before anything checks the names, and a PLY face naming
        // a vertex past its element's count ended `lantern render` with a bus error (found by
        // fuzz_mesh; fuzz/regressions/mesh/). add_mesh checks every index and skips points
        // and lines itself.
        const aiScene* scene = importer.ReadFile(path_, 0);
        if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode) {
            const std::string error = importer.GetErrorString();
            // What is left once points and lines are sorted out: nothing.
            if (error.find("No meshes remaining") != std::string::npos)
                fail("", "the file contains no faces to render");
            fail("", "cannot read mesh file: " + (error.empty() ? "it holds no scene" : error));
        }
        scene_ = scene;
        walk(scene->mRootNode, aiMatrix4x4());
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
    const aiScene* scene_ = nullptr;
    GltfContent content_;
    std::map<unsigned, uint32_t> material_map_; // Assimp material -> content_.materials
    size_t fan_faces_ = 0;

    [[noreturn]] void fail(const std::string& where, const std::string& message) const {
        throw InputError(path_, where, 0, 0, message);
    }

    void warn(const std::string& message) const {
        if (warnings_)
            warnings_->push_back(message);
        else
            std::fprintf(stderr, "warning: %s: %s\n", path_.c_str(), message.c_str());
    }

    void walk(const aiNode* node, const aiMatrix4x4& parent) {
        const aiMatrix4x4 world = parent * node->mTransformation;
        for (unsigned i = 0; i < node->mNumMeshes; ++i) {
            const unsigned index = node->mMeshes[i];
            if (index >= scene_->mNumMeshes) fail("", "a node refers to a missing mesh");
            add_mesh(*scene_->mMeshes[index], index, world);
        }
        for (unsigned i = 0; i < node->mNumChildren; ++i)
            walk(node->mChildren[i], world);
    }

    void add_mesh(const aiMesh& src, unsigned index, const aiMatrix4x4& world) {
        const std::string where =
            "mesh " + std::to_string(index) +
            (src.mName.length ? " ('" + std::string(src.mName.C_Str()) + "')" : std::string());
        TriangleMesh mesh;
        mesh.name = prefix_ + "/" + (src.mName.length ? src.mName.C_Str() : "mesh" + std::to_string(index));
        aiMatrix3x3 normal_matrix(world);
        normal_matrix.Inverse().Transpose();
        const bool has_normals = src.HasNormals();
        const bool has_uvs = src.HasTextureCoords(0);
        mesh.positions.reserve(src.mNumVertices);
        for (unsigned v = 0; v < src.mNumVertices; ++v) {
            const aiVector3D p = world * src.mVertices[v];
            if (!finite(src.mVertices[v]) || !finite(p))
                fail(where, "vertex " + std::to_string(v) + " is not finite");
            mesh.positions.emplace_back(p.x, p.y, p.z);
        }
        if (has_normals) {
            bool usable = true;
            for (unsigned v = 0; v < src.mNumVertices && usable; ++v) {
                aiVector3D n = normal_matrix * src.mNormals[v];
                const float length = n.Length();
                usable = finite(src.mNormals[v]) && std::isfinite(length) && length > 0.0f;
                if (usable) mesh.normals.emplace_back(n.x / length, n.y / length, n.z / length);
            }
            if (!usable) {
                warn(where + ": normals that are zero or not finite; the faces' own are used");
                mesh.normals.clear();
            }
        }
        if (has_uvs) {
            for (unsigned v = 0; v < src.mNumVertices; ++v) {
                const aiVector3D& t = src.mTextureCoords[0][v];
                if (!std::isfinite(t.x) || !std::isfinite(t.y))
                    fail(where, "texture coordinate " + std::to_string(v) + " is not finite");
                // OBJ and PLY put v = 0 at the bottom of the image; Lantern (as glTF) at the top.
                mesh.uvs.emplace_back(t.x, 1.0f - t.y);
            }
        }
        // A negative-determinant transform mirrors the mesh: keep the faces' winding.
        const bool mirrored = world.Determinant() < 0.0f;
        std::vector<uint32_t> corners;
        for (unsigned f = 0; f < src.mNumFaces; ++f) {
            const aiFace& face = src.mFaces[f];
            if (face.mNumIndices < 3) continue; // sorted out above; a stray one is skipped
            corners.assign(face.mIndices, face.mIndices + face.mNumIndices);
            for (uint32_t c : corners)
                if (c >= src.mNumVertices)
                    fail(where, "face " + std::to_string(f) + " refers to vertex " +
                                    std::to_string(c) + ", but there are only " +
                                    std::to_string(src.mNumVertices));
            PolygonTriangulation t = triangulate_polygon(mesh.positions, corners);
            if (t.fan_corners) ++fan_faces_;
            for (size_t k = 0; k < t.indices.size(); k += 3) {
                mesh.indices.push_back(t.indices[k]);
                mesh.indices.push_back(t.indices[k + (mirrored ? 2 : 1)]);
                mesh.indices.push_back(t.indices[k + (mirrored ? 1 : 2)]);
            }
        }
        if (mesh.indices.empty()) return;
        mesh.material = material(src.mMaterialIndex);
        content_.meshes.push_back(std::move(mesh));
    }

    uint32_t material(unsigned index) {
        auto known = material_map_.find(index);
        if (known != material_map_.end()) return known->second;
        Material m;
        m.type = MaterialType::diffuse;
        m.albedo = glm::vec3(0.8f);
        std::string name = "default";
        // PLY and STL files have no materials (Assimp makes up one, emissive among its
        // colours), nor has an OBJ face before any usemtl: they get the grey default.
        aiString ai_name;
        const aiMaterial* found = index < scene_->mNumMaterials ? scene_->mMaterials[index] : nullptr;
        if (found && found->Get(AI_MATKEY_NAME, ai_name) == AI_SUCCESS && ai_name.length &&
            std::string(ai_name.C_Str()) != AI_DEFAULT_MATERIAL_NAME && lowercase_extension(path_) == ".obj") {
            const aiMaterial& src = *found;
            name = ai_name.C_Str();
            const std::string where = "material '" + name + "'";
            aiColor3D c;
            if (src.Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS)
                m.albedo = glm::clamp(glm::vec3(c.r, c.g, c.b), glm::vec3(0.0f), glm::vec3(1.0f));
            if (src.Get(AI_MATKEY_COLOR_EMISSIVE, c) == AI_SUCCESS)
                m.emission = glm::max(glm::vec3(c.r, c.g, c.b), glm::vec3(0.0f));
            if (!std::isfinite(m.albedo.x + m.albedo.y + m.albedo.z) ||
                !std::isfinite(m.emission.x + m.emission.y + m.emission.z))
                fail(where, "colours are not finite");
            aiString file;
            if (src.GetTexture(aiTextureType_DIFFUSE, 0, &file) == AI_SUCCESS && file.length) {
                fs::path image = fs::path(path_).parent_path() / file.C_Str();
                try {
                    content_.textures.push_back(load_image_texture(image.string(), true));
                } catch (const InputError& e) {
                    fail(where + ".map_Kd", std::string("cannot read its texture: ") + e.what());
                }
                m.base_color_texture = uint32_t(content_.textures.size() - 1);
            }
            float opacity = 1.0f;
            if (src.Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS && opacity < 1.0f)
                warn(where + ": opacity " + std::to_string(opacity) +
                     " is not rendered (the surface is opaque)");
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

GltfContent import_mesh_file(const std::string& path, std::vector<std::string>* warnings) {
    return MeshImporter(path, warnings).run();
}

GltfContent import_model(const std::string& path, std::vector<std::string>* warnings) {
    return is_mesh_file_name(path) ? import_mesh_file(path, warnings) : import_gltf(path, warnings);
}

} // namespace lantern
