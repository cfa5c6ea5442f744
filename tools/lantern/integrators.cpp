#include "integrators.h"

#include "core/error.h"
#include "cpu/path_tracer.h"
#include "cpu/photon_mapper.h"
#include "cpu/radiosity.h"
#include "gpu/path_tracer.h"
#include "gpu/photon_mapper.h"
#include "gpu/radiosity.h"
#include "render_ao.h"

namespace lantern::cli {

namespace {

RenderOutput render_path(const Scene& scene, Backend backend, vk::Context* ctx,
                         const RenderOptions& options) {
    RenderOutput out;
    if (backend == Backend::gpu) {
        gpu::PathTracer tracer(*ctx, scene);
        out.beauty = tracer.render(options, &out.stats, &out.layers);
    } else {
        cpu::PathTracer tracer(scene);
        out.beauty = tracer.render(options, &out.stats, &out.layers);
    }
    return out;
}

// The Whitted tracer runs in the path-tracing kernel (frame.integrator selects it).
RenderOutput render_whitted(const Scene& scene, Backend backend, vk::Context* ctx,
                            const RenderOptions& options) {
    Scene whitted = scene;
    whitted.integrator = "whitted";
    return render_path(whitted, backend, ctx, options);
}

// The notes' step-count view runs in the path-tracing kernel too (INTEGRATOR_SDF_STEPS).
RenderOutput render_sdf_steps(const Scene& scene, Backend backend, vk::Context* ctx,
                              const RenderOptions& options) {
    if (scene.sdf_objects.empty())
        throw InputError(scene.source, "sdf", 0, 0,
                         "the sdf-steps view needs SDF objects, and the scene has none");
    Scene view = scene;
    view.integrator = "sdf-steps";
    return render_path(view, backend, ctx, options);
}

RenderOutput render_radiosity(const Scene& scene, Backend backend, vk::Context* ctx,
                              const RenderOptions& options) {
    reject_sdf_objects(scene, "radiosity");
    RenderOutput out;
    if (backend == Backend::gpu) {
        gpu::Radiosity radiosity(*ctx, scene);
        out.beauty = radiosity.render(options, &out.stats);
    } else {
        cpu::Radiosity radiosity(scene);
        out.beauty = radiosity.render(options, &out.stats);
    }
    return out;
}

RenderOutput render_photon(const Scene& scene, Backend backend, vk::Context* ctx,
                           const RenderOptions& options) {
    RenderOutput out;
    if (backend == Backend::gpu) {
        gpu::PhotonMapper mapper(*ctx, scene);
        out.beauty = mapper.render(options, &out.stats);
    } else {
        cpu::PhotonMapper mapper(scene);
        out.beauty = mapper.render(options, &out.stats);
    }
    return out;
}

} // namespace

void reject_sdf_objects(const Scene& scene, const char* integrator) {
    if (!scene.sdf_objects.empty())
        throw InputError(scene.source, "sdf", 0, 0,
                         std::string("the ") + integrator +
                             " integrator does not render SDF objects (path, whitted, photon, ao, ssao "
                             "and sdf-steps do)");
}

const std::vector<IntegratorEntry>& integrators() {
    static const std::vector<IntegratorEntry> table = {
        {"path",
         "unidirectional path tracing: next-event estimation and BSDF sampling combined by "
         "multiple importance sampling, Russian roulette; every material and light",
         render_path},
        {"whitted",
         "the notes' Whitted ray tracer: shadowed direct light, mirror reflection and "
         "refraction, an ambient term (the scene's integrator.ambient)",
         render_whitted},
        {"radiosity",
         "the notes' radiosity: patches with adaptive subdivision, form factors with "
         "ray-traced visibility, Gauss-Seidel / Jacobi / progressive solution, Gouraud display",
         render_radiosity},
        {"ao",
         "ray-traced ambient occlusion (the notes' A_p by Monte Carlo) at the first hit: "
         "integrator.ao_samples rays per sample within ao_distance; grey image and 'ao' layer",
         render_ao},
        {"ssao",
         "screen-space ambient occlusion from a G-buffer: ao_samples kernel points within "
         "ao_radius, range check, falloff, depth-aware blur; grey image and 'ao' layer",
         render_ssao},
        {"photon",
         "progressive photon mapping: global and caustic maps in a hashed grid, direct light "
         "by next-event estimation, specular paths ray traced; integrator.photons per pass "
         "(one pass per sample), photon_radius, photon_alpha, photon_final_gather",
         render_photon},
        {"sdf-steps",
         "the notes' step-count view of sphere tracing: each camera ray's SDF steps as a heat "
         "ramp (black none, yellow 64 or more); the mean is the 'steps' layer",
         render_sdf_steps},
    };
    return table;
}

const IntegratorEntry& find_integrator(const std::string& name) {
    std::string known;
    for (const auto& e : integrators()) {
        if (name == e.name) return e;
        known += std::string(known.empty() ? "" : ", ") + e.name;
    }
    throw InputError("unknown integrator '" + name + "' (available: " + known + ")");
}

} // namespace lantern::cli
