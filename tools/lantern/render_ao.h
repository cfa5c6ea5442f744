// The ambient-occlusion views of `lantern render`: --integrator ao (ray-traced, the notes'
// A_p by Monte Carlo) and --integrator ssao (screen space), on both backends. The AO image
// is the beauty (grey) and the EXR's "ao" layer.
#pragma once

#include "integrators.h"

namespace lantern::cli {

RenderOutput render_ao(const Scene& scene, Backend backend, vk::Context* ctx,
                       const RenderOptions& options);
RenderOutput render_ssao(const Scene& scene, Backend backend, vk::Context* ctx,
                         const RenderOptions& options);

} // namespace lantern::cli
