// Descriptor bindings and workgroup sizes, shared by the kernels and their host drivers.
#ifndef LANTERN_SHARED_BINDINGS_H
#define LANTERN_SHARED_BINDINGS_H

// Scene: every kernel that traces rays binds these.
#define BINDING_BVH_NODES 0
#define BINDING_PRIMITIVES 1
#define BINDING_MATERIALS 2
#define BINDING_EMITTERS 3
#define BINDING_POINT_LIGHTS 4
#define BINDING_FRAME 5
#define SCENE_BINDING_COUNT 6

// Path tracer
#define BINDING_ACCUM 6
#define PATHTRACE_BINDING_COUNT 7
#define PATHTRACE_GROUP_X 8
#define PATHTRACE_GROUP_Y 8

// Ray batches
#define BINDING_RAYS 6
#define BINDING_HITS 7
#define TRACE_BINDING_COUNT 8
#define TRACE_GROUP_SIZE 64

#endif
