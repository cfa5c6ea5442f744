// Implicit surfaces' GPU data (kernels/implicit_polygonise.comp and
// engine/geometry/implicit_polygonise.cpp); the field and the polygonisation are
// shared/geometry/implicit.h.
#ifndef LANTERN_SHARED_IMPLICIT_DATA_H
#define LANTERN_SHARED_IMPLICIT_DATA_H
#include "shared/geometry/bezier_patch.h"
#include "shared/geometry/implicit_field.h"

#define IMPLICIT_GROUP_SIZE 64
#define IMPLICIT_BINDING_BALLS 0    // vec4 per ball: centre, strength
#define IMPLICIT_BINDING_RADII 1    // float per ball
#define IMPLICIT_BINDING_CELLS 2    // uvec4 per cell of this level: x, y, z (in this level's cells)
#define IMPLICIT_BINDING_NEXT 3     // uvec4 per kept child; NEXT_COUNT's first uint counts them
#define IMPLICIT_BINDING_COUNTS 4   // uint per leaf: its triangles (COUNT), then their first (EMIT)
#define IMPLICIT_BINDING_VERTICES 5 // GpuTessVertex, three per triangle
#define IMPLICIT_BINDING_NEXT_COUNT 6
#define IMPLICIT_BINDING_VALUES 7   // float per leaf corner, eight a leaf: written by COUNT, read by EMIT
#define IMPLICIT_BINDING_COUNT 8
#define IMPLICIT_MODE_REFINE 0u
#define IMPLICIT_MODE_COUNT 1u
#define IMPLICIT_MODE_EMIT 2u

SHARED_BEGIN

// 32 bytes: the field and the finest grid.
struct ImplicitShape {
    vec4 origin;      // xyz: the cube's lowest corner
    float cell_size;  // of the finest cells
    float threshold;  // T
    uint field;       // IMPLICIT_*
    uint ball_count;
};
STATIC_ASSERT_SIZE(ImplicitShape, 32);

// 48 bytes of push constants.
struct ImplicitParams {
    ImplicitShape shape;
    uint mode;  // IMPLICIT_MODE_*
    uint begin; // first cell of this dispatch
    uint count;
    uint span;  // REFINE: finest cells per side of a child cell
};
STATIC_ASSERT_SIZE(ImplicitParams, 48);

SHARED_END

#endif
