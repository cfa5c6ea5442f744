#include "scene/json_scene.h"
#include "scene/json_csg.h"
#include "scene/json_patches.h"

#include "core/error.h"
#include "scene/file.h"
#include "scene/gltf.h"
#include "scene/mesh_file.h"
#include "scene/subdivision.h"
#include "scene/transform.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

namespace fs = std::filesystem;

namespace lantern::scene_json {

namespace {

constexpr const char* shape_types =
    "sphere, quad, triangle, mesh, csg, bezier_patch, nurbs, implicit, bezier_curve";

bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

class ShapeReader {
  public:
    ShapeReader(const std::string& base_dir, Scene& scene)
        : base_dir_(base_dir), scene_(scene), named_materials_(scene.materials.size()) {}

    void read(const JsonField& shape) {
        shape.require_object();
        JsonField type = shape.get("type");
        const std::string& t = type.as_string();
        if (t == "sphere") {
            shape.expect_keys({"type", "name", "material", "transform", "center", "radius"});
            read_sphere(shape);
        } else if (t == "quad") {
            shape.expect_keys({"type", "name", "material", "transform", "instances", "corners"});
            // Texture coordinates span the quad once: (0,0), (1,0), (1,1), (0,1) at its corners.
            add_polygon(shape, shape.get("corners"), 4, {0, 1, 2, 0, 2, 3},
                        {{0.0f, 0.0f}, {1.0f, 0.0f}, {1.0f, 1.0f}, {0.0f, 1.0f}});
        } else if (t == "triangle") {
            shape.expect_keys({"type", "name", "material", "transform", "instances", "vertices"});
            add_polygon(shape, shape.get("vertices"), 3, {0, 1, 2},
                        {{0.0f, 0.0f}, {1.0f, 0.0f}, {0.0f, 1.0f}});
        } else if (t == "mesh") {
            shape.expect_keys({"type", "name", "material", "transform", "instances", "file",
                               "normals", "subdivision"});
            read_mesh(shape);
        } else if (t == "csg") {
            shape.expect_keys({"type", "name", "material", "transform", "root"});
            read_csg(shape, [this](const JsonField& f) { return material(f); }, scene_);
        } else if (t == "bezier_patch") {
            shape.expect_keys({"type", "name", "material", "transform", "patches", "file",
                               "tessellation"});
            read_bezier_patch(shape, [this](const JsonField& f) { return material(f); },
                              base_dir_, scene_);
        } else if (t == "bezier_curve") {
            shape.expect_keys({"type", "name", "material", "transform", "control_points",
                               "curves", "radius", "sides", "continuity", "tessellation"});
            read_bezier_curve(shape, [this](const JsonField& f) { return material(f); }, scene_);
        } else if (t == "implicit") {
            shape.expect_keys({"type", "name", "material", "transform", "field", "threshold",
                               "balls", "resolution", "render"});
            read_implicit(shape, [this](const JsonField& f) { return material(f); }, scene_);
        } else if (t == "nurbs") {
            shape.expect_keys({"type", "name", "material", "transform", "degree", "knots_u",
                               "knots_v", "control_points", "tessellation"});
            read_nurbs(shape, [this](const JsonField& f) { return material(f); }, scene_);
        } else {
            type.fail("unknown shape type '" + t + "' (expected one of: " + shape_types + ")");
        }
    }

  private:
    const std::string& base_dir_;
    Scene& scene_;
    size_t named_materials_; // materials from the "materials" section, the only ones names can
                             // refer to
    // A model referenced by several shapes is read once and shares its materials.
    std::map<std::string, GltfContent> models_;
    std::map<std::string, uint32_t> model_material_offsets_;

    uint32_t material(const JsonField& field) const {
        const std::string& name = field.as_string();
        for (size_t i = 0; i < named_materials_; ++i) {
            if (scene_.materials[i].name == name) return uint32_t(i);
        }
        std::string defined;
        const size_t shown = 12;
        for (size_t i = 0; i < named_materials_ && i < shown; ++i)
            defined += (i ? ", " : "") + scene_.materials[i].name;
        if (named_materials_ > shown) defined += ", ...";
        field.fail(
            "unknown material '" + name + "' (" +
            (defined.empty() ? std::string("no materials are defined") : "defined: " + defined) +
            ")");
    }

