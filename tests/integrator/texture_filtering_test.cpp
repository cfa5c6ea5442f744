// Texture filtering (the notes' "preventing aliasing in texture reads"): a checkerboard
// image on a plane receding to the horizon, whose checks near the horizon are far smaller
// than a pixel. Point-sampled, one sample per pixel picks black or white at random there
// (moiré and noise); read through mip-maps with the camera ray's cone as the footprint, it
// shows their mean. The board emits its texture (and reflects nothing), so that the image
// is the texture's lookups alone, without lighting noise. The test measures the image's
// energy against a 1024-spp render in the band near the horizon, on both backends, seen
// directly and in a mirror (through a specular bounce, which keeps the cone); turning the
// mip-maps off must fail it. And the filtering must keep the image's mean.
#include "image_fixtures.h"
#include "render_support.h"
#include "support.h"

#include "scene/loader.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace lantern;

namespace {

const uint32_t kSize = 32;

// An 8 x 8 black and white checkerboard (4 x 4 checks), repeated 200 times across a plane
// 400 units wide from 400 units behind the camera to 400 in front. With `mirror`, a mirror
// 2 units in front of the camera fills the view and shows the plane behind it.
Scene checker_plane(bool mipmaps, bool mirror) {
    const std::string dir = test::temp_dir("texture-filtering");
    std::vector<uint8_t> pixels;
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            pixels.push_back(((x / 4) + (y / 4)) % 2 ? 255 : 0);
    test::write_file(dir + "/checker.png", test::png_bytes(8, 8, 1, pixels));
    std::string scene = R"({
      "camera": {"position": [0, 1, 0], "look_at": [0, 0.8, 20], "fov": 40},
      "film": {"width": 32, "height": 32, "spp": 1},
      "integrator": {"type": "path", "max_depth": 2},
      "textures": {"checker": {"type": "image", "file": "checker.png", "srgb": false,
                               "mipmaps": )" + std::string(mipmaps ? "true" : "false") + R"(,
                               "uv_transform": {"scale": 200}}},
      "materials": {"board": {"type": "diffuse", "albedo": [0, 0, 0], "emission": [1, 1, 1],
                              "emission_texture": "checker"},
                    "mirror": {"type": "mirror"}},
      "shapes": [
        {"type": "quad", "material": "board",
         "corners": [[-200, 0, -400], [-200, 0, 400], [200, 0, 400], [200, 0, -400]]})" +
                        std::string(mirror ? R"(,
        {"type": "quad", "material": "mirror",
         "corners": [[-50, -50, 2], [-50, 50, 2], [50, 50, 2], [50, -50, 2]]})"
                                           : "") +
                        "]}";
    return load_scene_json(scene, dir + "/scene.json", dir);
}

std::vector<float> render(Backend backend, bool mipmaps, bool mirror, uint32_t spp) {
    return test::render_image(backend, checker_plane(mipmaps, mirror), spp).rgb;
}

// High-frequency energy of the first channel over rows [y0, y1): the mean squared
// difference of horizontal neighbours (the moiré of a receding checkerboard runs along the
// rows).
double hf_energy(const std::vector<float>& a, uint32_t y0, uint32_t y1) {
    double sum = 0.0;
    for (uint32_t y = y0; y < y1; ++y)
        for (uint32_t x = 0; x + 1 < kSize; ++x) {
            const size_t i = (size_t(y) * kSize + x) * 3;
            sum += (double(a[i + 3]) - a[i]) * (double(a[i + 3]) - a[i]);
        }
    return sum / double((y1 - y0) * (kSize - 1));
}

double mean(const std::vector<float>& a, uint32_t y0, uint32_t y1) {
    double sum = 0.0;
    for (uint32_t y = y0; y < y1; ++y)
        for (uint32_t x = 0; x < kSize; ++x)
            sum += a[(size_t(y) * kSize + x) * 3];
    return sum / double((y1 - y0) * kSize);
}

// The point-sampled 1024-spp render, made once (Embree) for both backends' runs.
const std::vector<float>& reference(bool mirror) {
    static std::vector<float> cache[2];
    if (cache[mirror].empty()) cache[mirror] = render(Backend::embree, false, mirror, 1024);
    return cache[mirror];
}

} // namespace

TEST_CASE("texture filtering: a checkerboard receding to the horizon shows no moire at 1 spp, "
          "directly and in a mirror") {
    const Backend backend = test::each_backend();
    // A row is 1.25 degrees; the horizon crosses row 15 (the camera looks 0.57 degrees
    // down). Rows 16..18 see the plane from about 48 to 19 units away, where a pixel's
    // footprint along the ground is 50 to 8 checks long: the converged image is grey there
    // (within 0.1), point sampling at 1 spp is a coin toss per pixel, and the filtered
    // image should be as smooth as the converged one. The mirror shows the same rows.
    const uint32_t y0 = 16, y1 = 19;
    for (bool mirror : {false, true}) {
        INFO((mirror ? "in the mirror" : "directly"));
        const double e_reference = hf_energy(reference(mirror), y0, y1);
        const double e_filtered = hf_energy(render(backend, true, mirror, 1), y0, y1);
        const double e_point = hf_energy(render(backend, false, mirror, 1), y0, y1);
        INFO("high-frequency energy near the horizon: 1024 spp " << e_reference << ", 1 spp filtered "
             << e_filtered << ", 1 spp point-sampled " << e_point);
        CHECK(e_point > 10.0 * e_reference); // what the test must catch (0.39 against 0.0075)
        CHECK(e_filtered <= e_reference);
        // The filtering keeps the mean: the band's and the whole image's (0.25515 against
        // 0.25509 measured).
        const std::vector<float> filtered = render(backend, true, mirror, 64);
        CHECK(std::abs(mean(filtered, y0, y1) - mean(reference(mirror), y0, y1)) < 0.01);
        CHECK(std::abs(mean(filtered, 0, kSize) - mean(reference(mirror), 0, kSize)) < 0.002);
    }
}
