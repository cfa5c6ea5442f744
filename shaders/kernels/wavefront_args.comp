// wavefront_args: one invocation between the wavefront's stages (shared/data/wavefront.h)
// writes the indirect dispatch of the next stage from the queue lengths and empties the
// queues that stage fills.
#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_shader_atomic_int64 : require

#define WAVEFRONT_NO_SCENE 1
#include "kernels/wavefront.glsl"

uint groups(uint n) { return (n + WAVEFRONT_GROUP - 1u) / WAVEFRONT_GROUP; }

void main() {
    if (gl_GlobalInvocationID.x != 0u) return;
    if (wf.mode == WF_MODE_BEFORE_EXTEND) {
        wf_counts[WF_ARGS] = groups(wf_counts[WF_COUNT_ACTIVE + wf.queue]);
        wf_counts[WF_ARGS + 1u] = 1u;
        wf_counts[WF_ARGS + 2u] = 1u;
        for (uint b = 0u; b < WAVEFRONT_BINS; ++b) wf_counts[WF_COUNT_BIN + b] = 0u;
        // (The Whitted extension puts the samples whose ray missed there.)
        wf_counts[WF_COUNT_ACTIVE + 1u - wf.queue] = 0u;
    } else if (wf.mode == WF_MODE_BEFORE_SHADE) {
        for (uint b = 0u; b < WAVEFRONT_BINS; ++b) {
            wf_counts[WF_ARGS_BIN + 3u * b] = groups(wf_counts[WF_COUNT_BIN + b]);
            wf_counts[WF_ARGS_BIN + 3u * b + 1u] = 1u;
            wf_counts[WF_ARGS_BIN + 3u * b + 2u] = 1u;
        }
        wf_counts[WF_COUNT_SHADOW] = 0u;
    } else {
        wf_counts[WF_ARGS_SHADOW] = groups(wf_counts[WF_COUNT_SHADOW]);
        wf_counts[WF_ARGS_SHADOW + 1u] = 1u;
        wf_counts[WF_ARGS_SHADOW + 2u] = 1u;
    }
}
