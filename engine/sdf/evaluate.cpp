#include "sdf/evaluate.h"

#include "shared/math/noise.h"
#include "shared/math/sdf_bezier.h"
#include "shared/math/sdf_operators.h"
#include "shared/math/sdf_primitives.h"

namespace lantern::sdf {

namespace {

namespace s = shader;

float node_field(const SdfObject& o, uint32_t index, glm::vec3 p, uint32_t& material) {
    const SdfNode& n = o.nodes[index];
    glm::vec3 q = n.has_transform ? s::sdf_apply_rows(p, n.inverse_rows[0], n.inverse_rows[1],
                                                      n.inverse_rows[2])
                                  : p;
    glm::vec3 a(n.a), b(n.b), c(n.c), dd(n.d);
    float d = 0.0f;
    material = n.material;
    switch (n.kind) {
    case SdfKind::sphere:
        d = s::sdf_sphere(q, n.a.x);
        break;
    case SdfKind::box:
        d = s::sdf_box(q, a);
        break;
    case SdfKind::rounded_box:
        d = s::sdf_rounded_box(q, a, n.a.w);
        break;
    case SdfKind::cylinder:
        d = s::sdf_cylinder(q, n.a.x);
        break;
    case SdfKind::capped_cylinder:
        d = s::sdf_capped_cylinder(q, n.a.x, n.a.y);
        break;
    case SdfKind::torus:
        d = s::sdf_torus(q, n.a.x, n.a.y);
        break;
    case SdfKind::capsule:
        d = s::sdf_capsule(q, a, b, n.a.w);
        break;
    case SdfKind::cone:
        d = s::sdf_cone(q, n.a.x, n.a.y);
        break;
    case SdfKind::plane:
        d = s::sdf_plane(q, a, n.a.w);
        break;
    case SdfKind::ellipsoid:
        d = s::sdf_ellipsoid(q, a);
        break;
    case SdfKind::octahedron:
        d = s::sdf_octahedron(q, n.a.x);
        break;
    case SdfKind::bezier:
        d = n.b.w > 0.5f ? s::sdf_bezier_adaptive(q, a, b, c, dd, n.a.w, uint32_t(n.c.w), n.d.w)
                         : s::sdf_bezier_iterative(q, a, b, c, dd, n.a.w, uint32_t(n.c.w));
        break;
    case SdfKind::union_op:
    case SdfKind::intersection_op:
    case SdfKind::difference_op: {
        float k = n.a.x;
        d = node_field(o, n.children[0], q, material);
        for (size_t i = 1; i < n.children.size(); ++i) {
            uint32_t m;
            float e = node_field(o, n.children[i], q, m);
            if (n.kind == SdfKind::union_op) {
                if (s::sdf_pick_union(d, e) > 0.5f) material = m;
                d = k > 0.0f ? s::sdf_smooth_union(d, e, k) : s::sdf_union(d, e);
            } else if (n.kind == SdfKind::intersection_op) {
                if (s::sdf_pick_intersection(d, e) > 0.5f) material = m;
                d = k > 0.0f ? s::sdf_smooth_intersection(d, e, k) : s::sdf_intersection(d, e);
            } else {
                if (s::sdf_pick_difference(d, e) > 0.5f) material = m;
                d = k > 0.0f ? s::sdf_smooth_difference(d, e, k) : s::sdf_difference(d, e);
            }
        }
        break;
    }
    case SdfKind::twist:
        d = node_field(o, n.children[0], s::sdf_twist(q, n.a.x), material);
        break;
    case SdfKind::bend:
        d = node_field(o, n.children[0], s::sdf_bend(q, n.a.x), material);
        break;
    case SdfKind::repeat:
        d = node_field(o, n.children[0], s::sdf_repeat(q, a), material);
        break;
    case SdfKind::repeat_limited:
        d = node_field(o, n.children[0], s::sdf_repeat_limited(q, a, b), material);
        break;
    case SdfKind::displace:
        d = node_field(o, n.children[0], q, material) + n.a.x * s::perlin_noise(q * n.a.y);
        break;
    case SdfKind::round:
        d = s::sdf_round(node_field(o, n.children[0], q, material), n.a.x);
        break;
    case SdfKind::onion:
        d = s::sdf_onion(node_field(o, n.children[0], q, material), n.a.x);
        break;
    }
    return n.has_transform ? d * n.distance_scale : d;
}

} // namespace

float field(const SdfObject& object, glm::vec3 p, uint32_t* material) {
    uint32_t m = 0;
    float d = node_field(object, object.root, p, m);
    if (material) *material = m;
    return d;
}

} // namespace lantern::sdf
