// The ambient-occlusion views: ray-traced AO (the notes' A_p by Monte Carlo) and screen-space
// AO, on each backend. The AO image is the beauty (grey) and the EXR's "ao" layer.
#include "cpu/ao.h"
#include "film/ao_frame.h"
#include "gpu/ao.h"
#include "integrator/twin.h"

namespace lantern::integrator_twins {

std::unique_ptr<Integrator> make_ao(const PreparedScene& scene) {
    auto render = [](auto& ao, const RenderOptions& options) {
        RenderOutput out;
        const AoFrame frame = ao.rtao(options, &out.stats);
        ao_render_output(frame, out.stats.window, out.beauty, out.layers);
        return out;
    };
    return make_twin<gpu::AmbientOcclusion, cpu::AmbientOcclusion>(scene, render);
}

// One pass over the whole frame: SSAO is a function of the G-buffer, so more samples per
// pixel would repeat it; the crop is cut from it.
std::unique_ptr<Integrator> make_ssao(const PreparedScene& scene) {
    auto render = [](auto& ao, const RenderOptions& options) {
        RenderOutput out;
        const AoFrame frame = ao.ssao(&out.stats);
        out.stats.window = resolve_crop(options, frame.width, frame.height);
        ao_render_output(frame, out.stats.window, out.beauty, out.layers);
        return out;
    };
    return make_twin<gpu::AmbientOcclusion, cpu::AmbientOcclusion>(scene, render);
}

} // namespace lantern::integrator_twins
