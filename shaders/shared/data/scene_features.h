// What a scene's kernels are compiled for (issue: kernels specialised per scene). A GPU
// kernel gets the scene's own shaders/generated/scene_features.glsl from
// engine/gpu/scene_kernel.cpp (scene_features_glsl): the material types, texture kinds and
// lights the scene has, spheres or not, and the integrator the kernel runs. Code for what
// the scene lacks is behind a test of a compile-time constant and so compiled out: on
// lavapipe every branch body costs every lane, and on a GPU it costs registers. C++ (the
// Embree twin) has everything, and so does the shipped file (the build-time SPIR-V).
// Read by shared/math/bsdf.h, shared/integrators/*.h and common/*_traverse.glsl.
#ifndef LANTERN_SHARED_SCENE_FEATURES_H
#define LANTERN_SHARED_SCENE_FEATURES_H
#ifdef __cplusplus
#define SCENE_MATERIAL_TYPES 0xffffffffu
#define SCENE_TEXTURE_KINDS 0xffffffffu
#define SCENE_SPHERES 1
#define SCENE_PUNCTUAL_LIGHTS 1
#define SCENE_ENVIRONMENT_MAP 1
#define SCENE_INTEGRATOR SCENE_ANY_INTEGRATOR
#else
#include "generated/scene_features.glsl"
#endif
// The kernel serves every integrator (frame.integrator decides).
#define SCENE_ANY_INTEGRATOR 255u
// Constant expressions: some material is of type t; some texture of kind k; the kernel
// may run integrator i.
#define SCENE_HAS_MATERIAL(t) ((SCENE_MATERIAL_TYPES & (1u << (t))) != 0u)
#define SCENE_HAS_TEXTURE_KIND(k) ((SCENE_TEXTURE_KINDS & (1u << (k))) != 0u)
#define SCENE_RUNS_INTEGRATOR(i) (SCENE_INTEGRATOR == SCENE_ANY_INTEGRATOR || SCENE_INTEGRATOR == (i))
#endif
