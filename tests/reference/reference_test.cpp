// Lantern against a renderer it shares no code with: every scene of tests/reference/scenes/,
// rendered on both backends, is compared with its Mitsuba 3 reference
// (tests/reference/mitsuba/<scene>.exr, made by tools/reference/mitsuba_reference.py: the
// mean of many independent passes, and the variance of that mean).
//
// The comparison is a statistical test in the spirit of Mitsuba's own render tests: Lantern
// renders the scene in kBatches batches of kBatchSpp samples (sample offsets 0, kBatchSpp,
// ...), whose spread gives the variance of its mean. Each pixel and channel then gets
// Welch's t statistic
//     t = (mean_lantern - mean_reference) / sqrt(var_lantern + var_reference)
// with Welch-Satterthwaite degrees of freedom, and its two-sided p-value (GSL's Student t
// distribution, libgsl-dev). The same is done for 8 x 8 blocks of pixels (their average per
// batch, so that correlated pixels are accounted for) and for the whole image, which catch a
// small bias spread over many pixels that no single pixel shows. At each of the three levels
// the scene fails when the smallest p-value is below the Sidak-corrected threshold
// 1 - (1 - alpha)^(1/N) for N tests at that level: with alpha = 0.01 / 3, a correct renderer
// fails a scene with probability at most 1 %.
//
// Lantern's variance is the larger of its batches' estimate and the reference's variance per
// sample scaled to Lantern's samples (see Level::add).
//
// A relative 1e-5 of each value is added to the variance as 32-bit rounding (see Level::add),
// so that noise-free pixels (a lamp, a smooth sky) are held to float precision, not beyond.
#include <catch2/catch.hpp>

#include "io/exr.h"
#include "render_support.h"
#include "scene/loader.h"
#include "support.h"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

using namespace lantern;

namespace {

constexpr uint32_t kBatches = 32;
constexpr uint32_t kBatchSpp = 16;
constexpr uint32_t kBlock = 8;
constexpr double kAlpha = 0.01;

struct Estimate {
    uint32_t width = 0, height = 0;
    std::vector<double> mean;     // 3 per pixel
    std::vector<double> variance; // of the mean, 3 per pixel
    double dof = 0;               // of the variance estimate (passes - 1)
    double samples = 0;           // per pixel, over all passes
};

// One level of the test: the smallest p-value among its statistics, where it is.
struct Level {
    Level(const char* level_name, double relative_allowance)
        : name(level_name), allowance(relative_allowance) {}
    const char* name;
    double allowance; // relative difference treated as noise (float rounding, see add)
    size_t tests = 0;
    double min_p = 1.0;
    double worst_t = 0.0;
    std::string where;
    size_t below = 0; // statistics under the threshold

