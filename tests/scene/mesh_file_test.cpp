// Mesh files (scene/mesh_file.h): OBJ with MTL materials and textures, PLY and STL in ASCII
// and binary, polygons of any size triangulated by ear clipping (concave ones included),
// whole-model scenes, JSON `mesh` shapes, and broken files refused with the file named.
#include "image_fixtures.h"
#include "scene/mesh_file.h"
#include "scene/polygon.h"
#include "scene_test_util.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace lantern;
using lantern::test::put;
using lantern::test::expect_input_error;
using lantern::test::temp_dir;
using lantern::test::write_file;

namespace {

size_t triangles_of(const GltfContent& c) {
    size_t n = 0;
    for (const TriangleMesh& m : c.meshes)
        n += m.triangle_count();
    return n;
}

double area_of(const TriangleMesh& m) {
    double a = 0.0;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        glm::dvec3 p0(m.positions[m.indices[t]]), p1(m.positions[m.indices[t + 1]]),
            p2(m.positions[m.indices[t + 2]]);
        a += 0.5 * glm::length(glm::cross(p1 - p0, p2 - p0));
    }
    return a;
}

// Twice the signed area of triangle t in the xy plane (> 0: counter-clockwise).
double signed_xy(const TriangleMesh& m, size_t t) {
    glm::dvec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]),
        c(m.positions[m.indices[t + 2]]);
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

} // namespace

TEST_CASE("mesh files: ear clipping triangulates concave polygons inside their outline",
          "[mesh]") {
    // A comb: 7 teeth, 30 corners, counter-clockwise in the xy plane; area 7 + 6·0 ... by
    // the shoelace formula below.
    std::vector<glm::vec3> p;
    p.emplace_back(0, 0, 0);
    p.emplace_back(13, 0, 0);
    for (int k = 6; k >= 0; --k) {
        p.emplace_back(2 * k + 1, 3, 0);
        p.emplace_back(2 * k, 3, 0);
        if (k > 0) {
            p.emplace_back(2 * k, 1, 0);
            p.emplace_back(2 * k - 1, 1, 0);
        }
    }
    std::vector<uint32_t> corners(p.size());
    for (uint32_t i = 0; i < corners.size(); ++i)
        corners[i] = i;
    double shoelace = 0.0;
    for (size_t i = 0; i < p.size(); ++i) {
        const glm::vec3 a = p[i], b = p[(i + 1) % p.size()];
        shoelace += 0.5 * (double(a.x) * b.y - double(b.x) * a.y);
    }
    REQUIRE(shoelace > 0.0);
    PolygonTriangulation t = triangulate_polygon(p, corners);
    CHECK(t.fan_corners == 0);
    REQUIRE(t.indices.size() == (p.size() - 2) * 3);
    TriangleMesh m;
    m.positions = p;
    m.indices = t.indices;
    // The triangles tile the outline exactly: their areas add up to its area, and every one
    // keeps the polygon's winding (a triangle across a notch would overlap another, and the
    // areas would exceed the outline's).
    CHECK(area_of(m) == Approx(shoelace).epsilon(1e-12));
    for (size_t k = 0; k < m.indices.size(); k += 3)
        CHECK(signed_xy(m, k) > 0.0);
    // The same comb listed clockwise, and tilted out of the xy plane: the same area.
    std::vector<uint32_t> reversed(corners.rbegin(), corners.rend());
    for (glm::vec3& q : p)
        q = glm::vec3(q.x, 0.6f * q.y, 0.8f * q.y);
    PolygonTriangulation r = triangulate_polygon(p, reversed);
    m.positions = p;
    m.indices = r.indices;
    CHECK(r.fan_corners == 0);
    CHECK(area_of(m) == Approx(shoelace).epsilon(1e-6));
    // A bow tie crosses itself: no ear order exists for all of it, and it says so.
    std::vector<glm::vec3> bow = {{0, 0, 0}, {2, 2, 0}, {2, 0, 0}, {0, 2, 0}};
    CHECK(triangulate_polygon(bow, {0, 1, 2, 3}).indices.size() == 6);
}

