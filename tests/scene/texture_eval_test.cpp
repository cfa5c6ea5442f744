// shaders/shared/integrators/texture_eval.h in a C++ context of its own, on flattened scenes: bilinear
// and nearest image lookups with their wrap modes and uv transforms, procedural textures, interpolated normals and uvs, normal
// mapping and materials with their textures applied.
#include "render/flat_scene.h"
#include "scene_test_util.h"
#include "shared/math/noise.h"
#include "shared/math/rng.h"
#include "shared/math/sampling.h"
#include "shared/math/surface.h"

#include <cmath>

#include <glm/gtc/constants.hpp>

using namespace lantern;
using namespace lantern::shader;

namespace {

// The arrays texture_eval.h reads, as the CPU reference provides them.
struct TextureContext {
    const GpuTexture* textures;
    const glm::vec4* texels;
    const GpuTriangleShading* shading;
    const GpuMaterial* materials;

#include "shared/integrators/texture_eval.h"
};

TextureContext context(const FlatScene& flat) {
    return TextureContext{flat.textures.data(), flat.texels.data(), flat.shading.data(),
                          flat.materials.data()};
}

uint32_t bits(float f) { return glm::floatBitsToUint(f); }

void check_near(glm::vec4 a, glm::vec4 b, float margin = 1e-5f) {
    INFO("(" << a.x << ", " << a.y << ", " << a.z << ", " << a.w << ") vs (" << b.x << ", " << b.y
             << ", " << b.z << ", " << b.w << ")");
    CHECK(a.x == Approx(b.x).margin(margin));
    CHECK(a.y == Approx(b.y).margin(margin));
    CHECK(a.z == Approx(b.z).margin(margin));
    CHECK(a.w == Approx(b.w).margin(margin));
}

void check_near(glm::vec3 a, glm::vec3 b, float margin = 1e-5f) {
    check_near(glm::vec4(a, 0.0f), glm::vec4(b, 0.0f), margin);
}

// A 3×2 image with distinct texels, row 0 first.
Texture test_image() {
    Texture t;
    t.name = "grid";
    t.kind = TextureKind::image;
    t.width = 3;
    t.height = 2;
    for (int i = 0; i < 6; ++i)
        t.texels.push_back(glm::vec4(float(i), float(10 * i), 0.5f, 1.0f));
    return t;
}

Scene scene_with(std::vector<Texture> textures) {
    Scene s;
    s.materials.push_back(Material{});
    s.textures = std::move(textures);
    // A unit quad in the xy plane facing +z, corners as a JSON quad gets them.
    TriangleMesh quad;
    quad.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    quad.indices = {0, 1, 2, 0, 2, 3};
    quad.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    s.meshes.push_back(quad);
    Sphere ball;
    ball.center = glm::vec3(5, 0, 0);
    ball.radius = 2.0f;
    s.spheres.push_back(ball);
    return s;
}

} // namespace

TEST_CASE("texture eval: bilinear lookups are exact at texel centres", "[textures][eval]") {
    FlatScene flat = flatten_scene(scene_with({test_image()}));
    TextureContext ctx = context(flat);
    for (uint32_t y = 0; y < 2; ++y)
        for (uint32_t x = 0; x < 3; ++x) {
            glm::vec2 centre((x + 0.5f) / 3.0f, (y + 0.5f) / 2.0f);
            float i = float(y * 3 + x);
            check_near(ctx.eval_texture(0u, centre, glm::vec3(0.0f)),
                       glm::vec4(i, 10.0f * i, 0.5f, 1.0f));
        }
    // Halfway between two centres: their average.
    check_near(ctx.eval_texture(0u, glm::vec2(1.0f / 3.0f, 0.25f), glm::vec3(0.0f)),
               glm::vec4(0.5f, 5.0f, 0.5f, 1.0f));
    check_near(ctx.eval_texture(0u, glm::vec2(1.0f / 6.0f, 0.5f), glm::vec3(0.0f)),
               glm::vec4(1.5f, 15.0f, 0.5f, 1.0f));
}

