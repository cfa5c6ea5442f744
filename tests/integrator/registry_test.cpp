// The integrator registry and the prepared scene (engine/integrator/integrator.h): every
// registered integrator renders on both backends through make_integrator, honours a crop,
// agrees with the other backend, and one prepared scene serves several integrators; unknown
// names are errors that list the known ones and name the scene file's place.
#include "gpu_support.h"
#include "render_support.h"
#include "support.h"

#include "core/error.h"
#include "io/compare.h"
#include "scene/loader.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <set>
#include <stdexcept>

using namespace lantern;

namespace {

// A small Cornell box for `integrator` (an SDF scene for the step view, which needs one).
Scene scene_for(const std::string& integrator, uint32_t size) {
    Scene s = integrator == "sdf-steps"
                  ? load_scene_file(test::source_path("scenes/sdf/csg.json"))
                  : builtin_cornell_box();
    s.film.width = s.film.height = size;
    s.integrator = integrator;
    s.integrator_place = SourcePlace{};
    if (integrator == "photon") s.photon.photons = 5000;
    if (integrator == "radiosity") s.radiosity.patch_size = 240.0f;
    adapt_scene_to_integrator(s); // (the curvature view recolours the scene)
    return s;
}

} // namespace

TEST_CASE("registry: the integrators --help lists, each named once") {
    std::set<std::string> names;
    for (const IntegratorInfo& i : integrators()) {
        CHECK(names.insert(i.name).second);
        CHECK(std::string(i.description).size() > 20);
    }
    CHECK(names == std::set<std::string>{"path", "whitted", "radiosity", "ao", "ssao", "photon",
                                         "sdf-steps", "curvature"});
}

