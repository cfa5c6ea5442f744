#include "scene/gltf.h"

#include "core/error.h"
#include "scene/file.h"
#include "scene/transform.h"

#include <tiny_gltf.h>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>

namespace fs = std::filesystem;

namespace lantern {

namespace {

// Images only matter for textures, which we do not use; decoding them would cost time and
// let a broken PNG fail an otherwise usable model.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                const unsigned char*, int, void*) {
    return true;
}

std::string trim(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' '))
        s.pop_back();
    return s;
}

// Problems we can live with; the caller decides whether they are printed or collected.
class Warnings {
  public:
    Warnings(const std::string& path, std::vector<std::string>* sink) : path_(path), sink_(sink) {}
    void operator()(const std::string& message) const {
        if (sink_)
            sink_->push_back(message);
        else
            std::fprintf(stderr, "warning: %s: %s\n", path_.c_str(), message.c_str());
    }

  private:
    const std::string& path_;
    std::vector<std::string>* sink_;
};

tinygltf::Model load_model(const std::string& path, const Warnings& warn) {
    std::string bytes = read_whole_file(path);
    if (bytes.size() > std::numeric_limits<unsigned int>::max())
        throw InputError(path, "", 0, 0, "file is too large for a glTF (over 4 GiB)");

    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(skip_image, nullptr);
    tinygltf::Model model;
    std::string err, warnings;
    std::string base_dir = fs::path(path).parent_path().string();
    // Decide by content, not by name: a renamed .glb still loads, and a .glb without the
    // magic gets a clear message instead of a JSON parse error about binary bytes.
    bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    bool ok;
    if (binary) {
        ok = loader.LoadBinaryFromMemory(&model, &err, &warnings,
                                         reinterpret_cast<const unsigned char*>(bytes.data()),
                                         static_cast<unsigned int>(bytes.size()), base_dir);
    } else if (lowercase_extension(path) == ".glb") {
        throw InputError(path, "", 0, 0, "not a binary glTF file (it does not start with 'glTF')");
    } else {
        ok = loader.LoadASCIIFromString(&model, &err, &warnings, bytes.data(),
                                        static_cast<unsigned int>(bytes.size()), base_dir);
    }
    if (!ok) {
        err = trim(err);
        throw InputError(path, "", 0, 0,
                         "cannot read glTF: " + (err.empty() ? std::string("unknown error") : err));
    }
    if (!trim(warnings).empty()) warn(trim(warnings));
    return model;
}

