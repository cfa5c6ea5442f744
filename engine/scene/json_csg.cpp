// A "csg" shape (docs/csg.md): a tree of analytic solids under union, intersection and
// difference, traced exactly by ray intervals (shaders/shared/integrators/csg.h). Its nodes
// are written as the SDF section writes them (docs/sdf.md), so the same tree can be both an
// SDF object and a CSG shape. The tree is stored in postfix order with every solid's
// world-to-local map composed here; every problem is reported with its JSON path.
#include "scene/json_csg.h"
#include "scene/json_scene.h"

#include "shared/data/scene_data.h"

#include <cmath>
#include <limits>

namespace lantern::scene_json {

namespace {

constexpr const char* csg_node_types =
    "sphere, box, capped_cylinder, cylinder, cone, torus, union, intersection, difference";

struct Box {
    glm::dvec3 lo{std::numeric_limits<double>::infinity()};
    glm::dvec3 hi{-std::numeric_limits<double>::infinity()};
    bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z); }
    bool bounded() const {
        return std::isfinite(lo.x) && std::isfinite(lo.y) && std::isfinite(lo.z) &&
               std::isfinite(hi.x) && std::isfinite(hi.y) && std::isfinite(hi.z);
    }
};

Box unbounded_box() {
    Box b;
    b.lo = glm::dvec3(-std::numeric_limits<double>::infinity());
    b.hi = glm::dvec3(std::numeric_limits<double>::infinity());
    return b;
}

class CsgReader {
  public:
    CsgReader(const MaterialLookup& material, CsgShape& shape)
        : material_(material), shape_(shape) {}

    // Appends the postfix program of the node at `f` (placed by `to_world`); returns the world
    // box of its solid set.
    Box node(const JsonField& f, const glm::dmat4& to_world, uint32_t inherited_material) {
        f.require_object();
        JsonField type = f.get("type");
        const std::string& t = type.as_string();
        uint32_t mat = inherited_material;
        if (auto m = f.find("material")) mat = material_(*m);
        glm::dmat4 placed = to_world;
        if (auto tr = f.find("transform")) placed = to_world * glm::dmat4(read_transform(*tr));
        auto positive = [&](const char* key) { return f.get(key).as_float_min(0.0f, false); };
        CsgNode n;
        n.material = mat;
        glm::vec3 extent(0.0f); // the solid's local box: -extent..extent, but a cone's y
        if (t == "sphere") {
            f.expect_keys({"type", "material", "transform", "radius"});
            n.kind = shader::CSG_SPHERE;
            n.params.x = positive("radius");
            extent = glm::vec3(n.params.x);
        } else if (t == "box") {
            f.expect_keys({"type", "material", "transform", "half_size"});
            n.kind = shader::CSG_BOX;
            JsonField v = f.get("half_size");
            n.params = v.as_vec3();
            if (!(n.params.x > 0.0f && n.params.y > 0.0f && n.params.z > 0.0f))
                v.fail("expected three numbers > 0");
            extent = n.params;
        } else if (t == "capped_cylinder") {
            f.expect_keys({"type", "material", "transform", "radius", "half_height"});
            n.kind = shader::CSG_CAPPED_CYLINDER;
            n.params = glm::vec3(positive("radius"), positive("half_height"), 0.0f);
            extent = glm::vec3(n.params.x, n.params.y, n.params.x);
        } else if (t == "cylinder") {
            f.expect_keys({"type", "material", "transform", "radius"});
            n.kind = shader::CSG_CYLINDER;
            n.params.x = positive("radius");
        } else if (t == "cone") {
            f.expect_keys({"type", "material", "transform", "radius", "height"});
            n.kind = shader::CSG_CONE;
            n.params = glm::vec3(positive("radius"), positive("height"), 0.0f);
            extent = glm::vec3(n.params.x, n.params.y, n.params.x);
        } else if (t == "torus") {
            f.expect_keys({"type", "material", "transform", "major_radius", "minor_radius"});
            n.kind = shader::CSG_TORUS;
            n.params = glm::vec3(f.get("major_radius").as_float_min(0.0f, true),
                                 positive("minor_radius"), 0.0f);
            extent = glm::vec3(n.params.x + n.params.y, n.params.y, n.params.x + n.params.y);
        } else if (t == "union" || t == "intersection" || t == "difference") {
            f.expect_keys({"type", "material", "transform", "children"});
            return operation(f, t, placed, mat);
        } else {
            type.fail("unknown CSG node type '" + t + "' (expected one of: " + csg_node_types +
                      "; the other SDF node types are fields without intervals, for the "
                      "\"sdf\" section)");
        }
        if (++solids_ > shader::CSG_MAX_SOLIDS)
            f.fail("more than " + std::to_string(shader::CSG_MAX_SOLIDS) +
                   " solids in one CSG shape (each ray keeps one bit and four interval ends "
                   "per solid; split the shape)");
        // Each transform is checked as it is read; their product can still leave floats.
        const double det = glm::determinant(placed);
        const glm::mat4 inverse(glm::inverse(placed));
        bool finite = std::isfinite(det) && det != 0.0;
        for (int c = 0; c < 4 && finite; ++c)
            for (int r = 0; r < 4; ++r)
                finite = finite && std::isfinite(inverse[c][r]);
        if (!finite)
            (f.find("transform") ? *f.find("transform") : f)
                .fail("this solid's transform, with those above it, maps the world out of "
                      "floating-point range");
        n.world_to_local = inverse;
        shape_.program.push_back(n);
        if (n.kind == shader::CSG_CYLINDER) return unbounded_box();
        Box box;
        for (int c = 0; c < 8; ++c) {
            glm::dvec3 corner((c & 1) ? extent.x : -extent.x, (c & 2) ? extent.y : -extent.y,
                              (c & 4) ? extent.z : -extent.z);
            if (n.kind == shader::CSG_CONE) corner.y = (c & 2) ? 0.0 : -double(extent.y);
            glm::dvec3 w(placed * glm::dvec4(corner, 1.0));
            box.lo = glm::min(box.lo, w);
            box.hi = glm::max(box.hi, w);
        }
        return box;
    }

