#include "scene/sdf_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lantern {

namespace {

const float kInf = std::numeric_limits<float>::infinity();

// The smallest eigenvalue of a symmetric 3×3 matrix (the trigonometric closed form).
double smallest_eigenvalue(const double s[3][3]) {
    double p1 = s[0][1] * s[0][1] + s[0][2] * s[0][2] + s[1][2] * s[1][2];
    if (p1 == 0.0) return std::min({s[0][0], s[1][1], s[2][2]});
    double q = (s[0][0] + s[1][1] + s[2][2]) / 3.0;
    double p2 = (s[0][0] - q) * (s[0][0] - q) + (s[1][1] - q) * (s[1][1] - q) +
                (s[2][2] - q) * (s[2][2] - q) + 2.0 * p1;
    double p = std::sqrt(p2 / 6.0);
    double b[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            b[i][j] = (s[i][j] - (i == j ? q : 0.0)) / p;
    double det = b[0][0] * (b[1][1] * b[2][2] - b[1][2] * b[2][1]) -
                 b[0][1] * (b[1][0] * b[2][2] - b[1][2] * b[2][0]) +
                 b[0][2] * (b[1][0] * b[2][1] - b[1][1] * b[2][0]);
    double phi = std::acos(std::clamp(det / 2.0, -1.0, 1.0)) / 3.0;
    return q + 2.0 * p * std::cos(phi + 2.0 * 3.14159265358979323846 / 3.0);
}

void transform_box(const SdfNode& node, glm::vec3& lo, glm::vec3& hi) {
    if (!node.has_transform) return;
    if (!sdf_bounded(lo, hi)) {
        lo = glm::vec3(-kInf);
        hi = glm::vec3(kInf);
        return;
    }
    // The inverse rows map parent to local; the box's corners go the other way.
    glm::mat4 inv(1.0f);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c)
            inv[c][r] = node.inverse_rows[r][c];
    glm::mat4 m = glm::inverse(inv);
    glm::vec3 nlo(kInf), nhi(-kInf);
    for (int k = 0; k < 8; ++k) {
        glm::vec3 corner((k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z);
        glm::vec3 w(m * glm::vec4(corner, 1.0f));
        nlo = glm::min(nlo, w);
        nhi = glm::max(nhi, w);
    }
    lo = nlo;
    hi = nhi;
}

float max_corner_length(glm::vec3 lo, glm::vec3 hi, bool radial_only) {
    float r = 0.0f;
    for (int k = 0; k < 8; ++k) {
        glm::vec3 c((k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z);
        if (radial_only) c.y = 0.0f;
        r = std::max(r, glm::length(c));
    }
    return r;
}

} // namespace

bool sdf_is_leaf(SdfKind kind) {
    return uint32_t(kind) <= uint32_t(SdfKind::bezier);
}

bool sdf_is_combination(SdfKind kind) {
    return kind == SdfKind::union_op || kind == SdfKind::intersection_op ||
           kind == SdfKind::difference_op;
}

const char* sdf_kind_name(SdfKind kind) {
    static const char* names[] = {
        "sphere",     "box",     "rounded_box", "cylinder",       "capped_cylinder",
        "torus",      "capsule", "cone",        "plane",          "ellipsoid",
        "octahedron", "bezier",  "union",       "intersection",   "difference",
        "twist",      "bend",    "repeat",      "repeat_limited", "displace",
        "round",      "onion"};
    return names[uint32_t(kind)];
}

bool sdf_bounded(glm::vec3 lo, glm::vec3 hi) {
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(lo[i]) || !std::isfinite(hi[i])) return false;
    return true;
}

void sdf_node_bounds(const SdfObject& object, uint32_t index, glm::vec3& lo, glm::vec3& hi) {
    const SdfNode& n = object.nodes[index];
    glm::vec3 a(n.a);
    auto child = [&](size_t i, glm::vec3& l, glm::vec3& h) {
        sdf_node_bounds(object, n.children[i], l, h);
    };
    switch (n.kind) {
    case SdfKind::sphere:
        lo = glm::vec3(-n.a.x);
        hi = glm::vec3(n.a.x);
        break;
    case SdfKind::box:
    case SdfKind::rounded_box:
    case SdfKind::ellipsoid:
        lo = -a;
        hi = a;
        break;
    case SdfKind::cylinder:
        lo = glm::vec3(-n.a.x, -kInf, -n.a.x);
        hi = glm::vec3(n.a.x, kInf, n.a.x);
        break;
    case SdfKind::capped_cylinder:
        lo = glm::vec3(-n.a.x, -n.a.y, -n.a.x);
        hi = glm::vec3(n.a.x, n.a.y, n.a.x);
        break;
    case SdfKind::torus: {
        float r = n.a.x + n.a.y;
        lo = glm::vec3(-r, -n.a.y, -r);
        hi = glm::vec3(r, n.a.y, r);
        break;
    }
    case SdfKind::capsule:
        lo = glm::min(a, glm::vec3(n.b)) - n.a.w;
        hi = glm::max(a, glm::vec3(n.b)) + n.a.w;
        break;
    case SdfKind::cone:
        lo = glm::vec3(-n.a.x, -n.a.y, -n.a.x);
        hi = glm::vec3(n.a.x, 0.0f, n.a.x);
        break;
    case SdfKind::plane:
        lo = glm::vec3(-kInf);
        hi = glm::vec3(kInf);
        break;
    case SdfKind::octahedron:
        lo = glm::vec3(-n.a.x);
        hi = glm::vec3(n.a.x);
        break;
    case SdfKind::bezier:
        lo =
            glm::min(glm::min(a, glm::vec3(n.b)), glm::min(glm::vec3(n.c), glm::vec3(n.d))) - n.a.w;
        hi =
            glm::max(glm::max(a, glm::vec3(n.b)), glm::max(glm::vec3(n.c), glm::vec3(n.d))) + n.a.w;
        break;
    case SdfKind::union_op:
    case SdfKind::intersection_op:
    case SdfKind::difference_op: {
        // A smooth blend moves the surface by at most blend / 4.
        float grow = 0.25f * n.a.x;
        child(0, lo, hi);
        lo -= grow;
        hi += grow;
        for (size_t i = 1; i < n.children.size(); ++i) {
            glm::vec3 l, h;
            child(i, l, h);
            if (n.kind == SdfKind::union_op) {
                lo = glm::min(lo, l - grow);
                hi = glm::max(hi, h + grow);
            } else if (n.kind == SdfKind::intersection_op) {
                lo = glm::max(lo, l - grow);
                hi = glm::min(hi, h + grow);
            }
        }
        hi = glm::max(hi, lo); // an empty intersection: a degenerate box
        break;
    }
    case SdfKind::twist: {
        child(0, lo, hi);
        if (!sdf_bounded(lo, hi)) break;
        float r = max_corner_length(lo, hi, true);
        lo = glm::vec3(-r, lo.y, -r);
        hi = glm::vec3(r, hi.y, r);
        break;
    }
    case SdfKind::bend: {
        child(0, lo, hi);
        if (!sdf_bounded(lo, hi)) break;
        float r = max_corner_length(lo, hi, false);
        lo = glm::vec3(-r, -r, lo.z);
        hi = glm::vec3(r, r, hi.z);
        break;
    }
    case SdfKind::repeat:
        child(0, lo, hi);
        for (int i = 0; i < 3; ++i)
            if (n.a[i] > 0.0f) {
                lo[i] = -kInf;
                hi[i] = kInf;
            }
        break;
    case SdfKind::repeat_limited:
        child(0, lo, hi);
        for (int i = 0; i < 3; ++i)
            if (n.a[i] > 0.0f) {
                lo[i] -= n.a[i] * n.b[i];
                hi[i] += n.a[i] * n.b[i];
            }
        break;
    case SdfKind::displace:
    case SdfKind::round:
    case SdfKind::onion:
        child(0, lo, hi);
        lo -= std::abs(n.a.x);
        hi += std::abs(n.a.x);
        break;
    }
    transform_box(n, lo, hi);
}

float sdf_node_lipschitz(const SdfObject& object, uint32_t index) {
    const SdfNode& n = object.nodes[index];
    if (sdf_is_leaf(n.kind)) return 1.0f;
    float l = 1.0f;
    for (uint32_t c : n.children)
        l = std::max(l, sdf_node_lipschitz(object, c));
    glm::vec3 lo, hi;
    switch (n.kind) {
    case SdfKind::twist:
    case SdfKind::bend: {
        // The point turns by an angle k·y (k·x): a move changes the turned point by up to
        // 1 + |k|·r, r the child's reach from the axis.
        sdf_node_bounds(object, n.children[0], lo, hi);
        float r = sdf_bounded(lo, hi) ? max_corner_length(lo, hi, n.kind == SdfKind::twist) : 1.0f;
        l *= 1.0f + std::abs(n.a.x) * r;
        break;
    }
    case SdfKind::displace:
        // Gradient noise with unit lattice gradients changes by less than 3 per unit.
        l += 3.0f * std::abs(n.a.x) * std::abs(n.a.y);
        break;
    default:
        break;
    }
    return l;
}

void sdf_set_transform(SdfNode& node, const glm::mat4& m) {
    glm::mat4 inv = glm::inverse(m);
    for (int r = 0; r < 3; ++r)
        node.inverse_rows[r] = glm::vec4(inv[0][r], inv[1][r], inv[2][r], inv[3][r]);
    double s[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            double sum = 0.0;
            for (int k = 0; k < 3; ++k)
                sum += double(m[i][k]) * double(m[j][k]);
            s[i][j] = sum; // (MᵀM)_ij with m[col][row]: columns i and j
        }
    node.distance_scale = float(std::sqrt(std::max(smallest_eigenvalue(s), 0.0)));
    node.has_transform = true;
}

} // namespace lantern