bool all_finite(const std::vector<double>& values) {
    return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

// Where an accessor's elements are, once every bound has been checked.
struct AccessorData {
    const unsigned char* first = nullptr;
    size_t stride = 0;
    size_t count = 0;
    int component_type = 0;
};

class Importer {
  public:
    Importer(const tinygltf::Model& model, const std::string& path, const Warnings& warn)
        : model_(model), path_(path), warn_(warn), prefix_(fs::path(path).filename().string()),
          material_map_(model.materials.size(), -1) {}

    GltfContent run() {
        std::vector<int> roots = root_nodes();
        walk(roots);
        if (content_.meshes.empty()) {
            if (skipped_primitives_ > 0)
                fail("", "no triangles to import (" + std::to_string(skipped_primitives_) +
                             " primitive(s) of other modes were skipped)");
            fail("", "the scene contains no triangle meshes");
        }
        return std::move(content_);
    }

  private:
    const tinygltf::Model& model_;
    const std::string& path_;
    const Warnings& warn_;
    std::string prefix_;
    std::vector<int> material_map_; // glTF material -> index in content_.materials
    int default_material_ = -1;
    size_t skipped_primitives_ = 0;
    GltfContent content_;

    [[noreturn]] void fail(const std::string& where, const std::string& message) const {
        throw InputError(path_, where, 0, 0, message);
    }

    std::vector<int> root_nodes() const {
        int scene = model_.defaultScene;
        if (scene >= int(model_.scenes.size()))
            fail("scene", "scene " + std::to_string(scene) + " does not exist");
        if (scene < 0 && !model_.scenes.empty()) scene = 0;
        if (scene >= 0) return model_.scenes[size_t(scene)].nodes;
        // No scenes at all: every node that is nobody's child is a root.
        std::vector<bool> is_child(model_.nodes.size(), false);
        for (const tinygltf::Node& node : model_.nodes) {
            for (int child : node.children) {
                if (child >= 0 && size_t(child) < is_child.size()) is_child[size_t(child)] = true;
            }
        }
        std::vector<int> roots;
        for (size_t i = 0; i < model_.nodes.size(); ++i) {
            if (!is_child[i]) roots.push_back(int(i));
        }
        return roots;
    }

    glm::mat4 local_matrix(const tinygltf::Node& node, const std::string& where) const {
        if (!all_finite(node.matrix) || !all_finite(node.translation) ||
            !all_finite(node.rotation) || !all_finite(node.scale))
            fail(where, "transform has non-finite values");
        if (!node.matrix.empty()) {
            if (node.matrix.size() != 16) fail(where + ".matrix", "expected 16 numbers");
            glm::mat4 m;
            for (int i = 0; i < 16; ++i)
                m[i / 4][i % 4] = float(node.matrix[size_t(i)]);
            return m;
        }
        glm::vec3 t(0.0f), s(1.0f);
        glm::quat q(1.0f, 0.0f, 0.0f, 0.0f);
        if (!node.translation.empty()) {
            if (node.translation.size() != 3) fail(where + ".translation", "expected 3 numbers");
            t = glm::vec3(node.translation[0], node.translation[1], node.translation[2]);
        }
        if (!node.rotation.empty()) {
            if (node.rotation.size() != 4) fail(where + ".rotation", "expected 4 numbers");
            // glTF stores x, y, z, w; GLM's constructor takes w first.
            q = glm::quat(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]),
                          float(node.rotation[2]));
            if (!(glm::length(q) > 0.0f)) fail(where + ".rotation", "quaternion is zero");
            q = glm::normalize(q);
        }
        if (!node.scale.empty()) {
            if (node.scale.size() != 3) fail(where + ".scale", "expected 3 numbers");
            s = glm::vec3(node.scale[0], node.scale[1], node.scale[2]);
        }
        return compose_trs(t, glm::mat4_cast(q), s);
    }

    // Depth first with an explicit stack: node chains in a file can be deeper than our
    // call stack, and each node may be reached only once (glTF nodes form a forest), which
    // also rules out cycles and exponential re-instancing.
    void walk(const std::vector<int>& roots) {
        std::vector<bool> visited(model_.nodes.size(), false);
        std::vector<std::pair<int, glm::mat4>> stack;
        for (auto it = roots.rbegin(); it != roots.rend(); ++it)
            stack.emplace_back(*it, glm::mat4(1.0f));
        while (!stack.empty()) {
            auto [index, parent] = stack.back();
            stack.pop_back();
            std::string where = "nodes[" + std::to_string(index) + "]";
            if (index < 0 || size_t(index) >= model_.nodes.size())
                fail(where, "node " + std::to_string(index) + " does not exist (the file has " +
                                std::to_string(model_.nodes.size()) + " nodes)");
            if (visited[size_t(index)])
                fail(where, "node " + std::to_string(index) +
                                " is reached twice (nodes must form a tree, without cycles)");
            visited[size_t(index)] = true;
            const tinygltf::Node& node = model_.nodes[size_t(index)];
            glm::mat4 world = parent * local_matrix(node, where);
            visit(node, where, world);
            for (auto it = node.children.rbegin(); it != node.children.rend(); ++it)
                stack.emplace_back(*it, world);
        }
    }

    void visit(const tinygltf::Node& node, const std::string& where, const glm::mat4& world) {
        if (node.mesh >= 0) {
            if (size_t(node.mesh) >= model_.meshes.size())
                fail(where + ".mesh", "mesh " + std::to_string(node.mesh) + " does not exist");
            add_mesh(size_t(node.mesh), world);
        }
        if (node.camera >= 0 && !content_.camera) add_camera(node, where, world);
        auto light = node.extensions.find("KHR_lights_punctual");
        if (light != node.extensions.end() && light->second.IsObject() &&
            light->second.Has("light") && light->second.Get("light").IsInt())
            add_light(light->second.Get("light").GetNumberAsInt(), where, world);
    }

    void add_camera(const tinygltf::Node& node, const std::string& where, const glm::mat4& world) {
        if (size_t(node.camera) >= model_.cameras.size())
            fail(where + ".camera", "camera " + std::to_string(node.camera) + " does not exist");
        const tinygltf::Camera& camera = model_.cameras[size_t(node.camera)];
        if (camera.type != "perspective") return; // orthographic: keep looking
        double yfov = camera.perspective.yfov;
        if (!(yfov > 0.0 && yfov < glm::pi<double>())) {
            warn_("ignoring camera " + std::to_string(node.camera) +
                  " with a vertical field of view outside (0, pi)");
            return;
        }
        Camera c;
        glm::mat3 basis(world);
        // glTF cameras look down their local -Z with +Y up.
        glm::vec3 direction = basis * glm::vec3(0.0f, 0.0f, -1.0f);
        glm::vec3 up = basis * glm::vec3(0.0f, 1.0f, 0.0f);
        if (!(glm::length(direction) > 0.0f) || !(glm::length(glm::cross(direction, up)) > 0.0f)) {
            warn_("ignoring camera " + std::to_string(node.camera) +
                  " with a degenerate transform");
            return;
        }
        c.position = glm::vec3(world[3]);
        c.direction = glm::normalize(direction);
        c.up = glm::normalize(up);
        c.plane_distance = float(1.0 / std::tan(yfov * 0.5));
        content_.camera = c;
        double aspect = camera.perspective.aspectRatio;
        content_.camera_aspect_ratio =
            (aspect > 0.0 && std::isfinite(aspect)) ? float(aspect) : 0.0f;
    }

    void add_light(int index, const std::string& where, const glm::mat4& world) {
        if (index < 0 || size_t(index) >= model_.lights.size())
            fail(where + ".extensions.KHR_lights_punctual.light",
                 "light " + std::to_string(index) + " does not exist");
        const tinygltf::Light& light = model_.lights[size_t(index)];
        std::string name =
            light.name.empty() ? "light " + std::to_string(index) : "'" + light.name + "'";
        if (light.type != "point") {
            warn_("ignoring " + light.type + " light " + name +
                  " (only point lights are supported)");
            return;
        }
        glm::vec3 color(1.0f);
        if (light.color.size() == 3 && all_finite(light.color))
            color = glm::vec3(light.color[0], light.color[1], light.color[2]);
        float intensity = std::isfinite(light.intensity) ? float(light.intensity) : 0.0f;
        PointLight p;
        p.position = glm::vec3(world[3]);
        // Candela is lm/sr; treating it as W/sr is a unit shortcut we accept for now.
        p.intensity = glm::max(color * intensity, glm::vec3(0.0f));
        content_.point_lights.push_back(p);
    }

    AccessorData accessor(int index, const std::string& where, int type, const char* type_name,
                          std::initializer_list<int> component_types) const {
        std::string acc_name = "accessor " + std::to_string(index);
        if (index < 0 || size_t(index) >= model_.accessors.size())
            fail(where, acc_name + " does not exist (the file has " +
                            std::to_string(model_.accessors.size()) + " accessors)");
        const tinygltf::Accessor& acc = model_.accessors[size_t(index)];
        if (acc.sparse.isSparse) fail(where, acc_name + " is sparse, which is not supported");
        if (acc.type != type) fail(where, "expected " + acc_name + " to have type " + type_name);
        if (std::find(component_types.begin(), component_types.end(), acc.componentType) ==
            component_types.end())
            fail(where,
                 acc_name + " has unsupported component type " + std::to_string(acc.componentType));
        if (acc.bufferView < 0 || size_t(acc.bufferView) >= model_.bufferViews.size())
            fail(where, acc_name + " has no valid bufferView");
        const tinygltf::BufferView& view = model_.bufferViews[size_t(acc.bufferView)];
        std::string view_name = "bufferView " + std::to_string(acc.bufferView);
        if (view.buffer < 0 || size_t(view.buffer) >= model_.buffers.size())
            fail(where, view_name + " refers to a buffer that does not exist");
        const tinygltf::Buffer& buffer = model_.buffers[size_t(view.buffer)];
        if (view.byteOffset > buffer.data.size() ||
            view.byteLength > buffer.data.size() - view.byteOffset)
            fail(where, view_name + " (bytes " + std::to_string(view.byteOffset) + " + " +
                            std::to_string(view.byteLength) + ") lies outside its buffer of " +
                            std::to_string(buffer.data.size()) + " bytes");

        size_t components = size_t(tinygltf::GetNumComponentsInType(uint32_t(acc.type)));
        size_t component_size =
            size_t(tinygltf::GetComponentSizeInBytes(uint32_t(acc.componentType)));
        size_t element = components * component_size;
        size_t stride = view.byteStride == 0 ? element : view.byteStride;
        if (stride < element)
            fail(where, view_name + " has byteStride " + std::to_string(stride) +
                            ", less than the " + std::to_string(element) + "-byte element");
        AccessorData data;
        data.stride = stride;
        data.count = acc.count;
        data.component_type = acc.componentType;
        if (acc.count == 0) return data;
        // The last element must end inside the view; written to avoid overflow.
        bool fits = acc.byteOffset <= view.byteLength &&
                    element <= view.byteLength - acc.byteOffset &&
                    (acc.count - 1) <= (view.byteLength - acc.byteOffset - element) / stride;
        if (!fits)
            fail(where, acc_name + " (" + std::to_string(acc.count) + " elements of " +
                            std::to_string(element) + " bytes, stride " + std::to_string(stride) +
                            ", offset " + std::to_string(acc.byteOffset) + ") does not fit in " +
                            view_name + " of " + std::to_string(view.byteLength) + " bytes");
        data.first = buffer.data.data() + view.byteOffset + acc.byteOffset;
        return data;
    }

    std::vector<glm::vec3> read_positions(int index, const std::string& where) const {
        AccessorData data =
            accessor(index, where, TINYGLTF_TYPE_VEC3, "VEC3", {TINYGLTF_COMPONENT_TYPE_FLOAT});
        std::vector<glm::vec3> positions(data.count);
        for (size_t i = 0; i < data.count; ++i) {
            float xyz[3];
            std::memcpy(xyz, data.first + i * data.stride, sizeof xyz); // may be unaligned
            if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2]))
                fail(where, "position " + std::to_string(i) + " is not finite");
            positions[i] = glm::vec3(xyz[0], xyz[1], xyz[2]);
        }
        return positions;
    }

    std::vector<uint32_t> read_indices(int index, const std::string& where) const {
        AccessorData data =
            accessor(index, where, TINYGLTF_TYPE_SCALAR, "SCALAR",
                     {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                      TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT});
        std::vector<uint32_t> indices(data.count);
        for (size_t i = 0; i < data.count; ++i) {
            const unsigned char* p = data.first + i * data.stride;
            if (data.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
                indices[i] = *p;
            } else if (data.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
                uint16_t v;
                std::memcpy(&v, p, sizeof v);
                indices[i] = v;
            } else {
                std::memcpy(&indices[i], p, sizeof(uint32_t));
            }
        }
        return indices;
    }

    uint32_t material_index(int gltf_material, const std::string& where) {
        if (gltf_material < 0) {
            if (default_material_ < 0) {
                Material m;
                m.name = prefix_ + "/default";
                m.albedo = glm::vec3(0.8f);
                default_material_ = int(content_.materials.size());
                content_.materials.push_back(m);
            }
            return uint32_t(default_material_);
        }
        if (size_t(gltf_material) >= model_.materials.size())
            fail(where, "material " + std::to_string(gltf_material) + " does not exist");
        int& mapped = material_map_[size_t(gltf_material)];
        if (mapped < 0) {
            mapped = int(content_.materials.size());
            content_.materials.push_back(convert_material(size_t(gltf_material)));
        }
        return uint32_t(mapped);
    }

    Material convert_material(size_t index) const {
        const tinygltf::Material& src = model_.materials[index];
        std::string where = "materials[" + std::to_string(index) + "]";
        Material m;
        m.name = prefix_ + "/" + (src.name.empty() ? "material" + std::to_string(index) : src.name);
        const std::vector<double>& base = src.pbrMetallicRoughness.baseColorFactor;
        if (base.size() >= 3) {
            if (!all_finite(base)) fail(where, "baseColorFactor is not finite");
            m.albedo = glm::clamp(glm::vec3(base[0], base[1], base[2]), 0.0f, 1.0f);
        }
        if (src.emissiveFactor.size() == 3) {
            if (!all_finite(src.emissiveFactor)) fail(where, "emissiveFactor is not finite");
            float strength = 1.0f;
            auto ext = src.extensions.find("KHR_materials_emissive_strength");
            if (ext != src.extensions.end() && ext->second.Has("emissiveStrength") &&
                ext->second.Get("emissiveStrength").IsNumber()) {
                double s = ext->second.Get("emissiveStrength").GetNumberAsDouble();
                if (!std::isfinite(s) || s < 0.0) fail(where, "emissiveStrength is invalid");
                strength = float(s);
            }
            glm::vec3 e(src.emissiveFactor[0], src.emissiveFactor[1], src.emissiveFactor[2]);
            m.emission = glm::max(e, glm::vec3(0.0f)) * strength;
        }
        m.two_sided = src.doubleSided;
        return m;
    }

    void add_mesh(size_t mesh_index, const glm::mat4& world) {
        const tinygltf::Mesh& mesh = model_.meshes[mesh_index];
        for (size_t p = 0; p < mesh.primitives.size(); ++p) {
            const tinygltf::Primitive& prim = mesh.primitives[p];
            std::string where =
                "meshes[" + std::to_string(mesh_index) + "].primitives[" + std::to_string(p) + "]";
            if (prim.mode != -1 && prim.mode != TINYGLTF_MODE_TRIANGLES) {
                warn_("skipping " + where + " with mode " + std::to_string(prim.mode) +
                      " (only triangles are supported)");
                ++skipped_primitives_;
                continue;
            }
            auto position = prim.attributes.find("POSITION");
            if (position == prim.attributes.end())
                fail(where, "primitive has no POSITION attribute");

            TriangleMesh out;
            out.positions = read_positions(position->second, where + ".attributes.POSITION");
            if (prim.indices >= 0) {
                out.indices = read_indices(prim.indices, where + ".indices");
            } else {
                out.indices.resize(out.positions.size());
                for (size_t i = 0; i < out.indices.size(); ++i)
                    out.indices[i] = uint32_t(i);
            }
            if (out.indices.size() % 3 != 0)
                fail(where,
                     std::to_string(out.indices.size()) + " indices do not make whole triangles");
            for (size_t i = 0; i < out.indices.size(); ++i) {
                if (out.indices[i] >= out.positions.size())
                    fail(where + ".indices",
                         "index " + std::to_string(i) + " is " + std::to_string(out.indices[i]) +
                             ", but there are only " + std::to_string(out.positions.size()) +
                             " vertices");
            }
            if (!transform_mesh(out, world)) fail(where, "transformed positions are not finite");
            std::string mesh_name =
                mesh.name.empty() ? "mesh" + std::to_string(mesh_index) : mesh.name;
            out.name = prefix_ + "/" + mesh_name;
            if (mesh.primitives.size() > 1) out.name += "#" + std::to_string(p);
            out.material = material_index(prim.material, where + ".material");
            content_.meshes.push_back(std::move(out));
        }
    }
};

} // namespace

GltfContent import_gltf(const std::string& path, std::vector<std::string>* warnings) {
    Warnings warn(path, warnings);
    tinygltf::Model model = load_model(path, warn);
    return Importer(model, path, warn).run();
}

} // namespace lantern
