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
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

namespace fs = std::filesystem;

namespace lantern {

namespace {

bool finite(const aiVector3D& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// A PLY file's header, checked before Assimp sees it: "ply", then only format, comment,
// obj_info, element and property lines up to "end_header", within the first 64 KiB. Debian's
// Assimp (5.2) loops for ever on a header that never ends (found by fuzz_mesh: a 182-byte
// file); anything else it is left to refuse.
void check_ply_header(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return; // the importer reports it
    std::string head(65536, '\0');
    head.resize(std::fread(head.data(), 1, head.size(), f));
    std::fclose(f);
    size_t pos = 0;
    for (int line = 1;; ++line) {
        const size_t end = head.find('\n', pos);
        if (end == std::string::npos)
            throw InputError(path, "", line, 0,
                             "the PLY header has no end_header line (within its first 64 KiB)");
        std::string text = head.substr(pos, end - pos);
        if (!text.empty() && text.back() == '\r') text.pop_back();
        const std::string word = text.substr(0, text.find(' '));
        if (line == 1) {
            if (text != "ply") throw InputError(path, "", 1, 1, "a PLY file must begin with 'ply'");
        } else if (word == "end_header") {
            return;
        } else if (word != "format" && word != "comment" && word != "obj_info" &&
                   word != "element" && word != "property") {
            throw InputError(path, "", line, 1,
                             "unexpected PLY header line '" + text.substr(0, 40) +
                                 "' (expected format, comment, obj_info, element, property or "
                                 "end_header)");
        }
        pos = end + 1;
    }
}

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
        if (ext == ".ply") check_ply_header(path_);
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
