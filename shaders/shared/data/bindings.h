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
#define BINDING_TEXTURES 6 // GpuTexture descriptors
#define BINDING_TEXELS 7   // vec4 texels of every image texture
#define BINDING_SHADING 8  // GpuTriangleShading per global primitive id
#define BINDING_ENV_CDF 9  // environment-map sampling tables
#define SCENE_BINDING_COUNT 10

// Path tracer
#define BINDING_ACCUM 10 // vec4 per pixel: radiance sum, sample count
#define BINDING_AOV 11   // 2 vec4 per pixel: albedo sum, (normal sum, depth sum)
#define PATHTRACE_BINDING_COUNT 12
#define PATHTRACE_GROUP_X 8
#define PATHTRACE_GROUP_Y 8

// Ray batches
#define BINDING_RAYS 10
#define BINDING_HITS 11
#define TRACE_BINDING_COUNT 12
#define TRACE_GROUP_SIZE 64
// Wavefront path tracer (shared/data/wavefront.h): the path tracer's, then its stages' state
#define BINDING_WF_RAYS 12
#define BINDING_WF_STATE 13
#define BINDING_WF_HITS 14
#define BINDING_WF_QUEUES 15
#define BINDING_WF_COUNTS 16
#define BINDING_WF_RECORDS 17
#define WAVEFRONT_BINDING_COUNT 18

#endif