    double threshold() const {
        return tests ? 1.0 - std::pow(1.0 - kAlpha / 3.0, 1.0 / double(tests)) : 0.0;
    }
    // Lantern's mean ml with the variance vl estimated from batches (dl degrees of freedom),
    // the reference's mr, vr (dr); per_sample_ratio = reference samples / Lantern samples.
    void add(double ml, double vl, double dl, double mr, double vr, double dr,
             double per_sample_ratio, const std::string& at) {
        ++tests;
        // 32 batches of 16 samples underestimate the variance where rare paths carry much
        // of a pixel's light (they fail to show up, and then the mean is low too): the
        // reference's variance per sample, from 2048 times as many samples, scaled to
        // Lantern's sample count, is the estimate used where it is larger.
        const double vl_from_ref = vr * per_sample_ratio;
        if (vl_from_ref > vl) {
            vl = vl_from_ref;
            dl = dr;
        }
        // Both renderers compute in 32-bit floats: `allowance` (a relative 1e-5 for Mitsuba)
        // of the value is added as rounding noise, or pixels that show a smooth sky or a
        // lamp (almost no variance) would fail on the last bits of a float.
        const double rounding = allowance * std::max(std::abs(ml), std::abs(mr));
        const double v = vl + vr + rounding * rounding;
        double p;
        double t;
        if (!std::isfinite(ml) || !std::isfinite(mr)) {
            p = 0.0;
            t = INFINITY;
        } else if (v <= 0.0) { // both exactly 0
            p = 1.0;
            t = 0.0;
        } else {
            t = (ml - mr) / std::sqrt(v);
            const double denom = vl * vl / dl + vr * vr / dr;
            const double nu = denom > 0.0 ? v * v / denom : 1e9;
            p = 2.0 * gsl_cdf_tdist_Q(std::abs(t), nu);
        }
        pending_.push_back(p);
        if (p < min_p) {
            min_p = p;
            worst_t = t;
            where = at;
        }
    }
    void finish() {
        const double th = threshold();
        below = size_t(std::count_if(pending_.begin(), pending_.end(),
                                     [&](double p) { return p < th; }));
        pending_.clear();
    }
    bool ok() const { return below == 0; }
    std::string describe() const {
        std::ostringstream s;
        s << name << ": " << tests << " tests, min p " << min_p << " (threshold " << threshold()
          << "), t " << worst_t << " at " << where << ", " << below << " below";
        return s.str();
    }

private:
    std::vector<double> pending_;
};

const char* kChannel[3] = {"R", "G", "B"};

Estimate read_reference(const std::string& path) {
    const ExrFile f = read_exr(path);
    Estimate e;
    e.width = f.rgb.width;
    e.height = f.rgb.height;
    e.mean.assign(f.rgb.rgb.begin(), f.rgb.rgb.end());
    const ImageLayer* var = nullptr;
    for (const ImageLayer& l : f.layers)
        if (l.name == "variance") var = &l;
    if (!var || var->channels != std::vector<std::string>{"R", "G", "B"})
        FAIL(path << " has no variance.R, variance.G, variance.B channels");
    e.variance.assign(var->data.begin(), var->data.end());
    const std::optional<int64_t> passes = find_int(f.meta, "lantern:passes");
    if (!passes || *passes < 2) FAIL(path << " does not say how many passes it averages");
    e.dof = double(*passes) - 1.0;
    const std::optional<int64_t> pass_spp = find_int(f.meta, "lantern:pass_spp");
    if (!pass_spp || *pass_spp < 1) FAIL(path << " does not say how many samples a pass has");
    e.samples = double(*passes) * double(*pass_spp);
    return e;
}

// Per pixel and per block, sums over batches of the value and its square.
struct Batches {
    uint32_t width, height, blocks_x, blocks_y;
    std::vector<double> sum, sum2, block_sum, block_sum2;
    double image_sum[3] = {}, image_sum2[3] = {};

    Batches(uint32_t w, uint32_t h)
        : width(w), height(h), blocks_x((w + kBlock - 1) / kBlock), blocks_y((h + kBlock - 1) / kBlock),
          sum(size_t(w) * h * 3), sum2(size_t(w) * h * 3),
          block_sum(size_t(blocks_x) * blocks_y * 3), block_sum2(size_t(blocks_x) * blocks_y * 3) {}

