// The radiosity integrator on the GPU: the patches and solvers of engine/radiosity, form
// factors from gpu::RadiosityFormFactors, and the display by kernels/radiosity_display.comp
// (Gouraud-shaded vertex radiances, or a final gather into them), over the same passes
// and tiles as the path tracer. Its twin is cpu::Radiosity.
#pragma once

#include "core/render.h"
#include "io/exact_film.h"
#include "gpu/prepared_scene.h"
#include "gpu/radiosity_form_factors.h"
#include "io/image.h"

#include <memory>
#include <optional>

namespace lantern::gpu {

class Radiosity {
  public:
    explicit Radiosity(const PreparedScene& scene); // keeps a reference
    ~Radiosity();

    // The solution, computed on the first call.
    const radiosity::RadiositySolution& solve();
    // Solves if needed, then renders options.spp jittered primary rays per pixel of
    // options.crop (the whole frame by default). device_ms counts the display kernel only.
    // `film`, when given, receives the exact sums the image was made from (io/exact_film.h).
    Image render(const RenderOptions& options, RenderStats* stats = nullptr,
                 ExactFilm* film = nullptr);

    RadiosityFormFactors& form_factors() { return *form_factors_; }
    const FlatScene& flat() const { return scene_.flat(); }

  private:
    const PreparedScene& scene_;
    vk::Context& ctx_;
    std::unique_ptr<RadiosityFormFactors> form_factors_;
    std::unique_ptr<vk::ComputePipeline> display_;
    std::optional<radiosity::RadiositySolution> solution_;
};

} // namespace lantern::gpu