TEST_CASE("texture eval: mip levels keep the mean, and a footprint picks and blends them",
          "[textures][eval]") {
    // The 3 x 2 grid: level 1 is 1 x 1 (the whole image's mean; odd widths weighted by
    // how much of each texel a level texel covers).
    FlatScene flat = flatten_scene(scene_with({test_image()}));
    REQUIRE(flat.texels.size() == 6 + 1);
    check_near(flat.texels[6], glm::vec4(2.5f, 25.0f, 0.5f, 1.0f));
    // 5 x 3 of distinct values, box-filtered to 2 x 1, then 1 x 1: each level's mean is the
    // image's.
    Texture odd;
    odd.kind = TextureKind::image;
    odd.width = 5;
    odd.height = 3;
    for (int i = 0; i < 15; ++i)
        odd.texels.push_back(glm::vec4(float(i * i), 1.0f, 0.0f, 1.0f));
    flat = flatten_scene(scene_with({odd}));
    REQUIRE(flat.texels.size() == 15 + 2 + 1);
    double mean = 0.0;
    for (int i = 0; i < 15; ++i)
        mean += double(i * i) / 15.0;
    CHECK(0.5 * (flat.texels[15].x + flat.texels[16].x) == Approx(mean));
    CHECK(flat.texels[17].x == Approx(mean));
    // Left half of each row: columns 0, 1 and half of 2.
    CHECK(flat.texels[15].x == Approx((0 + 1 + 2.0 + 25 + 36 + 24.5 + 100 + 121 + 72) / 7.5));

    // Lookups: a footprint of a texel or less reads level 0; two texels, level 1 at its
    // texel centres; more than the image, its mean.
    Texture checks;
    checks.kind = TextureKind::image;
    checks.width = checks.height = 4;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            checks.texels.push_back(glm::vec4(float((x + y) % 2), float(x / 2), 0.0f, 1.0f));
    flat = flatten_scene(scene_with({checks}));
    TextureContext ctx = context(flat);
    const GpuTexture& t = flat.textures[0];
    REQUIRE(((bits(t.color_b.z) >> TEXTURE_SAMPLER_LEVELS_SHIFT) & 31u) == 2u);
    glm::vec2 centre(0.125f, 0.125f); // texel (0, 0)
    check_near(ctx.image_sample_filtered(t, centre, 0.0f), glm::vec4(0, 0, 0, 1));
    check_near(ctx.image_sample_filtered(t, centre, 0.25f), glm::vec4(0, 0, 0, 1));
    // Level 1 (2 x 2): its texel (0, 0) is the mean of the top-left 2 x 2: x 0.5, y 0.
    check_near(ctx.image_sample_filtered(t, glm::vec2(0.25f), 0.5f), glm::vec4(0.5f, 0, 0, 1));
    // Between levels 1 and 2, trilinearly: at lod 1.5, half of level 1 and half of the mean.
    glm::vec4 l1 = ctx.image_sample_filtered(t, glm::vec2(0.25f), 0.5f);
    glm::vec4 l2 = ctx.image_sample_filtered(t, glm::vec2(0.25f), 1.0f);
    check_near(l2, glm::vec4(0.5f, 0.5f, 0, 1));
    check_near(ctx.image_sample_filtered(t, glm::vec2(0.25f), 0.5f * std::sqrt(2.0f)),
               0.5f * (l1 + l2), 1e-5f);
    check_near(ctx.image_sample_filtered(t, glm::vec2(0.7f, 0.1f), 100.0f), glm::vec4(0.5f, 0.5f, 0, 1));
    // A uv transform that repeats the image 4 times shrinks texels by 4 in uv.
    Texture tiled = checks;
    tiled.uv_matrix = glm::mat2(4.0f);
    flat = flatten_scene(scene_with({tiled}));
    ctx = context(flat);
    check_near(ctx.image_sample_filtered(flat.textures[0], glm::vec2(0.0625f), 0.125f),
               glm::vec4(0.5f, 0, 0, 1));
    // No mip-maps for the nearest filter, or when turned off.
    for (bool nearest : {true, false}) {
        Texture plain = checks;
        plain.nearest = nearest;
        plain.mipmaps = !nearest ? false : true;
        flat = flatten_scene(scene_with({plain}));
        CHECK(flat.texels.size() == 16);
        ctx = context(flat);
        check_near(ctx.image_sample_filtered(flat.textures[0], centre, 100.0f), glm::vec4(0, 0, 0, 1));
    }
}

