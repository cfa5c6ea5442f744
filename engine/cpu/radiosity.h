// The Embree reference twin of gpu::Radiosity: the same meshing and solvers
// (engine/radiosity), form factors from cpu::RadiosityFormFactors, and the same display
// (shaders/shared/integrators/radiosity_display.h) compiled as C++, on all cores.
#pragma once

#include "core/render.h"
#include "io/exact_film.h"
#include "cpu/prepared_scene.h"
#include "cpu/radiosity_form_factors.h"
#include "io/image.h"

#include <memory>
#include <optional>

namespace lantern::cpu {

class Radiosity {
  public:
    explicit Radiosity(const PreparedScene& scene); // keeps a reference
    ~Radiosity();

    // The solution, computed on the first call.
    const radiosity::RadiositySolution& solve();
    // Solves if needed, then renders options.spp jittered primary rays per pixel.
    // `film`, when given, receives the exact sums the image was made from (io/exact_film.h).
    Image render(const RenderOptions& options, RenderStats* stats = nullptr,
                 ExactFilm* film = nullptr);

    RadiosityFormFactors& form_factors() { return *form_factors_; }
    const FlatScene& flat() const { return scene_.flat(); }

  private:
    const PreparedScene& scene_;
    const shader::FrameParams& frame_;
    std::unique_ptr<RadiosityFormFactors> form_factors_;
    std::optional<radiosity::RadiositySolution> solution_;
};

} // namespace lantern::cpu
