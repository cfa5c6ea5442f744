#include "sdf/codegen.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace lantern::sdf {

namespace {

// A float literal that reads back as the same float (9 significant digits).
std::string lit(float x) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.9g", double(x));
    std::string s(buf);
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
}

std::string lit(glm::vec3 v) {
    return "vec3(" + lit(v.x) + ", " + lit(v.y) + ", " + lit(v.z) + ")";
}
std::string lit(glm::vec4 v) {
    return "vec4(" + lit(v.x) + ", " + lit(v.y) + ", " + lit(v.z) + ", " + lit(v.w) + ")";
}

// A name as it may stand in a // comment: printable ASCII only. A line break (\n, \r) would
// end the comment and leave the rest of the name as code, and a backslash at the end would
// splice the next line into the comment (found by fuzz_sdf: an object named "octa\rhedron").
std::string comment_text(const std::string& name) {
    std::string out = name;
    for (char& c : out)
        if (c < 0x20 || c > 0x7e || c == '\\') c = '?';
    return out;
}

// Emits node `index` of `o` evaluated at point variable `p`: it defines d<index> (the
// distance in the parent's frame) and m<index> (the material), in the same order of
// operations as sdf::field (engine/sdf/evaluate.cpp).
class Emitter {
  public:
    Emitter(const SdfObject& o, std::ostringstream& out) : o_(o), out_(out) {}

    void node(uint32_t index, const std::string& p) {
        const SdfNode& n = o_.nodes[index];
        std::string i = std::to_string(index);
        std::string q = "q" + i, d = "d" + i, m = "m" + i;
        if (n.has_transform)
            line("vec3 " + q + " = sdf_apply_rows(" + p + ", " + lit(n.inverse_rows[0]) + ", " +
                 lit(n.inverse_rows[1]) + ", " + lit(n.inverse_rows[2]) + ");");
        else
            line("vec3 " + q + " = " + p + ";");
        line("uint " + m + " = " + std::to_string(n.material) + "u;");
        glm::vec3 a(n.a), b(n.b), c(n.c), dd(n.d);
        std::string value;
        switch (n.kind) {
        case SdfKind::sphere:
            value = "sdf_sphere(" + q + ", " + lit(n.a.x) + ")";
            break;
        case SdfKind::box:
            value = "sdf_box(" + q + ", " + lit(a) + ")";
            break;
        case SdfKind::rounded_box:
            value = "sdf_rounded_box(" + q + ", " + lit(a) + ", " + lit(n.a.w) + ")";
            break;
        case SdfKind::cylinder:
            value = "sdf_cylinder(" + q + ", " + lit(n.a.x) + ")";
            break;
        case SdfKind::capped_cylinder:
            value = "sdf_capped_cylinder(" + q + ", " + lit(n.a.x) + ", " + lit(n.a.y) + ")";
            break;
        case SdfKind::torus:
            value = "sdf_torus(" + q + ", " + lit(n.a.x) + ", " + lit(n.a.y) + ")";
            break;
        case SdfKind::capsule:
            value = "sdf_capsule(" + q + ", " + lit(a) + ", " + lit(b) + ", " + lit(n.a.w) + ")";
            break;
        case SdfKind::cone:
            value = "sdf_cone(" + q + ", " + lit(n.a.x) + ", " + lit(n.a.y) + ")";
            break;
        case SdfKind::plane:
            value = "sdf_plane(" + q + ", " + lit(a) + ", " + lit(n.a.w) + ")";
            break;
        case SdfKind::ellipsoid:
            value = "sdf_ellipsoid(" + q + ", " + lit(a) + ")";
            break;
        case SdfKind::octahedron:
            value = "sdf_octahedron(" + q + ", " + lit(n.a.x) + ")";
            break;
        case SdfKind::bezier: {
            std::string pts =
                lit(a) + ", " + lit(b) + ", " + lit(c) + ", " + lit(dd) + ", " + lit(n.a.w);
            std::string count = std::to_string(uint32_t(n.c.w)) + "u";
            value = n.b.w > 0.5f ? "sdf_bezier_adaptive(" + q + ", " + pts + ", " + count + ", " +
                                       lit(n.d.w) + ")"
                                 : "sdf_bezier_iterative(" + q + ", " + pts + ", " + count + ")";
            break;
        }
        case SdfKind::union_op:
        case SdfKind::intersection_op:
        case SdfKind::difference_op: {
            const char* name = n.kind == SdfKind::union_op          ? "union"
                               : n.kind == SdfKind::intersection_op ? "intersection"
                                                                    : "difference";
            float k = n.a.x;
            std::string c0 = std::to_string(n.children[0]);
            node(n.children[0], q);
            line("float " + d + " = d" + c0 + ";");
            line(m + " = m" + c0 + ";");
            for (size_t k_i = 1; k_i < n.children.size(); ++k_i) {
                std::string ci = std::to_string(n.children[k_i]);
                node(n.children[k_i], q);
                line("if (sdf_pick_" + std::string(name) + "(" + d + ", d" + ci + ") > 0.5) " + m +
                     " = m" + ci + ";");
                line(d + " = " +
                     (k > 0.0f ? "sdf_smooth_" + std::string(name) + "(" + d + ", d" + ci + ", " +
                                     lit(k) + ")"
                               : "sdf_" + std::string(name) + "(" + d + ", d" + ci + ")") +
                     ";");
            }
            finish(n, d);
            return;
        }
        case SdfKind::twist:
        case SdfKind::bend:
        case SdfKind::repeat:
        case SdfKind::repeat_limited: {
            std::string w = "w" + i;
            std::string map = n.kind == SdfKind::twist  ? "sdf_twist(" + q + ", " + lit(n.a.x) + ")"
                              : n.kind == SdfKind::bend ? "sdf_bend(" + q + ", " + lit(n.a.x) + ")"
                              : n.kind == SdfKind::repeat
                                  ? "sdf_repeat(" + q + ", " + lit(a) + ")"
                                  : "sdf_repeat_limited(" + q + ", " + lit(a) + ", " + lit(b) + ")";
            line("vec3 " + w + " = " + map + ";");
            unary(n, w, d, m, "");
            return;
        }
        case SdfKind::displace:
            unary(n, q, d, m,
                  " + " + lit(n.a.x) + " * perlin_noise(" + q + " * " + lit(n.a.y) + ")");
            return;
        case SdfKind::round:
        case SdfKind::onion: {
            std::string ci = std::to_string(n.children[0]);
            node(n.children[0], q);
            line(m + " = m" + ci + ";");
            line("float " + d + " = sdf_" + (n.kind == SdfKind::round ? "round" : "onion") + "(d" +
                 ci + ", " + lit(n.a.x) + ");");
            finish(n, d);
            return;
        }
        }
        line("float " + d + " = " + value + ";");
        finish(n, d);
    }