TEST_CASE("texture eval: a ray cone's footprint in uv units", "[textures][eval]") {
    FlatScene flat = flatten_scene(scene_with({test_image()}));
    TextureContext ctx = context(flat);
    // The unit quad has uv area = world area: a cone 0.01 wide head-on covers 0.01 of uv;
    // at 60 degrees from the normal, twice that (the footprint's long axis).
    glm::vec3 n(0, 0, 1);
    glm::vec2 f = ctx.texcoord_footprint(flat.primitives[0], 0u, glm::vec3(0.5f), n,
                                         glm::vec3(0, 0, -1), 0.01f);
    CHECK(f.x == Approx(0.01f));
    CHECK(f.y == Approx(0.01f)); // no second set: the first's
    glm::vec3 slant(0.0f, std::sin(glm::radians(60.0f)), -0.5f);
    CHECK(ctx.texcoord_footprint(flat.primitives[0], 0u, glm::vec3(0.5f), n, slant, 0.01f).x ==
          Approx(0.02f));
    CHECK(ctx.texcoord_footprint(flat.primitives[0], 0u, glm::vec3(0.5f), n, slant, 0.0f).x == 0.0f);
    // The sphere of radius 2: uv 1 over 4 pi r^2.
    glm::vec2 g = ctx.texcoord_footprint(flat.primitives[2], 2u, glm::vec3(5, 2, 0),
                                         glm::vec3(0, 1, 0), glm::vec3(0, -1, 0), 0.1f);
    CHECK(g.x == Approx(0.1f / (std::sqrt(4.0f * 3.14159265f) * 2.0f)));
}

TEST_CASE("texture eval: coordinates repeat, and the seam blends both edges", "[textures][eval]") {
    FlatScene flat = flatten_scene(scene_with({test_image()}));
    TextureContext ctx = context(flat);
    for (glm::vec2 uv : {glm::vec2(0.2f, 0.3f), glm::vec2(0.9f, 0.8f), glm::vec2(0.5f, 0.1f)}) {
        glm::vec4 base = ctx.eval_texture(0u, uv, glm::vec3(0.0f));
        check_near(ctx.eval_texture(0u, uv + glm::vec2(1.0f, -2.0f), glm::vec3(0.0f)), base, 1e-4f);
        check_near(ctx.eval_texture(0u, uv - glm::vec2(3.0f, 1.0f), glm::vec3(0.0f)), base, 1e-4f);
    }
    // u = 0 lies halfway between the last column's centre and the first's.
    check_near(ctx.eval_texture(0u, glm::vec2(0.0f, 0.25f), glm::vec3(0.0f)),
               glm::vec4(1.0f, 10.0f, 0.5f, 1.0f));
    // v = 0 likewise between the last row and the first.
    check_near(ctx.eval_texture(0u, glm::vec2(0.5f / 3.0f, 0.0f), glm::vec3(0.0f)),
               glm::vec4(1.5f, 15.0f, 0.5f, 1.0f));
    // Coordinates that are not numbers read a texel rather than out of bounds.
    glm::vec4 nan_read = ctx.eval_texture(0u, glm::vec2(std::nanf(""), INFINITY), glm::vec3(0.0f));
    CHECK(std::isfinite(nan_read.x));
}

