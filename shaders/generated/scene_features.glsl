// What a scene uses that the kernels compile in only when it does: the shipped file, for a
// scene with none of it. engine/gpu/scene_kernel.cpp compiles a scene's kernels at load time
// with its own version (scene_features_glsl) where the scene needs one.
// SCENE_ALPHA_TESTED: some triangle's material has alphaMode MASK or BLEND, so the
// traversals test alpha (shared/integrators/texture_eval.h alpha_passes).
// SCENE_INSTANCED: the scene has instances of meshes (Scene::instances), so the traversals
// walk two levels (shared/integrators/instance.h).
// SCENE_LAYERED_MATERIALS: some metal_rough material has a clearcoat or a sheen
// (shared/math/bsdf.h).
#ifndef LANTERN_SCENE_FEATURES
#define LANTERN_SCENE_FEATURES
#define SCENE_ALPHA_TESTED 0
#define SCENE_INSTANCED 0
#define SCENE_LAYERED_MATERIALS 0
#endif
