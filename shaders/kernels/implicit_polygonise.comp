// implicit_polygonise: the notes' octree polygonisation of an implicit surface (Appendix D;
// shared/geometry/implicit.h), as three kinds of dispatch (ImplicitParams::mode): REFINE,
// one invocation per cell of a level, keeps each of its eight children whose field bound
// straddles the threshold (appended to next[] by an atomic counter; the host sorts the
// finest level); COUNT, one per leaf, counts the triangles its six tetrahedra make and keeps its
// eight corner values; EMIT, one per leaf, writes them at the offsets the host summed, from
// those values.
// Inputs: balls[], radii[], cells[]. Outputs: next[] and next_count (REFINE), counts[]
// (COUNT), values[] (COUNT; EMIT reads them), vertices[] (EMIT). Parameters: ImplicitParams.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/geometry/implicit_data.h"

layout(local_size_x = IMPLICIT_GROUP_SIZE) in;

layout(std430, binding = IMPLICIT_BINDING_BALLS) readonly buffer BallBuffer { vec4 balls[]; };
layout(std430, binding = IMPLICIT_BINDING_RADII) readonly buffer RadiusBuffer { float radii[]; };
layout(std430, binding = IMPLICIT_BINDING_CELLS) readonly buffer CellBuffer { uvec4 cells[]; };
layout(std430, binding = IMPLICIT_BINDING_NEXT) writeonly buffer NextBuffer { uvec4 next[]; };
layout(std430, binding = IMPLICIT_BINDING_COUNTS) buffer CountBuffer { uint counts[]; };
layout(std430, binding = IMPLICIT_BINDING_VERTICES) writeonly buffer VertexBuffer { GpuTessVertex vertices[]; };
layout(std430, binding = IMPLICIT_BINDING_NEXT_COUNT) buffer NextCountBuffer { uint next_count[]; };
layout(std430, binding = IMPLICIT_BINDING_VALUES) buffer ValueBuffer { float corner_values[]; };
layout(push_constant) uniform PushConstants { ImplicitParams params; };

vec4 implicit_ball(uint i) { return balls[i]; }
float implicit_radius(uint i) { return radii[i]; }

#include "shared/geometry/implicit.h"

void main() {
    uint index = gl_GlobalInvocationID.x;
    if (index >= params.count) return;
    uint item = params.begin + index;
    ImplicitShape s = params.shape;
    if (params.mode == IMPLICIT_MODE_REFINE) {
        uvec3 cell = cells[item].xyz;
        float size = s.cell_size * float(params.span);
        for (uint k = 0u; k < 8u; ++k) {
            uvec3 child = 2u * cell + uvec3(k & 1u, (k >> 1u) & 1u, (k >> 2u) & 1u);
            vec3 lo = vec3(s.origin) + vec3(child) * size;
            if (implicit_box_may_cross(s, lo, lo + vec3(size))) {
                uint at = atomicAdd(next_count[0], 1u);
                next[at] = uvec4(child, 0u);
            }
        }
        return;
    }
    ivec3 cell = ivec3(cells[item].xyz);
    float values[8];
    if (params.mode == IMPLICIT_MODE_COUNT) {
        for (uint k = 0u; k < 8u; ++k) {
            values[k] = implicit_field(s, implicit_grid_point(s, implicit_corner(cell, k)));
            corner_values[8u * item + k] = values[k];
        }
        counts[item] = implicit_cell_triangle_count(values, s.threshold);
        return;
    }
    for (uint k = 0u; k < 8u; ++k) values[k] = corner_values[8u * item + k];
    uint n = implicit_cell_triangle_count(values, s.threshold);
    uint first = counts[item];
    for (uint t = 0u; t < n; ++t) {
        vec3 p0;
        vec3 p1;
        vec3 p2;
        implicit_cell_triangle(s, cell, values, t, p0, p1, p2);
        vertices[3u * (first + t)] = implicit_vertex(s, p0);
        vertices[3u * (first + t) + 1u] = implicit_vertex(s, p1);
        vertices[3u * (first + t) + 2u] = implicit_vertex(s, p2);
    }
}
