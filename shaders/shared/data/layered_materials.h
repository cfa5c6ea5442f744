// LANTERN_LAYERED_MATERIALS: metal_rough's layers (glTF KHR_materials_clearcoat's coat,
// KHR_materials_sheen's sheen) and the textures of those layers and of
// KHR_materials_specular. C++ always has them; a GPU kernel for a scene with such materials
// is compiled with SCENE_LAYERED_MATERIALS (shaders/generated/scene_features.glsl,
// FlatScene::layered_materials), and the others leave them out: on lavapipe every branch
// costs every lane. With the layers at 0 and no layer textures the two compute the same
// numbers. Read by shared/math/bsdf.h and shared/integrators/texture_eval.h.
#ifndef LANTERN_SHARED_LAYERED_MATERIALS_H
#define LANTERN_SHARED_LAYERED_MATERIALS_H
#ifdef __cplusplus
#define LANTERN_LAYERED_MATERIALS 1
#else
#include "generated/scene_features.glsl"
#define LANTERN_LAYERED_MATERIALS SCENE_LAYERED_MATERIALS
#endif
#endif
