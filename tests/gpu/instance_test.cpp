// Instances (Scene::instances) through the two-level BVH: every GPU layout and Embree against
// the same scene flattened (expand_instances), on random rays and in whole renders, with
// transforms that rotate, scale non-uniformly and mirror; instanced emitters; the loaders.
#include "gpu_support.h"
#include "render_support.h"
#include "support.h"

#include "../bvh/random_scene.h"
#include "../scene/scene_test_util.h"

#include "cpu/embree_scene.h"
#include "gpu/ray_tracer.h"
#include "scene/loader.h"
#include "scene/transform.h"

#include <glm/gtc/matrix_transform.hpp>

using namespace lantern;

namespace {

glm::mat4 placement(glm::vec3 t, float degrees, glm::vec3 axis, glm::vec3 s) {
    return glm::scale(glm::rotate(glm::translate(glm::mat4(1.0f), t), glm::radians(degrees),
                                  glm::normalize(axis)),
                      s);
}

// A random soup of triangles in [-2, 2]^3 placed 12 times (turned, stretched, one mirrored),
// beside world-space triangles and spheres.
Scene instanced_soup() {
    Scene scene = test::random_soup(1500, 40, 11);
    Scene part = test::random_soup(600, 0, 12);
    TriangleMesh mesh = part.meshes[0];
    for (glm::vec3& p : mesh.positions)
        p *= 0.2f;
    mesh.instanced = true;
    scene.meshes.push_back(mesh);
    const uint32_t index = uint32_t(scene.meshes.size() - 1);
    for (int k = 0; k < 12; ++k) {
        glm::vec3 s = k == 5 ? glm::vec3(-1.0f, 1.0f, 1.0f) : glm::vec3(1.0f + 0.1f * k, 1.0f, 0.7f);
        add_instance(scene, index,
                     placement(glm::vec3(-8.0f + 1.4f * k, 0.5f * k - 3.0f, 2.0f - 0.3f * k),
                               23.0f * k, glm::vec3(1.0f, 2.0f, 0.5f + k), s));
    }
    return scene;
}

struct RayAgreement {
    size_t rays = 0, same = 0, hits = 0;
    double max_t_error = 0.0;
};

// Hit or miss alike, and the same t where both hit (the primitive ids of an instanced and
// a flattened scene differ: t and the hit/miss decision are what must not).
RayAgreement same_hits(const std::vector<shader::GpuHit>& a, const std::vector<shader::GpuHit>& b) {
    RayAgreement r;
    r.rays = a.size();
    for (size_t i = 0; i < a.size(); ++i) {
        bool ha = a[i].prim != shader::INVALID_ID, hb = b[i].prim != shader::INVALID_ID;
        if (ha != hb) continue;
        if (ha) {
            double e = std::abs(a[i].t - b[i].t) / (1.0 + b[i].t);
            if (e > 1e-4) continue;
            r.hits++;
            r.max_t_error = std::max(r.max_t_error, e);
        }
        r.same++;
    }
    return r;
}

} // namespace

TEST_CASE("instances: every GPU layout and Embree find what the flattened scene has") {
    Scene scene = instanced_soup();
    REQUIRE(scene.instances.size() == 11); // the mirrored placement became a copy
    Scene flat_scene = scene;
    expand_instances(flat_scene);
    REQUIRE(flat_scene.instances.empty());
    CHECK(flat_scene.triangle_count() == scene.triangle_count());

    FlatScene flat = flatten_scene(scene), expanded = flatten_scene(flat_scene);
    cpu::EmbreeScene embree(flat), reference(expanded);
    auto rays = test::random_rays(60000, 21);
    for (bool any_hit : {false, true}) {
        auto ref = reference.trace(rays, any_hit);
        RayAgreement e = same_hits(embree.trace(rays, any_hit), ref);
        INFO((any_hit ? "any-hit" : "closest") << ": Embree " << e.same << " / " << e.rays);
        CHECK(double(e.same) / double(e.rays) >= 0.9999);
        for (BvhLayout layout : all_layouts()) {
            gpu::RayTracer tracer(test::gpu_context(), scene, layout);
            RayAgreement g = same_hits(tracer.trace(rays, any_hit), ref);
            INFO(layout_name(layout) << ": " << g.same << " / " << g.rays << " (hits " << g.hits
                                     << ", max t error " << g.max_t_error << ")");
            CHECK(double(g.same) / double(g.rays) >= 0.9999);
            if (!any_hit) CHECK(g.hits > rays.size() / 10);
            CHECK_NO_VALIDATION_MESSAGES();
        }
    }
}

