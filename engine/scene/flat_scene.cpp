#include "scene/flat_scene.h"

#include "shared/camera.h"
#include "shared/surface.h"

#include <glm/gtc/type_ptr.hpp>

namespace lantern {

using shader::GpuPrimitive;

namespace {

float uint_bits(uint32_t value) { return glm::uintBitsToFloat(value); }

GpuPrimitive make_triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c, uint32_t material,
                           uint32_t id) {
    GpuPrimitive p;
    p.p0 = glm::vec4(a, uint_bits(shader::PRIM_TRIANGLE));
    p.p1 = glm::vec4(b, uint_bits(material));
    p.p2 = glm::vec4(c, uint_bits(id));
    return p;
}

GpuPrimitive make_sphere(const Sphere& s, uint32_t id) {
    GpuPrimitive p;
    p.p0 = glm::vec4(s.center, uint_bits(shader::PRIM_SPHERE));
    p.p1 = glm::vec4(s.radius, 0.0f, 0.0f, uint_bits(s.material));
    p.p2 = glm::vec4(0.0f, 0.0f, 0.0f, uint_bits(id));
    return p;
}

} // namespace

FlatScene flatten_scene(const Scene& scene) {
    FlatScene flat;
    for (const Material& m : scene.materials) {
        shader::GpuMaterial g;
        g.base_color = glm::vec4(m.albedo, uint_bits(uint32_t(m.type)));
        g.emission = glm::vec4(m.emission, m.two_sided ? 1.0f : 0.0f);
        g.params = glm::vec4(0.5f, 0.0f, 1.5f, 0.0f);
        g.params2 = glm::vec4(0.0f, 32.0f, 0.0f, 1.0f);
        g.specular_color = glm::vec4(1.0f);
        g.gooch_cool = glm::vec4(0.0f, 0.0f, 0.6f, 0.3f);
        g.gooch_warm = glm::vec4(0.6f, 0.0f, 0.0f, 0.3f);
        g.textures = glm::vec4(uint_bits(shader::NO_TEXTURE));
        flat.materials.push_back(g);
    }
    for (const TriangleMesh& mesh : scene.meshes) {
        for (size_t t = 0; t < mesh.triangle_count(); ++t) {
            uint32_t material =
                mesh.triangle_materials.empty() ? mesh.material : mesh.triangle_materials[t];
            flat.primitives.push_back(make_triangle(
                mesh.positions[mesh.indices[3 * t]], mesh.positions[mesh.indices[3 * t + 1]],
                mesh.positions[mesh.indices[3 * t + 2]], material,
                uint32_t(flat.primitives.size())));
        }
    }
    flat.triangle_count = uint32_t(flat.primitives.size());
    for (const Sphere& s : scene.spheres)
        flat.primitives.push_back(make_sphere(s, uint32_t(flat.primitives.size())));
    flat.sphere_count = uint32_t(scene.spheres.size());
    flat.shading.assign(flat.primitives.size(), shader::GpuTriangleShading{});

    // Emitters are picked in proportion to their power (area × luminance of emission).
    double total = 0.0;
    std::vector<double> power;
    for (const GpuPrimitive& p : flat.primitives) {
        glm::vec3 le = glm::vec3(flat.materials[shader::prim_material(p)].emission);
        float weight = shader::luminance(le) * shader::primitive_area(p);
        if (!(weight > 0.0f)) continue;
        shader::GpuEmitter e;
        e.prim = p;
        e.info = glm::vec4(shader::primitive_area(p), 0.0f, 0.0f, 0.0f);
        flat.emitters.push_back(e);
        power.push_back(weight);
        total += weight;
    }
    double cumulative = 0.0;
    for (size_t i = 0; i < flat.emitters.size(); ++i) {
        cumulative += power[i];
        flat.emitters[i].info.y = float(power[i] / total);
        flat.emitters[i].info.z = float(cumulative / total);
    }
    if (!flat.emitters.empty()) flat.emitters.back().info.z = 1.0f; // no gap from rounding

    for (const PointLight& l : scene.point_lights) {
        shader::GpuPointLight g;
        g.position = glm::vec4(l.position, uint_bits(shader::LIGHT_POINT));
        g.intensity = glm::vec4(l.intensity, 0.0f);
        g.direction = glm::vec4(0.0f, -1.0f, 0.0f, -1.0f);
        flat.point_lights.push_back(g);
    }
    return flat;
}

shader::FrameParams make_frame_params(const Scene& scene, const FlatScene& flat) {
    const Camera& c = scene.camera;
    glm::vec3 forward = glm::normalize(c.direction);
    glm::vec3 side = glm::normalize(glm::cross(forward, c.up));
    glm::vec3 up = glm::cross(side, forward);
    shader::FrameParams f{};
    f.camera_position = glm::vec4(c.position, c.plane_distance);
    f.camera_direction = glm::vec4(forward, c.aperture_radius);
    f.camera_up = glm::vec4(up, c.focus_distance);
    f.camera_side = glm::vec4(side, 0.0f);
    f.background = glm::vec4(scene.background, 0.0f);
    f.environment = glm::vec4(uint_bits(shader::NO_TEXTURE), 1.0f, uint_bits(flat.env_cdf_width),
                              uint_bits(flat.env_cdf_height));
    f.width = scene.film.width;
    f.height = scene.film.height;
    f.seed = scene.film.seed;
    f.max_depth = scene.max_depth;
    f.emitter_count = uint32_t(flat.emitters.size());
    f.point_light_count = uint32_t(flat.point_lights.size());
    f.primitive_count = uint32_t(flat.primitives.size());
    f.integrator = shader::INTEGRATOR_PATH;
    f.lights = glm::vec4(0.0f);
    for (const shader::GpuEmitter& e : flat.emitters)
        f.lights.x += e.info.x * shader::luminance(glm::vec3(flat.materials[shader::prim_material(e.prim)].emission));
    return f;
}

std::vector<shader::GpuRay> camera_rays(const shader::FrameParams& frame) {
    std::vector<shader::GpuRay> rays;
    rays.reserve(size_t(frame.width) * frame.height);
    for (uint32_t y = 0; y < frame.height; ++y)
        for (uint32_t x = 0; x < frame.width; ++x) {
            glm::vec3 o, d;
            shader::camera_ray(frame, glm::vec2(x + 0.5f, y + 0.5f), glm::vec2(0.5f), o, d);
            shader::GpuRay r;
            r.origin_tmin = glm::vec4(o, 0.0f);
            r.direction_tmax = glm::vec4(d, shader::FLOAT_MAX);
            rays.push_back(r);
        }
    return rays;
}

} // namespace lantern
