// Instances in the loaders: glTF meshes that several nodes draw, EXT_mesh_gpu_instancing, the
// "instances" of JSON shapes (over models that instance meshes themselves), mirroring
// placements, the flattened scene, and the errors.
#include "render/flat_scene.h"
#include "scene/loader.h"
#include "scene/transform.h"

#include "scene_test_util.h"
#include "support.h"

#include <glm/gtc/matrix_transform.hpp>

using namespace lantern;
using lantern::test::check_scene_error;

namespace {

const std::string kModel = "tests/reference/gltf/instanced.gltf";

size_t instanced_meshes(const Scene& s) {
    size_t n = 0;
    for (const TriangleMesh& m : s.meshes)
        n += m.instanced;
    return n;
}

std::string json_with_shape(const std::string& shape) {
    return R"({"materials": {"m": {"type": "diffuse"}}, "shapes": [)" + shape + "]}";
}

} // namespace

TEST_CASE("instances: a glTF mesh drawn by three nodes and one drawn by EXT_mesh_gpu_instancing are stored once") {
    Scene s = load_model_scene(test::source_path(kModel));
    CHECK(s.meshes.size() == 2);
    CHECK(instanced_meshes(s) == 2);
    CHECK(s.instances.size() == 3 + 5);
    CHECK(s.triangle_count() == 8 * 2);
    // The fifth EXT_mesh_gpu_instancing instance: the parent's turn, then its own TRS.
    const glm::mat4& m = s.instances.back().transform;
    CHECK(m[3][0] == Approx(0.6f * std::cos(-0.15f) - (-0.55f + 0.2f) * std::sin(-0.15f)).margin(1e-5));
    CHECK(m[3][2] == Approx(0.16f).margin(1e-6));
    Scene flat = s;
    expand_instances(flat);
    CHECK(flat.instances.empty());
    CHECK(flat.meshes.size() == 8);
    CHECK(flat.triangle_count() == 16);
}

TEST_CASE("instances: JSON shapes place meshes and models once per entry of \"instances\"") {
    const std::string model = test::source_path(kModel);
    Scene s = load_scene_json(json_with_shape(R"({"type": "mesh", "file": ")" + model + R"(",
        "transform": {"translate": [0, 0, 1]},
        "instances": [{"translate": [-2, 0, 0]}, {"rotate": [0, 90, 0]}, {"scale": [-1, 1, 1]}]},
        {"type": "quad", "material": "m", "corners": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]],
         "instances": [{"translate": [0, 2, 0]}, {"translate": [0, 3, 0]}]})"),
                              "s.json", "");
    // The model's 8 placements times 3, of which the mirrored third become 8 world copies,
    // and 2 quads.
    CHECK(s.instances.size() == 8 * 2 + 2);
    CHECK(s.meshes.size() == 2 + 8 + 1);
    CHECK(s.triangle_count() == 8 * 2 * 3 + 2 * 2);
    // Each placement applies the shape's transform first, then its own.
    const MeshInstance& quad = s.instances.back();
    CHECK(glm::vec3(quad.transform[3]) == glm::vec3(0.0f, 3.0f, 0.0f));
    // (Per mesh of the model, placement after placement: the second placement of the first
    // node's mesh is the fourth instance.)
    const MeshInstance& turned = s.instances[3];
    glm::vec3 moved(turned.transform * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    glm::vec3 expected(glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 1, 0)) *
                       glm::vec4(-0.55f, 0.45f, 1.0f, 1.0f));
    CHECK(glm::length(moved - expected) < 1e-5f);
}

TEST_CASE("instances: bad \"instances\" are refused with their place") {
    // (Spheres take none: each sphere is its own shape.)
    check_scene_error(json_with_shape(R"({"type": "quad", "material": "m",
        "corners": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "instances": []})"),
                      "shapes[0].instances", 2, 68, "expected at least one instance");
    check_scene_error(json_with_shape(R"({"type": "quad", "material": "m",
        "corners": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "instances": [{"move": [1, 0, 0]}]})"),
                      "shapes[0].instances[0].move", 2, 70, "unknown key");
    check_scene_error(json_with_shape(R"({"type": "sphere", "material": "m", "center": [0,0,0],
        "radius": 1, "instances": [{}]})"),
                      "shapes[0].instances", 2, 22, "unknown key");
}

TEST_CASE("instances: a placed mesh is bounded by its placed convex hull, not its rotated box") {
    // An octahedron stretched to 4 x 0.5 x 0.5 (radii 2.4, 0.3, 0.3), turned 45 degrees about z:
    // its own box's rotated corners reach x = (2.4 + 0.3) / sqrt 2 = 1.91, the mesh only
    // 2.4 / sqrt 2 = 1.70, which the hull's vertices give.
    Scene s = load_scene_json(json_with_shape(R"({"type": "mesh", "material": "m", "file": ")" +
                                              test::source_path("scenes/geometry/octahedron.obj") +
                                              R"(", "transform": {"scale": [4, 0.5, 0.5]},
        "instances": [{"rotate": [0, 0, 45]}, {"translate": [5, 0, 0]}]})"),
                              "s.json", "");
    REQUIRE(s.instances.size() == 2);
    const FlatScene flat = flatten_scene(s);
    REQUIRE(flat.instances.size() == 2);
    REQUIRE(flat.prototypes.size() == 1);
    CHECK(flat.prototypes[0].hull.size() == 6);
    for (size_t k = 0; k < 2; ++k) {
        const shader::GpuPrimitive& p = flat.primitives[flat.instance_first + k];
        REQUIRE(shader::prim_kind(p) == shader::PRIM_INSTANCE);
        // The exact box of the placed mesh's vertices.
        const TriangleMesh& mesh = s.meshes[s.instances[k].mesh];
        glm::vec3 lo(1e30f), hi(-1e30f);
        for (const glm::vec3& v : mesh.positions) {
            const glm::vec3 w(s.instances[k].transform * glm::vec4(v, 1.0f));
            lo = glm::min(lo, w);
            hi = glm::max(hi, w);
        }
        INFO("instance " << k);
        test::check_near(glm::vec3(p.p1), lo, 2e-5f);
        test::check_near(glm::vec3(p.p2), hi, 2e-5f);
        CHECK(glm::all(glm::lessThanEqual(glm::vec3(p.p1), lo)));
        CHECK(glm::all(glm::greaterThanEqual(glm::vec3(p.p2), hi)));
    }
    CHECK(flat.primitives[flat.instance_first].p2.x == Approx(2.4f / std::sqrt(2.0f)).margin(2e-5));
}