namespace {

// A unit sphere of triangles with smooth vertex normals (which a non-uniform scale must turn
// by the inverse transpose), placed three times beside a floor, under two instanced lamps.
Scene instanced_spheres(uint32_t size) {
    Scene scene;
    scene.film.width = scene.film.height = size;
    scene.max_depth = 3;
    scene.camera = camera_look_at(glm::vec3(0.0f, 2.5f, -6.0f), glm::vec3(0.0f, 0.6f, 0.0f),
                                  glm::vec3(0.0f, 1.0f, 0.0f), 45.0f);
    Material clay;
    clay.albedo = glm::vec3(0.8f, 0.5f, 0.3f);
    Material shiny;
    shiny.type = MaterialType::metal_rough;
    shiny.albedo = glm::vec3(0.9f);
    shiny.metallic = 1.0f;
    shiny.roughness = 0.3f;
    Material lamp;
    lamp.emission = glm::vec3(8.0f);
    scene.materials = {clay, shiny, lamp};

    TriangleMesh floor;
    floor.positions = {{-4, 0, -4}, {-4, 0, 4}, {4, 0, 4}, {4, 0, -4}};
    floor.indices = {0, 1, 2, 0, 2, 3};
    scene.meshes.push_back(floor);

    TriangleMesh ball;
    const int rings = 12, segments = 16;
    for (int i = 0; i <= rings; ++i)
        for (int j = 0; j <= segments; ++j) {
            float th = glm::pi<float>() * float(i) / rings, ph = 2.0f * glm::pi<float>() * float(j) / segments;
            glm::vec3 n(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
            ball.positions.push_back(n);
            ball.normals.push_back(n);
        }
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            uint32_t a = uint32_t(i * (segments + 1) + j), b = a + segments + 1;
            ball.indices.insert(ball.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
        }
    ball.material = 1;
    ball.instanced = true;
    scene.meshes.push_back(ball);
    const uint32_t b = uint32_t(scene.meshes.size() - 1);
    add_instance(scene, b, placement({-1.6f, 0.6f, 0.0f}, 0.0f, {0, 1, 0}, glm::vec3(0.6f)));
    add_instance(scene, b, placement({0.2f, 0.5f, 0.4f}, 30.0f, {0, 0, 1}, {1.1f, 0.5f, 0.6f}));
    add_instance(scene, b, placement({1.8f, 0.9f, -0.2f}, 50.0f, {1, 1, 0}, {0.4f, 0.9f, 0.5f}));

    TriangleMesh light;
    light.positions = {{-0.4f, 0, -0.4f}, {0.4f, 0, -0.4f}, {0.4f, 0, 0.4f}, {-0.4f, 0, 0.4f}};
    light.indices = {0, 1, 2, 0, 2, 3};
    light.material = 2;
    light.instanced = true;
    scene.meshes.push_back(light);
    const uint32_t l = uint32_t(scene.meshes.size() - 1);
    add_instance(scene, l, placement({-1.0f, 3.0f, 0.0f}, 180.0f, {1, 0, 0}, glm::vec3(1.0f)));
    add_instance(scene, l, placement({1.5f, 2.5f, -1.0f}, 160.0f, {1, 0, 0.3f}, {1.5f, 1.0f, 0.7f}));
    scene.background = glm::vec3(0.05f);
    return scene;
}

} // namespace

TEST_CASE("instances: path tracing agrees with Embree and with the flattened scene, lamps included") {
    Scene scene = instanced_spheres(40);
    REQUIRE(scene.instances.size() == 5);
    Scene flat_scene = scene;
    expand_instances(flat_scene);
    FlatScene flat = flatten_scene(scene);
    CHECK(flat.emitters.size() == 4); // the lamps' triangles, placed by their instances
    CHECK(flat.primitives.size() == 2 + 5 + 12 * 16 * 2 + 2);

    Image gpu = test::render_image(Backend::gpu, scene, 8);
    Image cpu = test::render_image(Backend::embree, scene, 8);
    CHECK_BACKENDS_AGREE(gpu, cpu);
    // The same paths through the world-space copies: rounding moves a handful of hits.
    Image gpu_flat = test::render_image(Backend::gpu, flat_scene, 8);
    Image cpu_flat = test::render_image(Backend::embree, flat_scene, 8);
    CHECK_BACKENDS_AGREE(gpu, gpu_flat, 2e-5, 1e-4);
    CHECK_BACKENDS_AGREE(cpu, cpu_flat, 2e-5, 1e-4);
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("instances: radiosity, ambient occlusion and photon mapping render instanced scenes") {
    Scene scene = instanced_spheres(20);
    scene.radiosity.patch_size = 1.0f;
    scene.radiosity.adaptive = false;
    scene.photon.photons = 4000;
    Scene flat_scene = scene;
    expand_instances(flat_scene);
    // Radiosity expands the instances itself (adapt_scene_to_integrator): the same patches,
    // the same image.
    scene.integrator = flat_scene.integrator = "radiosity";
    for (Backend b : {Backend::gpu, Backend::embree})
        CHECK_BACKENDS_AGREE(test::render_image(b, scene, 1), test::render_image(b, flat_scene, 1),
                             1e-12, 1e-9);
    // Ambient occlusion: the occlusion rays of the flattened scene. (Its automatic radius
    // comes from the world's box, which an instance's box, turned, makes larger: set here.)
    scene.integrator = flat_scene.integrator = "ao";
    scene.ao.radius = flat_scene.ao.radius = 0.8f;
    Image ao = test::render_image(Backend::gpu, scene, 2);
    CHECK_BACKENDS_AGREE(ao, test::render_image(Backend::embree, scene, 2));
    CHECK_BACKENDS_AGREE(ao, test::render_image(Backend::gpu, flat_scene, 2), 1e-5, 2e-4);
    // Photon mapping: photon paths amplify any rounding, so only the backends are compared.
    scene.integrator = "photon";
    CHECK_BACKENDS_AGREE(test::render_image(Backend::gpu, scene, 1),
                         test::render_image(Backend::embree, scene, 1));
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("instances: 10^4 Stanford bunnies fit as instances and render, and flattened the memory budget refuses them") {
    std::string path = test::shared_data_path("meshes/bunny.ply");
    SKIP_WITHOUT(path);
    Scene scene = load_model_scene(path);
    REQUIRE(scene.meshes.size() == 1);
    const size_t bunny = scene.meshes[0].triangle_count();
    scene.meshes[0].instanced = true;
    // The faces' own normals, as the PLY file has none. With the vertex normals the import
    // now gives it, the backends differ by a relative MSE of 1.3e-3 here (1.5e-16 with
    // max_depth 1, 0 with 16 bunnies): the diffuse bounces leave these pixel-sized
    // instances at grazing angles to their triangles, where Embree's rounding of the ray
    // into each instance decides more of them differently. Not a question of memory, which
    // is what this test is for.
    scene.meshes[0].normals.clear();
    bool placed = true;
    for (int i = 0; i < 100; ++i)
        for (int j = 0; j < 100; ++j)
            placed = placed &&
                     add_instance(scene, 0,
                                  placement({0.2f * i - 10.0f, 0.0f, 0.2f * j - 10.0f},
                                            37.0f * (i + j), {0, 1, 0},
                                            glm::vec3(0.8f + 0.004f * ((i * 7 + j) % 100))));
    REQUIRE(placed);
    scene.camera = camera_look_at({0.0f, 6.0f, -14.0f}, {0.0f, 0.0f, 0.0f}, {0, 1, 0}, 50.0f);
    scene.film.width = 64;
    scene.film.height = 36;
    scene.max_depth = 2;
    CHECK(scene.triangle_count() == 10000 * bunny);
    FlatScene flat = flatten_scene(scene);
    // One record per instance beside one copy of the mesh (the README's promise).
    CHECK(flat.primitives.size() == 10000 + bunny);
    CHECK(flat.shading.size() == 2 * 10000 + bunny);
    Image cpu = test::render_image(Backend::embree, scene, 1);
    Image gpu = test::render_image(Backend::gpu, scene, 1);
    // Bunnies a pixel or two across: Embree maps the ray into each instance with its own
    // rounding, which decides a grazing ray or two differently (of 2304).
    CHECK_BACKENDS_AGREE(gpu, cpu, 5e-5, 2e-4);
    double sum = 0.0;
    for (float x : cpu.rgb)
        sum += x;
    CHECK(sum > 0.0);
    InputError e = test::expect_input_error([&] { expand_instances(scene); });
    CHECK_THAT(e.what(), Catch::Contains("memory budget"));
    CHECK_NO_VALIDATION_MESSAGES();
}