    void add(const Image& img) {
        std::vector<double> block(block_sum.size(), 0.0);
        double image[3] = {};
        for (uint32_t y = 0; y < height; ++y)
            for (uint32_t x = 0; x < width; ++x)
                for (int c = 0; c < 3; ++c) {
                    const double v = img.rgb[(size_t(y) * width + x) * 3 + c];
                    sum[(size_t(y) * width + x) * 3 + c] += v;
                    sum2[(size_t(y) * width + x) * 3 + c] += v * v;
                    block[(size_t(y / kBlock) * blocks_x + x / kBlock) * 3 + c] += v;
                    image[c] += v;
                }
        for (size_t i = 0; i < block.size(); ++i) {
            block_sum[i] += block[i];
            block_sum2[i] += block[i] * block[i];
        }
        for (int c = 0; c < 3; ++c) {
            image_sum[c] += image[c];
            image_sum2[c] += image[c] * image[c];
        }
    }
};

// Mean and variance of the mean from sums over n batches.
void moments(double s, double s2, double n, double& mean, double& var) {
    mean = s / n;
    var = std::max(s2 / n - mean * mean, 0.0) * n / (n - 1.0) / n;
}

// Which image of a render is compared: the beauty (R, G, B) or an AOV layer.
Image image_of(const RenderOutput& out, const std::string& layer) {
    if (layer.empty()) return out.beauty;
    for (const ImageLayer& l : out.layers)
        if (l.name == layer && l.channels.size() == 3) {
            Image img = make_image(out.beauty.width, out.beauty.height);
            img.rgb.assign(l.data.begin(), l.data.end());
            return img;
        }
    FAIL("the render has no layer '" << layer << "'");
    return {};
}

// `scene` on this test's backend against the reference at ref_path: its beauty, or its
// `layer` (the albedo AOV against Blender's base colour).
void check_against(const std::string& name, const Scene& scene, const std::string& ref_path,
                   const char* renderer, const std::string& layer, double allowance) {
    const Backend backend = test::each_backend();
    if (!std::filesystem::exists(ref_path))
        FAIL(ref_path << " is missing: tools/reference/ has the script that makes it");
    const Estimate ref = read_reference(ref_path);
    REQUIRE(scene.film.width == ref.width);
    REQUIRE(scene.film.height == ref.height);
    const uint32_t w = ref.width, h = ref.height;

    // Prepared once (BVH, kernel), rendered batch by batch.
    const PreparedScene prepared(scene, backend, test::context_for(backend));
    const std::unique_ptr<Integrator> integrator = make_integrator(scene.integrator, prepared);
    Batches b(w, h);
    for (uint32_t i = 0; i < kBatches; ++i) {
        RenderOptions o;
        o.spp = kBatchSpp;
        o.sample_offset = i * kBatchSpp;
        b.add(image_of(integrator->render(o), layer));
    }

    const double n = kBatches, dl = kBatches - 1.0;
    const double ratio_spp = ref.samples / (double(kBatches) * kBatchSpp);
    Level pixels("pixels", allowance), blocks("8x8 blocks", allowance), image("image", allowance);
    double ref_image[3] = {}, ref_image_var[3] = {};
    std::vector<double> ref_block(b.block_sum.size(), 0.0), ref_block_var(b.block_sum.size(), 0.0);
    std::vector<double> block_pixels(b.block_sum.size(), 0.0);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) {
                const size_t i = (size_t(y) * w + x) * 3 + c;
                double ml, vl;
                moments(b.sum[i], b.sum2[i], n, ml, vl);
                pixels.add(ml, vl, dl, ref.mean[i], ref.variance[i], ref.dof, ratio_spp,
                           "(" + std::to_string(x) + ", " + std::to_string(y) + ") " + kChannel[c]);
                const size_t bi = (size_t(y / kBlock) * b.blocks_x + x / kBlock) * 3 + c;
                ref_block[bi] += ref.mean[i];
                ref_block_var[bi] += ref.variance[i]; // Mitsuba's passes are independent per pixel
                block_pixels[bi] += 1.0;
                ref_image[c] += ref.mean[i];
                ref_image_var[c] += ref.variance[i];
            }
    for (size_t bi = 0; bi < ref_block.size(); ++bi) {
        double ml, vl;
        moments(b.block_sum[bi], b.block_sum2[bi], n, ml, vl);
        const double k = block_pixels[bi];
        const size_t blk = bi / 3;
        blocks.add(ml / k, vl / (k * k), dl, ref_block[bi] / k, ref_block_var[bi] / (k * k), ref.dof,
                   ratio_spp, "block (" + std::to_string(blk % b.blocks_x * kBlock) + ", " +
                       std::to_string(blk / b.blocks_x * kBlock) + ") " + kChannel[bi % 3]);
    }
    const double px = double(w) * h;
    double ratio[3];
    for (int c = 0; c < 3; ++c) {
        double ml, vl;
        moments(b.image_sum[c], b.image_sum2[c], n, ml, vl);
        ratio[c] = ref_image[c] > 0 ? ml / ref_image[c] : 1.0;
        image.add(ml / px, vl / (px * px), dl, ref_image[c] / px, ref_image_var[c] / (px * px),
                  ref.dof, ratio_spp, std::string("channel ") + kChannel[c]);
    }
    pixels.finish();
    blocks.finish();
    image.finish();
    std::ostringstream summary;
    summary << "reference " << name << " (" << backend_name(backend) << ", " << kBatches << " x "
            << kBatchSpp << " spp against " << ref.dof + 1 << " " << renderer
            << " passes): mean ratio "
            << ratio[0] << " " << ratio[1] << " " << ratio[2] << "; " << pixels.describe() << "; "
            << blocks.describe() << "; " << image.describe();
    std::printf("%s\n", summary.str().c_str());
    INFO(summary.str());
    CHECK(pixels.ok());
    CHECK(blocks.ok());
    CHECK(image.ok());
}

