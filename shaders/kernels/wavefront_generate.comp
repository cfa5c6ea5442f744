// wavefront_generate: the camera rays of a batch of paths (shared/data/wavefront.h): path
// first + i of the pass goes into slot i, and every slot into active queue 0. For the
// Whitted integrator the camera ray is its sample's ray stack.
#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_shader_atomic_int64 : require

#include "kernels/wavefront.glsl"

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i == 0u) wf_counts[WF_COUNT_ACTIVE] = wf.count;
    if (i >= wf.count) return;
    uint j = wf.first + i;
    uint band_pixels = wf.accum.width * wf.accum.height;
    uint p = j % band_pixels;
    uint x = wf.accum.x + p % wf.accum.width;
    uint y = wf.accum.y + p / wf.accum.width;
    vec3 origin;
    vec3 dir;
    SampleKey key = pixel_sample_ray(frame, x, y, wf.sample_begin + j / band_pixels, origin, dir);
    if (wavefront_whitted()) {
        WhittedSample w;
        w.radiance = vec3(0.0f);
        w.count = 1u;
        w.key = key;
        w.pixel = p;
        store_whitted(i, w);
        store_whitted_ray(i, 0u, whitted_camera_ray(origin, dir));
    } else {
        WavefrontPath path;
        path.key = key;
        path.pixel = p;
        path_begin(path.st);
        store_path(i, path);
        store_ray(i, origin, dir);
    }
    wf_queue[i] = i;
}
