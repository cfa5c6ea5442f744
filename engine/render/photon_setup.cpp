#include "render/photon_setup.h"
#include "render/primitive_bounds.h"

#include "core/error.h"
#include "shared/math/surface.h"

#include <algorithm>
#include <cmath>

namespace lantern {

namespace {

// Power of a punctual light (see photon_lights).
glm::vec3 punctual_power(const shader::GpuPointLight& l, float bounds_radius) {
    const glm::vec3 i(l.intensity);
    const uint32_t type = shader::floatBitsToUint(l.position.w);
    const float pi = 3.14159265358979f;
    if (type == shader::LIGHT_DIRECTIONAL) return i * (pi * bounds_radius * bounds_radius);
    if (type != shader::LIGHT_SPOT) return i * (4.0f * pi);
    const float m = l.intensity.w;
    const float c = m > 0.0f ? std::max(l.direction.w, 0.0f) : l.direction.w;
    // ∫ cos^m over the cone of cosines [c, 1]: 2π (1 − c^{m+1}) / (m + 1)
    const float cm = c > 0.0f ? std::pow(c, m + 1.0f) : (m > 0.0f ? 0.0f : c);
    return i * (2.0f * pi * (1.0f - cm) / (m + 1.0f));
}

} // namespace

void check_photon_settings(const PhotonSettings& s, const std::string& file) {
    if (s.photons == 0)
        throw InputError(file, "integrator.photons", 0, 0,
                         "expected at least 1 photon per pass but found 0");
    if (!(s.radius >= 0.0f) || !std::isfinite(s.radius))
        throw InputError(file, "integrator.photon_radius", 0, 0,
                         "expected a radius >= 0 (0: automatic) but found " +
                             std::to_string(s.radius));
    if (!(s.alpha > 0.0f && s.alpha < 1.0f))
        throw InputError(file, "integrator.photon_alpha", 0, 0,
                         "expected a number strictly between 0 and 1 but found " +
                             std::to_string(s.alpha));
    if (s.final_gather > 256)
        throw InputError(file, "integrator.photon_final_gather", 0, 0,
                         "expected at most 256 final-gather rays but found " +
                             std::to_string(s.final_gather));
}

glm::vec3 environment_integral(const FlatScene& flat, const shader::FrameParams& frame) {
    const double pi = 3.14159265358979;
    const uint32_t id = shader::floatBitsToUint(frame.environment.x);
    if (id == shader::NO_TEXTURE || id >= flat.textures.size())
        return glm::vec3(frame.background) * float(4.0 * pi);
    const shader::GpuTexture& t = flat.textures[id];
    const uint32_t first = glm::floatBitsToUint(t.info.y);
    const uint32_t w = glm::floatBitsToUint(t.info.z);
    const uint32_t h = glm::floatBitsToUint(t.info.w);
    glm::dvec3 sum(0.0);
    for (uint32_t y = 0; y < h; ++y) {
        const double solid_angle = (2.0 * pi / w) * (pi / h) * std::sin((y + 0.5) / h * pi);
        for (uint32_t x = 0; x < w; ++x)
            sum += glm::dvec3(glm::vec3(flat.texels[first + size_t(y) * w + x])) * solid_angle;
    }
    return glm::vec3(sum * double(frame.environment.y));
}

std::vector<shader::GpuPhotonLight> photon_lights(const FlatScene& flat, glm::vec4 bounds,
                                                  const shader::FrameParams& frame) {
    std::vector<shader::GpuPhotonLight> lights;
    std::vector<glm::vec3> power;
    const float pi = 3.14159265358979f;
    for (size_t i = 0; i < flat.emitters.size(); ++i) {
        const auto& e = flat.emitters[i];
        const glm::vec4 le = flat.materials[shader::prim_material(e.prim)].emission;
        power.push_back(glm::vec3(le) *
                        (shader::primitive_area(e.prim) * pi * (le.w != 0.0f ? 2.0f : 1.0f)));
        shader::GpuPhotonLight l{};
        l.info = glm::vec4(glm::uintBitsToFloat(shader::PHOTON_LIGHT_EMITTER),
                           glm::uintBitsToFloat(uint32_t(i)), 0.0f, 0.0f);
        lights.push_back(l);
    }
    for (size_t i = 0; i < flat.point_lights.size(); ++i) {
        power.push_back(punctual_power(flat.point_lights[i], bounds.w));
        shader::GpuPhotonLight l{};
        l.info = glm::vec4(glm::uintBitsToFloat(shader::PHOTON_LIGHT_PUNCTUAL),
                           glm::uintBitsToFloat(uint32_t(i)), 0.0f, 0.0f);
        lights.push_back(l);
    }
    power.push_back(environment_integral(flat, frame) * (pi * bounds.w * bounds.w));
    {
        shader::GpuPhotonLight l{};
        l.info = glm::vec4(glm::uintBitsToFloat(shader::PHOTON_LIGHT_ENVIRONMENT), 0.0f, 0.0f,
                           0.0f);
        lights.push_back(l);
    }
    double total = 0.0;
    for (const auto& p : power)
        total += std::max(0.0, double(p.x + p.y + p.z));
    std::vector<shader::GpuPhotonLight> kept;
    double cumulative = 0.0;
    for (size_t i = 0; i < lights.size() && total > 0.0; ++i) {
        const double w = std::max(0.0, double(power[i].x + power[i].y + power[i].z));
        if (w <= 0.0) continue;
        cumulative += w;
        shader::GpuPhotonLight l = lights[i];
        l.power = glm::vec4(power[i], float(w / total));
        l.info.z = float(cumulative / total);
        kept.push_back(l);
    }
    if (!kept.empty()) kept.back().info.z = 1.0f; // no gap from rounding
    return kept;
}

glm::vec3 total_photon_power(const std::vector<shader::GpuPhotonLight>& lights) {
    glm::vec3 sum(0.0f);
    for (const auto& l : lights)
        sum += glm::vec3(l.power);
    return sum;
}

glm::vec4 scene_bounding_sphere(const FlatScene& flat) {
    if (flat.primitives.empty()) return glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    const Aabb box = world_bounds(flat);
    return glm::vec4(box.center(), std::max(0.5f * glm::length(box.extent()), 1e-6f));
}

float initial_photon_radius(const PhotonSettings& settings, const FlatScene& flat) {
    if (settings.radius > 0.0f) return settings.radius;
    const double area = world_surface_area(flat);
    const double r =
        std::sqrt(50.0 * area / (3.14159265358979 * double(std::max(settings.photons, 1u))));
    const float fallback = 0.01f * scene_bounding_sphere(flat).w;
    return r > 0.0 && std::isfinite(r) ? float(r) : fallback;
}

float progressive_radius(float r0, float alpha, uint32_t pass) {
    // ∏_{i=1}^{pass} (i + α) / (i + 1) = Γ(pass + 1 + α) / Γ(1 + α) / Γ(pass + 2)
    const double j = double(pass);
    const double log_ratio =
        std::lgamma(j + 1.0 + alpha) - std::lgamma(1.0 + alpha) - std::lgamma(j + 2.0);
    return float(double(r0) * std::sqrt(std::exp(log_ratio)));
}

PhotonSetup prepare_photons(const Scene& scene, const FlatScene& flat,
                            const shader::FrameParams& frame) {
    PhotonSetup s;
    s.settings = scene.photon;
    check_photon_settings(s.settings, scene.source);
    s.max_bounces = std::min(scene.max_depth, shader::PHOTON_MAX_BOUNCES);
    s.bounds = scene_bounding_sphere(flat);
    s.radius0 = initial_photon_radius(s.settings, flat);
    s.lights = photon_lights(flat, s.bounds, frame);
    return s;
}

uint32_t photon_table_size(uint32_t photons) {
    uint32_t t = 1024;
    while (t < photons && t < (1u << 22))
        t *= 2;
    return t;
}

} // namespace lantern