TEST_CASE("mesh files: OBJ with MTL materials, textures, normals and polygons", "[mesh]") {
    const std::string dir = temp_dir("mesh-obj");
    write_file(dir + "/checker.png", test::png_bytes(2, 1, 3, {255, 0, 0, 0, 0, 255}));
    write_file(dir + "/model.mtl", R"(newmtl red
Kd 0.8 0.1 0.1
newmtl lamp
Kd 0.5 0.5 0.5
Ke 4 3 2
newmtl painted
Kd 1 1 1
map_Kd checker.png
)");
    // An L-shaped hexagon (concave at (1, 1)), a textured quad and an emitting triangle,
    // with negative (relative) indices in the last face.
    write_file(dir + "/model.obj", R"(mtllib model.mtl
o ell
v 0 0 0
v 2 0 0
v 2 1 0
v 1 1 0
v 1 2 0
v 0 2 0
usemtl red
f 1 2 3 4 5 6
o quad
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
usemtl painted
f 7/1/1 8/2/1 9/3/1 10/4/1
o light
v 0 0 3
v 1 0 3
v 0 1 3
usemtl lamp
f -3 -2 -1
)");
    std::vector<std::string> warnings;
    GltfContent c = import_mesh_file(dir + "/model.obj", &warnings);
    INFO(warnings.size());
    CHECK(warnings.empty());
    REQUIRE(c.meshes.size() == 3);
    CHECK(triangles_of(c) == 4 + 2 + 1);
    CHECK(area_of(c.meshes[0]) == Approx(3.0));
    CHECK(area_of(c.meshes[1]) == Approx(1.0));
    const Material& red = c.materials[c.meshes[0].material];
    CHECK(red.name == "model.obj/red");
    CHECK(red.type == MaterialType::diffuse);
    CHECK(red.albedo.x == Approx(0.8f));
    CHECK(red.albedo.y == Approx(0.1f));
    const Material& painted = c.materials[c.meshes[1].material];
    REQUIRE(painted.base_color_texture < c.textures.size());
    CHECK(c.textures[painted.base_color_texture].width == 2);
    // OBJ's v = 0 is the bottom of the image; Lantern's uvs have it at the top.
    REQUIRE(c.meshes[1].uvs.size() == 4);
    CHECK(c.meshes[1].uvs[0].y == Approx(1.0f));
    REQUIRE(c.meshes[1].normals.size() == 4);
    CHECK(c.meshes[1].normals[0].z == Approx(1.0f));
    CHECK(c.materials[c.meshes[2].material].emission.x == Approx(4.0f));

    // As a whole scene it gets a camera framing it; inside a JSON scene it is a mesh shape.
    Scene s = load_scene_file(dir + "/model.obj");
    CHECK(s.meshes.size() == 3);
    CHECK(s.textures.size() == 1);
    write_file(dir + "/scene.json", R"({"shapes": [{"type": "mesh", "file": "model.obj"}]})");
    Scene js = load_scene_file(dir + "/scene.json");
    CHECK(js.meshes.size() == 3);
    CHECK(js.materials[js.meshes[2].material].emission.x == Approx(4.0f));
}

