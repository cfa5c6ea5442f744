// The scene buffers every ray-tracing kernel binds (numbers in shared/data/bindings.h).
#include "shared/data/scene_data.h"
#include "shared/data/bvh_node.h"
#if BVH_LAYOUT == BVH_LAYOUT_BVH8Q
// Header, nodes and traversal copies of the primitives as RGBA32UI texels
// (common/bvh8q_traverse.glsl); a texel buffer, which CPU drivers read by vector gathers.
layout(binding = BINDING_BVH_NODES) uniform usamplerBuffer bvh_texels;
#else
layout(std430, binding = BINDING_BVH_NODES) readonly buffer NodeBuffer { GpuBvhNode nodes[]; };
#endif
layout(std430, binding = BINDING_PRIMITIVES) readonly buffer PrimitiveBuffer { GpuPrimitive primitives[]; };
layout(std430, binding = BINDING_MATERIALS) readonly buffer MaterialBuffer { GpuMaterial materials[]; };
layout(std430, binding = BINDING_EMITTERS) readonly buffer EmitterBuffer { GpuEmitter emitters[]; };
layout(std430, binding = BINDING_POINT_LIGHTS) readonly buffer PointLightBuffer { GpuPointLight point_lights[]; };
layout(std430, binding = BINDING_FRAME) readonly buffer FrameBuffer { FrameParams frame; };
layout(std430, binding = BINDING_TEXTURES) readonly buffer TextureBuffer { GpuTexture textures[]; };
layout(std430, binding = BINDING_TEXELS) readonly buffer TexelBuffer { vec4 texels[]; };
layout(std430, binding = BINDING_SHADING) readonly buffer ShadingBuffer { GpuTriangleShading shading[]; };
layout(std430, binding = BINDING_ENV_CDF) readonly buffer EnvCdfBuffer { float env_cdf[]; };
