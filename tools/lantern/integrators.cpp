#include "integrators.h"

#include "core/error.h"
#include "cpu/path_tracer.h"
#include "cpu/radiosity.h"
#include "gpu/path_tracer.h"
#include "gpu/radiosity.h"

namespace lantern::cli {

namespace {

RenderOutput render_path(const Scene& scene, Backend backend, vk::Context* ctx,
                         const RenderOptions& options) {
    RenderOutput out;
    if (backend == Backend::gpu) {
        gpu::PathTracer tracer(*ctx, scene);
        out.beauty = tracer.render(options, &out.stats);
    } else {
        cpu::PathTracer tracer(scene);
        out.beauty = tracer.render(options, &out.stats);
    }
    return out;
}

RenderOutput render_radiosity(const Scene& scene, Backend backend, vk::Context* ctx,
                              const RenderOptions& options) {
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

} // namespace

const std::vector<IntegratorEntry>& integrators() {
    static const std::vector<IntegratorEntry> table = {
        {"path",
         "unidirectional path tracing of diffuse surfaces: next-event estimation to area and "
         "point lights, cosine-weighted bounces, Russian roulette",
         render_path},
        {"radiosity",
         "radiosity: patches with adaptive subdivision, form factors with ray-traced "
         "visibility, Gauss-Seidel / Jacobi / progressive solution, Gouraud display",
         render_radiosity},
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
