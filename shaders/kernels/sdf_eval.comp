#version 460
// The scene's SDF fields at a batch of points, through every function the generated file
// (engine/sdf/codegen.cpp) defines: the tests compare it with the CPU evaluator
// (tests/gpu/sdf_test.cpp), and fuzz_sdf compiles it with the code generated for every tree
// it reaches, so that no accepted tree generates GLSL that glslang refuses.
// In: xyz the point. Out: x the field, y the material bits, z the safe step (the field over
// its Lipschitz bound), w the scene distance (min over every object, each clipped to its box).
#extension GL_GOOGLE_include_directive : require
#include "generated/sdf_scene.glsl"
layout(local_size_x = 64) in;
layout(std430, binding = 0) buffer Points { vec4 points[]; };
layout(push_constant) uniform Push { uint count; uint object; } push;
void main() {
#if SDF_OBJECT_COUNT > 0 // the shipped generated file (no objects) only makes it compile
    uint i = gl_GlobalInvocationID.x;
    if (i >= push.count) return;
    uint m;
    vec3 p = points[i].xyz;
    float d = sdf_object_field(push.object, p, m);
    // The material through the lookup the integrators use must be the field's own.
    if (sdf_object_material(push.object, p) != m || sdf_object_normals(push.object) > 1u)
        m = 0xffffffffu;
    points[i] = vec4(d, uintBitsToFloat(m), sdf_object_distance(push.object, p),
                     sdf_scene_distance(p));
#endif
}