  private:
    const SdfObject& o_;
    std::ostringstream& out_;

    void line(const std::string& s) { out_ << "    " << s << "\n"; }

    // One child at point w; `suffix` is added to its distance.
    void unary(const SdfNode& n, const std::string& w, const std::string& d, const std::string& m,
               const std::string& suffix) {
        std::string ci = std::to_string(n.children[0]);
        node(n.children[0], w);
        line(m + " = m" + ci + ";");
        line("float " + d + " = d" + ci + suffix + ";");
        finish(n, d);
    }

    void finish(const SdfNode& n, const std::string& d) {
        if (n.has_transform) line(d + " *= " + lit(n.distance_scale) + ";");
    }
};

} // namespace

std::string scene_glsl(const std::vector<SdfObject>& objects) {
    std::ostringstream out;
    out << "// Generated by engine/sdf/codegen.cpp from the scene's SDF objects.\n"
        << "#define SDF_OBJECT_COUNT " << objects.size() << "\n"
        << "#include \"shared/math/noise.h\"\n#include \"shared/math/sdf_bezier.h\"\n"
        << "#include \"shared/math/sdf_operators.h\"\n#include \"shared/math/sdf_primitives.h\"\n\n";
    for (size_t k = 0; k < objects.size(); ++k) {
        const SdfObject& o = objects[k];
        out << "// object " << k << (o.name.empty() ? "" : ": " + comment_text(o.name)) << "\n"
            << "float sdf_field_" << k << "(vec3 p, out uint material) {\n";
        Emitter(o, out).node(o.root, "p");
        out << "    material = m" << o.root << ";\n    return d" << o.root << ";\n}\n\n";
    }
    out << "float sdf_object_field(uint object, vec3 p, out uint material) {\n";
    for (size_t k = 0; k < objects.size(); ++k)
        out << "    if (object == " << k << "u) return sdf_field_" << k << "(p, material);\n";
    out << "    material = 0u;\n    return 3.402823466e38;\n}\n\n"
        << "float sdf_object_distance(uint object, vec3 p) {\n    uint m;\n";
    for (size_t k = 0; k < objects.size(); ++k)
        out << "    if (object == " << k << "u) return sdf_field_" << k << "(p, m) / "
            << lit(objects[k].lipschitz) << ";\n";
    out << "    return 3.402823466e38;\n}\n\n"
        << "uint sdf_object_material(uint object, vec3 p) {\n    uint m;\n"
        << "    sdf_object_field(object, p, m);\n    return m;\n}\n\n"
        << "uint sdf_object_normals(uint object) {\n";
    for (size_t k = 0; k < objects.size(); ++k)
        out << "    if (object == " << k << "u) return " << uint32_t(objects[k].normals) << "u;\n";
    out << "    return 0u;\n}\n\n"
        << "// Every object clipped to its box: max(field, distance to the box) never\n"
        << "// over-estimates the distance to the part of the object the box keeps.\n"
        << "float sdf_scene_distance(vec3 p) {\n    float d = 3.402823466e38;\n";
    for (size_t k = 0; k < objects.size(); ++k)
        out << "    d = min(d, max(sdf_object_distance(" << k << "u, p), sdf_box_distance(p, "
            << lit(objects[k].bounds_min) << ", " << lit(objects[k].bounds_max) << ")));\n";
    out << "    return d;\n}\n\n"
        << "uint sdf_steps_taken = 0u;\n"
        << "bool sdf_skip_objects = false; // trace_occluded_surfaces: rays that pass SDFs\n";
    return out.str();
}

} // namespace lantern::sdf
