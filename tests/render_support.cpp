#include "render_support.h"

#include "gpu_support.h"

#include <catch2/catch.hpp>

#include "cpu/embree_scene.h"
#include "gpu/ray_tracer.h"
#include "io/compare.h"
#include "render/flat_scene.h"
#include "scene/loader.h"
#include "scene/sdf_tree.h"
#include "support.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <sstream>

namespace lantern::test {

Backend each_backend() {
    const Backend b = GENERATE(Backend::gpu, Backend::embree);
    UNSCOPED_INFO("backend: " << backend_name(b));
    return b;
}

vk::Context* context_for(Backend backend) {
    return backend == Backend::gpu ? &gpu_context() : nullptr;
}

Scene load_photon_scene(const std::string& relative, uint32_t photons, uint32_t size) {
    Scene s = load_scene_file(source_path(relative));
    s.photon.photons = photons;
    s.film.width = s.film.height = size;
    s.integrator = "photon";
    s.integrator_place = SourcePlace{};
    return s;
}

Scene showcase_with_spheres_replaced(uint32_t size,
                                     const std::function<void(Scene&, const Sphere&)>& replace) {
    Scene scene = load_scene_file(source_path("scenes/materials-showcase.json"));
    scene.film.width = scene.film.height = size;
    const std::vector<Sphere> spheres = std::move(scene.spheres);
    scene.spheres.clear();
    for (const Sphere& s : spheres) replace(scene, s);
    return scene;
}

void add_sdf_sphere(Scene& scene, const Sphere& sphere) {
    SdfObject o;
    SdfNode n;
    n.kind = SdfKind::sphere;
    n.a.x = sphere.radius;
    n.material = sphere.material;
    sdf_set_transform(n, glm::translate(glm::mat4(1.0f), sphere.center));
    o.nodes.push_back(n);
    sdf_node_bounds(o, 0, o.bounds_min, o.bounds_max);
    scene.sdf_objects.push_back(o);
}

void add_csg_sphere(Scene& scene, const Sphere& sphere, int shape_material) {
    CsgShape csg;
    CsgNode n;
    n.kind = shader::CSG_SPHERE;
    n.params.x = sphere.radius;
    n.material = sphere.material;
    n.world_to_local = glm::translate(glm::mat4(1.0f), -sphere.center);
    csg.program.push_back(n);
    csg.material = shape_material < 0 ? sphere.material : uint32_t(shape_material);
    csg.bounds_min = sphere.center - glm::vec3(1.001f * sphere.radius);
    csg.bounds_max = sphere.center + glm::vec3(1.001f * sphere.radius);
    scene.csg_shapes.push_back(csg);
}

RenderOutput render(Backend backend, const Scene& scene, uint32_t spp, uint32_t sample_offset) {
    RenderOptions o;
    o.spp = spp;
    o.sample_offset = sample_offset;
    return render_scene(scene, backend, context_for(backend), o);
}

Image render_image(Backend backend, const Scene& scene, uint32_t spp, uint32_t sample_offset) {
    return render(backend, scene, spp, sample_offset).beauty;
}

void check_scene_file_agrees_within(const std::string& relative, uint32_t width, uint32_t height,
                                    uint32_t spp, const std::string& integrator,
                                    double max_rel_mse, double max_mean_rel) {
    Scene scene = load_scene_file(source_path(relative));
    scene.film.width = width;
    scene.film.height = height;
    scene.integrator = integrator;
    const Image gpu = render_image(Backend::gpu, scene, spp);
    const Image cpu = render_image(Backend::embree, scene, spp);
    INFO(relative << ", " << integrator << ", " << spp << " spp");
    CHECK_BACKENDS_AGREE(gpu, cpu, max_rel_mse, max_mean_rel);
    CHECK(mean_rgb(cpu).y > 0.05);
    CHECK_NO_VALIDATION_MESSAGES();
}

void check_scene_file_agrees(const std::string& relative, uint32_t width, uint32_t height, uint32_t spp,
                             const std::vector<std::pair<std::string, double>>& integrators) {
    for (const auto& [integrator, limit] : integrators)
        check_scene_file_agrees_within(relative, width, height, spp, integrator, limit, 1e-6);
}

Agreement backends_agree(const Image& gpu, const Image& embree, double max_rel_mse,
                         double max_mean_rel) {
    Agreement a;
    const ImageDiff d = compare_images(gpu, embree);
    a.relative_mse = d.relative_mse;
    std::ostringstream why;
    why << "GPU vs Embree: relative MSE " << d.relative_mse << " (limit " << max_rel_mse << ")";
    a.ok = d.relative_mse <= max_rel_mse;
    const glm::dvec3 mg = mean_rgb(gpu), me = mean_rgb(embree);
    for (int c = 0; c < 3; ++c) {
        const bool close = std::abs(mg[c] - me[c]) <= max_mean_rel * std::abs(me[c]) + 1e-12;
        why << "; channel " << c << " mean GPU " << mg[c] << " vs Embree " << me[c]
            << (close ? "" : " (over the limit)");
        a.ok = a.ok && close;
    }
    why << " (mean limit " << max_mean_rel << " relative)";
    a.why = why.str();
    return a;
}

std::vector<uint8_t> surface_mask(const RenderOutput& out) {
    for (const ImageLayer& l : out.layers)
        if (l.channels.size() == 1 && l.channels[0] == "Z") {
            std::vector<uint8_t> mask(l.data.size());
            for (size_t i = 0; i < l.data.size(); ++i)
                mask[i] = std::isfinite(l.data[i]) && l.data[i] > 0.0f;
            return mask;
        }
    FAIL("the render has no Z layer to mask with");
    return {};
}

std::vector<uint8_t> surface_mask(const Scene& scene) {
    PreparedScene prepared(scene, Backend::embree);
    RenderOptions o;
    o.spp = 1;
    return surface_mask(make_integrator("path", prepared)->render(o));
}

double masked_mean(const Image& image, const std::vector<uint8_t>& mask) {
    double sum = 0.0;
    size_t n = 0;
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x) {
            if (!mask[size_t(y) * image.width + x]) continue;
            const glm::vec3 c = image.at(x, y);
            sum += (double(c.x) + c.y + c.z) / 3.0;
            ++n;
        }
    return n ? sum / double(n) : 0.0;
}

HitAgreement compare_primary_hits(const Scene& scene) {
    FlatScene flat = flatten_scene(scene);
    auto rays = camera_rays(make_frame_params(scene, flat));
    gpu::RayTracer gpu_tracer(gpu_context(), scene);
    auto gpu_hits = gpu_tracer.trace(rays, false);
    cpu::EmbreeScene embree(flat);
    auto cpu_hits = embree.trace(rays, false);
    HitAgreement a;
    a.rays = rays.size();
    for (size_t i = 0; i < rays.size(); ++i) {
        if (gpu_hits[i].prim != cpu_hits[i].prim) continue;
        a.same_prim++;
        if (gpu_hits[i].prim == shader::INVALID_ID) continue;
        a.hits++;
        double rel = std::abs(double(gpu_hits[i].t) - cpu_hits[i].t) / std::abs(double(cpu_hits[i].t));
        a.max_rel_t_error = std::max(a.max_rel_t_error, rel);
    }
    return a;
}

} // namespace lantern::test