TEST_CASE("texture eval: clamp and mirror wrap modes, the nearest filter and uv transforms",
          "[textures][eval]") {
    // Texel (x, y) of the 3×2 image has red x + 3y.
    auto red = [](glm::vec4 v) { return v.x; };
    Texture clamp = test_image();
    clamp.wrap_u = TextureWrap::clamp;
    clamp.wrap_v = TextureWrap::clamp;
    Texture mirror = test_image();
    mirror.wrap_u = TextureWrap::mirror;
    mirror.wrap_v = TextureWrap::mirror;
    Texture nearest = test_image();
    nearest.nearest = true;
    Texture moved = test_image();
    // uv' = (2 v + 0.5, -u): KHR_texture_transform with rotation 90°, scale (1, 2), offset (0.5, 0).
    uv_transform_from_trs(glm::vec2(0.5f, 0.0f), 1.5707963f, glm::vec2(1.0f, 2.0f), moved);
    FlatScene flat = flatten_scene(scene_with({clamp, mirror, nearest, moved, test_image()}));
    TextureContext ctx = context(flat);
    const glm::vec3 p(0.0f);
    // Clamp: beyond the edge, the edge texels; at u = 0 no blend with the last column.
    CHECK(red(ctx.eval_texture(0u, glm::vec2(-3.0f, 0.25f), p)) == Approx(0.0f).margin(1e-4));
    CHECK(red(ctx.eval_texture(0u, glm::vec2(7.0f, 0.25f), p)) == Approx(2.0f).margin(1e-4));
    CHECK(red(ctx.eval_texture(0u, glm::vec2(0.0f, 0.25f), p)) == Approx(0.0f).margin(1e-4));
    CHECK(red(ctx.eval_texture(0u, glm::vec2(0.5f / 3.0f, 5.0f), p)) == Approx(3.0f).margin(1e-4));
    // Mirror: [1, 2) reads the image reversed, [2, 3) as it is; u = 1 is the last column,
    // not a blend with the first.
    CHECK(red(ctx.eval_texture(1u, glm::vec2(1.0f + 0.5f / 3.0f, 0.25f), p)) == Approx(2.0f).margin(1e-4));
    CHECK(red(ctx.eval_texture(1u, glm::vec2(2.0f + 0.5f / 3.0f, 0.25f), p)) == Approx(0.0f).margin(1e-4));
    CHECK(red(ctx.eval_texture(1u, glm::vec2(1.0f, 0.25f), p)) == Approx(2.0f).margin(1e-4));
    CHECK(red(ctx.eval_texture(1u, glm::vec2(-0.5f / 3.0f, 0.25f), p)) == Approx(0.0f).margin(1e-4));
    // Nearest: the texel the point lies in, no blending, repeating.
    CHECK(red(ctx.eval_texture(2u, glm::vec2(0.34f, 0.49f), p)) == Approx(1.0f).margin(1e-4));
    CHECK(red(ctx.eval_texture(2u, glm::vec2(0.99f, 0.51f), p)) == Approx(5.0f).margin(1e-4));
    CHECK(red(ctx.eval_texture(2u, glm::vec2(-0.01f, -0.01f), p)) == Approx(5.0f).margin(1e-4));
    // Transformed: the lookup reads the plain texture at the transformed coordinates.
    for (glm::vec2 uv : {glm::vec2(0.1f, 0.2f), glm::vec2(0.7f, 0.35f), glm::vec2(-0.4f, 1.3f)}) {
        const glm::vec2 moved_uv(2.0f * uv.y + 0.5f, -uv.x);
        check_near(ctx.eval_texture(3u, uv, p), ctx.eval_texture(4u, moved_uv, p), 1e-4f);
    }
}

TEST_CASE("texture eval: procedural textures mix their two colours", "[textures][eval]") {
    Texture brick;
    brick.kind = TextureKind::brick;
    brick.color_a = glm::vec3(0.6f, 0.1f, 0.1f);
    brick.color_b = glm::vec3(0.9f);
    brick.scale = 10.0f;
    brick.param = 0.1f;
    Texture perlin;
    perlin.kind = TextureKind::perlin;
    perlin.color_a = glm::vec3(0.0f);
    perlin.color_b = glm::vec3(1.0f, 0.5f, 0.25f);
    perlin.scale = 2.0f;
    perlin.param = 3.0f;
    Texture wood;
    wood.kind = TextureKind::wood;
    wood.color_a = glm::vec3(0.2f);
    wood.color_b = glm::vec3(0.8f);
    wood.param = 1.0f;
    Texture checks;
    checks.kind = TextureKind::checker;
    checks.color_a = glm::vec3(1.0f);
    checks.color_b = glm::vec3(0.0f);
    checks.scale = 4.0f;
    FlatScene flat = flatten_scene(scene_with({brick, perlin, wood, checks}));
    CHECK(flat.texels.empty());
    TextureContext ctx = context(flat);
    check_near(ctx.eval_texture(0u, glm::vec2(0.15f, 0.55f), glm::vec3(9.0f)),
               glm::vec4(0.6f, 0.1f, 0.1f, 1.0f));
    check_near(ctx.eval_texture(0u, glm::vec2(0.105f, 0.55f), glm::vec3(9.0f)),
               glm::vec4(0.9f, 0.9f, 0.9f, 1.0f));
    // Perlin noise reads the world position: noise 0 (at a lattice point) is halfway.
    check_near(ctx.eval_texture(1u, glm::vec2(0.3f), glm::vec3(1.0f, 2.0f, 3.0f)),
               glm::vec4(0.5f, 0.25f, 0.125f, 1.0f));
    glm::vec3 p(0.37f, 0.81f, -0.44f);
    float n = fractal_noise(p * 2.0f, 3.0f);
    check_near(ctx.eval_texture(1u, glm::vec2(0.0f), p),
               glm::vec4(glm::vec3(1.0f, 0.5f, 0.25f) * (0.5f + 0.5f * n), 1.0f));
    float f = wood_rings(p, 1.0f);
    check_near(ctx.eval_texture(2u, glm::vec2(0.0f), p), glm::vec4(glm::vec3(0.2f + 0.6f * f), 1));
    check_near(ctx.eval_texture(3u, glm::vec2(0.1f, 0.1f), p), glm::vec4(1.0f));
    check_near(ctx.eval_texture(3u, glm::vec2(0.3f, 0.1f), p), glm::vec4(0, 0, 0, 1));
}

