// A render's exact per-pixel sums of its samples (shared/math/exact_sum.h: a pair of 64-bit
// integers a channel), and the images made from them. Every integrator that adds
// samples per pixel (path tracing, Whitted, the SDF step view, photon mapping, radiosity)
// hands back its film with its images, and makes the images from the film alone, here. The
// sums do not depend on how the samples were split into passes, bands or runs, so two runs
// of sample ranges [0, n) and [n, 2n) add up (add_films) to the film of one run of [0, 2n),
// and develop() then gives that run's images, bit for bit: what `lantern render --sums`
// stores and `lantern merge` adds (docs/farm.md).
#pragma once

#include "io/image.h"

#include <glm/ext/vector_int2_sized.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace lantern {

enum class FilmKind {
    radiance,   // R, G, B, sample count: the mean image
    path,       // shared/data/path_sums.h: the mean image and the albedo, N and Z layers
    path_steps, // the same with the camera ray's sphere-tracing steps as a layer
};

const char* film_kind_name(FilmKind kind); // "radiance", "path", "path+steps"
std::optional<FilmKind> parse_film_kind(const std::string& name);
uint32_t film_channels(FilmKind kind); // sums a pixel: 4 or 12

struct ExactFilm {
    FilmKind kind = FilmKind::radiance;
    uint32_t width = 0; // the window rendered
    uint32_t height = 0;
    std::vector<glm::i64vec2> sums; // row by row, film_channels(kind) a pixel

    size_t pixel_count() const { return size_t(width) * height; }
};

// A zeroed film.
ExactFilm make_film(FilmKind kind, uint32_t width, uint32_t height);

// The sum as a double (rounded once), in the units of the samples.
double exact_value(const glm::i64vec2& sum);

// into += from, exactly, channel by channel. std::invalid_argument when the kinds or sizes
// differ, std::overflow_error when a sum would pass 64 bits.
void add_films(ExactFilm& into, const ExactFilm& from);

// The images of a film: the mean of each pixel's radiance samples (black where it has
// none), and for path films the first-hit layers: mean albedo, the normalized sum of the
// normals (the mean direction), mean depth, and mean steps (path_steps).
struct DevelopedFilm {
    Image beauty;
    std::vector<ImageLayer> layers;
};
DevelopedFilm develop(const ExactFilm& film);

// A path film from the GPU's two images of the window (shared/data/path_sums.h: the first
// PATH_SUM_BEAUTY channels of each pixel, then the rest).
ExactFilm path_film(const std::vector<glm::i64vec2>& beauty, const std::vector<glm::i64vec2>& aovs,
                    uint32_t width, uint32_t height, bool steps);

} // namespace lantern
