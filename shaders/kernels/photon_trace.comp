// photon_trace: traces one batch of photons (shared/integrators/photon_trace.h) and appends the ones
// stored at diffuse hits to the global or the caustic map, in whatever order invocations
// finish (each photon carries its id: photon index × PHOTON_MAX_BOUNCES + bounce).
// Inputs: the scene buffers; the photon lights (power and pick CDF). Outputs: the two
// photon arrays and their counters (a count beyond the capacity means "grow and retrace").
// Parameters (push constants, PhotonParams): the batch's photon range, the pass, N, the
// capacities, the scene's bounding sphere. One invocation per photon.
#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

#include "shared/data/photon_bindings.h"
#include "shared/math/camera.h"
#include "shared/math/rng.h"
#include "shared/math/pixel_sample.h"
#include "shared/math/sobol.h"
#include "shared/math/surface.h"
#include "shared/data/photon_data.h"

layout(local_size_x = PHOTON_TRACE_GROUP_SIZE) in;

#include "kernels/scene_bindings.glsl"
layout(push_constant) uniform PushConstants { PhotonParams params; };
#include "kernels/photon_maps.glsl"

#include "common/bvh_traverse.glsl"
#include "shared/math/bsdf.h"
#include "shared/math/noise.h"
#include "shared/integrators/texture_eval.h"
#include "shared/integrators/environment.h"
#include "shared/integrators/path_integrator.h"

#include "shared/integrators/photon_trace.h"

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= params.photon_count) return;
    trace_photon(params, params.photon_begin + i, frame.seed);
}
