#include "render/flat_scene.h"

#include "render/ao_settings.h"
#include "render/convex_hull.h"
#include "render/environment_cdf.h"
#include "render/primitive_bounds.h"
#include "shared/geometry/implicit_field.h"
#include "shared/math/camera.h"
#include "shared/math/surface.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lantern {

using shader::GpuPrimitive;

namespace {

using namespace shader; // for the shared code the contexts include

float uint_bits(uint32_t value) { return glm::uintBitsToFloat(value); }

// no_texture and shader::NO_TEXTURE are the same bits; a real index must exist.
uint32_t texture_id(uint32_t index, const Scene& scene) {
    return index < scene.textures.size() ? index : shader::NO_TEXTURE;
}

shader::GpuMaterial make_material(const Material& m, const Scene& scene) {
    shader::GpuMaterial g;
    g.base_color = glm::vec4(m.albedo, uint_bits(uint32_t(m.type)));
    g.emission = glm::vec4(m.emission, m.two_sided ? 1.0f : 0.0f);
    g.params = glm::vec4(m.roughness, m.metallic, m.ior, m.transmission);
    g.params2 = glm::vec4(m.anisotropy, m.phong_exponent, m.phong_ks, m.normal_scale);
    g.specular_color = glm::vec4(m.specular_color, m.specular);
    g.coat = glm::vec4(m.clearcoat, m.clearcoat_roughness, m.clearcoat_normal_scale, 0.0f);
    g.layer_textures = glm::vec4(uint_bits(texture_id(m.clearcoat_texture, scene)),
                                 uint_bits(texture_id(m.clearcoat_roughness_texture, scene)),
                                 uint_bits(texture_id(m.clearcoat_normal_texture, scene)),
                                 uint_bits(texture_id(m.specular_texture, scene)));
    g.layer_textures2 = glm::vec4(uint_bits(texture_id(m.specular_color_texture, scene)),
                                  uint_bits(texture_id(m.sheen_color_texture, scene)),
                                  uint_bits(texture_id(m.sheen_roughness_texture, scene)), 0.0f);
    g.coat_normal = glm::vec4(0.0f);
    g.sheen = glm::vec4(m.sheen_color, m.sheen_roughness);
    g.gooch_cool = glm::vec4(m.gooch_cool, m.gooch_alpha);
    g.gooch_warm = glm::vec4(m.gooch_warm, m.gooch_beta);
    g.textures = glm::vec4(uint_bits(texture_id(m.base_color_texture, scene)),
                           uint_bits(texture_id(m.metal_rough_texture, scene)),
                           uint_bits(texture_id(m.normal_texture, scene)),
                           uint_bits(texture_id(m.emission_texture, scene)));
    g.alpha = glm::vec4(m.alpha, m.alpha_cutoff, uint_bits(uint32_t(m.alpha_mode)), 0.0f);
    glm::vec3 sigma(0.0f);
    if (m.type == MaterialType::glass && std::isfinite(m.attenuation_distance) &&
        m.attenuation_distance > 0.0f)
        sigma = -glm::log(glm::max(m.attenuation_color, glm::vec3(1e-30f))) / m.attenuation_distance;
    g.volume = glm::vec4(sigma, 0.0f);
    return g;
}

// One level down a mip chain: each texel of the w2 x h2 result (w2 = max(w / 2, 1), ...) is
// the mean of the area of the source it covers, fractional texels weighted by how much of
// them it covers (odd sizes too), so that every level keeps the image's mean. Separable:
// rows, then columns.
std::vector<glm::vec4> next_mip_level(const std::vector<glm::vec4>& src, uint32_t w, uint32_t h,
                                      uint32_t w2, uint32_t h2) {
    // The weights of source texels [0, n) over destination texel i of m.
    auto filter = [](uint32_t n, uint32_t m, uint32_t i, auto&& add) {
        const double lo = double(i) * n / m, hi = double(i + 1) * n / m;
        for (uint32_t k = uint32_t(lo); k < n && double(k) < hi; ++k) {
            double cover = std::min(hi, double(k + 1)) - std::max(lo, double(k));
            if (cover > 0.0) add(k, float(cover * m / n));
        }
    };
    std::vector<glm::vec4> rows(size_t(w2) * h, glm::vec4(0.0f));
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w2; ++x)
            filter(w, w2, x, [&](uint32_t k, float weight) {
                rows[size_t(y) * w2 + x] += weight * src[size_t(y) * w + k];
            });
    std::vector<glm::vec4> out(size_t(w2) * h2, glm::vec4(0.0f));
    for (uint32_t y = 0; y < h2; ++y)
        for (uint32_t x = 0; x < w2; ++x)
            filter(h, h2, y, [&](uint32_t k, float weight) {
                out[size_t(y) * w2 + x] += weight * rows[size_t(k) * w2 + x];
            });
    return out;
}

