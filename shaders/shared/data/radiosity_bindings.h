// Descriptor bindings and workgroup sizes of the radiosity kernels, after the scene's
// (shared/data/bindings.h), shared by the kernels and engine/gpu/radiosity*.
#ifndef LANTERN_SHARED_RADIOSITY_BINDINGS_H
#define LANTERN_SHARED_RADIOSITY_BINDINGS_H
#include "shared/data/bindings.h"

// radiosity_form_factors
#define BINDING_RAD_ELEMENTS (SCENE_BINDING_COUNT + 0)
#define BINDING_RAD_ROWS (SCENE_BINDING_COUNT + 1)        // uint element id of each row
#define BINDING_RAD_FORM_FACTORS (SCENE_BINDING_COUNT + 2) // float per (row, column)
#define RAD_FORM_FACTOR_BINDING_COUNT (SCENE_BINDING_COUNT + 3)

// radiosity_hemicube: elements and rows as above, then
#define BINDING_RAD_ITEMS (SCENE_BINDING_COUNT + 2)       // uint element per (row, pixel)
#define BINDING_RAD_PATCH_NODES (SCENE_BINDING_COUNT + 3) // GpuPatchNode
#define BINDING_RAD_PATCH_ROOTS (SCENE_BINDING_COUNT + 4) // uint node per global prim id
#define RAD_HEMICUBE_BINDING_COUNT (SCENE_BINDING_COUNT + 5)

// radiosity_display: patch nodes and roots as above, then
#define BINDING_RAD_ELEMENT_SHADING (SCENE_BINDING_COUNT + 5) // GpuElementShading
#define BINDING_RAD_VERTEX_RADIANCE (SCENE_BINDING_COUNT + 6) // vec4
#define BINDING_RAD_ACCUM (SCENE_BINDING_COUNT + 7)           // vec4 per pixel: sum, count
#define RAD_DISPLAY_BINDING_COUNT (SCENE_BINDING_COUNT + 8)

#define RAD_GROUP_SIZE 64
#define RAD_DISPLAY_GROUP_X 8
#define RAD_DISPLAY_GROUP_Y 8

#endif
