// The integrators of the path-tracing kernel (kernels/pathtrace.comp and its Embree twin,
// shared/integrators/path_integrator.h): path tracing, the notes' Whitted ray tracer and the
// SDF step-count view, told apart by the frame's integrator mode.
#include "core/error.h"
#include "cpu/path_tracer.h"
#include "gpu/path_tracer.h"
#include "integrator/twin.h"

namespace lantern::integrator_twins {

namespace {

std::unique_ptr<Integrator> make_mode(const PreparedScene& scene, uint32_t mode) {
    auto render = [](auto& tracer, const RenderOptions& options) {
        RenderOutput out;
        ExactFilm film;
        out.beauty = tracer.render(options, &out.stats, &out.layers, &film);
        out.film = std::move(film);
        return out;
    };
    return make_twin<gpu::PathTracer, cpu::PathTracer>(scene, render, mode);
}

} // namespace

std::unique_ptr<Integrator> make_path(const PreparedScene& scene) {
    return make_mode(scene, shader::INTEGRATOR_PATH);
}

std::unique_ptr<Integrator> make_whitted(const PreparedScene& scene) {
    return make_mode(scene, shader::INTEGRATOR_WHITTED);
}

std::unique_ptr<Integrator> make_sdf_steps(const PreparedScene& scene) {
    if (scene.scene().sdf_objects.empty())
        throw InputError(scene.scene().source, "sdf", 0, 0,
                         "the sdf-steps view needs SDF objects, and the scene has none");
    return make_mode(scene, shader::INTEGRATOR_SDF_STEPS);
}

} // namespace lantern::integrator_twins
