// Merging runs by sample count, and assembling a frame from its parts.
#include "core/error.h"
#include "core/render.h"
#include "io/assemble.h"
#include "io/exr.h"
#include "io/merge.h"
#include "support.h"

#include <catch2/catch.hpp>

using namespace lantern;

namespace {

NamedExr render_like(const std::string& name, uint32_t w, uint32_t h, float value, int64_t spp,
                     int64_t offset, int64_t seed = 7) {
    NamedExr r;
    r.path = name;
    r.file.rgb = make_image(w, h);
    for (float& v : r.file.rgb.rgb)
        v = value;
    r.file.layers.push_back(ImageLayer{"", {"Z"}, std::vector<float>(size_t(w) * h, value * 10)});
    r.file.meta.ints = {
        {"lantern:spp", spp}, {"lantern:sample_offset", offset}, {"lantern:seed", seed}};
    r.file.meta.strings = {{"lantern:scene", "box.json"}};
    return r;
}

} // namespace

TEST_CASE("merge weights each run by its sample count") {
    std::vector<std::string> warnings;
    ExrFile m = merge_renders(
        {render_like("a", 3, 2, 1.0f, 8, 0), render_like("b", 3, 2, 3.0f, 24, 8)}, warnings);
    CHECK(warnings.empty());
    for (float v : m.rgb.rgb)
        CHECK(v == Approx(2.5f)); // (8·1 + 24·3) / 32
    for (float v : m.layers.at(0).data)
        CHECK(v == Approx(25.0f));
    CHECK(find_int(m.meta, "lantern:spp") == 32);
    CHECK(find_int(m.meta, "lantern:sample_offset") == 0); // 0..7 and 8..31 join
    CHECK(find_int(m.meta, "lantern:seed") == 7);
    CHECK(find_int(m.meta, "lantern:merged_runs") == 2);
}

TEST_CASE("merge records no sample offset for ranges that do not join, and warns on overlap") {
    std::vector<std::string> warnings;
    ExrFile gap = merge_renders({render_like("a", 1, 1, 1, 8, 0), render_like("b", 1, 1, 1, 8, 16)},
                                warnings);
    CHECK_FALSE(find_int(gap.meta, "lantern:sample_offset").has_value());
    CHECK(warnings.empty());
    merge_renders({render_like("a", 1, 1, 1, 8, 0), render_like("b", 1, 1, 1, 8, 4)}, warnings);
    REQUIRE(warnings.size() == 1);
    CHECK_THAT(warnings[0], Catch::Contains("share samples 4 to 7"));
    warnings.clear();
    ExrFile seeds = merge_renders(
        {render_like("a", 1, 1, 1, 8, 0, 1), render_like("b", 1, 1, 1, 8, 0, 2)}, warnings);
    CHECK(warnings.empty()); // different seeds are independent samples
    CHECK_FALSE(find_int(seeds.meta, "lantern:seed").has_value());
}

TEST_CASE("merge rejects renders that are not of the same pixels or lack a sample count") {
    std::vector<std::string> w;
    CHECK_THROWS_AS(merge_renders({render_like("a", 2, 2, 1, 8, 0)}, w), InputError);
    try {
        merge_renders({render_like("a", 2, 2, 1, 8, 0), render_like("b", 2, 3, 1, 8, 8)}, w);
        FAIL("expected an InputError");
    } catch (const InputError& e) {
        CHECK(e.file == "b");
        CHECK_THAT(e.what(), Catch::Contains("2x3"));
    }
    NamedExr no_spp = render_like("c", 2, 2, 1, 8, 8);
    no_spp.file.meta.ints.erase("lantern:spp");
    CHECK_THROWS_WITH(merge_renders({render_like("a", 2, 2, 1, 8, 0), no_spp}, w),
                      Catch::Contains("lantern:spp"));
    NamedExr zero = render_like("z", 2, 2, 1, 0, 8);
    CHECK_THROWS_AS(merge_renders({render_like("a", 2, 2, 1, 8, 0), zero}, w), InputError);
    NamedExr other_layers = render_like("d", 2, 2, 1, 8, 8);
    other_layers.file.layers[0].channels = {"ao"};
    CHECK_THROWS_WITH(merge_renders({render_like("a", 2, 2, 1, 8, 0), other_layers}, w),
                      Catch::Contains("channels"));
    NamedExr moved = render_like("e", 2, 2, 1, 8, 8);
    moved.file.placement = FramePlacement{4, 4, 2, 2};
    CHECK_THROWS_AS(merge_renders({render_like("a", 2, 2, 1, 8, 0), moved}, w), InputError);
    // Two files alike whose pixels reach outside their frame (fuzz_exr found this: the merge
    // was written, and write_exr threw std::invalid_argument, exit 1): refused as input.
    for (FramePlacement outside : {FramePlacement{3, 3, 2, 0}, FramePlacement{4, 4, -1, 0}}) {
        NamedExr a = render_like("a", 2, 2, 1, 8, 0), b = render_like("b", 2, 2, 1, 8, 8);
        a.file.placement = b.file.placement = outside;
        CHECK_THROWS_WITH(merge_renders({a, b}, w), Catch::Contains("reach outside its frame"));
    }
}

