// trace_rays over the bvh2 layout; the kernel is shaders/kernels/trace_rays_body.glsl.
#version 460
#extension GL_GOOGLE_include_directive : require

#define BVH_LAYOUT 0 // BVH_LAYOUT_BVH2
#include "kernels/trace_rays_body.glsl"