TEST_CASE("texture eval: shading normals and texture coordinates of hits", "[textures][eval]") {
    Scene s = scene_with({});
    // A second quad, with vertex normals tilted differently at each corner, wound so that
    // its geometric normal is -z while the vertex normals say +z.
    TriangleMesh bent;
    bent.positions = {{0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}};
    bent.indices = {0, 1, 2, 0, 2, 3};
    bent.normals = {glm::normalize(glm::vec3(-1, 0, 1)), glm::normalize(glm::vec3(0, 1, 1)),
                    glm::vec3(0, 0, 1), glm::normalize(glm::vec3(1, 0, 1))};
    s.meshes.push_back(bent);
    FlatScene flat = flatten_scene(s);
    TextureContext ctx = context(flat);
    REQUIRE(flat.primitives.size() == 5);

    // Triangle 1 of the first quad is (c0, c2, c3): barycentrics (u, v) weight c2 and c3.
    glm::vec3 n;
    glm::vec4 uv;
    glm::vec4 colour;
    ctx.surface_attributes(flat.primitives[1], 1u, glm::vec3(0.5f, 0.7f, 0.0f), glm::vec3(0, 0, 1),
                           0.2f, 0.5f, n, uv, colour);
    CHECK(colour == glm::vec4(1.0f)); // no vertex colours: white
    CHECK(uv.z == uv.x);              // no second set: the first
    CHECK(uv.w == uv.y);
    CHECK(n == glm::vec3(0, 0, 1)); // no vertex normals: the geometric one
    CHECK(uv.x == Approx(0.2f));    // 0.3·(0,0) + 0.2·(1,1) + 0.5·(0,1)
    CHECK(uv.y == Approx(0.7f));

    // The bent quad's triangle 0 is (c0, c1, c2); its geometric normal is -z.
    glm::vec3 geo = surface_point(flat.primitives[2], glm::vec3(0.5f, 0.5f, 5.0f),
                                  glm::vec3(0, 0, -1), 4.0f, 0.25f, 0.25f)
                        .normal;
    check_near(geo, glm::vec3(0, 0, -1));
    ctx.surface_attributes(flat.primitives[2], 2u, glm::vec3(0.0f), geo, 0.25f, 0.25f, n, uv, colour);
    glm::vec3 blend = 0.5f * bent.normals[0] + 0.25f * bent.normals[1] + 0.25f * bent.normals[2];
    // Interpolated, normalized, and turned to the geometric normal's side.
    check_near(n, -glm::normalize(blend));
    // Without texture coordinates, uv are the barycentric weights.
    CHECK(glm::vec2(uv) == glm::vec2(0.25f, 0.25f));

    // Spheres: spherical coordinates about the centre, in the environment's convention.
    const GpuPrimitive& ball = flat.primitives[4];
    glm::vec3 c(5, 0, 0);
    ctx.surface_attributes(ball, 4u, c + glm::vec3(0, 2, 0), glm::vec3(0, 1, 0), 0, 0, n, uv, colour);
    CHECK(uv.y == Approx(0.0f).margin(1e-6));
    CHECK(n == glm::vec3(0, 1, 0));
    ctx.surface_attributes(ball, 4u, c + glm::vec3(0, 0, -2), glm::vec3(0, 0, -1), 0, 0, n, uv, colour);
    CHECK(uv.x == Approx(0.5f));
    CHECK(uv.y == Approx(0.5f));
    ctx.surface_attributes(ball, 4u, c + glm::vec3(2, 0, 0), glm::vec3(1, 0, 0), 0, 0, n, uv, colour);
    CHECK(uv.x == Approx(0.75f));
    ctx.surface_attributes(ball, 4u, c + glm::vec3(0, -2, 0), glm::vec3(0, -1, 0), 0, 0, n, uv, colour);
    CHECK(uv.y == Approx(1.0f));
}

