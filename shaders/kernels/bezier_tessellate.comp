// bezier_tessellate: bicubic Bezier patches into triangles, by the plan the host made
// (engine/geometry/bezier_tessellation.h: segments per edge and per side by the notes'
// flatness test). One kernel, three kinds of dispatch (TessParams::mode): one invocation per
// vertex (position from the Bernstein sum, or from the edge's own four points for edge
// vertices; normal from dP/du × dP/dv; (u, v)), one per interior grid quad (two triangles),
// and one per patch edge (its strip to the grid, a zipper). The arithmetic is
// shared/geometry/bezier_patch.h, which the C++ tessellator runs too.
// Inputs: patches[] (GpuTessPatch), control[] (vec4, 16 per patch). Outputs: vertices[]
// (GpuTessVertex), indices[] (three per triangle, into the whole mesh). Parameters:
// TessParams (the mode and this dispatch's range of items).
#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/geometry/bezier_patch.h"

layout(local_size_x = TESS_GROUP_SIZE) in;

layout(std430, binding = TESS_BINDING_PATCHES) readonly buffer PatchBuffer { GpuTessPatch patches[]; };
layout(std430, binding = TESS_BINDING_CONTROL) readonly buffer ControlBuffer { vec4 control[]; };
layout(std430, binding = TESS_BINDING_VERTICES) writeonly buffer VertexBuffer { GpuTessVertex vertices[]; };
layout(std430, binding = TESS_BINDING_INDICES) writeonly buffer IndexBuffer { uint indices[]; };
layout(push_constant) uniform PushConstants { TessParams params; };

// The last patch whose first item (vertex or quad) is at or before `item`.
uint patch_of(uint item, bool quads) {
    uint lo = 0u;
    uint hi = params.patch_count - 1u;
    while (lo < hi) {
        uint mid = (lo + hi + 1u) / 2u;
        uint first = quads ? patches[mid].quad_offset : patches[mid].vertex_offset;
        if (first <= item)
            lo = mid;
        else
            hi = mid - 1u;
    }
    return lo;
}

void put(uint triangle, uint base, uvec3 t) {
    indices[3u * triangle] = base + t.x;
    indices[3u * triangle + 1u] = base + t.y;
    indices[3u * triangle + 2u] = base + t.z;
}

void main() {
    uint index = gl_GlobalInvocationID.x;
    if (index >= params.count) return;
    uint item = params.begin + index;
    if (params.mode == TESS_MODE_VERTICES) {
        uint p = patch_of(item, false);
        GpuTessPatch tp = patches[p];
        vec3 cp[16];
        for (uint i = 0u; i < 16u; ++i)
            cp[i] = control[tp.control_offset + i].xyz;
        vertices[item] = tess_vertex(tp, cp, item - tp.vertex_offset);
    } else if (params.mode == TESS_MODE_QUADS) {
        // Patches without quads share their quad_offset with the next: the search finds the
        // last of them, the one that has the quad.
        uint p = patch_of(item, true);
        GpuTessPatch tp = patches[p];
        uint q = item - tp.quad_offset;
        put(tp.triangle_offset + 2u * q, tp.vertex_offset, tess_quad_triangle(tp, q, false));
        put(tp.triangle_offset + 2u * q + 1u, tp.vertex_offset, tess_quad_triangle(tp, q, true));
    } else {
        GpuTessPatch tp = patches[item / 4u];
        uint k = item % 4u;
        uint first = tp.triangle_offset + tess_strip_first_triangle(tp, k);
        uint steps = tess_edge_segments(tp, k) + tess_edge_inner_segments(tp, k);
        for (uint s = 0u; s < steps; ++s) {
            bool degenerate;
            uvec3 t = tess_strip_step(tp, k, s, degenerate);
            if (!degenerate) put(first + tess_strip_slot(tp, k, s), tp.vertex_offset, t);
        }
    }
}