namespace {

NamedExr part(const std::string& name, uint32_t fw, uint32_t fh, PixelRect r, float value) {
    NamedExr p = render_like(name, r.width, r.height, value, 4, 0);
    p.file.placement = FramePlacement{fw, fh, int32_t(r.x), int32_t(r.y)};
    return p;
}

} // namespace

TEST_CASE("assemble puts parts where their data windows say") {
    std::vector<std::string> w;
    ExrFile f = assemble_parts({part("top", 4, 3, {0, 0, 4, 1}, 1.0f),
                                part("bottom-left", 4, 3, {0, 1, 1, 2}, 2.0f),
                                part("bottom-right", 4, 3, {1, 1, 3, 2}, 3.0f)},
                               false, w);
    CHECK(w.empty());
    REQUIRE(f.rgb.width == 4);
    REQUIRE(f.rgb.height == 3);
    CHECK(f.rgb.at(3, 0) == glm::vec3(1.0f));
    CHECK(f.rgb.at(0, 2) == glm::vec3(2.0f));
    CHECK(f.rgb.at(1, 1) == glm::vec3(3.0f));
    CHECK(f.layers.at(0).data.at(2 * 4 + 3) == 30.0f);
    CHECK(find_int(f.meta, "lantern:spp") == 4);
    CHECK(f.placement.is_whole_frame(4, 3));
}

TEST_CASE("assemble rejects overlaps, gaps (unless allowed) and parts of other frames") {
    std::vector<std::string> w;
    CHECK_THROWS_WITH(
        assemble_parts({part("a", 4, 2, {0, 0, 4, 2}, 1), part("b", 4, 2, {3, 1, 1, 1}, 1)}, false,
                       w),
        Catch::Contains("overlaps a at pixel (3,1)"));
    CHECK_THROWS_WITH(assemble_parts({part("a", 4, 2, {0, 0, 4, 1}, 1)}, false, w),
                      Catch::Contains("4 of the 8 pixels") && Catch::Contains("(0,1)"));
    ExrFile gappy = assemble_parts({part("a", 4, 2, {0, 0, 4, 1}, 1)}, true, w);
    CHECK(gappy.rgb.at(0, 1) == glm::vec3(0.0f));
    CHECK(w.size() == 1);
    CHECK_THROWS_WITH(
        assemble_parts({part("a", 4, 2, {0, 0, 4, 1}, 1), part("b", 5, 2, {0, 1, 4, 1}, 1)}, false,
                       w),
        Catch::Contains("5x2 frame"));
}

TEST_CASE("merge and assemble write their own keys over an input's key of the other type") {
    // An input whose "lantern:parts" and "lantern:spp" are strings, not the ints the
    // commands write: the output holds the commands' ints (the writer refused a key in both
    // maps, and `lantern assemble` aborted; found by fuzz_exr, whose input is
    // fuzz/regressions/exr/assemble-metadata-key-of-another-type.exr).
    NamedExr a = render_like("a.exr", 2, 2, 1.0f, 4, 0);
    a.file.meta.strings["lantern:parts"] = "three";
    a.file.meta.strings["lantern:merged_runs"] = "x";
    NamedExr b = render_like("b.exr", 2, 2, 3.0f, 4, 4);
    std::vector<std::string> warnings;
    const std::string dir = test::temp_dir("merge-key-types");
    ExrFile merged = merge_renders({a, b}, warnings);
    CHECK(merged.meta.ints.at("lantern:merged_runs") == 2);
    CHECK(merged.meta.strings.count("lantern:merged_runs") == 0);
    write_exr(dir + "/merged.exr", merged.rgb, merged.layers, merged.meta);
    ExrFile assembled = assemble_parts({a}, false, warnings);
    CHECK(assembled.meta.ints.at("lantern:parts") == 1);
    CHECK(assembled.meta.strings.count("lantern:parts") == 0);
    write_exr(dir + "/assembled.exr", assembled.rgb, assembled.layers, assembled.meta);
    // The fuzzer's input itself goes through the same steps.
    const ExrFile input = read_exr(test::source_path("fuzz/regressions/exr/assemble-metadata-key-of-another-type.exr"));
    ExrFile alone = assemble_parts({NamedExr{"input.exr", input}}, true, warnings);
    write_exr(dir + "/alone.exr", alone.rgb, alone.layers, alone.meta);
    CHECK(read_exr(dir + "/alone.exr").meta.ints.at("lantern:parts") == 1);
}