TEST_CASE("texture eval: normal maps tilt the normal in the uv frame", "[textures][eval]") {
    auto one_texel = [](glm::vec3 rgb) {
        Texture t;
        t.kind = TextureKind::image;
        t.width = t.height = 1;
        t.texels = {glm::vec4(rgb, 1.0f)};
        return t;
    };
    Scene s = scene_with({one_texel({0.5f, 0.5f, 1.0f}), one_texel({1.0f, 0.5f, 0.5f}),
                          one_texel({0.5f, 1.0f, 0.5f}), one_texel({0.75f, 0.5f, 1.0f})});
    FlatScene flat = flatten_scene(s);
    TextureContext ctx = context(flat);
    GpuMaterial m = flat.materials[0];
    glm::vec3 n(0, 0, 1);
    glm::vec3 p(0.6f, 0.3f, 0.0f);
    TextureContext::TexCoords uv = ctx.unfiltered_texcoords(glm::vec4(0.6f, 0.3f, 0.6f, 0.3f));
    const GpuPrimitive& tri = flat.primitives[0];
    auto mapped = [&](uint32_t texture, float scale, const GpuPrimitive& prim, uint32_t id,
                      glm::vec3 normal, glm::vec3 at) {
        GpuMaterial with = m;
        with.textures.z = glm::uintBitsToFloat(texture);
        with.params2.w = scale;
        return ctx.apply_normal_map(with, normal, prim, id, uv, at);
    };
    // No map: untouched.
    CHECK(ctx.apply_normal_map(m, n, tri, 0u, uv, p) == n);
    // The flat colour (0.5, 0.5, 1) is the unperturbed normal.
    check_near(mapped(0u, 1.0f, tri, 0u, n, p), n);
    // +x of the map is the tangent dP/du: the quad's u runs along +x.
    check_near(mapped(1u, 1.0f, tri, 0u, n, p), glm::vec3(1, 0, 0));
    // +y of the map points up the image, towards decreasing v: here -y.
    check_near(mapped(2u, 1.0f, tri, 0u, n, p), glm::vec3(0, -1, 0));
    // A half tilt, and the scale multiplying it (glTF's normalTexture.scale).
    check_near(mapped(3u, 1.0f, tri, 0u, n, p), glm::normalize(glm::vec3(0.5f, 0.0f, 1.0f)));
    check_near(mapped(3u, 2.0f, tri, 0u, n, p), glm::normalize(glm::vec3(1.0f, 0.0f, 1.0f)));
    check_near(mapped(1u, 0.0f, tri, 0u, n, p), n);
    // On a sphere the tangent follows u around +Y: at the -z side it is +x.
    const GpuPrimitive& ball = flat.primitives[2];
    glm::vec3 front = glm::vec3(5, 0, -2);
    check_near(mapped(1u, 1.0f, ball, 2u, glm::vec3(0, 0, -1), front), glm::vec3(1, 0, 0));
    check_near(mapped(2u, 1.0f, ball, 2u, glm::vec3(0, 0, -1), front), glm::vec3(0, 1, 0));
    // At a pole there is no uv frame; the tilt keeps its size in some tangent direction.
    glm::vec3 pole = mapped(3u, 1.0f, ball, 2u, glm::vec3(0, 1, 0), glm::vec3(5, 2, 0));
    CHECK(glm::dot(pole, glm::vec3(0, 1, 0)) == Approx(1.0f / std::sqrt(1.25f)));
}

