// NURBS tessellation's GPU data and its pure helpers (the grid's welding and triangles),
// shared by kernels/nurbs_tessellate.comp and engine/geometry/nurbs_tessellation.cpp. The
// surface itself is evaluated by shared/geometry/nurbs.h.
//
// A surface is cut into a grid of grid_u × grid_v vertices at parameters the host chose
// (every knot among them), u fastest. Where the surface closes on itself (its first and
// last columns, or rows, of control points are the same and its knots are clamped) the last
// column's vertices are the first column's; where a row or column of control points is one
// point repeated (a pole of a surface of revolution), that side's vertices are all one.
// Triangles that this welding makes degenerate are left out by the host.
#ifndef LANTERN_SHARED_NURBS_DATA_H
#define LANTERN_SHARED_NURBS_DATA_H
#include "shared/geometry/bezier_patch.h"

#define NURBS_MAX_DEGREE 7
#define NURBS_MAX_ORDER 8
#define NURBS_GROUP_SIZE 64
#define NURBS_BINDING_KNOTS 0    // float: knots_u then knots_v
#define NURBS_BINDING_CONTROL 1  // vec4 (w x, w y, w z, w), u fastest
#define NURBS_BINDING_PARAMS 2   // float: the grid's u parameters, then its v parameters
#define NURBS_BINDING_VERTICES 3 // GpuTessVertex per grid vertex
#define NURBS_BINDING_INDICES 4  // uint, three per triangle (two per grid quad)
#define NURBS_BINDING_COUNT 5
#define NURBS_MODE_VERTICES 0u
#define NURBS_MODE_QUADS 1u
// NurbsTessParams::flags
#define NURBS_CLOSED_U 1u
#define NURBS_CLOSED_V 2u
#define NURBS_POLE_U0 4u  // the column u = u_min is one point
#define NURBS_POLE_U1 8u  // u = u_max
#define NURBS_POLE_V0 16u // the row v = v_min
#define NURBS_POLE_V1 32u // v = v_max

SHARED_BEGIN

// 32 bytes: a surface's sizes and where its knots and control points start.
struct NurbsShape {
    uint count_u;  // control points along u (n)
    uint count_v;
    uint degree_u; // p
    uint degree_v;
    uint knots_u; // first of its count_u + degree_u + 1 knots
    uint knots_v;
    uint control; // first of its count_u × count_v control points
    uint pad0;
};
STATIC_ASSERT_SIZE(NurbsShape, 32);

// 64 bytes of push constants.
struct NurbsTessParams {
    NurbsShape shape;
    uint mode;  // NURBS_MODE_*
    uint begin; // first item of this dispatch
    uint count;
    uint flags; // NURBS_CLOSED_*, NURBS_POLE_*
    uint grid_u; // vertices per row
    uint grid_v;
    uint pad0;
    uint pad1;
};
STATIC_ASSERT_SIZE(NurbsTessParams, 64);

// The vertex grid vertex (i, j) is drawn with, after the welding above.
INLINE uint nurbs_grid_vertex(NurbsTessParams t, uint i, uint j) {
    if ((t.flags & NURBS_CLOSED_U) != 0u && i == t.grid_u - 1u) i = 0u;
    if ((t.flags & NURBS_CLOSED_V) != 0u && j == t.grid_v - 1u) j = 0u;
    if ((t.flags & NURBS_POLE_V0) != 0u && j == 0u) i = 0u;
    if ((t.flags & NURBS_POLE_V1) != 0u && j == t.grid_v - 1u) i = 0u;
    if ((t.flags & NURBS_POLE_U0) != 0u && i == 0u) j = 0u;
    if ((t.flags & NURBS_POLE_U1) != 0u && i == t.grid_u - 1u) j = 0u;
    return j * t.grid_u + i;
}

// Triangle `second` (0 or 1) of grid quad q (u fastest), counter-clockwise in (u, v).
INLINE uvec3 nurbs_quad_triangle(NurbsTessParams t, uint q, bool second) {
    uint i = q % (t.grid_u - 1u);
    uint j = q / (t.grid_u - 1u);
    uint a = nurbs_grid_vertex(t, i, j);
    uint b = nurbs_grid_vertex(t, i + 1u, j);
    uint c = nurbs_grid_vertex(t, i + 1u, j + 1u);
    uint d = nurbs_grid_vertex(t, i, j + 1u);
    if (second) return uvec3(a, c, d);
    return uvec3(a, b, c);
}

SHARED_END

#endif
