// Exact sums (shared/math/exact_sum.h), the films made of them (io/exact_film.h), their
// EXR channels and their merge.
#include "core/error.h"
#include "io/exact_film.h"
#include "io/exr.h"
#include "io/merge.h"
#include "shared/data/path_sums.h"
#include "shared/math/exact_sum.h"
#include "support.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

using namespace lantern;
using shader::exact_add;
using shader::exact_from_count;
using shader::exact_from_float;

namespace {

// Radiance-like samples over many magnitudes, with an occasional negative (normals).
std::vector<float> samples(size_t n, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> exponent(-14.0f, 14.0f), unit(0.0f, 1.0f);
    std::vector<float> v(n);
    for (float& x : v) x = std::exp2(exponent(rng)) * (unit(rng) < 0.2f ? -1.0f : 1.0f);
    return v;
}

glm::i64vec2 exact_sum_of(const float* x, size_t n) {
    glm::i64vec2 s(0);
    for (size_t i = 0; i < n; ++i) s = exact_add(s, exact_from_float(x[i]));
    return s;
}

} // namespace

TEST_CASE("exact sums: a float in range converts without rounding, others as documented") {
    for (float x : {1.0f, -1.0f, 0.5f, 3.0e-5f, -7.62939453125e-6f /* 2^-17 */, 17.25f,
                    123456.789f, 1.0e11f, -1.0e11f, 1.0f + 0x1p-23f})
        CHECK(exact_value(exact_from_float(x)) == double(x));
    CHECK(exact_from_float(0.0f) == glm::i64vec2(0));
    CHECK(exact_from_float(-0.0f) == glm::i64vec2(0));
    CHECK(exact_from_float(std::numeric_limits<float>::infinity()) == glm::i64vec2(0));
    CHECK(exact_from_float(std::numeric_limits<float>::quiet_NaN()) == glm::i64vec2(0));
    // Beyond 2^40: clamped just below it.
    CHECK(exact_value(exact_from_float(1.0e30f)) == double(EXACT_MAX_MAGNITUDE));
    CHECK(exact_value(exact_from_float(-1.0e30f)) == -double(EXACT_MAX_MAGNITUDE));
    // Below 2^-17, bits under 2^-40 are dropped (toward zero): an error under 1e-12.
    const float tiny = 1.2345e-9f;
    CHECK(std::abs(exact_value(exact_from_float(tiny)) - double(tiny)) < 0x1p-40);
    CHECK(std::abs(exact_value(exact_from_float(tiny))) <= double(tiny));
    CHECK(exact_value(exact_from_count(7)) == 7.0);
}

TEST_CASE("exact sums: any grouping of the samples gives the same sum, where float does not") {
    const std::vector<float> x = samples(4096, 11);
    const glm::i64vec2 all = exact_sum_of(x.data(), x.size());
    // It is the true sum: a long double sum agrees to well within its own rounding.
    long double reference = 0.0L;
    for (float v : x) reference += v;
    CHECK(std::abs(exact_value(all) - double(reference)) <= 1e-9 * std::abs(double(reference)));
    bool float_differs = false;
    std::mt19937 rng(5);
    for (int trial = 0; trial < 20; ++trial) {
        // Split into runs of random lengths, as passes, tasks and merges do.
        glm::i64vec2 grouped(0);
        float float_grouped = 0.0f;
        for (size_t begin = 0; begin < x.size();) {
            const size_t n = std::min<size_t>(1 + rng() % 300, x.size() - begin);
            grouped = exact_add(grouped, exact_sum_of(x.data() + begin, n));
            float part = 0.0f;
            for (size_t i = begin; i < begin + n; ++i) part += x[i];
            float_grouped += part;
            begin += n;
        }
        CHECK(grouped == all);
        float sequential = 0.0f;
        for (float v : x) sequential += v;
        float_differs = float_differs || float_grouped != sequential;
    }
    CHECK(float_differs); // what the exact sums are for
}

