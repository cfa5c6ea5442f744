#include "cpu/radiosity_form_factors.h"
#include "cpu/scene_context.h"

#include "radiosity/hemicube.h"
#include "shared/math/form_factor.h"
#include "shared/data/radiosity_data.h"
#include "shared/math/rng.h"
#include "shared/math/sobol.h"
#include "shared/math/surface.h"

#include <tbb/parallel_for.h>

namespace lantern::cpu {

using namespace shader;

namespace {

// The C++ context of the shared estimators (see their headers): GLSL's buffers are member
// arrays, the ray queries go to Embree. Primitive indices are global ids here.
struct FormFactorContext : EmbreeQueries {
    const GpuElement* elements;
    const GpuPrimitive* primitives;
    const uint32_t* patch_roots;
    const GpuPatchNode* patch_nodes;

    GpuPrimitive traced_primitive(uint32_t i) const { return primitives[i]; }

#include "shared/integrators/form_factor_visibility.h"
#include "shared/integrators/patch_lookup.h"
#include "shared/integrators/hemicube.h"
};

static_assert(uint32_t(radiosity::FormFactorBackend::Query::rows) == FF_ROWS &&
                  uint32_t(radiosity::FormFactorBackend::Query::columns) == FF_COLUMNS,
              "queries are the kernel's modes");

} // namespace

RadiosityFormFactors::RadiosityFormFactors(const EmbreeScene& embree, const FlatScene& flat,
                                           const RadiositySettings& settings, uint32_t seed)
    : embree_(embree), flat_(flat), settings_(settings), seed_(seed) {}

void RadiosityFormFactors::set_mesh(const radiosity::PatchMesh& mesh) {
    elements_ = radiosity::gpu_elements(mesh);
    nodes_ = radiosity::gpu_patch_nodes(mesh);
    roots_ = mesh.root_node_of_prim;
}

void RadiosityFormFactors::query(const std::vector<uint32_t>& rows, Query query,
                                 std::vector<float>& out) {
    const FormFactorContext ctx{{&embree_}, elements_.data(), flat_.primitives.data(),
                                roots_.data(), nodes_.data()};
    const uint32_t n = uint32_t(elements_.size());
    const uint32_t count = uint32_t(rows.size());
    if (settings_.form_factors == FormFactorMethod::hemicube) {
        const uint32_t res = settings_.hemicube_resolution;
        const uint32_t pixels = hemicube_pixel_count(res);
        std::vector<uint32_t> ids(size_t(count) * pixels);
        tbb::parallel_for(tbb::blocked_range<size_t>(0, ids.size(), 1024),
                          [&](const tbb::blocked_range<size_t>& range) {
                              FormFactorContext c = ctx;
                              for (size_t k = range.begin(); k != range.end(); ++k)
                                  ids[k] = c.hemicube_pixel_element(rows[k / pixels],
                                                                    uint32_t(k % pixels), res);
                          });
        radiosity::hemicube_rows(ids, count, res, n, out);
        if (query == Query::columns) radiosity::rows_to_columns(rows, elements_, out);
        return;
    }
    const uint32_t method = settings_.form_factors == FormFactorMethod::monte_carlo
                                ? FORM_FACTOR_MONTE_CARLO
                                : FORM_FACTOR_CONTOUR;
    const uint32_t mode = uint32_t(query); // Query and FF_* share their numbers
    out.assign(size_t(count) * n, 0.0f);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, out.size(), 256),
                      [&](const tbb::blocked_range<size_t>& range) {
                          FormFactorContext c = ctx;
                          for (size_t k = range.begin(); k != range.end(); ++k)
                              out[k] = c.form_factor_output(rows[k / n], uint32_t(k % n),
                                                            settings_.samples, method, seed_, mode);
                      });
}

} // namespace lantern::cpu