// Appends the texture's descriptor, and its texels when it is an image: level 0, then its
// mip levels down to 1 x 1 when it has mip-maps (layout in shared/integrators/texture_eval.h
// mip_level).
void add_texture(const Texture& t, bool mipmaps, FlatScene& flat) {
    shader::GpuTexture g;
    uint32_t first = uint32_t(flat.texels.size());
    bool image = t.kind == TextureKind::image;
    g.info = glm::vec4(uint_bits(uint32_t(t.kind)), uint_bits(first),
                       uint_bits(image ? t.width : 0u), uint_bits(image ? t.height : 0u));
    uint32_t levels = 0; // mip levels after level 0
    if (image && mipmaps && t.mipmaps && !t.nearest && !t.texels.empty())
        for (uint32_t w = t.width, h = t.height; w > 1 || h > 1; ++levels) {
            w = std::max(w / 2, 1u);
            h = std::max(h / 2, 1u);
        }
    if (image) {
        // The sampler: the uv transform's matrix (column-major) in color_a, its offset, the
        // wrap, filter, uv-set and mip-level bits and the sRGB flag in color_b (layout in
        // shared/data/scene_data.h).
        const uint32_t sampler = uint32_t(t.wrap_u) | (uint32_t(t.wrap_v) << 2) |
                                 (t.nearest ? shader::TEXTURE_SAMPLER_NEAREST : 0u) |
                                 (t.uv_set == 1 ? shader::TEXTURE_SAMPLER_UV1 : 0u) |
                                 (levels << shader::TEXTURE_SAMPLER_LEVELS_SHIFT);
        g.color_a = glm::vec4(t.uv_matrix[0][0], t.uv_matrix[0][1], t.uv_matrix[1][0],
                              t.uv_matrix[1][1]);
        g.color_b = glm::vec4(t.uv_offset.x, t.uv_offset.y, uint_bits(sampler),
                              t.srgb_decoded ? 1.0f : 0.0f);
    } else {
        g.color_a = glm::vec4(t.color_a, t.scale);
        g.color_b = glm::vec4(t.color_b, t.param);
    }
    if (image) {
        flat.texels.insert(flat.texels.end(), t.texels.begin(), t.texels.end());
        std::vector<glm::vec4> level = t.texels;
        for (uint32_t k = 0, w = t.width, h = t.height; k < levels; ++k) {
            uint32_t w2 = std::max(w / 2, 1u), h2 = std::max(h / 2, 1u);
            level = next_mip_level(level, w, h, w2, h2);
            flat.texels.insert(flat.texels.end(), level.begin(), level.end());
            w = w2;
            h = h2;
        }
    }
    flat.textures.push_back(g);
}

