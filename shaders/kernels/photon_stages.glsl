// What the photon stages share (kernels/photon_stage_*.comp, engine/gpu/photon_mapper.cpp):
// photon tracing split as the path tracer's wavefront is (shared/data/wavefront.h), over
// the same queues: the photons of a batch leave their lights into slots; each bounce the
// extension finds every active photon's closest hit and puts it into the bin of the hit's
// material type, and one scattering kernel per bin, compiled for that type alone, stores
// and scatters it (photon_hit of shared/integrators/photon_trace.h, as trace_photon runs it
// in kernels/photon_trace.comp). Stored photons carry their ids and each map's cells are
// sorted by id before the gather, so the order they are stored in changes nothing.
#include "shared/data/photon_bindings.h"
#include "shared/data/wavefront.h"
#include "shared/math/camera.h"
#include "shared/math/rng.h"
#include "shared/math/pixel_sample.h"
#include "shared/math/sobol.h"
#include "shared/math/surface.h"
#include "shared/data/photon_data.h"

layout(local_size_x = WAVEFRONT_GROUP) in;

#include "kernels/scene_bindings.glsl"
layout(std430, binding = BINDING_PHOTON_STAGE_STATE) buffer StateBuffer { vec4 ps_state[]; };
layout(std430, binding = BINDING_PHOTON_STAGE_HITS) buffer HitBuffer { vec4 ps_hits[]; };
layout(push_constant) uniform PushConstants {
    WavefrontParams wf;   // the stage's queue, bounce and bin (wf.mode)
    PhotonParams params;  // the batch: params.photon_begin + slot is the slot's photon
};
#include "kernels/photon_maps.glsl"
#include "kernels/wavefront_queues.glsl"

#include "common/bvh_traverse.glsl"
#include "shared/math/bsdf.h"
#include "shared/math/noise.h"
#include "shared/integrators/texture_eval.h"
#include "shared/integrators/environment.h"
#include "shared/integrators/path_integrator.h"
#include "shared/integrators/photon_trace.h"

void store_photon_path(uint slot, PhotonPath p) {
    ps_state[PHOTON_STAGE_STATE_VEC4S * slot + 0u] = vec4(p.ph.origin, 0.0f);
    ps_state[PHOTON_STAGE_STATE_VEC4S * slot + 1u] =
        vec4(p.ph.dir, uintBitsToFloat(p.diffuse_before ? 1u : 0u));
    ps_state[PHOTON_STAGE_STATE_VEC4S * slot + 2u] = vec4(p.ph.power, 0.0f);
}

PhotonPath load_photon_path(uint slot) {
    PhotonPath p;
    vec4 d = ps_state[PHOTON_STAGE_STATE_VEC4S * slot + 1u];
    p.ph.origin = ps_state[PHOTON_STAGE_STATE_VEC4S * slot + 0u].xyz;
    p.ph.dir = d.xyz;
    p.diffuse_before = floatBitsToUint(d.w) != 0u;
    p.ph.power = ps_state[PHOTON_STAGE_STATE_VEC4S * slot + 2u].xyz;
    return p;
}
