// The notes' radiosity (engine/radiosity) over the form factors and display of each backend.
#include "core/error.h"
#include <stdexcept>
#include "cpu/radiosity.h"
#include "gpu/radiosity.h"
#include "integrator/twin.h"

namespace lantern::integrator_twins {

std::unique_ptr<Integrator> make_radiosity(const PreparedScene& scene) {
    // Patches are cut from meshes: an SDF object or a CSG shape would be left out of the
    // solution.
    if (!scene.scene().sdf_objects.empty())
        throw InputError(scene.scene().source, "sdf", 0, 0,
                         "the radiosity integrator does not render SDF objects (path, whitted, "
                         "photon, ao, ssao and sdf-steps do)");
    if (!scene.scene().csg_shapes.empty())
        throw InputError(scene.scene().source, "shapes", 0, 0,
                         "the radiosity integrator does not render CSG shapes (path, whitted, "
                         "photon, ao and ssao do)");
    if (!scene.scene().implicit_surfaces.empty())
        throw InputError(scene.scene().source, "shapes", 0, 0,
                         "the radiosity integrator does not render implicit shapes traced "
                         "directly (give them \"render\": \"polygonise\")");
    if (!scene.scene().instances.empty())
        throw std::logic_error("radiosity over instances: adapt_scene_to_integrator expands them");
    return make_twin<gpu::Radiosity, cpu::Radiosity>(scene, render_beauty);
}

} // namespace lantern::integrator_twins