TEST_CASE("exact films: develop gives the mean, the first-hit layers and black where empty") {
    ExactFilm film = make_film(FilmKind::path_steps, 2, 1);
    glm::i64vec2* p = film.sums.data();
    for (int k = 0; k < 3; ++k) {
        p[PATH_SUM_RADIANCE + k] = exact_from_float(float(k + 1)); // over 4 samples
        p[PATH_SUM_ALBEDO + k] = exact_from_float(2.0f);
    }
    p[PATH_SUM_COUNT] = exact_from_count(4);
    p[PATH_SUM_NORMAL + 0] = exact_from_float(3.0f);
    p[PATH_SUM_NORMAL + 1] = exact_from_float(-4.0f);
    p[PATH_SUM_DEPTH] = exact_from_float(10.0f);
    p[PATH_SUM_STEPS] = exact_from_float(6.0f);
    const DevelopedFilm d = develop(film);
    CHECK(d.beauty.at(0, 0) == glm::vec3(0.25f, 0.5f, 0.75f));
    CHECK(d.beauty.at(1, 0) == glm::vec3(0.0f)); // no samples
    REQUIRE(d.layers.size() == 4);
    CHECK(d.layers[0].name == "albedo");
    CHECK(d.layers[0].data[0] == 0.5f);
    CHECK(d.layers[1].name == "N");
    CHECK(d.layers[1].data[0] == 0.6f);
    CHECK(d.layers[1].data[1] == -0.8f);
    CHECK(d.layers[2].data[0] == 2.5f); // Z
    CHECK(d.layers[3].data[0] == 1.5f); // steps
    CHECK(develop(make_film(FilmKind::radiance, 3, 2)).layers.empty());

    ExactFilm other = make_film(FilmKind::path, 2, 1);
    CHECK_THROWS_AS(add_films(film, other), std::invalid_argument);
    ExactFilm big = make_film(FilmKind::radiance, 1, 1);
    big.sums[0].x = std::numeric_limits<int64_t>::max();
    CHECK_THROWS_AS(add_films(big, big), std::overflow_error);
}