// What a triangle carries beyond its positions: vertex normals and texture coordinates,
// when its mesh has them (one per position). Vertex colours and second texture coordinates
// go to two extra records, appended to `extras` (layout in shared/data/scene_data.h).
shader::GpuTriangleShading make_shading(const TriangleMesh& mesh, size_t triangle,
                                        std::vector<shader::GpuTriangleShading>& extras,
                                        uint32_t extras_base) {
    shader::GpuTriangleShading s{};
    uint32_t i0 = mesh.indices[3 * triangle];
    uint32_t i1 = mesh.indices[3 * triangle + 1];
    uint32_t i2 = mesh.indices[3 * triangle + 2];
    uint32_t flags = 0;
    glm::vec3 n0(0.0f), n1(0.0f), n2(0.0f);
    if (mesh.normals.size() == mesh.positions.size()) {
        n0 = mesh.normals[i0];
        n1 = mesh.normals[i1];
        n2 = mesh.normals[i2];
        flags |= shader::SHADING_NORMALS;
    }
    glm::vec2 t0(0.0f), t1(1.0f, 0.0f), t2(0.0f, 1.0f);
    if (mesh.uvs.size() == mesh.positions.size()) {
        t0 = mesh.uvs[i0];
        t1 = mesh.uvs[i1];
        t2 = mesh.uvs[i2];
        flags |= shader::SHADING_UVS;
    }
    const bool colors = mesh.colors.size() == mesh.positions.size();
    const bool uvs1 = mesh.uvs1.size() == mesh.positions.size();
    if (colors || uvs1) {
        uint64_t index = uint64_t(extras_base) + extras.size();
        if (index >= (uint64_t(1) << (32 - shader::SHADING_EXTRAS_SHIFT)))
            throw std::length_error("too many triangles with vertex colours or TEXCOORD_1");
        flags |= shader::SHADING_EXTRAS | (uint32_t(index) << shader::SHADING_EXTRAS_SHIFT);
        glm::vec4 c0(1.0f), c1(1.0f), c2(1.0f);
        if (colors) {
            c0 = mesh.colors[i0];
            c1 = mesh.colors[i1];
            c2 = mesh.colors[i2];
        }
        glm::vec2 s0 = t0, s1 = t1, s2 = t2;
        if (uvs1) {
            s0 = mesh.uvs1[i0];
            s1 = mesh.uvs1[i1];
            s2 = mesh.uvs1[i2];
        }
        shader::GpuTriangleShading a{c0, c1, c2, glm::vec4(s0, s1)};
        shader::GpuTriangleShading b{glm::vec4(s2, 0.0f, 0.0f), glm::vec4(0.0f),
                                     glm::vec4(0.0f), glm::vec4(0.0f)};
        extras.push_back(a);
        extras.push_back(b);
    }
    s.n0_u0 = glm::vec4(n0, t0.x);
    s.n1_v0 = glm::vec4(n1, t0.y);
    s.n2_u1 = glm::vec4(n2, t1.x);
    s.uv = glm::vec4(t1.y, t2.x, t2.y, uint_bits(flags));
    return s;
}

shader::GpuPointLight make_light(const PointLight& l) {
    shader::GpuPointLight g;
    uint32_t type = l.type == LightType::spot          ? shader::LIGHT_SPOT
                    : l.type == LightType::directional ? shader::LIGHT_DIRECTIONAL
                                                       : shader::LIGHT_POINT;
    g.position = glm::vec4(l.position, uint_bits(type));
    g.intensity = glm::vec4(l.intensity, l.type == LightType::spot ? l.spot_exponent : 0.0f);
    glm::vec3 d = glm::length(l.direction) > 0.0f ? glm::normalize(l.direction)
                                                  : glm::vec3(0.0f, -1.0f, 0.0f);
    g.direction = glm::vec4(d, l.type == LightType::spot ? l.cone_cos : -1.0f);
    return g;
}

GpuPrimitive make_triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c, uint32_t material,
                           uint32_t id) {
    GpuPrimitive p;
    p.p0 = glm::vec4(a, uint_bits(shader::PRIM_TRIANGLE));
    p.p1 = glm::vec4(b, uint_bits(material));
    p.p2 = glm::vec4(c, uint_bits(id));
    return p;
}

