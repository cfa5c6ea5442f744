// nurbs_tessellate: a NURBS surface (the notes' Appendix C) into a grid of triangles at the
// parameters the host chose (engine/geometry/nurbs_tessellation.h: every knot, and segments
// within each span by the notes' flatness test). Two kinds of dispatch
// (NurbsTessParams::mode): one invocation per grid vertex (the surface point by the
// Cox–de Boor basis, its normal dS/du × dS/dv, its (u, v)), and one per grid quad (two
// triangles, with the seams and poles welded). The arithmetic is shared/geometry/nurbs.h and
// nurbs_data.h, which the C++ tessellator runs too.
// Inputs: knots[], control[] ((w x, w y, w z, w)), params[] (the grid's u then v parameters).
// Outputs: vertices[] (GpuTessVertex), indices[]. Parameters: NurbsTessParams.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/geometry/nurbs_data.h"

layout(local_size_x = NURBS_GROUP_SIZE) in;

layout(std430, binding = NURBS_BINDING_KNOTS) readonly buffer KnotBuffer { float knots[]; };
layout(std430, binding = NURBS_BINDING_CONTROL) readonly buffer ControlBuffer { vec4 control[]; };
layout(std430, binding = NURBS_BINDING_PARAMS) readonly buffer ParamBuffer { float params[]; };
layout(std430, binding = NURBS_BINDING_VERTICES) writeonly buffer VertexBuffer { GpuTessVertex vertices[]; };
layout(std430, binding = NURBS_BINDING_INDICES) writeonly buffer IndexBuffer { uint indices[]; };
layout(push_constant) uniform PushConstants { NurbsTessParams tess; };

float nurbs_knot(uint i) { return knots[i]; }
vec4 nurbs_control(uint i) { return control[i]; }

#include "shared/geometry/nurbs.h"

void main() {
    uint index = gl_GlobalInvocationID.x;
    if (index >= tess.count) return;
    uint item = tess.begin + index;
    if (tess.mode == NURBS_MODE_VERTICES) {
        float u = params[item % tess.grid_u];
        float v = params[tess.grid_u + item / tess.grid_u];
        vertices[item] = nurbs_vertex(tess.shape, u, v);
    } else {
        for (uint k = 0u; k < 2u; ++k) {
            uvec3 t = nurbs_quad_triangle(tess, item, k == 1u);
            indices[6u * item + 3u * k] = t.x;
            indices[6u * item + 3u * k + 1u] = t.y;
            indices[6u * item + 3u * k + 2u] = t.z;
        }
    }
}
