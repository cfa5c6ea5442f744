// Progressive photon mapping (docs/photon-mapping.md) on each backend.
#include "cpu/photon_mapper.h"
#include "gpu/photon_mapper.h"
#include "integrator/twin.h"

namespace lantern::integrator_twins {

std::unique_ptr<Integrator> make_photon(const PreparedScene& scene) {
    auto render = [](auto& mapper, const RenderOptions& options) {
        RenderOutput out;
        ExactFilm film;
        out.beauty = mapper.render(options, &out.stats, nullptr, &film);
        out.film = std::move(film);
        return out;
    };
    return make_twin<gpu::PhotonMapper, cpu::PhotonMapper>(scene, render);
}

} // namespace lantern::integrator_twins