  private:
    const MaterialLookup& material_;
    CsgShape& shape_;
    uint32_t solids_ = 0;

    // Children folded left to right (difference: the first minus every later one), each
    // operation after its two operands.
    Box operation(const JsonField& f, const std::string& t, const glm::dmat4& placed,
                  uint32_t mat) {
        const uint32_t op = t == "union"          ? shader::CSG_UNION
                            : t == "intersection" ? shader::CSG_INTERSECTION
                                                  : shader::CSG_DIFFERENCE;
        JsonField c = f.get("children");
        c.require_array();
        if (c.size() < 2) c.fail("expected at least two child nodes");
        Box box = node(c.at(0), placed, mat);
        for (size_t i = 1; i < c.size(); ++i) {
            Box b = node(c.at(i), placed, mat);
            CsgNode n;
            n.kind = op;
            shape_.program.push_back(n);
            if (op == shader::CSG_UNION) {
                box.lo = glm::min(box.lo, b.lo);
                box.hi = glm::max(box.hi, b.hi);
            } else if (op == shader::CSG_INTERSECTION) {
                box.lo = glm::max(box.lo, b.lo);
                box.hi = glm::min(box.hi, b.hi);
            }
        }
        if (box.empty()) // (only an intersection can be: its children's boxes are apart)
            f.fail("this intersection is empty: its children's boxes do not overlap");
        return box;
    }
};

} // namespace

void read_csg(const JsonField& shape, const MaterialLookup& material, Scene& scene) {
    CsgShape csg;
    csg.name = shape.find("name") ? shape.find("name")->as_string() : shape.path();
    csg.material = material(shape.get("material"));
    glm::dmat4 to_world(1.0);
    if (auto tr = shape.find("transform")) to_world = glm::dmat4(read_transform(*tr));
    CsgReader reader(material, csg);
    JsonField root = shape.get("root");
    Box box = reader.node(root, to_world, csg.material);
    if (!box.bounded())
        root.fail("this tree is unbounded: an infinite cylinder must be intersected with, or "
                  "subtracted from, bounded solids");
    // A hair of room, so that a surface on its (tight) box is not lost to rounding.
    const glm::dvec3 extent = box.hi - box.lo;
    const glm::dvec3 far = glm::max(glm::abs(box.lo), glm::abs(box.hi));
    const double reach = std::max(far.x, std::max(far.y, far.z));
    const glm::dvec3 pad = 1e-4 * extent + glm::dvec3(1e-5 * (1.0 + reach));
    csg.bounds_min = glm::vec3(box.lo - pad);
    csg.bounds_max = glm::vec3(box.hi + pad);
    scene.csg_shapes.push_back(std::move(csg));
}

} // namespace lantern::scene_json
