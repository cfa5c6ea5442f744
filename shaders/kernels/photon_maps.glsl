// The photon tracer's buffers beyond the scene's (shared/data/photon_bindings.h) and how a
// stored photon is appended to its map, shared by kernels/photon_trace.comp and the photon
// stages (kernels/photon_stage_*.comp), which provide `params` (PhotonParams) as push
// constants.
layout(std430, binding = BINDING_PHOTON_LIGHTS) readonly buffer PhotonLightBuffer { GpuPhotonLight photon_lights[]; };
layout(std430, binding = BINDING_GLOBAL_PHOTONS) writeonly buffer GlobalBuffer { GpuPhoton global_photons[]; };
layout(std430, binding = BINDING_CAUSTIC_PHOTONS) writeonly buffer CausticBuffer { GpuPhoton caustic_photons[]; };
layout(std430, binding = BINDING_PHOTON_COUNTERS) buffer CounterBuffer { uint photon_counters[]; };

void store_photon(uint map, GpuPhoton p) {
    uint i = atomicAdd(photon_counters[map], 1u);
    if (map == PHOTON_MAP_GLOBAL) {
        if (i < params.global_capacity) global_photons[i] = p;
    } else if (i < params.caustic_capacity) {
        caustic_photons[i] = p;
    }
}