    std::string mesh_name(const JsonField& shape) const {
        if (auto f = shape.find("name")) return f->as_string();
        return shape.path();
    }

    std::vector<glm::vec3> read_points(const JsonField& field, size_t n) const {
        if (field.size() != n)
            field.fail("expected an array of " + std::to_string(n) + " points but found " +
                       std::to_string(field.size()) + " elements");
        std::vector<glm::vec3> points;
        for (size_t i = 0; i < n; ++i)
            points.push_back(field.at(i).as_vec3());
        return points;
    }

    void read_sphere(const JsonField& shape) {
        if (auto f = shape.find("name")) f->as_string(); // accepted for readability, not kept
        Sphere sphere;
        sphere.material = material(shape.get("material"));
        sphere.center = shape.get("center").as_vec3();
        sphere.radius = shape.get("radius").as_float_min(0.0f, false);
        if (auto f = shape.find("transform")) {
            float scale = 1.0f;
            const glm::mat4 m = read_similarity(*f, "spheres", scale);
            sphere.center = glm::vec3(m * glm::vec4(sphere.center, 1.0f));
            sphere.radius *= scale;
            if (!finite(sphere.center) || !std::isfinite(sphere.radius))
                f->fail("the transformed sphere is not finite");
        }
        scene_.spheres.push_back(sphere);
    }

    // "instances": an array of transforms, each placing the shape once more (after its own
    // "transform"); the shape is then stored once and traced through a two-level BVH.
    std::optional<std::vector<glm::mat4>> read_instances(const JsonField& shape) const {
        auto f = shape.find("instances");
        if (!f) return std::nullopt;
        std::vector<glm::mat4> out;
        for (size_t i = 0; i < f->size(); ++i)
            out.push_back(read_transform(f->at(i)));
        if (out.empty()) f->fail("expected at least one instance");
        return out;
    }

    // Adds `mesh` (in its own space) as an instanced mesh placed by each of `placements`.
    void add_instanced(const JsonField& shape, TriangleMesh mesh,
                       const std::vector<glm::mat4>& placements) {
        mesh.instanced = true;
        const uint32_t index = uint32_t(scene_.meshes.size());
        scene_.meshes.push_back(std::move(mesh));
        for (size_t i = 0; i < placements.size(); ++i)
            if (!add_instance(scene_, index, placements[i]))
                shape.get("instances").at(i).fail("transformed positions are not finite");
    }

    void add_polygon(const JsonField& shape, const JsonField& points, size_t n,
                     std::vector<uint32_t> indices, std::vector<glm::vec2> uvs) {
        TriangleMesh mesh;
        mesh.name = mesh_name(shape);
        mesh.material = material(shape.get("material"));
        mesh.positions = read_points(points, n);
        mesh.indices = std::move(indices);
        mesh.uvs = std::move(uvs);
        const glm::mat4 m = shape.find("transform") ? read_transform(*shape.find("transform"))
                                                    : glm::mat4(1.0f);
        if (auto instances = read_instances(shape)) {
            for (glm::mat4& placement : *instances)
                placement = placement * m;
            add_instanced(shape, std::move(mesh), *instances);
            return;
        }
        if (auto f = shape.find("transform")) {
            if (!transform_mesh(mesh, m)) f->fail("transformed positions are not finite");
        }
        scene_.meshes.push_back(std::move(mesh));
    }

    static SourcePlace place_of(const JsonField& f) { return {f.path(), f.line(), f.column()}; }

