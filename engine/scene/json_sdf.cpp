// The scene file's "sdf" section: SDF objects, each a tree of nodes (docs/sdf.md). Every
// parameter is checked here, so that a bad node is reported with its JSON path (e.g.
// sdf[0].root.children[1].radius) before anything is compiled.
#include "scene/json_scene.h"

#include <cmath>
#include <limits>

namespace lantern::scene_json {

namespace {

constexpr const char* node_types =
    "sphere, box, rounded_box, cylinder, capped_cylinder, torus, capsule, cone, plane, "
    "ellipsoid, octahedron, bezier, union, intersection, difference, smooth_union, "
    "smooth_intersection, smooth_difference, twist, bend, repeat, repeat_limited, displace, "
    "round, onion";

class SdfReader {
  public:
    SdfReader(const Scene& scene, SdfObject& object) : scene_(scene), object_(object) {}

    uint32_t material(const JsonField& field) const {
        const std::string& name = field.as_string();
        for (size_t i = 0; i < scene_.materials.size(); ++i)
            if (scene_.materials[i].name == name) return uint32_t(i);
        field.fail("unknown material '" + name + "'");
    }

    // Appends the node and its subtree; returns its index.
    uint32_t node(const JsonField& f, uint32_t inherited_material) {
        f.require_object();
        JsonField type = f.get("type");
        const std::string& t = type.as_string();
        uint32_t index = uint32_t(object_.nodes.size());
        size_t in_scene = object_.nodes.size();
        for (const SdfObject& o : scene_.sdf_objects)
            in_scene += o.nodes.size();
        if (in_scene >= max_sdf_nodes)
            f.fail("more than " + std::to_string(max_sdf_nodes) +
                   " SDF nodes in the scene: each node is compiled into the scene's kernel "
                   "at every place it evaluates the field (docs/sdf.md, \"Limits\")");
        object_.nodes.emplace_back();
        SdfNode n;
        n.material = inherited_material;
        if (auto m = f.find("material")) n.material = material(*m);
        if (auto tr = f.find("transform")) sdf_set_transform(n, read_transform(*tr));
        auto keys = [&](std::initializer_list<const char*> own) {
            std::vector<const char*> all = {"type", "material", "transform"};
            all.insert(all.end(), own.begin(), own.end());
            check_keys(f, all);
        };
        auto positive = [&](const char* key) { return f.get(key).as_float_min(0.0f, false); };
        auto non_negative = [&](const char* key) { return f.get(key).as_float_min(0.0f, true); };
        auto positive_vec3 = [&](const char* key) {
            JsonField v = f.get(key);
            glm::vec3 x = v.as_vec3();
            if (!(x.x > 0.0f && x.y > 0.0f && x.z > 0.0f)) v.fail("expected three numbers > 0");
            return x;
        };
        std::vector<JsonField> kids;
        if (t == "sphere") {
            keys({"radius"});
            n.kind = SdfKind::sphere;
            n.a.x = positive("radius");
        } else if (t == "box" || t == "rounded_box" || t == "ellipsoid") {
            n.kind = t == "box"         ? SdfKind::box
                     : t == "ellipsoid" ? SdfKind::ellipsoid
                                        : SdfKind::rounded_box;
            const char* size = t == "ellipsoid" ? "radii" : "half_size";
            if (t == "rounded_box")
                keys({size, "radius"});
            else
                keys({size});
            n.a = glm::vec4(positive_vec3(size), 0.0f);
            if (t == "rounded_box") {
                JsonField r = f.get("radius");
                n.a.w = r.as_float_min(0.0f, true);
                if (n.a.w > std::min(n.a.x, std::min(n.a.y, n.a.z)))
                    r.fail("expected a radius no larger than the smallest half_size");
            }
        } else if (t == "cylinder") {
            keys({"radius"});
            n.kind = SdfKind::cylinder;
            n.a.x = positive("radius");
        } else if (t == "capped_cylinder") {
            keys({"radius", "half_height"});
            n.kind = SdfKind::capped_cylinder;
            n.a.x = positive("radius");
            n.a.y = positive("half_height");
        } else if (t == "torus") {
            keys({"major_radius", "minor_radius"});
            n.kind = SdfKind::torus;
            n.a.x = non_negative("major_radius");
            n.a.y = positive("minor_radius");
        } else if (t == "capsule") {
            keys({"a", "b", "radius"});
            n.kind = SdfKind::capsule;
            n.a = glm::vec4(f.get("a").as_vec3(), positive("radius"));
            n.b = glm::vec4(f.get("b").as_vec3(), 0.0f);
        } else if (t == "cone") {
            keys({"radius", "height"});
            n.kind = SdfKind::cone;
            n.a.x = positive("radius");
            n.a.y = positive("height");
        } else if (t == "plane") {
            keys({"normal", "offset"});
            n.kind = SdfKind::plane;
            JsonField nf = f.get("normal");
            glm::vec3 normal = nf.as_vec3();
            if (!(glm::length(normal) > 0.0f)) nf.fail("expected a nonzero normal");
            float offset = 0.0f;
            if (auto o = f.find("offset")) offset = o->as_float();
            n.a = glm::vec4(glm::normalize(normal), offset);
        } else if (t == "octahedron") {
            keys({"size"});
            n.kind = SdfKind::octahedron;
            n.a.x = positive("size");
        } else if (t == "bezier") {
            keys({"points", "radius", "method", "segments", "max_depth", "flatness"});
            read_bezier(f, n);
        } else if (t == "union" || t == "intersection" || t == "difference" ||
                   t == "smooth_union" || t == "smooth_intersection" || t == "smooth_difference") {
            bool smooth = t.rfind("smooth_", 0) == 0;
            std::string op = smooth ? t.substr(7) : t;
            n.kind = op == "union"          ? SdfKind::union_op
                     : op == "intersection" ? SdfKind::intersection_op
                                            : SdfKind::difference_op;
            if (smooth) {
                keys({"children", "radius"});
                n.a.x = positive("radius");
            } else {
                keys({"children"});
            }
            JsonField c = f.get("children");
            c.require_array();
            if (c.size() < 2) c.fail("expected at least two child nodes");
            for (size_t i = 0; i < c.size(); ++i)
                kids.push_back(c.at(i));
        } else if (t == "twist" || t == "bend") {
            keys({"child", "rate"});
            n.kind = t == "twist" ? SdfKind::twist : SdfKind::bend;
            n.a.x = f.get("rate").as_float();
            kids.push_back(f.get("child"));
        } else if (t == "repeat" || t == "repeat_limited") {
            n.kind = t == "repeat" ? SdfKind::repeat : SdfKind::repeat_limited;
            if (t == "repeat")
                keys({"child", "period"});
            else
                keys({"child", "period", "copies"});
            JsonField p = f.get("period");
            glm::vec3 period = p.as_vec3_range(0.0f, std::numeric_limits<float>::max());
            if (!(period.x > 0.0f || period.y > 0.0f || period.z > 0.0f))
                p.fail("expected a period > 0 on at least one axis (0: not repeated)");
            n.a = glm::vec4(period, 0.0f);
            if (t == "repeat_limited") {
                JsonField c = f.get("copies");
                glm::vec3 copies = c.as_vec3_range(0.0f, 1e6f);
                for (int i = 0; i < 3; ++i)
                    if (copies[i] != std::floor(copies[i]))
                        c.fail("expected whole numbers of copies on each side");
                n.b = glm::vec4(copies, 0.0f);
            }
            kids.push_back(f.get("child"));
        } else if (t == "displace") {
            keys({"child", "amplitude", "frequency"});
            n.kind = SdfKind::displace;
            n.a.x = f.get("amplitude").as_float();
            n.a.y = positive("frequency");
            kids.push_back(f.get("child"));
        } else if (t == "round" || t == "onion") {
            n.kind = t == "round" ? SdfKind::round : SdfKind::onion;
            const char* key = t == "round" ? "radius" : "thickness";
            keys({"child", key});
            n.a.x = t == "round" ? non_negative(key) : positive(key);
            kids.push_back(f.get("child"));
        } else {
            type.fail("unknown SDF node type '" + t + "' (expected one of: " + node_types + ")");
        }
        for (const JsonField& k : kids)
            n.children.push_back(node(k, n.material));
        object_.nodes[index] = n;
        return index;
    }

