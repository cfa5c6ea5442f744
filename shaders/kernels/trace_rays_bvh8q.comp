// trace_rays over the bvh8q layout; the kernel is shaders/kernels/trace_rays_body.glsl.
#version 460
#extension GL_GOOGLE_include_directive : require

#define BVH_LAYOUT 1 // BVH_LAYOUT_BVH8Q
#include "kernels/trace_rays_body.glsl"