TEST_CASE("mesh files: PLY and STL, ASCII and binary, give the same triangles", "[mesh]") {
    const std::string dir = temp_dir("mesh-ply-stl");
    // A unit square as one quad face (PLY) and as two facets (STL).
    write_file(dir + "/ascii.ply", R"(ply
format ascii 1.0
element vertex 4
property float x
property float y
property float z
element face 1
property list uchar int vertex_indices
end_header
0 0 0
1 0 0
1 1 0
0 1 0
4 0 1 2 3
)");
    for (const char* format : {"binary_little_endian", "binary_big_endian"}) {
        std::string ply = std::string("ply\nformat ") + format +
                          " 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                          "property float z\nelement face 1\nproperty list uchar int "
                          "vertex_indices\nend_header\n";
        const bool big = std::strcmp(format, "binary_big_endian") == 0;
        auto put_be = [&](auto v) {
            char bytes[sizeof(v)];
            std::memcpy(bytes, &v, sizeof(v));
            if (big) std::reverse(bytes, bytes + sizeof(v));
            ply.append(bytes, sizeof(v));
        };
        for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f, 1.f, 0.f, 0.f, 1.f, 0.f})
            put_be(v);
        ply += char(4);
        for (int32_t i : {0, 1, 2, 3})
            put_be(i);
        write_file(dir + "/" + format + ".ply", ply);
    }
    write_file(dir + "/ascii.stl", R"(solid square
facet normal 0 0 1
 outer loop
  vertex 0 0 0
  vertex 1 0 0
  vertex 1 1 0
 endloop
endfacet
facet normal 0 0 1
 outer loop
  vertex 0 0 0
  vertex 1 1 0
  vertex 0 1 0
 endloop
endfacet
endsolid square
)");
    std::string stl(80, ' ');
    put(stl, uint32_t(2));
    const float facets[2][9] = {{0, 0, 0, 1, 0, 0, 1, 1, 0}, {0, 0, 0, 1, 1, 0, 0, 1, 0}};
    for (const auto& tri : facets) {
        for (float n : {0.f, 0.f, 1.f})
            put(stl, n);
        for (float v : tri)
            put(stl, v);
        put(stl, uint16_t(0));
    }
    write_file(dir + "/binary.stl", stl);
    for (const char* name : {"ascii.ply", "binary_little_endian.ply", "binary_big_endian.ply",
                             "ascii.stl", "binary.stl"}) {
        INFO(name);
        std::vector<std::string> warnings;
        GltfContent c = import_mesh_file(dir + "/" + name, &warnings);
        CHECK(triangles_of(c) == 2);
        REQUIRE(c.meshes.size() == 1);
        CHECK(area_of(c.meshes[0]) == Approx(1.0));
        for (size_t t = 0; t < c.meshes[0].indices.size(); t += 3)
            CHECK(signed_xy(c.meshes[0], t) > 0.0); // the file's winding is kept
        REQUIRE(c.materials.size() == 1);
        // The formats have no materials: the grey default, not emitting.
        CHECK(c.materials[0].name == std::string(name) + "/default");
        CHECK(c.materials[0].albedo == glm::vec3(0.8f));
        CHECK(c.materials[0].emission == glm::vec3(0.0f));
    }
}

