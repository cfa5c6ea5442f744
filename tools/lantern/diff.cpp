// `lantern diff`: how far one render is from another, in numbers and as a heat map.
#include "commands.h"
#include "image_inputs.h"

#include "core/error.h"
#include "io/compare.h"
#include "io/flip.h"
#include "io/png.h"
#include "io/sanitize.h"

#include <cmath>
#include <cstdio>

namespace lantern::cli {

void add_diff_command(CLI::App& app, DiffArgs& a) {
    CLI::App* d = app.add_subcommand(
        "diff", "Compare an EXR with a reference: RMSE, relative MSE, maximum absolute error and "
                "a perceptual FLIP-like error (0 = indistinguishable, 1 = opposite); exit code 3 "
                "when a --max-* threshold is exceeded");
    d->add_option("test", a.test, "The EXR to judge")->required();
    d->add_option("reference", a.reference, "The reference EXR")->required();
    d->add_option("--heatmap", a.heatmap, "Write the per-pixel FLIP error as a PNG heat map");
    d->add_option(
        "--exposure", a.exposure,
        "Exposure in stops applied to both before the perceptual comparison [default: 0]");
    d->add_option("--tonemap", a.tonemap,
                  "Tone map before the perceptual comparison: clamp or filmic")
        ->check(CLI::IsMember({"clamp", "filmic"}));
    d->add_option("--ppd", a.pixels_per_degree,
                  "Pixels per degree of visual angle for FLIP [default: 67, a 4K monitor at 0.7 m]")
        ->check(CLI::Range(1.0, 1000.0));
    d->add_option("--max-flip", a.max_flip, "Fail (exit 3) when the mean FLIP error exceeds this")
        ->check(CLI::NonNegativeNumber);
    d->add_option("--max-rel-mse", a.max_rel_mse,
                  "Fail (exit 3) when the relative MSE exceeds this")
        ->check(CLI::NonNegativeNumber);
}

int run_diff(const DiffArgs& a) {
    if (!std::isfinite(a.exposure)) throw InputError("--exposure must be a finite number");
    if (!a.heatmap.empty()) {
        // Checked first so that a typo does not cost the comparison.
        std::string ext = a.heatmap.size() >= 4 ? a.heatmap.substr(a.heatmap.size() - 4) : "";
        for (char& c : ext)
            c = char(std::tolower(static_cast<unsigned char>(c)));
        if (ext != ".png") throw InputError("--heatmap '" + a.heatmap + "': must end in .png");
    }
    ExrFile test = read_exr(a.test);
    ExrFile ref = read_exr(a.reference);
    if (test.rgb.width != ref.rgb.width || test.rgb.height != ref.rgb.height)
        throw InputError(a.test, "", 0, 0,
                         "is " + std::to_string(test.rgb.width) + "x" +
                             std::to_string(test.rgb.height) + " but the reference " + a.reference +
                             " is " + std::to_string(ref.rgb.width) + "x" +
                             std::to_string(ref.rgb.height));
    const size_t bad_test = count_nonfinite(test.rgb.rgb), bad_ref = count_nonfinite(ref.rgb.rgb);
    ImageDiff d = compare_images(test.rgb, ref.rgb);
    FlipOptions fo;
    fo.pixels_per_degree = a.pixels_per_degree;
    fo.display.exposure = a.exposure;
    fo.display.tonemap = a.tonemap == "filmic" ? ToneMap::filmic : ToneMap::clamp;
    FlipResult flip = flip_error(test.rgb, ref.rgb, fo);

    std::printf("size          %ux%u (%zu pixels)\n", test.rgb.width, test.rgb.height, d.pixels);
    std::printf("rmse          %.6g\n", d.rmse);
    std::printf("relative mse  %.6g\n", d.relative_mse);
    std::printf("max abs error %.6g\n", d.max_abs_error);
    std::printf("flip          %.6g mean, %.6g max (%g pixels per degree, exposure %g, %s)\n",
                flip.mean, flip.max, a.pixels_per_degree, double(a.exposure), a.tonemap.c_str());
    std::printf("mean          %.6g test, %.6g reference\n", d.mean_a, d.mean_b);
    for (const auto& [name, file] : {std::pair{"test", &test}, std::pair{"reference", &ref}})
        if (auto spp = find_int(file->meta, "lantern:spp"))
            std::printf("spp           %lld %s\n", static_cast<long long>(*spp), name);
    if (bad_test || bad_ref)
        std::printf("non-finite    %zu test, %zu reference (the errors above are NaN)\n", bad_test,
                    bad_ref);
    if (!a.heatmap.empty()) {
        write_png_rgb8(a.heatmap, test.rgb.width, test.rgb.height, error_heatmap(flip.error));
        std::printf("heat map      %s\n", a.heatmap.c_str());
    }
    bool over = false;
    // NaN errors fail a threshold too.
    if (a.max_flip >= 0.0 && !(flip.mean <= a.max_flip)) {
        std::printf("FAIL: mean FLIP %.6g exceeds --max-flip %g\n", flip.mean, a.max_flip);
        over = true;
    }
    if (a.max_rel_mse >= 0.0 && !(d.relative_mse <= a.max_rel_mse)) {
        std::printf("FAIL: relative MSE %.6g exceeds --max-rel-mse %g\n", d.relative_mse,
                    a.max_rel_mse);
        over = true;
    }
    return over ? kExitDiffers : kExitOk;
}

} // namespace lantern::cli