    // A mesh shape's "subdivision" block (docs/scene-format.md); `loop_chosen` is left empty
    // when no scheme is given (each mesh then gets the one its faces suit).
    static SubdivisionSettings read_subdivision(const JsonField& f, std::optional<bool>& loop_chosen) {
        f.require_object();
        f.expect_keys({"scheme", "levels", "tolerance", "limit", "creases", "corners"});
        SubdivisionSettings s;
        s.place = place_of(f);
        if (auto scheme = f.find("scheme")) {
            const std::string& name = scheme->as_string();
            if (name == "catmull-clark")
                s.scheme = SubdivisionScheme::catmull_clark;
            else if (name == "loop")
                s.scheme = SubdivisionScheme::loop;
            else if (name == "doo-sabin")
                s.scheme = SubdivisionScheme::doo_sabin;
            else
                scheme->fail("unknown subdivision scheme '" + name +
                             "' (expected catmull-clark, loop or doo-sabin)");
            loop_chosen = s.scheme == SubdivisionScheme::loop;
        }
        if (auto levels = f.find("levels")) s.levels = uint32_t(levels->as_integer(1, kMaxSubdivisionLevels));
        if (auto tolerance = f.find("tolerance")) {
            if (f.has("levels"))
                tolerance->fail("give \"levels\" or \"tolerance\" (which chooses the level), not both");
            s.tolerance = tolerance->as_float_min(0.0f, false);
        }
        if (auto limit = f.find("limit")) {
            s.limit = limit->as_bool();
            if (s.limit && s.scheme == SubdivisionScheme::doo_sabin)
                limit->fail("Doo-Sabin subdivision keeps the refined cage's vertices: its limit "
                            "surface is not evaluated (leave out \"limit\")");
        }
        auto sharpness = [](const JsonField& e) {
            return e.find("sharpness") ? e.get("sharpness").as_float_range(0.0f, 10.0f) : 10.0f;
        };
        if (auto creases = f.find("creases"))
            for (size_t i = 0; i < creases->size(); ++i) {
                const JsonField c = creases->at(i);
                c.require_object();
                c.expect_keys({"edge", "sharpness"});
                const JsonField edge = c.get("edge");
                if (edge.size() != 2) edge.fail("expected the edge's two end points [[x, y, z], [x, y, z]]");
                SubdivisionCrease crease;
                crease.a = edge.at(0).as_vec3();
                crease.b = edge.at(1).as_vec3();
                crease.sharpness = sharpness(c);
                crease.place = place_of(c);
                s.creases.push_back(crease);
            }
        if (auto corners = f.find("corners"))
            for (size_t i = 0; i < corners->size(); ++i) {
                const JsonField c = corners->at(i);
                c.require_object();
                c.expect_keys({"vertex", "sharpness"});
                SubdivisionCorner corner;
                corner.vertex = c.get("vertex").as_vec3();
                corner.sharpness = sharpness(c);
                corner.place = place_of(c);
                s.corners.push_back(corner);
            }
        return s;
    }

