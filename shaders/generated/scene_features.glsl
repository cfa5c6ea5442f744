// What a scene uses that the kernels compile in only when it does: the shipped file, for a
// scene with none of it. engine/gpu/scene_kernel.cpp compiles a scene's kernels at load time
// with its own version (scene_features_glsl) where the scene needs one.
// SCENE_ALPHA_TESTED: some triangle's material has alphaMode MASK or BLEND, so the
// traversals test alpha (shared/integrators/texture_eval.h alpha_passes).
// SCENE_INSTANCED: the scene has instances of meshes (Scene::instances), so the traversals
// walk two levels (shared/integrators/instance.h).
// SCENE_LAYERED_MATERIALS: some metal_rough material has a clearcoat or a sheen
// (shared/math/bsdf.h).
// SCENE_CSG: the scene has CSG shapes, so the traversals trace their trees by ray intervals
// (shared/integrators/csg.h).
// The rest (shared/data/scene_features.h) are on here, for every scene: a bit per material
// type (1 << MATERIAL_*) and texture kind (1 << TEXTURE_*), spheres, punctual lights, an
// environment map, and SCENE_INTEGRATOR, one INTEGRATOR_* or 255 for any.
#ifndef LANTERN_SCENE_FEATURES
#define LANTERN_SCENE_FEATURES
#define SCENE_ALPHA_TESTED 0
#define SCENE_INSTANCED 0
#define SCENE_LAYERED_MATERIALS 0
#define SCENE_CSG 0
#define SCENE_MATERIAL_TYPES 0xffffffffu
#define SCENE_TEXTURE_KINDS 0xffffffffu
#define SCENE_SPHERES 1
#define SCENE_PUNCTUAL_LIGHTS 1
#define SCENE_ENVIRONMENT_MAP 1
#define SCENE_INTEGRATOR 255u
#endif
