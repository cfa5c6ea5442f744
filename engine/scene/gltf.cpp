#include "scene/gltf.h"

#include "core/error.h"
#include "core/memory_budget.h"
#include "scene/camera_animation.h"
#include "scene/file.h"
#include "scene/image_texture.h"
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
#include <array>
#include <map>
#include <tuple>
#include <set>

namespace fs = std::filesystem;

namespace lantern {

namespace {

// Keeps each image's encoded bytes (bits = 0 marks them as such): only the images that
// materials use are decoded, later, each once per use (sRGB colour or linear data), and a
// broken image nobody uses cannot fail an otherwise usable model.
//
// An image in a bufferView is handed over as &buffer.data[byteOffset] and byteLength with
// neither checked against the buffer (tinygltf 2.7), so its bytes are not read here: they are
// copied by copy_buffer_view_images once the view has been checked. Bytes from a file or a
// data URI are tinygltf's own decoded copy, whose size is right.
bool keep_encoded_image(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                        const unsigned char* bytes, int size, void*) {
    if (image->bufferView < 0 && bytes && size > 0) image->image.assign(bytes, bytes + size);
    image->bits = 0;
    return true;
}

// The encoded bytes of every image stored in a bufferView, after checking that the view lies
// inside its buffer (InputError naming the image and the view otherwise).
void copy_buffer_view_images(tinygltf::Model& model, const std::string& path) {
    for (size_t i = 0; i < model.images.size(); ++i) {
        tinygltf::Image& image = model.images[i];
        if (image.bufferView < 0) continue;
        const std::string where = "images[" + std::to_string(i) + "].bufferView";
        if (size_t(image.bufferView) >= model.bufferViews.size())
            throw InputError(path, where, 0, 0,
                             "bufferView " + std::to_string(image.bufferView) +
                                 " does not exist (there are " +
                                 std::to_string(model.bufferViews.size()) + ")");
        const tinygltf::BufferView& view = model.bufferViews[size_t(image.bufferView)];
        const std::string view_name = "bufferView " + std::to_string(image.bufferView);
        if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size())
            throw InputError(path, where, 0, 0, view_name + " names no buffer");
        const std::vector<unsigned char>& data = model.buffers[size_t(view.buffer)].data;
        if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
            throw InputError(path, where, 0, 0,
                             view_name + " (bytes " + std::to_string(view.byteOffset) + " + " +
                                 std::to_string(view.byteLength) + ") reaches past the end of buffer " +
                                 std::to_string(view.buffer) + " (" + std::to_string(data.size()) +
                                 " bytes)");
        image.image.assign(data.begin() + std::ptrdiff_t(view.byteOffset),
                           data.begin() + std::ptrdiff_t(view.byteOffset + view.byteLength));
    }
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

// The GLB container's sizes against the file's, before tinygltf reads it: tinygltf 2.7
// copies a BIN chunk whose declared length runs past the end of the file, reading beyond
// its buffer (found by fuzz_gltf after 7.3 million executions; fuzz/regressions/gltf/).
void check_glb_container(const std::string& bytes, const std::string& path) {
    auto u32 = [&](size_t at) {
        uint32_t v;
        std::memcpy(&v, bytes.data() + at, 4);
        return uint64_t(v);
    };
    auto bad = [&](const std::string& what) {
        throw InputError(path, "", 0, 0, "broken GLB container: " + what);
    };
    if (bytes.size() < 20) bad("shorter than its 12-byte header and one chunk header");
    if (u32(4) != 2) bad("version " + std::to_string(u32(4)) + " (expected 2)");
    const uint64_t length = u32(8);
    if (length > bytes.size() || length < 20)
        bad("the header declares " + std::to_string(length) + " bytes but the file has " +
            std::to_string(bytes.size()));
    const uint64_t json = u32(12);
    if (20 + json > length)
        bad("the JSON chunk (" + std::to_string(json) + " bytes) runs past the end of the file");
    const uint64_t bin_at = 20 + json;
    if (bin_at + 8 <= length) {
        const uint64_t bin = u32(bin_at);
        if (bin_at + 8 + bin > length)
            bad("the chunk after the JSON (" + std::to_string(bin) +
                " bytes) runs past the end of the file");
    }
}

tinygltf::Model load_model(const std::string& path, const Warnings& warn) {
    std::string bytes = read_whole_file(path);
    if (bytes.size() > std::numeric_limits<unsigned int>::max())
        throw InputError(path, "", 0, 0, "file is too large for a glTF (over 4 GiB)");

    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(keep_encoded_image, nullptr);
    tinygltf::Model model;
    std::string err, warnings;
    std::string base_dir = fs::path(path).parent_path().string();
    // Decide by content, not by name: a renamed .glb still loads, and a .glb without the
    // magic gets a clear message instead of a JSON parse error about binary bytes.
    bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    if (!binary && lowercase_extension(path) == ".glb")
        throw InputError(path, "", 0, 0, "not a binary glTF file (it does not start with 'glTF')");
    if (binary) check_glb_container(bytes, path);
    bool ok;
    // tinygltf indexes some arrays with .at(): an accessor whose bufferView the file does not
    // have made it throw std::out_of_range, which ended the process (found by fuzz_gltf
    // after 7.3 million executions; the input is in fuzz/regressions/gltf/).
    try {
        if (binary)
            ok = loader.LoadBinaryFromMemory(&model, &err, &warnings,
                                             reinterpret_cast<const unsigned char*>(bytes.data()),
                                             static_cast<unsigned int>(bytes.size()), base_dir);
        else
            ok = loader.LoadASCIIFromString(&model, &err, &warnings, bytes.data(),
                                            static_cast<unsigned int>(bytes.size()), base_dir);
    } catch (const std::exception& e) {
        throw InputError(path, "", 0, 0,
                         std::string("cannot read glTF: the file refers to something it does not "
                                     "have (tinygltf: ") +
                             e.what() + ")");
    }
    if (!ok) {
        err = trim(err);
        throw InputError(path, "", 0, 0,
                         "cannot read glTF: " + (err.empty() ? std::string("unknown error") : err));
    }
    if (!trim(warnings).empty()) warn(trim(warnings));
    copy_buffer_view_images(model, path);
    return model;
}

bool all_finite(const std::vector<double>& values) {
    return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

class Importer {
  public:
    Importer(const tinygltf::Model& model, const std::string& path, const Warnings& warn)
        : model_(model), path_(path), warn_(warn), prefix_(fs::path(path).filename().string()),
          material_map_(model.materials.size(), -1) {}

    GltfContent run() {
        check_extensions();
        std::vector<int> roots = root_nodes();
        walk(roots);
        read_camera_animation();
        place_meshes();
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
    // A texture reference as the scene sees it: the glTF image, its colour space, the
    // sampler and the uv transform.
    struct SamplerKey {
        int source;
        bool srgb;
        uint32_t wrap_u, wrap_v;
        bool nearest;
        bool mipmaps;
        std::array<float, 6> transform;
        uint32_t uv_set;
        bool operator<(const SamplerKey& o) const {
            return std::tie(source, srgb, wrap_u, wrap_v, nearest, mipmaps, transform, uv_set) <
                   std::tie(o.source, o.srgb, o.wrap_u, o.wrap_v, o.nearest, o.mipmaps,
                            o.transform, o.uv_set);
        }
    };
    // -> index in content_.textures
    std::map<SamplerKey, uint32_t> texture_map_;
    size_t skipped_primitives_ = 0;
    GltfContent content_;
    struct Placement {
        size_t mesh;
        glm::mat4 world;
        bool gpu_instanced;
    };
    std::vector<Placement> placements_; // the meshes the nodes draw, in walk order
    std::vector<int> parent_;           // each node's parent (-1: a root), set by walk
    int camera_node_ = -1;              // the node of content_.camera
    double camera_yfov_ = 0.0;

    [[noreturn]] void fail(const std::string& where, const std::string& message) const {
        throw InputError(path_, where, 0, 0, message);
    }

    // The extensions this importer reads. A required one it does not is an error (the model
    // would render wrongly without it); a used one it does not gets one warning naming all
    // of them, so that nothing is dropped silently.
    void check_extensions() const {
        static const std::set<std::string> implemented = {
            "KHR_lights_punctual", "KHR_materials_emissive_strength", "KHR_materials_ior",
            "KHR_materials_transmission", "KHR_materials_unlit", "KHR_materials_volume",
            "KHR_texture_transform", "EXT_mesh_gpu_instancing", "KHR_materials_clearcoat",
            "KHR_materials_specular", "KHR_materials_sheen"};
        auto list = [](const std::set<std::string>& names) {
            std::string out;
            for (const std::string& n : names)
                out += (out.empty() ? "" : ", ") + n;
            return out;
        };
        for (size_t i = 0; i < model_.extensionsRequired.size(); ++i) {
            const std::string& name = model_.extensionsRequired[i];
            if (!implemented.count(name))
                fail("extensionsRequired[" + std::to_string(i) + "]",
                     "the model requires " + name + ", which Lantern does not implement (it "
                     "implements " + list(implemented) + ")");
        }
        std::set<std::string> ignored;
        for (const std::string& name : model_.extensionsUsed)
            if (!implemented.count(name)) ignored.insert(name);
        if (!ignored.empty())
            warn_("ignoring extension" + std::string(ignored.size() > 1 ? "s " : " ") +
                  list(ignored) + " (not implemented; the model renders without " +
                  (ignored.size() > 1 ? "them)" : "it)"));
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
        const Trs trs = node_trs(node, where);
        return compose_trs(trs.t, glm::mat4_cast(trs.q), trs.s);
    }

    struct Trs {
        glm::vec3 t{0.0f};
        glm::quat q{1.0f, 0.0f, 0.0f, 0.0f};
        glm::vec3 s{1.0f};
    };
    // The translation, rotation and scale of a node without a matrix (finite, checked).
    Trs node_trs(const tinygltf::Node& node, const std::string& where) const {
        Trs trs;
        if (!node.translation.empty()) {
            if (node.translation.size() != 3) fail(where + ".translation", "expected 3 numbers");
            trs.t = glm::vec3(node.translation[0], node.translation[1], node.translation[2]);
        }
        if (!node.rotation.empty()) {
            if (node.rotation.size() != 4) fail(where + ".rotation", "expected 4 numbers");
            // glTF stores x, y, z, w; GLM's constructor takes w first.
            glm::quat q(float(node.rotation[3]), float(node.rotation[0]),
                        float(node.rotation[1]), float(node.rotation[2]));
            if (!(glm::length(q) > 0.0f)) fail(where + ".rotation", "quaternion is zero");
            trs.q = glm::normalize(q);
        }
        if (!node.scale.empty()) {
            if (node.scale.size() != 3) fail(where + ".scale", "expected 3 numbers");
            trs.s = glm::vec3(node.scale[0], node.scale[1], node.scale[2]);
        }
        return trs;
    }

    // Depth first with an explicit stack: node chains in a file can be deeper than our
    // call stack, and each node may be reached only once (glTF nodes form a forest), which
    // also rules out cycles and exponential re-instancing.
    void walk(const std::vector<int>& roots) {
        std::vector<bool> visited(model_.nodes.size(), false);
        parent_.assign(model_.nodes.size(), -1);
        std::vector<std::tuple<int, glm::mat4, int>> stack;
        for (auto it = roots.rbegin(); it != roots.rend(); ++it)
            stack.emplace_back(*it, glm::mat4(1.0f), -1);
        while (!stack.empty()) {
            auto [index, parent, parent_index] = stack.back();
            stack.pop_back();
            std::string where = "nodes[" + std::to_string(index) + "]";
            if (index < 0 || size_t(index) >= model_.nodes.size())
                fail(where, "node " + std::to_string(index) + " does not exist (the file has " +
                                std::to_string(model_.nodes.size()) + " nodes)");
            if (visited[size_t(index)])
                fail(where, "node " + std::to_string(index) +
                                " is reached twice (nodes must form a tree, without cycles)");
            visited[size_t(index)] = true;
            parent_[size_t(index)] = parent_index;
            const tinygltf::Node& node = model_.nodes[size_t(index)];
            glm::mat4 world = parent * local_matrix(node, where);
            const bool had_camera = content_.camera.has_value();
            visit(node, where, world);
            if (!had_camera && content_.camera) camera_node_ = index;
            for (auto it = node.children.rbegin(); it != node.children.rend(); ++it)
                stack.emplace_back(*it, world, index);
        }
    }

    void visit(const tinygltf::Node& node, const std::string& where, const glm::mat4& world) {
        if (node.mesh >= 0) {
            if (size_t(node.mesh) >= model_.meshes.size())
                fail(where + ".mesh", "mesh " + std::to_string(node.mesh) + " does not exist");
            auto gpu = node.extensions.find("EXT_mesh_gpu_instancing");
            if (gpu != node.extensions.end()) {
                for (const glm::mat4& m :
                     gpu_instances(gpu->second, where + ".extensions.EXT_mesh_gpu_instancing"))
                    placements_.push_back({size_t(node.mesh), world * m, true});
            } else {
                placements_.push_back({size_t(node.mesh), world, false});
            }
        }
        if (node.camera >= 0 && !content_.camera) add_camera(node, where, world);
        auto light = node.extensions.find("KHR_lights_punctual");
        if (light != node.extensions.end() && light->second.IsObject() &&
            light->second.Has("light") && light->second.Get("light").IsInt())
            add_light(light->second.Get("light").GetNumberAsInt(), where, world);
    }

    // EXT_mesh_gpu_instancing: the node's mesh drawn once per element of its TRANSLATION,
    // ROTATION and SCALE accessors (each optional, all of one count), in the node's space.
    std::vector<glm::mat4> gpu_instances(const tinygltf::Value& ext, const std::string& where) const {
        if (!ext.IsObject() || !ext.Has("attributes") || !ext.Get("attributes").IsObject())
            fail(where, "expected an object with \"attributes\"");
        const tinygltf::Value& attributes = ext.Get("attributes");
        auto accessor = [&](const char* name) -> int {
            if (!attributes.Has(name)) return -1;
            if (!attributes.Get(name).IsInt())
                fail(where + ".attributes." + name, "expected an accessor index");
            return attributes.Get(name).GetNumberAsInt();
        };
        const int t = accessor("TRANSLATION"), r = accessor("ROTATION"), sc = accessor("SCALE");
        std::vector<glm::vec3> translations, scales;
        std::vector<glm::vec4> rotations;
        const std::string at = where + ".attributes.";
        if (t >= 0) translations = read_vectors<3>(read_numbers(t, at + "TRANSLATION", {{TINYGLTF_TYPE_VEC3, "VEC3"}}, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false), at + "TRANSLATION", "translation");
        if (sc >= 0) scales = read_vectors<3>(read_numbers(sc, at + "SCALE", {{TINYGLTF_TYPE_VEC3, "VEC3"}}, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false), at + "SCALE", "scale");
        if (r >= 0)
            rotations = read_vectors<4>(
                read_numbers(r, at + "ROTATION", {{TINYGLTF_TYPE_VEC4, "VEC4"}},
                             {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE,
                              TINYGLTF_COMPONENT_TYPE_SHORT},
                             true),
                at + "ROTATION", "rotation");
        size_t count = std::max({translations.size(), scales.size(), rotations.size()});
        for (auto [name, n] : {std::pair<const char*, size_t>{"TRANSLATION", translations.size()},
                               {"ROTATION", rotations.size()}, {"SCALE", scales.size()}})
            if (attributes.Has(name) && n != count)
                fail(at + name, std::to_string(n) + " elements where another attribute has " +
                                    std::to_string(count));
        std::vector<glm::mat4> out;
        out.reserve(count);
        for (size_t i = 0; i < count; ++i) {
            glm::vec3 tr = translations.empty() ? glm::vec3(0.0f) : translations[i];
            glm::vec3 scale = scales.empty() ? glm::vec3(1.0f) : scales[i];
            glm::quat q(1.0f, 0.0f, 0.0f, 0.0f);
            if (!rotations.empty()) q = glm::quat(rotations[i].w, rotations[i].x, rotations[i].y, rotations[i].z);
            if (glm::length(q) > 0.0f) q = glm::normalize(q);
            out.push_back(compose_trs(tr, glm::mat4_cast(q), scale));
        }
        return out;
    }

    // Meshes drawn once are placed in the world as they are read; a mesh that several nodes
    // draw, or that EXT_mesh_gpu_instancing draws, is read once, in its own space, and
    // instanced (a mirroring placement gets a world-space copy: scene/transform.h).
    void place_meshes() {
        std::vector<size_t> uses(model_.meshes.size(), 0);
        std::vector<bool> gpu(model_.meshes.size(), false);
        for (const Placement& p : placements_) {
            uses[p.mesh] += 1;
            if (p.gpu_instanced) gpu[p.mesh] = true;
        }
        std::vector<std::vector<uint32_t>> read(model_.meshes.size());
        std::vector<bool> done(model_.meshes.size(), false);
        for (const Placement& p : placements_) {
            if (uses[p.mesh] == 1 && !gpu[p.mesh]) {
                add_mesh(p.mesh, p.world, false);
                continue;
            }
            if (!done[p.mesh]) {
                size_t first = content_.meshes.size();
                add_mesh(p.mesh, glm::mat4(1.0f), true);
                for (size_t k = first; k < content_.meshes.size(); ++k)
                    read[p.mesh].push_back(uint32_t(k));
                done[p.mesh] = true;
            }
            for (uint32_t k : read[p.mesh])
                content_.instances.push_back(MeshInstance{k, p.world});
        }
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
        std::optional<Camera> c = camera_from(world, yfov);
        if (!c) {
            warn_("ignoring camera " + std::to_string(node.camera) +
                  " with a degenerate transform");
            return;
        }
        camera_yfov_ = yfov;
        content_.camera = *c;
        double aspect = camera.perspective.aspectRatio;
        content_.camera_aspect_ratio =
            (aspect > 0.0 && std::isfinite(aspect)) ? float(aspect) : 0.0f;
    }

    // The camera a glTF camera node with world matrix `world` sees (glTF cameras look down
    // their local -Z with +Y up); none when the transform is degenerate.
    static std::optional<Camera> camera_from(const glm::mat4& world, double yfov) {
        glm::mat3 basis(world);
        glm::vec3 direction = basis * glm::vec3(0.0f, 0.0f, -1.0f);
        glm::vec3 up = basis * glm::vec3(0.0f, 1.0f, 0.0f);
        if (!(glm::length(direction) > 0.0f) || !(glm::length(glm::cross(direction, up)) > 0.0f))
            return std::nullopt;
        Camera c;
        c.position = glm::vec3(world[3]);
        c.direction = glm::normalize(direction);
        c.up = glm::normalize(up);
        c.plane_distance = float(1.0 / std::tan(yfov * 0.5));
        return c;
    }

    // The first animation whose channels move the camera's node or one of its ancestors
    // (translation, rotation, scale), sampled at every frame of its length at
    // CameraAnimation::fps (scene/camera_animation.h interpolates).
    void read_camera_animation() {
        if (camera_node_ < 0) return;
        std::vector<int> chain; // root first
        for (int n = camera_node_; n >= 0; n = parent_[size_t(n)]) chain.insert(chain.begin(), n);
        auto trs_path = [](const std::string& p) {
            return p == "translation" ? 0 : p == "rotation" ? 1 : p == "scale" ? 2 : -1;
        };
        auto moves_camera = [&](const tinygltf::AnimationChannel& ch) {
            return trs_path(ch.target_path) >= 0 &&
                   std::find(chain.begin(), chain.end(), ch.target_node) != chain.end();
        };
        int chosen = -1;
        for (size_t a = 0; a < model_.animations.size(); ++a) {
            const auto& channels = model_.animations[a].channels;
            if (std::any_of(channels.begin(), channels.end(), moves_camera)) {
                if (chosen < 0) {
                    chosen = int(a);
                } else {
                    warn_("animation " + std::to_string(a) + " also moves the camera; using " +
                          "animation " + std::to_string(chosen) + " only");
                    break;
                }
            }
        }
        if (chosen < 0) return;
        const tinygltf::Animation& anim = model_.animations[size_t(chosen)];
        const std::string at = "animations[" + std::to_string(chosen) + "]";
        std::map<int, std::array<std::optional<KeyTrack>, 3>> tracks;
        float duration = 0.0f;
        for (size_t c = 0; c < anim.channels.size(); ++c) {
            const tinygltf::AnimationChannel& ch = anim.channels[c];
            if (!moves_camera(ch)) continue;
            const std::string where = at + ".channels[" + std::to_string(c) + "]";
            if (!model_.nodes[size_t(ch.target_node)].matrix.empty())
                fail(where + ".target.node",
                     "node " + std::to_string(ch.target_node) +
                         " is animated but has a matrix (glTF animates translation, rotation "
                         "and scale)");
            if (ch.sampler < 0 || size_t(ch.sampler) >= anim.samplers.size())
                fail(where + ".sampler", "sampler " + std::to_string(ch.sampler) +
                                             " does not exist");
            KeyTrack track = read_track(anim.samplers[size_t(ch.sampler)],
                                        at + ".samplers[" + std::to_string(ch.sampler) + "]",
                                        trs_path(ch.target_path));
            duration = std::max(duration, track.times.back());
            tracks[ch.target_node][size_t(trs_path(ch.target_path))] = std::move(track);
        }
        CameraAnimation out;
        const double frames = std::ceil(double(duration) * out.fps - 1e-3) + 1.0;
        if (!(frames <= double(kMaxAnimationFrames)))
            fail(at, "the animation lasts " + std::to_string(duration) + " s, more than " +
                         std::to_string(kMaxAnimationFrames) + " frames at " +
                         std::to_string(int(out.fps)) + " fps");
        for (uint32_t f = 0; f < uint32_t(frames); ++f) {
            const float t = float(f) / out.fps;
            glm::mat4 world(1.0f);
            for (int n : chain) {
                const tinygltf::Node& node = model_.nodes[size_t(n)];
                const std::string where = "nodes[" + std::to_string(n) + "]";
                auto it = tracks.find(n);
                if (it == tracks.end()) {
                    world = world * local_matrix(node, where);
                    continue;
                }
                Trs trs = node_trs(node, where);
                const auto& [tt, tr, ts] = it->second;
                if (tt) trs.t = glm::vec3(sample_track(*tt, t));
                if (tr) {
                    const glm::vec4 q = sample_track(*tr, t);
                    trs.q = glm::quat(q.w, q.x, q.y, q.z);
                }
                if (ts) trs.s = glm::vec3(sample_track(*ts, t));
                world = world * compose_trs(trs.t, glm::mat4_cast(trs.q), trs.s);
            }
            std::optional<Camera> camera = camera_from(world, camera_yfov_);
            if (!camera)
                fail(at, "at frame " + std::to_string(f) + " (" + std::to_string(t) +
                             " s) the camera's transform is degenerate");
            out.cameras.push_back(*camera);
        }
        content_.camera_animation = std::move(out);
    }

    // A sampler's keys: times (SCALAR float, finite, strictly increasing) and values (VEC3
    // float for translation and scale; VEC4 float or normalized integers for rotation), three
    // values per key for CUBICSPLINE.
    KeyTrack read_track(const tinygltf::AnimationSampler& sampler, const std::string& where,
                        int path) const {
        KeyTrack track;
        track.rotation = path == 1;
        if (sampler.interpolation == "STEP")
            track.interpolation = KeyInterpolation::step;
        else if (sampler.interpolation == "CUBICSPLINE")
            track.interpolation = KeyInterpolation::cubic_spline;
        else if (sampler.interpolation != "LINEAR" && !sampler.interpolation.empty())
            fail(where + ".interpolation", "unknown interpolation '" + sampler.interpolation +
                                               "' (expected LINEAR, STEP or CUBICSPLINE)");
        const std::vector<glm::vec<1, float>> times = read_vectors<1>(
            read_numbers(sampler.input, where + ".input", {{TINYGLTF_TYPE_SCALAR, "SCALAR"}},
                         {TINYGLTF_COMPONENT_TYPE_FLOAT}, false),
            where + ".input", "key time");
        if (times.empty()) fail(where + ".input", "the sampler has no keys");
        for (size_t i = 0; i < times.size(); ++i) {
            if (i > 0 && !(times[i].x > times[i - 1].x))
                fail(where + ".input", "key time " + std::to_string(i) + " (" +
                                           std::to_string(times[i].x) +
                                           " s) is not after the one before");
            track.times.push_back(times[i].x);
        }
        if (track.rotation) {
            for (const glm::vec4& q : read_vectors<4>(
                     read_numbers(sampler.output, where + ".output", {{TINYGLTF_TYPE_VEC4, "VEC4"}},
                                  {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE,
                                   TINYGLTF_COMPONENT_TYPE_SHORT},
                                  true),
                     where + ".output", "rotation"))
                track.values.push_back(q);
        } else {
            for (const glm::vec3& v : read_vectors<3>(
                     read_numbers(sampler.output, where + ".output", {{TINYGLTF_TYPE_VEC3, "VEC3"}},
                                  {TINYGLTF_COMPONENT_TYPE_FLOAT}, false),
                     where + ".output", path == 0 ? "translation" : "scale"))
                track.values.push_back(glm::vec4(v, 0.0f));
        }
        const size_t expected =
            track.times.size() * (track.interpolation == KeyInterpolation::cubic_spline ? 3 : 1);
        if (track.values.size() != expected)
            fail(where + ".output", std::to_string(track.values.size()) + " values for " +
                                        std::to_string(track.times.size()) + " keys (expected " +
                                        std::to_string(expected) + ")");
        return track;
    }

    void add_light(int index, const std::string& where, const glm::mat4& world) {
        if (index < 0 || size_t(index) >= model_.lights.size())
            fail(where + ".extensions.KHR_lights_punctual.light",
                 "light " + std::to_string(index) + " does not exist");
        const tinygltf::Light& light = model_.lights[size_t(index)];
        std::string name =
            light.name.empty() ? "light " + std::to_string(index) : "'" + light.name + "'";
        PointLight p;
        if (light.type == "point") {
            p.type = LightType::point;
        } else if (light.type == "spot") {
            p.type = LightType::spot;
        } else if (light.type == "directional") {
            p.type = LightType::directional;
        } else {
            warn_("ignoring " + light.type + " light " + name +
                  " (expected point, spot or directional)");
            return;
        }
        glm::vec3 color(1.0f);
        if (light.color.size() == 3 && all_finite(light.color))
            color = glm::vec3(light.color[0], light.color[1], light.color[2]);
        float intensity = std::isfinite(light.intensity) ? float(light.intensity) : 0.0f;
        p.position = glm::vec3(world[3]);
        // Candela (lux for directional lights) taken as W/sr (W/m²): a unit shortcut.
        p.intensity = glm::max(color * intensity, glm::vec3(0.0f));
        if (p.type != LightType::point) {
            // Spot and directional lights shine down their node's local -Z.
            glm::vec3 d = glm::mat3(world) * glm::vec3(0.0f, 0.0f, -1.0f);
            float length = glm::length(d);
            if (!(length > 0.0f) || !std::isfinite(length)) {
                warn_("ignoring " + light.type + " light " + name +
                      " with a degenerate transform");
                return;
            }
            p.direction = d / length;
        }
        if (p.type == LightType::spot) {
            // glTF fades from the inner to the outer cone; we keep the outer one, hard.
            double outer = light.spot.outerConeAngle;
            if (!std::isfinite(outer) || outer <= 0.0 || outer > glm::half_pi<double>()) {
                warn_("spot light " + name +
                      ": outerConeAngle outside (0, pi/2], using the default pi/4");
                outer = glm::quarter_pi<double>();
            }
            p.cone_cos = float(std::cos(outer));
        }
        content_.point_lights.push_back(p);
    }

    // The bytes of bufferView `index`, checked against its buffer; `where` and `owner` name
    // the place that refers to it.
    std::pair<const unsigned char*, size_t> view_bytes(int index, const std::string& where,
                                                       const std::string& owner) const {
        if (index < 0 || size_t(index) >= model_.bufferViews.size())
            fail(where, owner + " has no valid bufferView (" + std::to_string(index) + ")");
        const tinygltf::BufferView& view = model_.bufferViews[size_t(index)];
        std::string view_name = "bufferView " + std::to_string(index);
        if (view.buffer < 0 || size_t(view.buffer) >= model_.buffers.size())
            fail(where, view_name + " refers to a buffer that does not exist");
        const tinygltf::Buffer& buffer = model_.buffers[size_t(view.buffer)];
        if (view.byteOffset > buffer.data.size() ||
            view.byteLength > buffer.data.size() - view.byteOffset)
            fail(where, view_name + " (bytes " + std::to_string(view.byteOffset) + " + " +
                            std::to_string(view.byteLength) + ") lies outside its buffer of " +
                            std::to_string(buffer.data.size()) + " bytes");
        return {buffer.data.data() + view.byteOffset, view.byteLength};
    }

    // One component at p, as glTF defines its value: integers normalized to [0, 1] (unsigned)
    // or [-1, 1] (signed) when `normalize`, else their value.
    static double component(const unsigned char* p, int type, bool normalize) {
        switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            int8_t c;
            std::memcpy(&c, p, 1);
            return normalize ? std::max(double(c) / 127.0, -1.0) : double(c);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return normalize ? double(*p) / 255.0 : double(*p);
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            int16_t c;
            std::memcpy(&c, p, 2);
            return normalize ? std::max(double(c) / 32767.0, -1.0) : double(c);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            uint16_t c;
            std::memcpy(&c, p, 2);
            return normalize ? double(c) / 65535.0 : double(c);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            uint32_t c;
            std::memcpy(&c, p, 4);
            return normalize ? double(c) / 4294967295.0 : double(c);
        }
        default: {
            float c;
            std::memcpy(&c, p, 4); // may be unaligned
            return double(c);
        }
        }
    }

    // An accessor's elements, `components` numbers each (row by row), once every byte range
    // it names has been checked: read from its bufferView, or zeros where it has none, then
    // with its sparse substitutions applied (glTF 2.0 section 3.6.2.3). Integer components
    // are normalized when `normalize` (the texture coordinates and colours, which glTF
    // requires to be normalized when they are integers), else read as their values.
    struct Numbers {
        std::vector<double> values;
        size_t count = 0;
        size_t components = 0;
    };
    Numbers read_numbers(int index, const std::string& where,
                         std::initializer_list<std::pair<int, const char*>> types,
                         std::initializer_list<int> component_types, bool normalize) const {
        std::string acc_name = "accessor " + std::to_string(index);
        if (index < 0 || size_t(index) >= model_.accessors.size())
            fail(where, acc_name + " does not exist (the file has " +
                            std::to_string(model_.accessors.size()) + " accessors)");
        const tinygltf::Accessor& acc = model_.accessors[size_t(index)];
        std::string type_names;
        bool type_ok = false;
        for (const auto& [t, name] : types) {
            type_ok = type_ok || acc.type == t;
            type_names += (type_names.empty() ? "" : " or ") + std::string(name);
        }
        if (!type_ok) fail(where, "expected " + acc_name + " to have type " + type_names);
        if (std::find(component_types.begin(), component_types.end(), acc.componentType) ==
            component_types.end())
            fail(where,
                 acc_name + " has unsupported component type " + std::to_string(acc.componentType));
        Numbers out;
        out.components = size_t(tinygltf::GetNumComponentsInType(uint32_t(acc.type)));
        out.count = acc.count;
        size_t component_size =
            size_t(tinygltf::GetComponentSizeInBytes(uint32_t(acc.componentType)));
        size_t element = out.components * component_size;
        const unsigned char* first = nullptr;
        size_t stride = element;
        if (acc.bufferView >= 0) {
            auto [bytes, length] = view_bytes(acc.bufferView, where, acc_name);
            const tinygltf::BufferView& view = model_.bufferViews[size_t(acc.bufferView)];
            std::string view_name = "bufferView " + std::to_string(acc.bufferView);
            stride = view.byteStride == 0 ? element : view.byteStride;
            if (stride < element)
                fail(where, view_name + " has byteStride " + std::to_string(stride) +
                                ", less than the " + std::to_string(element) + "-byte element");
            // The last element must end inside the view; written to avoid overflow.
            bool fits = acc.count == 0 ||
                        (acc.byteOffset <= length && element <= length - acc.byteOffset &&
                         (acc.count - 1) <= (length - acc.byteOffset - element) / stride);
            if (!fits)
                fail(where, acc_name + " (" + std::to_string(acc.count) + " elements of " +
                                std::to_string(element) + " bytes, stride " +
                                std::to_string(stride) + ", offset " +
                                std::to_string(acc.byteOffset) + ") does not fit in " +
                                view_name + " of " + std::to_string(length) + " bytes");
            first = bytes + acc.byteOffset;
        } else if (!acc.sparse.isSparse && acc.count > 0) {
            fail(where, acc_name + " has no bufferView and is not sparse");
        }
        // Without a view the count is bounded by nothing in the file: charge it first.
        if (acc.count > (uint64_t(1) << 40) / (out.components * sizeof(double)))
            fail(where, acc_name + " declares " + std::to_string(acc.count) + " elements");
        check_memory_budget(uint64_t(acc.count) * out.components * sizeof(double),
                            acc_name + " (" + std::to_string(acc.count) + " elements)", path_,
                            where);
        out.values.assign(out.count * out.components, 0.0);
        if (first) {
            for (size_t i = 0; i < out.count; ++i)
                for (size_t c = 0; c < out.components; ++c)
                    out.values[i * out.components + c] = component(
                        first + i * stride + c * component_size, acc.componentType, normalize);
        }
        if (acc.sparse.isSparse) apply_sparse(acc, acc_name, where, element, component_size,
                                              normalize, out);
        return out;
    }

    void apply_sparse(const tinygltf::Accessor& acc, const std::string& acc_name,
                      const std::string& where, size_t element, size_t component_size,
                      bool normalize, Numbers& out) const {
        const std::string at = where + " (" + acc_name + ".sparse)";
        const auto& sparse = acc.sparse;
        if (sparse.count < 1 || size_t(sparse.count) > acc.count)
            fail(at, "sparse count " + std::to_string(sparse.count) + " must be in [1, " +
                         std::to_string(acc.count) + "]");
        size_t n = size_t(sparse.count);
        int index_type = sparse.indices.componentType;
        if (index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
            index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            fail(at, "sparse indices have component type " + std::to_string(index_type) +
                         " (expected 5121, 5123 or 5125)");
        size_t index_size = size_t(tinygltf::GetComponentSizeInBytes(uint32_t(index_type)));
        // A packed run of n items of `size` bytes at `offset` in view `view`.
        auto run = [&](int view, int offset, size_t size, const char* what) {
            auto [bytes, length] = view_bytes(view, at, std::string("sparse ") + what);
            if (offset < 0 || size_t(offset) > length || n > (length - size_t(offset)) / size)
                fail(at, "sparse " + std::string(what) + " (" + std::to_string(n) + " of " +
                             std::to_string(size) + " bytes at offset " +
                             std::to_string(offset) + ") do not fit in bufferView " +
                             std::to_string(view) + " of " + std::to_string(length) +
                             " bytes");
            return bytes + offset;
        };
        const unsigned char* indices =
            run(sparse.indices.bufferView, sparse.indices.byteOffset, index_size, "indices");
        const unsigned char* values =
            run(sparse.values.bufferView, sparse.values.byteOffset, element, "values");
        double previous = -1.0;
        for (size_t k = 0; k < n; ++k) {
            double i = component(indices + k * index_size, index_type, false);
            if (i <= previous || i >= double(acc.count))
                fail(at, "sparse index " + std::to_string(k) + " is " +
                             std::to_string(uint64_t(i)) +
                             (i <= previous ? ", not greater than the one before"
                                            : ", past the accessor's " +
                                                  std::to_string(acc.count) + " elements"));
            previous = i;
            for (size_t c = 0; c < out.components; ++c)
                out.values[size_t(i) * out.components + c] =
                    component(values + k * element + c * component_size, acc.componentType,
                              normalize);
        }
    }

    // The accessor's elements as float vectors of N components, each finite.
    template <int N>
    std::vector<glm::vec<N, float>> read_vectors(const Numbers& numbers, const std::string& where,
                                                 const char* what) const {
        std::vector<glm::vec<N, float>> out(numbers.count, glm::vec<N, float>(1.0f));
        for (size_t i = 0; i < numbers.count; ++i) {
            for (size_t c = 0; c < numbers.components && c < size_t(N); ++c) {
                double x = numbers.values[i * numbers.components + c];
                if (!std::isfinite(x) || std::abs(x) > 3.4e38)
                    fail(where, std::string(what) + " " + std::to_string(i) + " is not finite");
                out[i][int(c)] = float(x);
            }
        }
        return out;
    }

    std::vector<glm::vec3> read_positions(int index, const std::string& where) const {
        return read_vectors<3>(read_numbers(index, where, {{TINYGLTF_TYPE_VEC3, "VEC3"}},
                                            {TINYGLTF_COMPONENT_TYPE_FLOAT}, false),
                               where, "position");
    }

    std::vector<glm::vec3> read_normals(int index, const std::string& where) const {
        return read_vectors<3>(read_numbers(index, where, {{TINYGLTF_TYPE_VEC3, "VEC3"}},
                                            {TINYGLTF_COMPONENT_TYPE_FLOAT}, false),
                               where, "normal");
    }

    // Floats, or unsigned bytes and shorts normalized to [0, 1], as glTF allows.
    std::vector<glm::vec2> read_uvs(int index, const std::string& where) const {
        return read_vectors<2>(
            read_numbers(index, where, {{TINYGLTF_TYPE_VEC2, "VEC2"}},
                         {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                          TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                         true),
            where, "texture coordinate");
    }

    // COLOR_0: RGB (alpha 1) or RGBA, floats or normalized unsigned bytes and shorts; linear.
    std::vector<glm::vec4> read_colors(int index, const std::string& where) const {
        return read_vectors<4>(
            read_numbers(index, where, {{TINYGLTF_TYPE_VEC3, "VEC3"}, {TINYGLTF_TYPE_VEC4, "VEC4"}},
                         {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                          TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                         true),
            where, "colour");
    }

    std::vector<uint32_t> read_indices(int index, const std::string& where) const {
        Numbers numbers =
            read_numbers(index, where, {{TINYGLTF_TYPE_SCALAR, "SCALAR"}},
                         {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                          TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                         false);
        std::vector<uint32_t> indices(numbers.count);
        for (size_t i = 0; i < numbers.count; ++i)
            indices[i] = uint32_t(numbers.values[i]);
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

    // A number from a material extension, or `fallback` when it is absent; `where` names
    // it when it is not a finite number within [min, max].
    double extension_number(const tinygltf::Material& src, const char* extension,
                            const char* key, double fallback, double min, double max,
                            const std::string& where) const {
        auto ext = src.extensions.find(extension);
        if (ext == src.extensions.end() || !ext->second.IsObject() || !ext->second.Has(key))
            return fallback;
        const tinygltf::Value& v = ext->second.Get(key);
        double x = v.IsNumber() ? v.GetNumberAsDouble() : std::nan("");
        if (!std::isfinite(x) || x < min || x > max)
            fail(where + ".extensions." + extension + "." + key,
                 std::string(key) + " must be a number in [" + std::to_string(min) + ", " +
                     std::to_string(max) + "]");
        return x;
    }

    // An RGB factor of a material extension, each component in [0, max].
    glm::vec3 extension_color(const tinygltf::Material& src, const char* extension, const char* key,
                              glm::vec3 fallback, double max, const std::string& where) const {
        auto ext = src.extensions.find(extension);
        if (ext == src.extensions.end() || !ext->second.IsObject() || !ext->second.Has(key))
            return fallback;
        const tinygltf::Value& c = ext->second.Get(key);
        const std::string at = where + ".extensions." + extension + "." + key;
        if (!c.IsArray() || c.ArrayLen() != 3) fail(at, "expected an array of 3 numbers");
        glm::vec3 out;
        for (int k = 0; k < 3; ++k) {
            double x = c.Get(k).IsNumber() ? c.Get(k).GetNumberAsDouble() : std::nan("");
            if (!std::isfinite(x) || x < 0.0 || x > max)
                fail(at, "expected numbers in [0, " + std::to_string(max) + "]");
            out[k] = float(x);
        }
        return out;
    }

    // A textureInfo inside material extension `extension` (its index, texCoord, own
    // extensions such as KHR_texture_transform, and a normal map's `scale`): the Scene
    // texture, or no_texture when the extension or the key is absent.
    uint32_t extension_texture(const tinygltf::Material& src, const char* extension,
                               const char* key, bool srgb, const std::string& where,
                               float* scale = nullptr) {
        auto ext = src.extensions.find(extension);
        if (ext == src.extensions.end() || !ext->second.IsObject() || !ext->second.Has(key))
            return no_texture;
        const std::string at = where + ".extensions." + extension + "." + key;
        const tinygltf::Value& info = ext->second.Get(key);
        if (!info.IsObject()) fail(at, "expected a textureInfo object");
        auto integer = [&](const char* name, int fallback) {
            if (!info.Has(name)) return fallback;
            const tinygltf::Value& v = info.Get(name);
            if (!v.IsInt() || v.GetNumberAsInt() < 0)
                fail(at + "." + name, "expected an index >= 0");
            return v.GetNumberAsInt();
        };
        if (!info.Has("index")) fail(at, "the textureInfo has no index");
        int index = integer("index", -1);
        int tex_coord = integer("texCoord", 0);
        tinygltf::ExtensionMap extensions;
        if (info.Has("extensions")) {
            const tinygltf::Value& e = info.Get("extensions");
            if (!e.IsObject()) fail(at + ".extensions", "expected an object");
            for (const std::string& name : e.Keys()) extensions.emplace(name, e.Get(name));
        }
        if (scale) {
            *scale = 1.0f;
            if (info.Has("scale")) {
                const tinygltf::Value& v = info.Get("scale");
                double x = v.IsNumber() ? v.GetNumberAsDouble() : std::nan("");
                if (!std::isfinite(x) || std::abs(x) > 1e30)
                    fail(at + ".scale", "expected a finite number");
                *scale = float(x);
            }
        }
        return texture(index, tex_coord, extensions, srgb, at);
    }

    // KHR_materials_specular, _clearcoat and _sheen: their factors and textures (metal_rough's
    // layers, shared/math/bsdf.h).
    void read_layers(const tinygltf::Material& src, const std::string& where, Material& m) {
        m.specular = float(extension_number(src, "KHR_materials_specular", "specularFactor", 1.0,
                                            0.0, 1.0, where));
        m.specular_color = extension_color(src, "KHR_materials_specular", "specularColorFactor",
                                           glm::vec3(1.0f), 1e30, where);
        m.clearcoat = float(extension_number(src, "KHR_materials_clearcoat", "clearcoatFactor",
                                             0.0, 0.0, 1.0, where));
        m.clearcoat_roughness = float(extension_number(
            src, "KHR_materials_clearcoat", "clearcoatRoughnessFactor", 0.0, 0.0, 1.0, where));
        m.sheen_color = extension_color(src, "KHR_materials_sheen", "sheenColorFactor",
                                        glm::vec3(0.0f), 1.0, where);
        m.sheen_roughness = float(extension_number(src, "KHR_materials_sheen",
                                                   "sheenRoughnessFactor", 0.0, 0.0, 1.0, where));
        m.specular_texture =
            extension_texture(src, "KHR_materials_specular", "specularTexture", false, where);
        m.specular_color_texture = extension_texture(src, "KHR_materials_specular",
                                                     "specularColorTexture", true, where);
        m.clearcoat_texture =
            extension_texture(src, "KHR_materials_clearcoat", "clearcoatTexture", false, where);
        m.clearcoat_roughness_texture = extension_texture(
            src, "KHR_materials_clearcoat", "clearcoatRoughnessTexture", false, where);
        m.clearcoat_normal_texture =
            extension_texture(src, "KHR_materials_clearcoat", "clearcoatNormalTexture", false,
                              where, &m.clearcoat_normal_scale);
        m.sheen_color_texture =
            extension_texture(src, "KHR_materials_sheen", "sheenColorTexture", true, where);
        m.sheen_roughness_texture =
            extension_texture(src, "KHR_materials_sheen", "sheenRoughnessTexture", false, where);
    }

    // The sampler of texture `index` (repeat, bilinear and mip-mapped when it has none):
    // glTF's wrapS and wrapT, magFilter nearest or linear, and whether minFilter asks for
    // mip-maps.
    void read_sampler(int index, Texture& t) const {
        int sampler = model_.textures[size_t(index)].sampler;
        if (sampler < 0) return;
        std::string at = "samplers[" + std::to_string(sampler) + "]";
        if (size_t(sampler) >= model_.samplers.size())
            fail("textures[" + std::to_string(index) + "].sampler",
                 "sampler " + std::to_string(sampler) + " does not exist");
        const tinygltf::Sampler& s = model_.samplers[size_t(sampler)];
        auto wrap = [&](int mode, const char* key) {
            if (mode == TINYGLTF_TEXTURE_WRAP_REPEAT) return TextureWrap::repeat;
            if (mode == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE) return TextureWrap::clamp;
            if (mode == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT) return TextureWrap::mirror;
            fail(at + "." + key, "unknown wrap mode " + std::to_string(mode) +
                                     " (expected 10497 repeat, 33071 clamp or 33648 mirrored repeat)");
        };
        t.wrap_u = wrap(s.wrapS, "wrapS");
        t.wrap_v = wrap(s.wrapT, "wrapT");
        t.nearest = s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST;
        // minFilter NEAREST or LINEAR asks for no mip-maps; the *_MIPMAP_* filters (and no
        // minFilter) get them, read trilinearly.
        t.mipmaps = s.minFilter != TINYGLTF_TEXTURE_FILTER_NEAREST &&
                    s.minFilter != TINYGLTF_TEXTURE_FILTER_LINEAR;
    }

    // KHR_texture_transform on a texture reference: sets t's uv transform; returns the
    // texCoord it overrides (or `tex_coord`).
    int read_texture_transform(const tinygltf::ExtensionMap& extensions, int tex_coord,
                               const std::string& where, Texture& t) const {
        auto ext = extensions.find("KHR_texture_transform");
        if (ext == extensions.end()) return tex_coord;
        const std::string at = where + ".extensions.KHR_texture_transform";
        const tinygltf::Value& v = ext->second;
        if (!v.IsObject()) fail(at, "expected an object");
        auto number = [&](const tinygltf::Value& x, const std::string& key) {
            double d = x.IsNumber() ? x.GetNumberAsDouble() : std::nan("");
            if (!std::isfinite(d) || std::abs(d) > 1e6) fail(at + "." + key, "expected a finite number");
            return float(d);
        };
        auto pair = [&](const char* key, glm::vec2 fallback) {
            if (!v.Has(key)) return fallback;
            const tinygltf::Value& a = v.Get(key);
            if (!a.IsArray() || a.ArrayLen() != 2) fail(at + "." + key, "expected an array of 2 numbers");
            return glm::vec2(number(a.Get(0), std::string(key) + "[0]"),
                             number(a.Get(1), std::string(key) + "[1]"));
        };
        glm::vec2 offset = pair("offset", glm::vec2(0.0f));
        glm::vec2 scale = pair("scale", glm::vec2(1.0f));
        float rotation = v.Has("rotation") ? number(v.Get("rotation"), "rotation") : 0.0f;
        uv_transform_from_trs(offset, rotation, scale, t);
        if (v.Has("texCoord")) {
            const tinygltf::Value& c = v.Get("texCoord");
            if (!c.IsInt() || c.GetNumberAsInt() < 0) fail(at + ".texCoord", "expected an index >= 0");
            return c.GetNumberAsInt();
        }
        return tex_coord;
    }

    // The Scene texture of a material's texture reference, decoding its image on first
    // use; no_texture when there is none or it cannot be used (with a warning). References
    // to one image with different samplers or transforms share the decoded texels' source
    // but get a Texture each.
    uint32_t texture(int index, int tex_coord, const tinygltf::ExtensionMap& extensions, bool srgb,
                     const std::string& where) {
        if (index < 0) return no_texture;
        if (size_t(index) >= model_.textures.size())
            fail(where + ".index", "texture " + std::to_string(index) + " does not exist");
        Texture sampled;
        read_sampler(index, sampled);
        tex_coord = read_texture_transform(extensions, tex_coord, where, sampled);
        if (tex_coord > 1) {
            warn_(where + " uses TEXCOORD_" + std::to_string(tex_coord) +
                  "; only TEXCOORD_0 and TEXCOORD_1 are read, so TEXCOORD_0 is used instead");
            tex_coord = 0;
        }
        sampled.uv_set = uint32_t(tex_coord);
        int source = model_.textures[size_t(index)].source;
        if (source < 0) {
            warn_("ignoring " + where + ": texture " + std::to_string(index) +
                  " has no PNG or JPEG source");
            return no_texture;
        }
        std::string at = "images[" + std::to_string(source) + "]";
        if (size_t(source) >= model_.images.size())
            fail("textures[" + std::to_string(index) + "].source",
                 "image " + std::to_string(source) + " does not exist");
        const SamplerKey key{source, srgb, uint32_t(sampled.wrap_u), uint32_t(sampled.wrap_v),
                             sampled.nearest, sampled.mipmaps,
                             {sampled.uv_matrix[0][0], sampled.uv_matrix[0][1],
                              sampled.uv_matrix[1][0], sampled.uv_matrix[1][1],
                              sampled.uv_offset.x, sampled.uv_offset.y},
                             sampled.uv_set};
        auto known = texture_map_.find(key);
        if (known != texture_map_.end()) return known->second;
        // The image decoded once per colour space; a variant copies its texels.
        const Texture* decoded = nullptr;
        for (const auto& [k, i] : texture_map_)
            if (k.source == source && k.srgb == srgb) decoded = &content_.textures[i];
        Texture t;
        if (decoded) {
            t = *decoded;
        } else {
            const tinygltf::Image& image = model_.images[size_t(source)];
            if (image.image.empty())
                fail(at, "image data could not be loaded" +
                             (image.uri.empty() || image.uri.rfind("data:", 0) == 0
                                  ? std::string()
                                  : " (from '" + image.uri + "')"));
            t = decode_image_texture(image.image.data(), image.image.size(), srgb, path_, at);
            t.name = prefix_ + "/" +
                     (image.name.empty() ? "image" + std::to_string(source) : image.name);
        }
        t.wrap_u = sampled.wrap_u;
        t.wrap_v = sampled.wrap_v;
        t.nearest = sampled.nearest;
        t.mipmaps = sampled.mipmaps;
        t.uv_matrix = sampled.uv_matrix;
        t.uv_offset = sampled.uv_offset;
        t.uv_set = sampled.uv_set;
        uint32_t mapped = uint32_t(content_.textures.size());
        content_.textures.push_back(std::move(t));
        texture_map_.emplace(key, mapped);
        return mapped;
    }

    Material convert_material(size_t index) {
        const tinygltf::Material& src = model_.materials[index];
        std::string where = "materials[" + std::to_string(index) + "]";
        Material m;
        m.name = prefix_ + "/" + (src.name.empty() ? "material" + std::to_string(index) : src.name);
        m.type = MaterialType::metal_rough;
        const tinygltf::PbrMetallicRoughness& pbr = src.pbrMetallicRoughness;
        const std::vector<double>& base = pbr.baseColorFactor;
        if (base.size() >= 3) {
            if (!all_finite(base)) fail(where, "baseColorFactor is not finite");
            m.albedo = glm::clamp(glm::vec3(base[0], base[1], base[2]), 0.0f, 1.0f);
            if (base.size() >= 4) m.alpha = std::clamp(float(base[3]), 0.0f, 1.0f);
        }
        if (src.alphaMode == "MASK") {
            m.alpha_mode = AlphaMode::mask;
        } else if (src.alphaMode == "BLEND") {
            m.alpha_mode = AlphaMode::blend;
        } else if (src.alphaMode != "OPAQUE" && !src.alphaMode.empty()) {
            fail(where + ".alphaMode",
                 "unknown alphaMode '" + src.alphaMode + "' (expected OPAQUE, MASK or BLEND)");
        }
        if (!std::isfinite(src.alphaCutoff) || src.alphaCutoff < 0.0)
            fail(where + ".alphaCutoff", "alphaCutoff must be a number >= 0");
        m.alpha_cutoff = float(src.alphaCutoff);
        if (!std::isfinite(pbr.metallicFactor) || !std::isfinite(pbr.roughnessFactor))
            fail(where + ".pbrMetallicRoughness",
                 "metallicFactor or roughnessFactor is not finite");
        m.metallic = std::clamp(float(pbr.metallicFactor), 0.0f, 1.0f);
        m.roughness = std::clamp(float(pbr.roughnessFactor), 0.0f, 1.0f);
        std::string pbr_at = where + ".pbrMetallicRoughness";
        m.base_color_texture = texture(pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                                       pbr.baseColorTexture.extensions, true,
                                       pbr_at + ".baseColorTexture");
        m.metal_rough_texture =
            texture(pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
                    pbr.metallicRoughnessTexture.extensions, false,
                    pbr_at + ".metallicRoughnessTexture");
        m.normal_texture = texture(src.normalTexture.index, src.normalTexture.texCoord,
                                   src.normalTexture.extensions, false, where + ".normalTexture");
        if (!std::isfinite(src.normalTexture.scale))
            fail(where + ".normalTexture.scale", "scale is not finite");
        m.normal_scale = float(src.normalTexture.scale);
        m.emission_texture = texture(src.emissiveTexture.index, src.emissiveTexture.texCoord,
                                     src.emissiveTexture.extensions, true,
                                     where + ".emissiveTexture");
        if (src.emissiveFactor.size() == 3) {
            if (!all_finite(src.emissiveFactor)) fail(where, "emissiveFactor is not finite");
            float strength = float(extension_number(src, "KHR_materials_emissive_strength",
                                                    "emissiveStrength", 1.0, 0.0, 1e30, where));
            glm::vec3 e(src.emissiveFactor[0], src.emissiveFactor[1], src.emissiveFactor[2]);
            m.emission = glm::max(e, glm::vec3(0.0f)) * strength;
        }
        // KHR_materials_ior allows 0 (meaning "no refraction"); our dielectrics need >= 1.
        double ior = extension_number(src, "KHR_materials_ior", "ior", 1.5, 0.0, 1e30, where);
        if (ior < 1.0 || ior > 4.0) {
            warn_(where + ": ior " + std::to_string(ior) + " clamped to [1, 4]");
            ior = std::clamp(ior, 1.0, 4.0);
        }
        m.ior = float(ior);
        read_layers(src, where, m);
        m.transmission = float(extension_number(src, "KHR_materials_transmission",
                                                "transmissionFactor", 0.0, 0.0, 1.0, where));
        // Mostly transmissive materials are glass (tinted by the base colour, as rough as
        // the material says); a little transmission stays a parameter of metal_rough.
        if (m.transmission >= 0.5f) m.type = MaterialType::glass;
        auto transmission = src.extensions.find("KHR_materials_transmission");
        if (transmission != src.extensions.end() && transmission->second.IsObject() &&
            transmission->second.Has("transmissionTexture"))
            warn_(where + ": ignoring transmissionTexture (a material is glass or not by its "
                  "transmissionFactor)");
        // (KHR_materials_volume's thickness, factor or texture, stands in for the distance
        // a rasteriser cannot trace; a ray tracer measures it, so only thickness > 0 is read.)
        // KHR_materials_volume: a transmissive object with a thickness has a volume whose
        // attenuation follows Beer-Lambert (a thickness of 0 is a thin wall: none).
        auto volume = src.extensions.find("KHR_materials_volume");
        if (volume != src.extensions.end() && m.type == MaterialType::glass &&
            extension_number(src, "KHR_materials_volume", "thicknessFactor", 0.0, 0.0, 1e30,
                             where) > 0.0) {
            m.attenuation_distance = float(extension_number(
                src, "KHR_materials_volume", "attenuationDistance",
                std::numeric_limits<double>::infinity(), 1e-30,
                std::numeric_limits<double>::infinity(), where));
            const tinygltf::Value& v = volume->second;
            if (v.Has("attenuationColor")) {
                const tinygltf::Value& c = v.Get("attenuationColor");
                const std::string at = where + ".extensions.KHR_materials_volume.attenuationColor";
                if (!c.IsArray() || c.ArrayLen() != 3) fail(at, "expected an array of 3 numbers");
                for (int k = 0; k < 3; ++k) {
                    double x = c.Get(k).IsNumber() ? c.Get(k).GetNumberAsDouble() : std::nan("");
                    if (!std::isfinite(x) || x < 0.0 || x > 1.0)
                        fail(at, "expected numbers in [0, 1]");
                    m.attenuation_color[k] = float(x);
                }
            }
        }
        // KHR_materials_unlit: the base colour shown as it is, whatever the light: an
        // emitter of the base colour (factor x texture) that reflects nothing.
        if (src.extensions.count("KHR_materials_unlit")) {
            m.type = MaterialType::diffuse;
            m.emission = m.albedo;
            m.emission_texture = m.base_color_texture;
            m.albedo = glm::vec3(0.0f);
            m.base_color_texture = no_texture;
        }
        m.two_sided = src.doubleSided;
        return m;
    }

    // NORMAL, TEXCOORD_0, TEXCOORD_1 and COLOR_0, when present; each must have one element
    // per position.
    void read_vertex_attributes(const tinygltf::Primitive& prim, const std::string& where,
                                TriangleMesh& out) const {
        auto read = [&](const char* name, auto reader, auto& values, const char* what) {
            auto it = prim.attributes.find(name);
            if (it == prim.attributes.end()) return;
            const std::string at = where + ".attributes." + name;
            values = (this->*reader)(it->second, at);
            if (values.size() != out.positions.size())
                fail(at, std::to_string(values.size()) + " " + what + " for " +
                             std::to_string(out.positions.size()) + " positions");
        };
        read("NORMAL", &Importer::read_normals, out.normals, "normals");
        read("TEXCOORD_0", &Importer::read_uvs, out.uvs, "texture coordinates");
        read("TEXCOORD_1", &Importer::read_uvs, out.uvs1, "texture coordinates");
        read("COLOR_0", &Importer::read_colors, out.colors, "colours");
    }

    // Reads the mesh's triangle primitives, placed by `world`, or in its own space when
    // `instanced` (for content_.instances to place).
    void add_mesh(size_t mesh_index, const glm::mat4& world, bool instanced) {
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
            read_vertex_attributes(prim, where, out);
            out.instanced = instanced;
            if (!instanced && !transform_mesh(out, world))
                fail(where, "transformed positions are not finite");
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