GpuPrimitive make_sphere(const Sphere& s, uint32_t id) {
    GpuPrimitive p;
    p.p0 = glm::vec4(s.center, uint_bits(shader::PRIM_SPHERE));
    p.p1 = glm::vec4(s.radius, 0.0f, 0.0f, uint_bits(s.material));
    p.p2 = glm::vec4(0.0f, 0.0f, 0.0f, uint_bits(id));
    return p;
}


// The shared instance code (shared/integrators/instance.h) over the flattened scene's
// shading records: places instanced triangles in the world for the emitter list.
struct InstancePlacement {
    const shader::GpuTriangleShading* shading;
#include "shared/integrators/instance.h"
};

// The three rows of an affine matrix's top 3 x 4 as a shading record (instance.h).
shader::GpuTriangleShading affine_rows(const glm::dmat4& m, float w_of_uv) {
    auto row = [&](int i) {
        return glm::vec4(float(m[0][i]), float(m[1][i]), float(m[2][i]), float(m[3][i]));
    };
    return shader::GpuTriangleShading{row(0), row(1), row(2), glm::vec4(w_of_uv, 0.0f, 0.0f, 0.0f)};
}

GpuPrimitive triangle_of(const TriangleMesh& mesh, size_t t, const Scene& scene, uint32_t id,
                         bool& alpha_tested) {
    uint32_t material = mesh.triangle_materials.empty() ? mesh.material : mesh.triangle_materials[t];
    GpuPrimitive p = make_triangle(mesh.positions[mesh.indices[3 * t]],
                                   mesh.positions[mesh.indices[3 * t + 1]],
                                   mesh.positions[mesh.indices[3 * t + 2]], material, id);
    if (material < scene.materials.size() &&
        scene.materials[material].alpha_mode != AlphaMode::opaque) {
        p.p0.w = uint_bits(shader::PRIM_TRIANGLE | shader::PRIM_ALPHA_TESTED);
        alpha_tested = true;
    }
    return p;
}

} // namespace