  private:
    const Scene& scene_;
    SdfObject& object_;

    static void check_keys(const JsonField& f, const std::vector<const char*>& allowed) {
        // JsonField::expect_keys takes an initializer list; the lists here are built per
        // type, so check by hand with the same message shape.
        for (const JsonMember& member : f.value().members) {
            const std::string& key = member.key;
            bool ok = false;
            for (const char* a : allowed)
                ok = ok || key == a;
            if (!ok) {
                std::string list;
                for (const char* a : allowed)
                    list += std::string(list.empty() ? "" : ", ") + a;
                f.fail_at_key(key, "unknown key '" + key +
                                       "' for this node type (allowed: " + list + ")");
            }
        }
    }

    void read_bezier(const JsonField& f, SdfNode& n) {
        n.kind = SdfKind::bezier;
        JsonField pts = f.get("points");
        pts.require_array();
        if (pts.size() != 4) pts.fail("expected four control points");
        glm::vec3 p[4];
        for (size_t i = 0; i < 4; ++i)
            p[i] = pts.at(i).as_vec3();
        float radius = f.get("radius").as_float_min(0.0f, false);
        bool adaptive = false;
        if (auto m = f.find("method")) {
            const std::string& s = m->as_string();
            if (s == "adaptive")
                adaptive = true;
            else if (s != "iterative")
                m->fail("unknown method '" + s + "' (expected iterative or adaptive)");
        }
        if (adaptive && f.has("segments"))
            f.fail_at_key(
                "segments",
                "'segments' is for the iterative method (adaptive takes max_depth, flatness)");
        if (!adaptive && (f.has("max_depth") || f.has("flatness")))
            f.fail_at_key(f.has("max_depth") ? "max_depth" : "flatness",
                          "'max_depth' and 'flatness' are for the adaptive method");
        float count = 50.0f; // the notes: "in the demo, 50 steps suffices"
        float flatness = 1e-3f;
        if (auto s = f.find("segments")) count = float(s->as_integer(1, 1024));
        if (adaptive) {
            count = 8.0f;
            if (auto d = f.find("max_depth")) count = float(d->as_integer(0, 10));
            if (auto fl = f.find("flatness")) flatness = fl->as_float_min(0.0f, false);
        }
        n.a = glm::vec4(p[0], radius);
        n.b = glm::vec4(p[1], adaptive ? 1.0f : 0.0f);
        n.c = glm::vec4(p[2], count);
        n.d = glm::vec4(p[3], flatness);
    }
};

void read_object(const JsonField& f, Scene& scene) {
    f.require_object();
    f.expect_keys({"name", "material", "root", "bounds", "lipschitz", "normals"});
    SdfObject o;
    if (auto n = f.find("name")) o.name = n->as_string();
    if (auto n = f.find("normals")) {
        const std::string& s = n->as_string();
        if (s == "central")
            o.normals = SdfNormals::central;
        else if (s != "tetrahedron")
            n->fail("unknown normals '" + s + "' (expected tetrahedron or central)");
    }
    SdfReader reader(scene, o);
    uint32_t material = reader.material(f.get("material"));
    o.root = reader.node(f.get("root"), material);
    glm::vec3 lo, hi;
    sdf_node_bounds(o, o.root, lo, hi);
    if (auto b = f.find("bounds")) {
        b->expect_keys({"min", "max"});
        glm::vec3 bmin = b->get("min").as_vec3(), bmax = b->get("max").as_vec3();
        if (!(bmin.x < bmax.x && bmin.y < bmax.y && bmin.z < bmax.z))
            b->fail("expected min < max on every axis");
        lo = glm::max(lo, bmin);
        hi = glm::min(hi, bmax);
        if (!(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z))
            b->fail("the bounds do not overlap the object's own box");
    } else if (!sdf_bounded(lo, hi)) {
        f.fail("this object is unbounded (an infinite repetition, plane or cylinder): give "
               "\"bounds\": {\"min\": [x, y, z], \"max\": [x, y, z]}");
    }
    o.bounds_min = lo;
    o.bounds_max = hi;
    o.lipschitz = sdf_node_lipschitz(o, o.root);
    if (auto l = f.find("lipschitz")) o.lipschitz = l->as_float_min(1.0f, true);
    scene.sdf_objects.push_back(std::move(o));
}

} // namespace

void read_sdf(const JsonField& field, Scene& scene) {
    field.require_array();
    for (size_t i = 0; i < field.size(); ++i)
        read_object(field.at(i), scene);
}

} // namespace lantern::scene_json
