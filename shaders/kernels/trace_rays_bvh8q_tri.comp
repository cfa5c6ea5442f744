// trace_rays over the bvh8q layout, for scenes made of triangles only; the kernel is
// shaders/kernels/trace_rays_body.glsl.
#version 460
#extension GL_GOOGLE_include_directive : require

#define BVH_LAYOUT 1 // BVH_LAYOUT_BVH8Q
#define BVH8Q_TRIANGLES_ONLY
#include "kernels/trace_rays_body.glsl"
