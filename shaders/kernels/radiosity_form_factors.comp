// radiosity_form_factors: form factors with visibility for row ids rows[row_begin + r] and
// the columns j in [column_begin, column_begin + column_count): the matrix's rows or its
// columns (FF_*), written at out[(row_begin + r) * element_count + j].
// Inputs: the scene buffers (the BVH for the visibility rays), the elements, the row ids.
// Parameters (push constants): the block of rows and columns, samples per pair, the
// estimator (contour or Monte Carlo), the seed, the mode. One invocation per pair; the
// estimators are shaders/shared/integrators/form_factor_visibility.h.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/data/radiosity_bindings.h"
#include "shared/math/form_factor.h"
#include "shared/data/radiosity_data.h"
#include "shared/math/rng.h"
#include "shared/math/sobol.h"
#include "shared/math/surface.h"

layout(local_size_x = RAD_GROUP_SIZE) in;

#include "kernels/scene_bindings.glsl"
layout(std430, binding = BINDING_RAD_ELEMENTS) readonly buffer ElementBuffer { GpuElement elements[]; };
layout(std430, binding = BINDING_RAD_ROWS) readonly buffer RowBuffer { uint row_ids[]; };
layout(std430, binding = BINDING_RAD_FORM_FACTORS) writeonly buffer OutBuffer { float form_factors[]; };
layout(push_constant) uniform PushConstants { FormFactorParams params; };

#include "common/bvh_traverse.glsl"
#include "shared/integrators/form_factor_visibility.h"

void main() {
    uint c = gl_GlobalInvocationID.x;
    uint r = gl_GlobalInvocationID.y;
    if (c >= params.column_count || r >= params.row_count) return;
    uint row = params.row_begin + r;
    uint j = params.column_begin + c;
    form_factors[row * params.element_count + j] = form_factor_output(
        row_ids[row], j, params.samples, params.method, params.seed, params.mode);
}