    void read_mesh(const JsonField& shape) {
        // Read everything that can fail before touching the file system or the scene.
        std::optional<uint32_t> override_material;
        if (auto f = shape.find("material")) override_material = material(*f);
        glm::mat4 m(1.0f);
        auto transform = shape.find("transform");
        if (transform) m = read_transform(*transform);
        const std::optional<std::vector<glm::mat4>> instances = read_instances(shape);
        std::optional<SubdivisionSettings> subdivision;
        std::optional<bool> loop_chosen;
        if (auto f = shape.find("subdivision")) subdivision = read_subdivision(*f, loop_chosen);
        MeshNormals normals = MeshNormals::angle;
        if (auto f = shape.find("normals"))
            if (!parse_mesh_normals(f->as_string(), normals))
                f->fail("expected \"angle\", \"area\" or \"faces\" but found '" + f->as_string() + "'");

        JsonField file = shape.get("file");
        const std::string& name = file.as_string();
        if (name.empty()) file.fail("expected a file name but found an empty string");
        if (!is_model_file_name(name))
            file.fail(std::string("expected a ") + model_file_types() + " file but found '" +
                      name + "'");
        fs::path resolved =
            fs::path(name).is_absolute() ? fs::path(name) : fs::path(base_dir_) / name;
        std::string resolved_str = resolved.lexically_normal().string();
        std::error_code ec;
        if (!fs::is_regular_file(resolved, ec))
            file.fail("model file '" + name + "' not found (looked for " + resolved_str + ")");

        std::string key = fs::weakly_canonical(resolved, ec).string();
        if (ec) key = resolved_str;
        if (normals != MeshNormals::angle) key += normals == MeshNormals::area ? "#area" : "#faces";
        auto it = models_.find(key);
        if (it == models_.end()) {
            try {
                it = models_.emplace(key, import_model(resolved_str, nullptr, normals)).first;
            } catch (const InputError& e) {
                // Keep both places: where the scene refers to the model, and what is wrong in it.
                file.fail(std::string("cannot import model: ") + e.what());
            }
        }
        const GltfContent& model = it->second;

        uint32_t offset = 0;
        if (!override_material) {
            auto known = model_material_offsets_.find(key);
            if (known == model_material_offsets_.end()) {
                offset = uint32_t(scene_.materials.size());
                // The model's textures join the scene's, and its materials follow them.
                uint32_t texture_offset = uint32_t(scene_.textures.size());
                scene_.textures.insert(scene_.textures.end(), model.textures.begin(),
                                       model.textures.end());
                for (Material m : model.materials) {
                    for (uint32_t* t : m.texture_slots())
                        if (*t != no_texture) *t += texture_offset;
                    scene_.materials.push_back(m);
                }
                model_material_offsets_.emplace(key, offset);
            } else {
                offset = known->second;
            }
        }
        std::string prefix = shape.find("name") ? shape.find("name")->as_string() + "/" : "";
        for (size_t k = 0; k < model.meshes.size(); ++k) {
            const TriangleMesh& source = model.meshes[k];
            TriangleMesh mesh = source;
            if (subdivision) {
                // Without a scheme: Loop for a mesh of triangles, Catmull–Clark otherwise.
                SubdivisionSettings settings = *subdivision;
                if (!loop_chosen) {
                    bool triangles = true;
                    for (uint32_t n : mesh.face_sizes) triangles = triangles && n == 3;
                    settings.scheme = triangles ? SubdivisionScheme::loop : SubdivisionScheme::catmull_clark;
                }
                mesh = subdivide_surface(mesh, settings, shape.source());
            }
            mesh.name = prefix + source.name;
            if (override_material) {
                mesh.material = *override_material;
                mesh.triangle_materials.clear();
            } else {
                mesh.material += offset;
                for (uint32_t& tm : mesh.triangle_materials)
                    tm += offset;
            }
            // Where the model places it (once, in its world, unless the model instances it),
            // then where the shape does.
            std::vector<glm::mat4> in_model{glm::mat4(1.0f)};
            if (source.instanced) {
                in_model.clear();
                for (const MeshInstance& instance : model.instances)
                    if (instance.mesh == k) in_model.push_back(instance.transform);
            }
            if (instances) {
                std::vector<glm::mat4> placements;
                for (const glm::mat4& placement : *instances)
                    for (const glm::mat4& local : in_model)
                        placements.push_back(placement * m * local);
                add_instanced(shape, std::move(mesh), placements);
            } else if (source.instanced) {
                std::vector<glm::mat4> placements;
                for (const glm::mat4& local : in_model)
                    placements.push_back(m * local);
                mesh.instanced = true;
                const uint32_t index = uint32_t(scene_.meshes.size());
                scene_.meshes.push_back(std::move(mesh));
                for (const glm::mat4& placement : placements)
                    if (!add_instance(scene_, index, placement))
                        (transform ? *transform : file).fail("transformed positions are not finite");
            } else {
                if (!transform_mesh(mesh, m) && transform)
                    transform->fail("transformed positions are not finite");
                scene_.meshes.push_back(std::move(mesh));
            }
        }
    }
};

} // namespace

void read_shapes(const JsonField& field, const std::string& base_dir, Scene& scene) {
    ShapeReader reader(base_dir, scene);
    for (size_t i = 0; i < field.size(); ++i)
        reader.read(field.at(i));
}

} // namespace lantern::scene_json
