// Progressive photon mapping (docs/photon-mapping.md) on each backend.
#include "cpu/photon_mapper.h"
#include "gpu/photon_mapper.h"
#include "integrator/twin.h"

namespace lantern::integrator_twins {

std::unique_ptr<Integrator> make_photon(const PreparedScene& scene) {
    return make_twin<gpu::PhotonMapper, cpu::PhotonMapper>(scene, render_beauty);
}

} // namespace lantern::integrator_twins
