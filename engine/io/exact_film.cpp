#include "io/exact_film.h"

#include "io/aov.h"
#include "shared/data/path_sums.h"
#include "shared/math/exact_sum.h"

#include <cmath>
#include <stdexcept>

namespace lantern {

const char* film_kind_name(FilmKind kind) {
    switch (kind) {
    case FilmKind::radiance: return "radiance";
    case FilmKind::path: return "path";
    case FilmKind::path_steps: return "path+steps";
    }
    return "?";
}

std::optional<FilmKind> parse_film_kind(const std::string& name) {
    for (FilmKind k : {FilmKind::radiance, FilmKind::path, FilmKind::path_steps})
        if (name == film_kind_name(k)) return k;
    return std::nullopt;
}

uint32_t film_channels(FilmKind kind) {
    return kind == FilmKind::radiance ? PATH_SUM_BEAUTY : PATH_SUM_CHANNELS;
}

ExactFilm make_film(FilmKind kind, uint32_t width, uint32_t height) {
    ExactFilm f;
    f.kind = kind;
    f.width = width;
    f.height = height;
    f.sums.assign(f.pixel_count() * film_channels(kind), glm::i64vec2(0));
    return f;
}

double exact_value(const glm::i64vec2& s) {
    // whole * 2^40 + fraction fits 128 bits for any sum of exact_sum.h's range.
    // (A product, not a shift: shifting a negative value left is undefined in C++17.)
    const __int128 units = __int128(s.x) * (__int128(1) << 40) + __int128(s.y);
    return double(units) * 0x1p-40;
}

void add_films(ExactFilm& into, const ExactFilm& from) {
    if (into.kind != from.kind || into.width != from.width || into.height != from.height ||
        into.sums.size() != from.sums.size())
        throw std::invalid_argument("add_films: films of different kinds or sizes");
    for (size_t i = 0; i < into.sums.size(); ++i) {
        glm::i64vec2& a = into.sums[i];
        const glm::i64vec2& b = from.sums[i];
        if (__builtin_add_overflow(a.x, b.x, &a.x) || __builtin_add_overflow(a.y, b.y, &a.y))
            throw std::overflow_error("the films' sums overflow 64 bits (beyond 2^23 samples of "
                                      "radiance near 2^40 in one pixel)");
    }
}

DevelopedFilm develop(const ExactFilm& film) {
    const size_t n = film.pixel_count();
    const uint32_t channels = film_channels(film.kind);
    if (film.sums.size() != n * channels)
        throw std::invalid_argument("develop: a film whose sums do not match its size");
    DevelopedFilm out;
    out.beauty = make_image(film.width, film.height);
    const bool path = film.kind != FilmKind::radiance;
    const bool steps = film.kind == FilmKind::path_steps;
    ImageLayer albedo = make_aov_layer(Aov::albedo, path ? n : 0);
    ImageLayer normal = make_aov_layer(Aov::normal, path ? n : 0);
    ImageLayer depth = make_aov_layer(Aov::depth, path ? n : 0);
    ImageLayer step_layer = make_aov_layer(Aov::steps, steps ? n : 0);
    for (size_t i = 0; i < n; ++i) {
        const glm::i64vec2* s = film.sums.data() + i * channels;
        const double count = exact_value(s[PATH_SUM_COUNT]);
        if (!(count > 0.0)) continue;
        auto mean = [&](uint32_t c) { return float(exact_value(s[c]) / count); };
        for (uint32_t c = 0; c < 3; ++c) out.beauty.rgb[3 * i + c] = mean(PATH_SUM_RADIANCE + c);
        if (!path) continue;
        double nrm[3], len2 = 0.0;
        for (uint32_t c = 0; c < 3; ++c) {
            albedo.data[3 * i + c] = mean(PATH_SUM_ALBEDO + c);
            nrm[c] = exact_value(s[PATH_SUM_NORMAL + c]);
            len2 += nrm[c] * nrm[c];
        }
        const double len = std::sqrt(len2);
        for (uint32_t c = 0; c < 3; ++c)
            normal.data[3 * i + c] = len > 0.0 ? float(nrm[c] / len) : 0.0f;
        depth.data[i] = mean(PATH_SUM_DEPTH);
        if (steps) step_layer.data[i] = mean(PATH_SUM_STEPS);
    }
    if (path) out.layers = {albedo, normal, depth};
    if (steps) out.layers.push_back(step_layer);
    return out;
}

ExactFilm path_film(const std::vector<glm::i64vec2>& beauty, const std::vector<glm::i64vec2>& aovs,
                    uint32_t width, uint32_t height, bool steps) {
    ExactFilm f = make_film(steps ? FilmKind::path_steps : FilmKind::path, width, height);
    const size_t n = f.pixel_count();
    constexpr uint32_t rest = PATH_SUM_CHANNELS - PATH_SUM_BEAUTY;
    if (beauty.size() != n * PATH_SUM_BEAUTY || aovs.size() != n * rest)
        throw std::invalid_argument("path_film: images whose sizes do not match the window");
    for (size_t i = 0; i < n; ++i) {
        glm::i64vec2* d = f.sums.data() + i * PATH_SUM_CHANNELS;
        for (uint32_t c = 0; c < PATH_SUM_BEAUTY; ++c) d[c] = beauty[i * PATH_SUM_BEAUTY + c];
        for (uint32_t c = 0; c < rest; ++c) d[PATH_SUM_BEAUTY + c] = aovs[i * rest + c];
    }
    return f;
}

} // namespace lantern