TEST_CASE("registry: every integrator renders a crop on both backends, and they agree") {
    for (const IntegratorInfo& info : integrators()) {
        INFO("integrator " << info.name);
        const Scene scene = scene_for(info.name, 24);
        RenderOptions o;
        o.spp = 2;
        o.crop = PixelRect{5, 3, 11, 7};
        Image images[2];
        for (Backend backend : all_backends()) {
            INFO("backend " << backend_name(backend));
            PreparedScene prepared(scene, backend, test::context_for(backend));
            const RenderOutput out = make_integrator(info.name, prepared)->render(o);
            CHECK(out.beauty.width == 11);
            CHECK(out.beauty.height == 7);
            CHECK(out.stats.window == o.crop);
            CHECK(out.stats.samples_per_pixel >= 1);
            for (const ImageLayer& layer : out.layers)
                CHECK(layer.data.size() == layer.channels.size() * 11 * 7);
            images[backend == Backend::gpu ? 0 : 1] = out.beauty;
        }
        // Cornell box (and csg for the step view): measured from 0 (ao, steps) to 3.7e-10
        // (radiosity), 1e-11 (photon), 2.8e-11 (path).
        CHECK_BACKENDS_AGREE(images[0], images[1]);
    }
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("registry: a window the GPU renders in bands equals one it keeps whole, bit for bit") {
    // Bands are what lets any resolution render on any device (gpu/accumulation_image.h):
    // the device holds one band's sums per pass and the host adds them up.
    for (const IntegratorInfo& info : integrators()) {
        INFO("integrator " << info.name);
        const Scene scene = scene_for(info.name, 24);
        PreparedScene prepared(scene, Backend::gpu, test::context_for(Backend::gpu));
        RenderOptions whole;
        whole.spp = 3;
        whole.samples_per_pass = 1; // three passes: the host adds up each band three times
        whole.crop = PixelRect{5, 3, 11, 7};
        RenderOptions banded = whole;
        banded.band_pixels = 2 * 11; // bands of two rows, the last of one
        const RenderOutput a = make_integrator(info.name, prepared)->render(whole);
        const RenderOutput b = make_integrator(info.name, prepared)->render(banded);
        CHECK(a.beauty.rgb == b.beauty.rgb);
        REQUIRE(a.layers.size() == b.layers.size());
        for (size_t i = 0; i < a.layers.size(); ++i) CHECK(a.layers[i].data == b.layers[i].data);
    }
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("registry: runs of sample ranges add up to one run's film and images, bit for bit") {
    // The exact sums (shared/math/exact_sum.h) make a pixel's sum independent of how its
    // samples were split: here 5 samples as one pass, as passes of 2, and as runs of 1 and 4
    // (sample offsets 0 and 1) whose films are added, as `lantern merge` adds them.
    const Backend backend = test::each_backend();
    for (const IntegratorInfo& info : integrators()) {
        INFO("integrator " << info.name);
        const Scene scene = scene_for(info.name, 16);
        PreparedScene prepared(scene, backend, test::context_for(backend));
        RenderOptions one;
        one.spp = 5;
        one.samples_per_pass = 5;
        const std::unique_ptr<Integrator> integrator = make_integrator(info.name, prepared);
        const RenderOutput whole = integrator->render(one);
        REQUIRE(whole.film.has_value() == info.exact_sums);
        CHECK(integrator_keeps_sums(info.name) == info.exact_sums);
        if (!info.exact_sums) continue;
        RenderOptions passes = one;
        passes.samples_per_pass = 2;
        const RenderOutput split = integrator->render(passes);
        CHECK(split.film->sums == whole.film->sums);
        RenderOptions first = one, rest = one;
        first.spp = 1;
        rest.spp = 4;
        rest.sample_offset = 1;
        ExactFilm sum = *integrator->render(first).film;
        add_films(sum, *integrator->render(rest).film);
        CHECK(sum.sums == whole.film->sums);
        const DevelopedFilm developed = develop(sum);
        CHECK(developed.beauty.rgb == whole.beauty.rgb);
        REQUIRE(developed.layers.size() == whole.layers.size());
        for (size_t i = 0; i < whole.layers.size(); ++i)
            CHECK(developed.layers[i].data == whole.layers[i].data);
    }
    if (backend == Backend::gpu) CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("registry: one prepared scene serves several integrators as separate ones would") {
    const Backend backend = test::each_backend();
    Scene scene = scene_for("path", 16);
    PreparedScene shared(scene, backend, test::context_for(backend));
    RenderOptions o;
    o.spp = 2;
    for (const char* name : {"path", "whitted", "ao", "path"}) {
        INFO(name);
        const Image from_shared = make_integrator(name, shared)->render(o).beauty;
        PreparedScene own(scene, backend, test::context_for(backend));
        CHECK(from_shared.rgb == make_integrator(name, own)->render(o).beauty.rgb);
    }
    // The kernel's mode belongs to the integrator: Whitted and path differ over one scene.
    CHECK(make_integrator("whitted", shared)->render(o).beauty.rgb !=
          make_integrator("path", shared)->render(o).beauty.rgb);
    if (backend == Backend::gpu) CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("registry: an unknown integrator is an InputError listing the known ones") {
    Scene scene = builtin_cornell_box();
    PreparedScene prepared(scene, Backend::embree);
    try {
        make_integrator("pathh", prepared);
        FAIL("no error");
    } catch (const InputError& e) {
        CHECK(std::string(e.what()).find("unknown integrator 'pathh'") != std::string::npos);
        CHECK(std::string(e.what()).find("path, whitted, radiosity, ao, ssao, photon, sdf-steps") !=
              std::string::npos);
    }
    CHECK_THROWS_AS(prepared.gpu(), std::logic_error);
    CHECK_THROWS_AS(check_integrator_name("ssa0"), InputError);
    CHECK_NOTHROW(check_integrator_name("ssao"));
}

TEST_CASE("registry: a scene file's unknown integrator.type names the file, path and line:column") {
    const std::string dir = test::temp_dir("registry");
    const std::string file = dir + "/typo.json";
    std::ofstream(file) << "{\n  \"integrator\": {\n    \"type\": \"wittted\"\n  }\n}\n";
    Scene scene = load_scene_file(file); // the reader only knows it is a name
    try {
        check_scene_integrator(scene);
        FAIL("no error");
    } catch (const InputError& e) {
        CHECK(e.file == file);
        CHECK(e.json_path == "integrator.type");
        CHECK(e.line == 3);
        CHECK(e.column == 13);
        CHECK(e.what_is_wrong.find("(available: path, whitted") != std::string::npos);
    }
    // make_integrator says the same for that name
    PreparedScene prepared(scene, Backend::embree);
    try {
        make_integrator(scene.integrator, prepared);
        FAIL("no error");
    } catch (const InputError& e) {
        CHECK(e.line == 3);
    }
}

TEST_CASE("registry: integrators refuse scenes they cannot render, naming the reason") {
    const Scene plain = builtin_cornell_box();
    PreparedScene prepared(plain, Backend::embree);
    CHECK_THROWS_WITH(make_integrator("sdf-steps", prepared),
                      Catch::Contains("needs SDF objects"));
    const Scene sdf = load_scene_file(test::source_path("scenes/sdf/csg.json"));
    PreparedScene sdf_prepared(sdf, Backend::embree);
    CHECK_THROWS_WITH(make_integrator("radiosity", sdf_prepared),
                      Catch::Contains("does not render SDF objects"));
    const Scene csg = load_scene_file(test::source_path("scenes/geometry/csg-part.json"));
    PreparedScene csg_prepared(csg, Backend::embree);
    CHECK_THROWS_WITH(make_integrator("radiosity", csg_prepared),
                      Catch::Contains("does not render CSG shapes"));
}