FlatScene flatten_scene(const Scene& scene) {
    FlatScene flat;
    for (const Material& m : scene.materials) {
        flat.materials.push_back(make_material(m, scene));
        if (m.has_layers()) flat.layered_materials = true;
    }
    // The environment map is looked up by direction, never minified through a cone: it
    // gets no mip-maps.
    for (size_t i = 0; i < scene.textures.size(); ++i)
        add_texture(scene.textures[i], i != scene.environment.texture, flat);
    // Instanced meshes with triangles, and the instances that place them.
    std::vector<uint32_t> prototype_of(scene.meshes.size(), UINT32_MAX);
    size_t world_triangles = 0, prototype_triangles = 0;
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
        const TriangleMesh& mesh = scene.meshes[m];
        if (!mesh.instanced) {
            world_triangles += mesh.triangle_count();
        } else if (mesh.triangle_count() > 0) {
            prototype_of[m] = uint32_t(flat.prototypes.size());
            FlatPrototype proto;
            proto.count = uint32_t(mesh.triangle_count());
            std::vector<glm::dvec3> points;
            points.reserve(mesh.positions.size());
            for (const glm::vec3& p : mesh.positions) {
                proto.bounds.grow(p);
                points.emplace_back(p);
            }
            const ConvexHull hull = convex_hull(points);
            if (hull.ok) {
                for (const glm::dvec3& v : hull.vertices) proto.hull.emplace_back(v);
            } else {
                for (int c = 0; c < 8; ++c)
                    proto.hull.emplace_back((c & 1) ? proto.bounds.max.x : proto.bounds.min.x,
                                            (c & 2) ? proto.bounds.max.y : proto.bounds.min.y,
                                            (c & 4) ? proto.bounds.max.z : proto.bounds.min.z);
            }
            flat.prototypes.push_back(proto);
            prototype_triangles += mesh.triangle_count();
        }
    }
    for (const MeshInstance& instance : scene.instances)
        if (instance.mesh < scene.meshes.size() && prototype_of[instance.mesh] != UINT32_MAX)
            flat.instances.push_back(FlatInstance{prototype_of[instance.mesh], instance.transform});
    size_t traced_implicit = 0;
    for (const ImplicitSurface& surface : scene.implicit_surfaces) traced_implicit += surface.traced;
    // The extras go after every primitive's record, whose count is known now.
    const uint64_t primitive_total = uint64_t(world_triangles) + scene.spheres.size() +
                                     scene.sdf_objects.size() + scene.csg_shapes.size() +
                                     traced_implicit +
                                     flat.instances.size() + prototype_triangles;
    // Placed triangles carry their instance's global id + 1 above PRIM_INSTANCE_SHIFT.
    if (!flat.instances.empty() && primitive_total >= (uint64_t(1) << (32 - shader::PRIM_INSTANCE_SHIFT)))
        throw std::length_error("too many primitives in a scene with instances");
    std::vector<shader::GpuTriangleShading> extras;
    for (const TriangleMesh& mesh : scene.meshes) {
        if (mesh.instanced) continue;
        for (size_t t = 0; t < mesh.triangle_count(); ++t) {
            flat.primitives.push_back(
                triangle_of(mesh, t, scene, uint32_t(flat.primitives.size()), flat.alpha_tested));
            flat.shading.push_back(make_shading(mesh, t, extras, uint32_t(primitive_total)));
        }
    }
    flat.triangle_count = uint32_t(flat.primitives.size());
    for (const Sphere& s : scene.spheres)
        flat.primitives.push_back(make_sphere(s, uint32_t(flat.primitives.size())));
    flat.sphere_count = uint32_t(scene.spheres.size());
    for (size_t k = 0; k < scene.sdf_objects.size(); ++k) {
        const SdfObject& o = scene.sdf_objects[k];
        // A hair of room: a surface that touches its (tight) box must not be lost to
        // rounding where the march reaches the box's far face.
        glm::vec3 extent = o.bounds_max - o.bounds_min;
        glm::vec3 far = glm::max(glm::abs(o.bounds_min), glm::abs(o.bounds_max));
        float reach = glm::max(far.x, glm::max(far.y, far.z));
        glm::vec3 pad = 1e-4f * extent + glm::vec3(1e-5f * (1.0f + reach));
        GpuPrimitive p;
        p.p0 = glm::vec4(o.bounds_min - pad, uint_bits(shader::PRIM_SDF));
        p.p1 = glm::vec4(o.bounds_max + pad, uint_bits(o.nodes[o.root].material));
        p.p2 = glm::vec4(uint_bits(uint32_t(k)), 0.0f, 0.0f,
                         uint_bits(uint32_t(flat.primitives.size())));
        flat.primitives.push_back(p);
    }
    flat.sdf_objects = scene.sdf_objects;
    // Spheres carry nothing beyond their geometry (their uv is computed from the hit).
    flat.shading.resize(flat.primitives.size(), shader::GpuTriangleShading{});
    const uint32_t csg_first = uint32_t(flat.primitives.size());
    // CSG shapes: a box each; their trees' node records go among the extras
    // (shared/integrators/csg.h).
    for (const CsgShape& csg : scene.csg_shapes) {
        const uint64_t first = primitive_total + extras.size();
        // (CSG_BITS keeps the words normal floats below 0x7f800000.)
        if (first + csg.program.size() >= 0x3f800000u)
            throw std::length_error("too many shading records for the CSG shapes");
        GpuPrimitive p;
        p.p0 = glm::vec4(csg.bounds_min, uint_bits(shader::PRIM_CSG));
        p.p1 = glm::vec4(csg.bounds_max, uint_bits(csg.material));
        p.p2 = glm::vec4(uint_bits(uint32_t(first) | shader::CSG_BITS),
                         uint_bits(uint32_t(csg.program.size()) | shader::CSG_BITS), 0.0f,
                         uint_bits(uint32_t(flat.primitives.size())));
        flat.primitives.push_back(p);
        flat.shading.push_back(shader::GpuTriangleShading{});
        for (const CsgNode& node : csg.program) {
            if (node.material > shader::CSG_MAX_MATERIAL)
                throw std::length_error("a CSG solid's material index is beyond 2^21");
            shader::GpuTriangleShading r = affine_rows(glm::dmat4(node.world_to_local), 0.0f);
            r.uv = glm::vec4(node.params,
                             uint_bits(node.kind | (node.material << shader::CSG_MATERIAL_SHIFT) |
                                       shader::CSG_BITS));
            extras.push_back(r);
        }
    }
    // Implicit surfaces traced directly: PRIM_CSG primitives too (CSG_SHAPE_IMPLICIT), whose
    // records are a head and the balls (shared/geometry/implicit_trace.h).
    // (One to polygonise is left out, as patches are: tessellate_scene makes their meshes.)
    for (const ImplicitSurface& surface : scene.implicit_surfaces) {
        if (!surface.traced) continue;
        const uint64_t first = primitive_total + extras.size();
        const uint64_t records = surface.balls.size() + 1;
        if (first + records >= 0x3f800000u)
            throw std::length_error("too many shading records for the implicit surfaces");
        glm::vec3 lo, hi;
        implicit_bounds(surface, lo, hi);
        // A hair of room, as for SDF objects: the surface may touch the box.
        const glm::vec3 pad = 1e-4f * (hi - lo);
        lo -= pad;
        hi += pad;
        GpuPrimitive p;
        p.p0 = glm::vec4(lo, uint_bits(shader::PRIM_CSG));
        p.p1 = glm::vec4(hi, uint_bits(surface.material));
        p.p2 = glm::vec4(uint_bits(uint32_t(first) | shader::CSG_BITS),
                         uint_bits(uint32_t(records) | shader::CSG_BITS),
                         uint_bits(shader::CSG_SHAPE_IMPLICIT | shader::CSG_BITS),
                         uint_bits(uint32_t(flat.primitives.size())));
        flat.primitives.push_back(p);
        flat.shading.push_back(shader::GpuTriangleShading{});
        shader::GpuTriangleShading head{};
        head.uv = glm::vec4(surface.threshold, glm::length(hi - lo) / shader::IMPLICIT_TRACE_LEAVES,
                            uint_bits(surface.field | shader::CSG_BITS), 0.0f);
        extras.push_back(head);
        for (const ImplicitBall& b : surface.balls) {
            shader::GpuTriangleShading r{};
            r.n0_u0 = glm::vec4(b.center, b.strength);
            r.n1_v0 = glm::vec4(b.radius, 0.0f, 0.0f, 0.0f);
            extras.push_back(r);
        }
    }
    flat.csg_count = uint32_t(flat.primitives.size()) - csg_first;

    // Instances: a box in the world each; their records hold world-to-object, with the index
    // of an extra record that holds object-to-world (shared/integrators/instance.h).
    flat.instance_first = uint32_t(flat.primitives.size());
    for (const FlatInstance& instance : flat.instances) {
        const FlatPrototype& proto = flat.prototypes[instance.prototype];
        // The placed hull's box: as tight as the placed mesh's own (its extremes are hull
        // vertices), where the placed corners of the mesh's box are not once it is rotated.
        Aabb box;
        for (const glm::vec3& v : proto.hull)
            box.grow(glm::vec3(instance.object_to_world * glm::vec4(v, 1.0f)));
        // A hair of room for the transform's rounding (the rays are placed, not the mesh).
        const glm::vec3 reach = glm::max(glm::abs(box.min), glm::abs(box.max));
        const glm::vec3 pad = 1e-6f * (box.max - box.min) +
                              glm::vec3(1e-7f * std::max(reach.x, std::max(reach.y, reach.z)));
        box.min -= pad;
        box.max += pad;
        GpuPrimitive p;
        p.p0 = glm::vec4(0.0f, uint_bits(instance.prototype), 0.0f, uint_bits(shader::PRIM_INSTANCE));
        p.p1 = glm::vec4(box.min, uint_bits(0u));
        p.p2 = glm::vec4(box.max, uint_bits(uint32_t(flat.primitives.size())));
        flat.primitives.push_back(p);
        const glm::dmat4 o2w(instance.object_to_world);
        const uint32_t o2w_record = uint32_t(primitive_total + extras.size());
        flat.shading.push_back(affine_rows(glm::inverse(o2w), uint_bits(o2w_record)));
        extras.push_back(affine_rows(o2w, 0.0f));
    }
    // The instanced meshes' triangles, in their own space.
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
        if (prototype_of[m] == UINT32_MAX) continue;
        const TriangleMesh& mesh = scene.meshes[m];
        flat.prototypes[prototype_of[m]].first = uint32_t(flat.primitives.size());
        for (size_t t = 0; t < mesh.triangle_count(); ++t) {
            flat.primitives.push_back(
                triangle_of(mesh, t, scene, uint32_t(flat.primitives.size()), flat.alpha_tested));
            flat.shading.push_back(make_shading(mesh, t, extras, uint32_t(primitive_total)));
        }
    }
    flat.shading.insert(flat.shading.end(), extras.begin(), extras.end());

    // Emitters are picked in proportion to their power (area × luminance of emission): the
    // world's primitives, and every instance's emissive triangles placed in the world.
    double total = 0.0;
    std::vector<double> power;
    auto add_emitter = [&](const GpuPrimitive& p) {
        glm::vec3 le = glm::vec3(flat.materials[shader::prim_material(p)].emission);
        float weight = shader::luminance(le) * shader::primitive_area(p);
        if (!(weight > 0.0f)) return;
        shader::GpuEmitter e;
        e.prim = p;
        e.info = glm::vec4(shader::primitive_area(p), 0.0f, 0.0f, 0.0f);
        flat.emitters.push_back(e);
        power.push_back(weight);
        total += weight;
    };
    for (uint32_t i = 0; i < flat.instance_first; ++i)
        add_emitter(flat.primitives[i]);
    InstancePlacement place{flat.shading.data()};
    for (size_t k = 0; k < flat.instances.size(); ++k) {
        const FlatPrototype& proto = flat.prototypes[flat.instances[k].prototype];
        for (uint32_t i = proto.first; i < proto.first + proto.count; ++i) {
            const GpuPrimitive& p = flat.primitives[i];
            if (glm::vec3(flat.materials[shader::prim_material(p)].emission) == glm::vec3(0.0f))
                continue;
            add_emitter(place.instance_world_primitive(p, flat.instance_first + uint32_t(k)));
        }
    }
    double cumulative = 0.0;
    for (size_t i = 0; i < flat.emitters.size(); ++i) {
        cumulative += power[i];
        flat.emitters[i].info.y = float(power[i] / total);
        flat.emitters[i].info.z = float(cumulative / total);
    }
    if (!flat.emitters.empty()) flat.emitters.back().info.z = 1.0f; // no gap from rounding

    for (const PointLight& l : scene.point_lights)
        flat.point_lights.push_back(make_light(l));
    uint32_t env = texture_id(scene.environment.texture, scene);
    if (env != shader::NO_TEXTURE && scene.textures[env].kind == TextureKind::image &&
        !scene.textures[env].texels.empty())
        build_environment_cdf(flat, env);
    return flat;
}