TEST_CASE("mesh files: the Stanford bunny as PLY matches its GLB", "[mesh][shared]") {
    const std::string ply = test::shared_data_path("meshes/bunny.ply");
    const std::string glb = test::shared_data_path("meshes/bunny.glb");
    SKIP_WITHOUT(ply);
    SKIP_WITHOUT(glb);
    GltfContent a = import_mesh_file(ply), b = import_gltf(glb);
    CHECK(triangles_of(a) == triangles_of(b));
    auto box = [](const GltfContent& c, glm::vec3& lo, glm::vec3& hi) {
        lo = glm::vec3(1e30f);
        hi = glm::vec3(-1e30f);
        for (const TriangleMesh& m : c.meshes)
            for (glm::vec3 p : m.positions) {
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
    };
    glm::vec3 alo, ahi, blo, bhi;
    box(a, alo, ahi);
    box(b, blo, bhi);
    INFO("ply box " << alo.x << " " << alo.y << " " << alo.z << " / " << ahi.x << " " << ahi.y
                    << " " << ahi.z << "; glb box " << blo.x << " " << blo.y << " " << blo.z
                    << " / " << bhi.x << " " << bhi.y << " " << bhi.z);
    CHECK(glm::length(ahi - alo) == Approx(glm::length(bhi - blo)).epsilon(1e-4));
}

TEST_CASE("mesh files: broken files give InputErrors naming the file", "[mesh][errors]") {
    const std::string dir = temp_dir("mesh-errors");
    auto error_of = [&](const std::string& name, const std::string& text) {
        const std::string path = dir + "/" + name;
        write_file(path, text);
        InputError e = expect_input_error([&] { load_scene_file(path); });
        CHECK(e.file == path);
        return e;
    };
    CHECK_THAT(error_of("index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n").what(),
               Catch::Contains("index.obj") && Catch::Contains("refers to vertex 9, but there are only 3 (line 4.)"));
    CHECK_THAT(error_of("empty.obj", "# nothing\n").what(), Catch::Contains("empty.obj"));
    CHECK_THAT(error_of("lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n").what_is_wrong,
               Catch::Contains("no faces"));
    CHECK_THAT(error_of("inf.obj", "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n").what(),
               Catch::Contains("inf.obj") && Catch::Contains("vertex 1 is not finite"));
    write_file(dir + "/t.mtl", "newmtl t\nmap_Kd missing.png\n");
    CHECK_THAT(error_of("texture.obj", "mtllib t.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl t\nf 1 2 3\n")
                   .what(),
               Catch::Contains("map_Kd") && Catch::Contains("missing.png"));
    CHECK_THAT(error_of("truncated.ply", "ply\nformat binary_little_endian 1.0\nelement vertex "
                                         "1000\nproperty float x\nend_header\n\x01\x02")
                   .what(),
               Catch::Contains("truncated.ply"));
    std::string stl(80, ' ');
    put(stl, uint32_t(1000000)); // a million facets claimed, none there
    CHECK_THAT(error_of("truncated.stl", stl).what(), Catch::Contains("truncated.stl"));
    CHECK_THAT(error_of("garbage.stl", std::string(200, '\x7f')).what(),
               Catch::Contains("garbage.stl"));
    // A PLY header that never ends made Assimp loop for ever (fuzz_mesh found it; the input
    // is in fuzz/regressions/mesh/); the header is checked first, naming the line (its first
    // fault is a property line of no known type).
    const std::string hang = test::read_file(test::source_path("fuzz/regressions/mesh/ply-header-without-end.ply"));
    InputError e = error_of("hang.ply", hang);
    CHECK(e.line == 7);
    CHECK_THAT(e.what_is_wrong, Catch::Contains("unknown PLY property 'property float nsolid tri'"));
    // A face naming a vertex past its element's count ended the process with a bus error in
    // Assimp's post-processing, which Lantern no longer asks for (fuzz_mesh found it). It
    // must load, or be an InputError.
    const std::string past = test::source_path("fuzz/regressions/mesh/ply-face-past-the-vertices.ply");
    try {
        load_scene_file(past);
    } catch (const InputError& err) {
        CHECK(err.file == past);
    }
    e = error_of("endless.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n");
    CHECK_THAT(e.what_is_wrong, Catch::Contains("the PLY header has no end_header line"));
    CHECK(e.line == 5);
}

TEST_CASE("mesh files: a PLY body is checked against its header (rows, lists, vertex names)") {
    using lantern::test::expect_input_error;
    const std::string dir = test::temp_dir("ply-body");
    auto error_of = [&](const std::string& name, const std::string& bytes) {
        test::write_file(dir + "/" + name, bytes);
        return expect_input_error([&] { load_scene_file(dir + "/" + name); });
    };
    const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                             "property float y\nproperty float z\nelement face 1\n"
                             "property list uchar int vertex_indices\nend_header\n";
    const std::string verts = "0 0 0\n1 0 0\n0 1 0\n";
    // A face naming a vertex past the three there are.
    InputError e = error_of("past.ply", head + verts + "3 0 1 3\n");
    CHECK(e.line == 13);
    CHECK_THAT(e.what_is_wrong, Catch::Contains("PLY face 0 names vertex 3, but there are 3 vertices"));
    e = error_of("negative.ply", head + verts + "3 0 -1 2\n");
    CHECK_THAT(e.what_is_wrong, Catch::Contains("names vertex -1"));
    // Rows one a line, with the values their properties need.
    e = error_of("short.ply", head + "0 0 0\n1 0\n0 1 0\n3 0 1 2\n");
    CHECK(e.line == 11);
    CHECK_THAT(e.what_is_wrong, Catch::Contains("fewer than its properties need"));
    e = error_of("long.ply", head + verts + "3 0 1 2 7\n");
    CHECK_THAT(e.what_is_wrong, Catch::Contains("5 values where its properties need 4"));
    e = error_of("missing.ply", head + verts);
    CHECK_THAT(e.what_is_wrong, Catch::Contains("the PLY body ends in face 0 of the 1"));
    // The regression fuzz_mesh found: more vertex rows than declared, read as faces.
    e = error_of("regression.ply", test::read_file(test::source_path(
                                       "fuzz/regressions/mesh/ply-face-past-the-vertices.ply")));
    CHECK_THAT(e.what_is_wrong, Catch::Contains("PLY face 0"));
    // Binary, both byte orders: a name past the vertices, and a body cut short.
    auto binary = [&](bool big, uint32_t name) {
        std::string b = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                        " 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                        "element face 1\nproperty list uchar uint vertex_indices\nend_header\n";
        auto put32 = [&](uint32_t v) {
            for (int k = 0; k < 4; ++k)
                b.push_back(char(big ? (v >> (24 - 8 * k)) & 0xff : (v >> (8 * k)) & 0xff));
        };
        const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
        for (float f : xyz) {
            uint32_t u;
            std::memcpy(&u, &f, 4);
            put32(u);
        }
        b.push_back(char(3));
        put32(0);
        put32(1);
        put32(name);
        return b;
    };
    for (bool big : {false, true}) {
        INFO((big ? "big" : "little") << " endian");
        CHECK(load_scene_file((test::write_file(dir + "/ok.ply", binary(big, 2)), dir + "/ok.ply"))
                  .triangle_count() == 1);
        e = error_of("bin-past.ply", binary(big, 7));
        CHECK_THAT(e.what_is_wrong, Catch::Contains("PLY face 0 names vertex 7"));
        std::string cut = binary(big, 2);
        cut.resize(cut.size() - 2);
        e = error_of("bin-cut.ply", cut);
        CHECK_THAT(e.what_is_wrong, Catch::Contains("the PLY body ends in face 0"));
    }
    // 10^9 vertices declared in a few bytes: refused at once.
    e = error_of("huge.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\n"
                             "property float x\nproperty float y\nproperty float z\nend_header\n"
                             "\x01\x02\x03\x04\x01\x02\x03\x04\x01\x02\x03\x04\x01\x02");
    CHECK_THAT(e.what_is_wrong, Catch::Contains("the PLY body ends in vertex 1 of the 1000000000"));
}

TEST_CASE("mesh files: PLY's other property names and types, elements read past, STL solids", "[mesh]") {
    // The fuzz seeds: vertex_index, texture_u/v, integer and double positions, colour
    // properties, a per-face uv list, edge and material elements; two ASCII STL solids.
    auto load = [](const char* name) {
        std::vector<std::string> warnings;
        GltfContent c = import_mesh_file(test::source_path(std::string("fuzz/corpus/mesh/") + name), &warnings);
        CHECK(warnings.empty());
        return c;
    };
    GltfContent extras = load("extras.ply");
    REQUIRE(extras.meshes.size() == 1);
    const TriangleMesh& e = extras.meshes[0];
    CHECK(e.indices == std::vector<uint32_t>{0, 1, 2});
    REQUIRE(e.positions.size() == 3);
    CHECK(e.positions[2] == glm::vec3(0.0f, 1.0f, 0.5f));
    REQUIRE(e.uvs.size() == 3);
    CHECK(e.uvs[1] == glm::vec2(1.0f, 1.0f)); // texture_u 1, texture_v 0, flipped
    CHECK(e.uvs[2] == glm::vec2(0.0f, 0.0f));
    GltfContent doubles = load("doubles-little.ply");
    REQUIRE(doubles.meshes.size() == 1);
    CHECK(doubles.meshes[0].positions[1] == glm::vec3(1.0f, 0.0f, 0.0f));
    CHECK(doubles.meshes[0].indices.size() == 3);
    GltfContent solids = load("two-solids.stl");
    CHECK(triangles_of(solids) == 2);
    CHECK(solids.meshes[0].positions[4] == glm::vec3(10.0f, 0.0f, 1.0f));
    CHECK(solids.meshes[0].normals.empty()); // facet normals are not kept
}

TEST_CASE("mesh files: OBJ and PLY without normals get the notes' angle-weighted vertex normals", "[mesh]") {
    // A unit cube of 8 shared corners, each face split by a diagonal. Weighted by angle,
    // every face adds π/2 at each of its corners whichever way its diagonal runs, so every
    // corner's normal points along the diagonal of the cube; weighted by area it depends on
    // the diagonals.
    std::vector<glm::vec3> p;
    for (int i = 0; i < 8; ++i) p.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
    const std::vector<uint32_t> tris = {0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4,
                                        2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5};
    const std::vector<glm::vec3> angle = vertex_normals(p, tris, MeshNormals::angle);
    const std::vector<glm::vec3> area = vertex_normals(p, tris, MeshNormals::area);
    double worst_area = 0.0;
    for (size_t v = 0; v < 8; ++v) {
        const glm::vec3 diagonal = glm::normalize(p[v] - glm::vec3(0.5f));
        CHECK(glm::dot(angle[v], diagonal) == Approx(1.0).epsilon(1e-6));
        worst_area = std::max(worst_area, 1.0 - double(glm::dot(area[v], diagonal)));
    }
    CHECK(worst_area > 1e-3);
    // In a file: a PLY square gets +z normals; "faces" leaves them out; corners split by a
    // uv seam in an OBJ share theirs.
    const std::string dir = temp_dir("mesh-normals");
    write_file(dir + "/square.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                                    "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                    "end_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
    GltfContent c = import_mesh_file(dir + "/square.ply");
    REQUIRE(c.meshes[0].normals.size() == 4);
    CHECK(c.meshes[0].normals[2] == glm::vec3(0.0f, 0.0f, 1.0f));
    CHECK(import_mesh_file(dir + "/square.ply", nullptr, MeshNormals::faces).meshes[0].normals.empty());
    write_file(dir + "/seam.obj", "v 0 0 0\nv 1 0 0\nv 1 1 1\nv 0 1 1\nv 2 0 1\nvt 0 0\nvt 1 0\nvt 0 1\n"
                                  "f 1/1 2/2 3/3 4/1\nf 2/3 5/2 3/1\n");
    c = import_mesh_file(dir + "/seam.obj");
    const TriangleMesh& m = c.meshes[0];
    REQUIRE(m.normals.size() == m.positions.size());
    for (size_t a = 0; a < m.positions.size(); ++a)
        for (size_t b = 0; b < m.positions.size(); ++b)
            if (m.positions[a] == m.positions[b]) CHECK(m.normals[a] == m.normals[b]);
    CHECK(m.positions.size() > 5); // the seam split some corners
    // A JSON mesh shape picks the weighting; a wrong name is refused at its key.
    write_file(dir + "/bad.json", R"({"materials": {"m": {"type": "diffuse", "albedo": [1, 1, 1]}},
  "shapes": [{"type": "mesh", "file": "square.ply", "material": "m", "normals": "smooth"}]})");
    InputError e = expect_input_error([&] { load_scene_file(dir + "/bad.json"); });
    CHECK(e.json_path == "shapes[0].normals");
    CHECK_THAT(e.what_is_wrong, Catch::Contains("\"angle\", \"area\" or \"faces\""));
    write_file(dir + "/flat.json", R"({"materials": {"m": {"type": "diffuse", "albedo": [1, 1, 1]}},
  "shapes": [{"type": "mesh", "file": "square.ply", "material": "m", "normals": "faces"},
             {"type": "mesh", "file": "square.ply", "material": "m"}]})");
    const Scene s = load_scene_file(dir + "/flat.json");
    REQUIRE(s.meshes.size() == 2);
    CHECK(s.meshes[0].normals.empty());
    CHECK(s.meshes[1].normals.size() == 4);
}