TEST_CASE("exact films: the EXR keeps them bit for bit, and refuses incomplete ones") {
    const std::string dir = test::temp_dir("exact-film");
    ExactFilm film = make_film(FilmKind::path, 3, 2);
    const std::vector<float> x = samples(film.sums.size(), 3);
    for (size_t i = 0; i < film.sums.size(); ++i)
        film.sums[i] = exact_add(exact_from_float(x[i]), glm::i64vec2(int64_t(i) << 40, -int64_t(i)));
    const DevelopedFilm d = develop(film);
    const std::string path = dir + "/film.exr";
    write_exr(path, d.beauty, d.layers, ImageMetadata{}, {}, &film);
    const ExrFile back = read_exr(path);
    REQUIRE(back.film);
    CHECK(back.film->kind == FilmKind::path);
    CHECK(back.film->sums == film.sums);
    CHECK(back.layers.size() == 3); // the sums are not layers
    CHECK(back.meta.strings.count("lantern:film") == 0);
    // Without a film, no sums.
    write_exr(dir + "/plain.exr", d.beauty, d.layers, ImageMetadata{});
    CHECK_FALSE(read_exr(dir + "/plain.exr").film);
    // A film of the wrong size is a caller's error.
    ExactFilm small = make_film(FilmKind::radiance, 1, 1);
    CHECK_THROWS_AS(write_exr(dir + "/bad.exr", d.beauty, {}, {}, {}, &small), std::invalid_argument);

    // Files that claim sums but do not hold a whole film.
    auto write_with = [&](const std::string& name, const std::vector<std::pair<std::string, Imf::PixelType>>& channels,
                          const char* kind) {
        Imf::Header h(1, 1);
        for (const char* c : {"R", "G", "B"}) h.channels().insert(c, Imf::Channel(Imf::FLOAT));
        for (const auto& [c, type] : channels) h.channels().insert(c, Imf::Channel(type));
        if (kind) h.insert("lantern:film", Imf::StringAttribute(kind));
        std::vector<uint32_t> zero(64, 0);
        Imf::FrameBuffer fb;
        for (const char* c : {"R", "G", "B"})
            fb.insert(c, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(zero.data()), 4, 4));
        for (const auto& [c, type] : channels)
            fb.insert(c, Imf::Slice(type, reinterpret_cast<char*>(zero.data()), 4, 4));
        const std::string p = dir + "/" + name;
        Imf::OutputFile f(p.c_str(), h);
        f.setFrameBuffer(fb);
        f.writePixels(1);
        return p;
    };
    auto message = [](const std::string& p) {
        try {
            read_exr(p);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string partial = write_with("partial.exr", {{"sums.00wl", Imf::UINT}}, "radiance");
    CHECK_THAT(message(partial), Catch::Contains("partial.exr") &&
                                     Catch::Contains("not the 16 of a 'radiance' film"));
    const std::string as_float = write_with("float.exr", {{"sums.00wl", Imf::FLOAT}}, "radiance");
    CHECK_THAT(message(as_float), Catch::Contains("holds exact sums but is not UINT"));
    const std::string no_kind = write_with("nokind.exr", {{"sums.00wl", Imf::UINT}}, nullptr);
    CHECK_THAT(message(no_kind), Catch::Contains("no lantern:film attribute"));
    const std::string odd_kind = write_with("oddkind.exr", {{"sums.00wl", Imf::UINT}}, "paths");
    CHECK_THAT(message(odd_kind), Catch::Contains("lantern:film is 'paths'"));
}

TEST_CASE("merge adds exact films into the one longer run's images, and weights the rest") {
    // Two "runs" of one pixel: 3 samples and 5 samples of the same kind.
    const std::vector<float> x = samples(8 * 3, 9);
    auto run = [&](size_t first, size_t count, int64_t offset) {
        NamedExr r;
        r.path = "run" + std::to_string(offset) + ".exr";
        ExactFilm f = make_film(FilmKind::radiance, 1, 1);
        for (size_t s = first; s < first + count; ++s)
            for (int c = 0; c < 3; ++c)
                f.sums[PATH_SUM_RADIANCE + c] =
                    exact_add(f.sums[PATH_SUM_RADIANCE + c], exact_from_float(x[3 * s + c]));
        f.sums[PATH_SUM_COUNT] = exact_from_count(uint32_t(count));
        r.file.rgb = develop(f).beauty;
        r.file.film = f;
        r.file.meta.ints = {{"lantern:spp", int64_t(count)}, {"lantern:sample_offset", offset},
                            {"lantern:seed", 1}};
        return r;
    };
    const NamedExr whole = run(0, 8, 0);
    std::vector<std::string> warnings;
    const ExrFile merged = merge_renders({run(0, 3, 0), run(3, 5, 3)}, warnings);
    CHECK(warnings.empty());
    REQUIRE(merged.film);
    CHECK(merged.film->sums == whole.file.film->sums);
    CHECK(merged.rgb.rgb == whole.file.rgb.rgb);
    CHECK(find_int(merged.meta, "lantern:spp") == 8);

    // One input without sums: weighted means, with a warning.
    NamedExr plain = run(3, 5, 3);
    plain.file.film.reset();
    const ExrFile weighted = merge_renders({run(0, 3, 0), plain}, warnings);
    CHECK_FALSE(weighted.film);
    REQUIRE(warnings.size() == 1);
    CHECK_THAT(warnings[0], Catch::Contains("not bit for bit"));
    for (int c = 0; c < 3; ++c)
        CHECK(weighted.rgb.rgb[c] == Approx(whole.file.rgb.rgb[c]).epsilon(1e-6));
}