Aabb world_bounds(const FlatScene& flat) {
    Aabb box;
    for (uint32_t i = 0; i < flat.world_primitive_count(); ++i)
        box.grow(primitive_bounds(flat.primitives[i]));
    return box;
}

double world_surface_area(const FlatScene& flat) {
    double area = 0.0;
    for (uint32_t i = 0; i < flat.instance_first; ++i)
        area += shader::primitive_area(flat.primitives[i]);
    std::vector<double> mesh_area(flat.prototypes.size(), 0.0);
    for (size_t k = 0; k < flat.prototypes.size(); ++k)
        for (uint32_t i = 0; i < flat.prototypes[k].count; ++i)
            mesh_area[k] += shader::primitive_area(flat.primitives[flat.prototypes[k].first + i]);
    for (const FlatInstance& instance : flat.instances)
        area += mesh_area[instance.prototype] *
                std::pow(std::abs(double(glm::determinant(glm::mat3(instance.object_to_world)))),
                         2.0 / 3.0);
    return area;
}

shader::FrameParams make_frame_params(const Scene& scene, const FlatScene& flat) {
    const Camera& c = scene.camera;
    glm::vec3 forward = glm::normalize(c.direction);
    glm::vec3 side = glm::normalize(glm::cross(forward, c.up));
    glm::vec3 up = glm::cross(side, forward);
    shader::FrameParams f{};
    f.camera_position = glm::vec4(c.position, c.plane_distance);
    f.camera_direction = glm::vec4(forward, c.aperture_radius);
    f.camera_up = glm::vec4(up, c.focus_distance);
    f.camera_side = glm::vec4(side, 0.0f);
    f.background = glm::vec4(scene.background, scene.ambient);
    // The map is there when flatten_scene built its sampling tables.
    uint32_t env = flat.env_cdf_width > 0 ? scene.environment.texture : shader::NO_TEXTURE;
    f.environment = glm::vec4(uint_bits(env), scene.environment.intensity,
                              uint_bits(flat.env_cdf_width), uint_bits(flat.env_cdf_height));
    f.width = scene.film.width;
    f.height = scene.film.height;
    f.seed = scene.film.seed;
    f.max_depth = scene.max_depth;
    f.emitter_count = uint32_t(flat.emitters.size());
    f.point_light_count = uint32_t(flat.point_lights.size());
    f.primitive_count = uint32_t(flat.primitives.size());
    // The path-tracing kernel's mode is the integrator's to set (engine/integrator).
    f.integrator = shader::INTEGRATOR_PATH;
    f.sdf =
        glm::vec4(scene.sdf_render.soft_shadow_k, scene.sdf_render.improved_penumbra ? 1.0f : 0.0f,
                  scene.sdf_render.ao_distance, 0.0f);
    f.lights = glm::vec4(0.0f);
    f.lights.y = resolve_ao_settings(scene.ao, flat).max_distance; // the Whitted ambient's AO
    for (const shader::GpuEmitter& e : flat.emitters)
        f.lights.x += e.info.x * shader::luminance(glm::vec3(flat.materials[shader::prim_material(e.prim)].emission));
    return f;
}

std::vector<shader::GpuRay> camera_rays(const shader::FrameParams& frame) {
    std::vector<shader::GpuRay> rays;
    rays.reserve(size_t(frame.width) * frame.height);
    for (uint32_t y = 0; y < frame.height; ++y)
        for (uint32_t x = 0; x < frame.width; ++x) {
            glm::vec3 o, d;
            shader::camera_ray(frame, glm::vec2(x + 0.5f, y + 0.5f), glm::vec2(0.5f), o, d);
            shader::GpuRay r;
            r.origin_tmin = glm::vec4(o, 0.0f);
            r.direction_tmax = glm::vec4(d, shader::FLOAT_MAX);
            rays.push_back(r);
        }
    return rays;
}

} // namespace lantern