TEST_CASE("texture eval: a normal map's tangent frame turns with its uv transform", "[textures][eval]") {
    // The map tilts towards its image's +u; turned a quarter (u' = v, v' = -u:
    // KHR_texture_transform rotation pi/2), +u' runs along the quad's +v, here +y. Scaled,
    // the axes keep their directions.
    Texture tilt;
    tilt.kind = TextureKind::image;
    tilt.width = tilt.height = 1;
    tilt.texels = {glm::vec4(1.0f, 0.5f, 0.5f, 1.0f)};
    Texture turned = tilt, stretched = tilt, turned_up = tilt;
    uv_transform_from_trs(glm::vec2(0.3f, 0.1f), glm::half_pi<float>(), glm::vec2(1.0f), turned);
    uv_transform_from_trs(glm::vec2(0.0f), 0.0f, glm::vec2(3.0f, 0.5f), stretched);
    turned_up.texels = {glm::vec4(0.5f, 1.0f, 0.5f, 1.0f)};
    uv_transform_from_trs(glm::vec2(0.0f), glm::half_pi<float>(), glm::vec2(1.0f), turned_up);
    Scene s = scene_with({tilt, turned, stretched, turned_up});
    FlatScene flat = flatten_scene(s);
    TextureContext ctx = context(flat);
    const glm::vec3 n(0, 0, 1), p(0.6f, 0.3f, 0.0f);
    TextureContext::TexCoords uv = ctx.unfiltered_texcoords(glm::vec4(0.6f, 0.3f, 0.6f, 0.3f));
    auto mapped = [&](uint32_t texture) {
        GpuMaterial with = flat.materials[0];
        with.textures.z = glm::uintBitsToFloat(texture);
        return ctx.apply_normal_map(with, n, flat.primitives[0], 0u, uv, p);
    };
    check_near(mapped(0u), glm::vec3(1, 0, 0));
    check_near(mapped(1u), glm::vec3(0, 1, 0));
    check_near(mapped(2u), glm::vec3(1, 0, 0));
    // The map's +y (up the image, decreasing v') turned: -v' = u, here +x.
    check_near(mapped(3u), glm::vec3(1, 0, 0));
}

TEST_CASE("texture eval: resolve_material applies the textures", "[textures][eval]") {
    Texture colour;
    colour.kind = TextureKind::image;
    colour.width = colour.height = 1;
    colour.texels = {glm::vec4(0.5f, 0.25f, 1.0f, 1.0f)};
    Scene s = scene_with({colour});
    Material& mat = s.materials[0];
    mat.type = MaterialType::metal_rough;
    mat.albedo = glm::vec3(0.8f, 0.8f, 0.4f);
    mat.roughness = 0.6f;
    mat.metallic = 0.5f;
    mat.emission = glm::vec3(2.0f);
    FlatScene plain = flatten_scene(s);
    mat.base_color_texture = 0;
    mat.metal_rough_texture = 0;
    mat.emission_texture = 0;
    FlatScene flat = flatten_scene(s);
    TextureContext ctx = context(flat);
    TextureContext::TexCoords uv = ctx.unfiltered_texcoords(glm::vec4(0.3f));
    glm::vec3 p(0.0f);
    GpuMaterial r = ctx.resolve_material(flat.materials[0], uv, glm::vec4(1.0f), p);
    check_near(glm::vec3(r.base_color), glm::vec3(0.4f, 0.2f, 0.4f));
    CHECK(glm::floatBitsToUint(r.base_color.w) == MATERIAL_METAL_ROUGH);
    CHECK(r.params.x == Approx(0.6f * 0.25f)); // roughness × G
    CHECK(r.params.y == Approx(0.5f * 1.0f));  // metallic × B
    CHECK(r.params.z == 1.5f);
    check_near(glm::vec3(r.emission), glm::vec3(1.0f, 0.5f, 2.0f));
    // Without textures it is the material itself.
    TextureContext plain_ctx = context(plain);
    GpuMaterial same = plain_ctx.resolve_material(plain.materials[0], uv, glm::vec4(1.0f), p);
    CHECK(same.base_color == plain.materials[0].base_color);
    CHECK(same.params == plain.materials[0].params);
    CHECK(same.emission == plain.materials[0].emission);
}
