// How an integrator of the registry is built over its two backend twins (gpu::X and cpu::X,
// each constructed from its backend's prepared scene): make_twin picks the twin of the
// scene's backend and wraps it, with `render(twin, options)` turning the twin's call into a
// RenderOutput. Private to engine/integrator.
#pragma once

#include "cpu/prepared_scene.h"
#include "gpu/prepared_scene.h"
#include "integrator/integrator.h"

#include <memory>
#include <utility>

namespace lantern::integrator_twins {

template <class Twin, class RenderFn> class TwinIntegrator final : public Integrator {
  public:
    template <class... Args>
    explicit TwinIntegrator(RenderFn render, Args&&... args)
        : twin_(std::forward<Args>(args)...), render_(render) {}
    RenderOutput render(const RenderOptions& options) override { return render_(twin_, options); }

  private:
    Twin twin_;
    RenderFn render_;
};

template <class GpuTwin, class CpuTwin, class RenderFn, class... Args>
std::unique_ptr<Integrator> make_twin(const PreparedScene& scene, RenderFn render, Args... args) {
    if (scene.backend() == Backend::gpu)
        return std::make_unique<TwinIntegrator<GpuTwin, RenderFn>>(render, scene.gpu(), args...);
    return std::make_unique<TwinIntegrator<CpuTwin, RenderFn>>(render, scene.cpu(), args...);
}

// The render of twins whose render(options, &stats, &film) returns the beauty alone.
inline constexpr auto render_beauty = [](auto& twin, const RenderOptions& options) {
    RenderOutput out;
    ExactFilm film;
    out.beauty = twin.render(options, &out.stats, &film);
    out.film = std::move(film);
    return out;
};

// The factories of registry.cpp's table, one file each.
std::unique_ptr<Integrator> make_path(const PreparedScene& scene);
std::unique_ptr<Integrator> make_whitted(const PreparedScene& scene);
std::unique_ptr<Integrator> make_sdf_steps(const PreparedScene& scene);
std::unique_ptr<Integrator> make_curvature(const PreparedScene& scene);
std::unique_ptr<Integrator> make_radiosity(const PreparedScene& scene);
std::unique_ptr<Integrator> make_ao(const PreparedScene& scene);
std::unique_ptr<Integrator> make_ssao(const PreparedScene& scene);
std::unique_ptr<Integrator> make_photon(const PreparedScene& scene);

} // namespace lantern::integrator_twins
