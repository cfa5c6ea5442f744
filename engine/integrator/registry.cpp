// The integrator registry: every name Lantern renders with, what --help says of it, and the
// factory that makes it over a prepared scene. Adding an integrator is one line here, its own
// file in this folder (a factory over its two backend twins) and its tests.
#include "core/error.h"
#include "integrator/curvature.h"
#include "integrator/twin.h"
#include "scene/transform.h"

#include <functional>

namespace lantern {

namespace {

struct Entry {
    IntegratorInfo info;
    std::unique_ptr<Integrator> (*make)(const PreparedScene&);
};

const std::vector<Entry>& table() {
    using namespace integrator_twins;
    static const std::vector<Entry> entries = {
        {{"path", "unidirectional path tracing: next-event estimation and BSDF sampling combined "
                  "by multiple importance sampling, Russian roulette; every material and light", true},
         make_path},
        {{"whitted", "the notes' Whitted ray tracer: shadowed direct light, mirror reflection "
                     "and refraction, an ambient term (the scene's integrator.ambient)", true},
         make_whitted},
        {{"radiosity", "the notes' radiosity: patches with adaptive subdivision, form factors "
                       "with ray-traced visibility, Gauss-Seidel / Jacobi / progressive "
                       "solution, Gouraud display", true},
         make_radiosity},
        {{"ao", "ray-traced ambient occlusion (the notes' A_p by Monte Carlo) at the first hit: "
                "integrator.ao_samples rays per sample within ao_distance; grey image and 'ao' "
                "layer"},
         make_ao},
        {{"ssao", "screen-space ambient occlusion from a G-buffer: ao_samples kernel points "
                  "within ao_radius, range check, falloff, depth-aware blur; grey image and "
                  "'ao' layer"},
         make_ssao},
        {{"photon", "progressive photon mapping: global and caustic maps in a hashed grid, "
                    "direct light by next-event estimation, specular paths ray traced; "
                    "integrator.photons per pass (one pass per sample), photon_radius, "
                    "photon_alpha, photon_final_gather", true},
         make_photon},
        {{"sdf-steps", "the notes' step-count view of sphere tracing: each camera ray's SDF "
                       "steps as a heat ramp (black none, yellow 64 or more); the mean is the "
                       "'steps' layer", true},
         make_sdf_steps},
        {{"curvature", "the notes' discrete Gaussian curvature of meshes (angle deficit over a "
                       "third of the area around each vertex) in false colour: blue negative, "
                       "white 0, red positive, full at the 95th percentile of |K|; grey for "
                       "boundaries and other shapes; shaded by the ambient occlusion", true},
         make_curvature},
    };
    return entries;
}

const Entry& find(const std::string& name, const std::string& file, const SourcePlace& place,
                  const std::string& what) {
    std::string known;
    for (const Entry& e : table()) {
        if (name == e.info.name) return e;
        known += std::string(known.empty() ? "" : ", ") + e.info.name;
    }
    const std::string message = "unknown integrator '" + name + "' (available: " + known + ")";
    if (!place.json_path.empty())
        throw InputError(file, place.json_path, place.line, place.column, message);
    throw InputError(what == "integrator" ? message : what + ": " + message);
}

} // namespace

bool integrator_keeps_sums(const std::string& name) {
    for (const Entry& e : table())
        if (name == e.info.name) return e.info.exact_sums;
    return false;
}

const std::vector<IntegratorInfo>& integrators() {
    static const std::vector<IntegratorInfo> infos = [] {
        std::vector<IntegratorInfo> v;
        for (const Entry& e : table()) v.push_back(e.info);
        return v;
    }();
    return infos;
}

void check_integrator_name(const std::string& name, const std::string& file,
                           const SourcePlace& place, const std::string& what) {
    find(name, file, place, what);
}

void check_scene_integrator(const Scene& scene) {
    check_integrator_name(scene.integrator, scene.source, scene.integrator_place);
}

std::unique_ptr<Integrator> make_integrator(const std::string& name, const PreparedScene& scene) {
    const Scene& s = scene.scene();
    const SourcePlace place = name == s.integrator ? s.integrator_place : SourcePlace{};
    return find(name, s.source, place, "integrator").make(scene);
}

void adapt_scene_to_integrator(Scene& scene) {
    if (scene.integrator == "radiosity") expand_instances(scene);
    if (scene.integrator == "curvature" && !(scene.curvature_view_scale > 0.0f))
        make_curvature_view(scene);
}

RenderOutput render_scene(const Scene& scene, Backend backend, vk::Context* ctx,
                          const RenderOptions& options) {
    check_scene_integrator(scene);
    if (has_surfaces_to_tessellate(scene)) { // before the curvature view, which colours meshes
        Scene tessellated = scene;
        tessellate_scene(tessellated, backend, ctx);
        return render_scene(tessellated, backend, ctx, options);
    }
    if ((scene.integrator == "radiosity" && !scene.instances.empty()) ||
        (scene.integrator == "curvature" && !(scene.curvature_view_scale > 0.0f))) {
        Scene adapted = scene;
        adapt_scene_to_integrator(adapted);
        return render_scene(adapted, backend, ctx, options);
    }
    PreparedScene prepared(scene, backend, ctx);
    return make_integrator(scene.integrator, prepared)->render(options);
}

} // namespace lantern
