// photon_stage_emit: the photons of a batch leave their lights (photon_begin), photon
// params.photon_begin + i into slot i; those that carry light go into active queue 0 (the
// host empties the counters first).
#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

#include "kernels/photon_stages.glsl"

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= params.photon_count) return;
    PhotonPath path;
    if (!photon_begin(params, params.photon_begin + i, frame.seed, path)) return;
    store_photon_path(i, path);
    enqueue(WF_COUNT_ACTIVE, i);
}