void check_scene(const std::string& name) {
    const Scene scene =
        load_scene_file(test::source_path("tests/reference/scenes/" + name + ".json"));
    check_against(name, scene, test::source_path("tests/reference/mitsuba/" + name + ".exr"),
                  "Mitsuba", "", 1e-5);
}

// A glTF model of tests/reference/gltf/ rendered whole (its own camera), at the
// reference's 48 x 48: its albedo AOV against the base colour Blender's importer gives it.
// The base colour has almost no variance, and Blender's silhouettes sit about 0.004 pixel
// from Lantern's (edge pixels differ by up to 0.4 % of their value; not traced further), so
// a relative 1e-3 is allowed: a 1 % factor or a dropped texture still fails by far.
void check_gltf_albedo(const std::string& name) {
    Scene scene = load_model_scene(test::source_path("tests/reference/gltf/" + name + ".gltf"));
    scene.film.width = scene.film.height = 48;
    check_against("gltf/" + name, scene,
                  test::source_path("tests/reference/blender/" + name + ".exr"), "Blender",
                  "albedo", 1e-3);
}

} // namespace

TEST_CASE("reference: Cornell box (diffuse, area light, 8 bounces) agrees with Mitsuba 3") {
    check_scene("cornell");
}
TEST_CASE("reference: point and spot lights agree with Mitsuba 3") { check_scene("point-spot"); }
TEST_CASE("reference: directional light and uniform sky agree with Mitsuba 3") {
    check_scene("directional");
}
TEST_CASE("reference: smooth conductor (mirror) agrees with Mitsuba 3") { check_scene("mirror"); }
TEST_CASE("reference: rough conductors, direct light only, agree with Mitsuba 3") {
    check_scene("rough-metal");
}
TEST_CASE("reference: smooth dielectric sphere on a textured floor agrees with Mitsuba 3") {
    check_scene("glass");
}
TEST_CASE("reference: rough dielectrics agree with Mitsuba 3") { check_scene("rough-glass"); }
TEST_CASE("reference: Fresnel reflectance of a glass slab at grazing angles agrees with Mitsuba 3") {
    check_scene("glass-fresnel");
}
TEST_CASE("reference: glass block with total internal reflection under an HDR sky agrees with Mitsuba 3") {
    check_scene("glass-block");
}
TEST_CASE("reference: image textures agree with Mitsuba 3") { check_scene("textured"); }
TEST_CASE("reference: texture wrap modes, nearest filter and uv transforms agree with Mitsuba 3") {
    check_scene("texture-sampling");
}
TEST_CASE("reference: HDR environment light agrees with Mitsuba 3") { check_scene("environment"); }
TEST_CASE("reference: thin-lens depth of field agrees with Mitsuba 3") {
    check_scene("depth-of-field");
}
TEST_CASE("reference: spherical area light agrees with Mitsuba 3") { check_scene("sphere-light"); }

TEST_CASE("reference: a glTF model's base colour texture, as Blender's glTF importer shows it") {
    check_gltf_albedo("textured");
}
TEST_CASE("reference: a glTF model's base colour factor times texture, as Blender shows it") {
    check_gltf_albedo("factor-texture");
}
TEST_CASE("reference: a glTF model's KHR_texture_transform, as Blender shows it") {
    check_gltf_albedo("transformed");
}
TEST_CASE("reference: a glTF model's clamp, mirrored-repeat and nearest samplers, as Blender shows them") {
    check_gltf_albedo("samplers");
}
TEST_CASE("reference: a glTF model's vertex colours times factor times texture, as Blender shows them") {
    check_gltf_albedo("vertex-colors");
}
TEST_CASE("reference: a glTF texture read through TEXCOORD_1, as Blender shows it") {
    check_gltf_albedo("texcoord1");
}
TEST_CASE("reference: a glTF alphaMode MASK cut-out in front of another quad, as Blender shows it") {
    check_gltf_albedo("alpha-mask");
}
TEST_CASE("reference: a glTF alphaMode BLEND quad (texture, factor and vertex alpha), as Blender shows it") {
    check_gltf_albedo("alpha-blend");
}
TEST_CASE("reference: a glTF mesh drawn by three nodes and one by EXT_mesh_gpu_instancing, as Blender shows them") {
    check_gltf_albedo("instanced");
}
