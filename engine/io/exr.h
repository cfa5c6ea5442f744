// OpenEXR output of renders and input of references: 32-bit float scanlines, ZIP
// compressed (lossless, so floats survive a round trip bit for bit).
#pragma once

#include "io/exact_film.h"
#include "io/image.h"
#include "io/metadata.h"

#include <optional>
#include <string>
#include <vector>

namespace lantern {

// Where an image lies in a larger frame: OpenEXR's data window (the pixels stored) inside its
// display window (the whole frame). A crop or a tile of a render is stored this way, so
// viewers show it in place and `lantern assemble` can put the parts together.
struct FramePlacement {
    uint32_t frame_width = 0; // 0: the frame is the image itself
    uint32_t frame_height = 0;
    int32_t x = 0; // the image's top-left pixel in the frame
    int32_t y = 0;

    bool is_whole_frame(uint32_t width, uint32_t height) const {
        return x == 0 && y == 0 && (frame_width == 0 || frame_width == width) &&
               (frame_height == 0 || frame_height == height);
    }
};

// Writes channels R, G, B from `rgb` plus every extra layer as "<name>.<channel>"
// ("albedo.R", "N.X"), or just "<channel>" for a layer with an empty name ("Z"), and the
// metadata as header attributes (see metadata.h). NaN and ±Inf are written as 0. The file
// is replaced atomically (see atomic_file.h).
// Throws std::invalid_argument for inconsistent input (buffer sizes, empty or duplicate
// channel names, a channel name with a '.', a metadata key that clashes with a standard
// EXR attribute), InputError when the output directory is missing, and std::runtime_error
// naming the path when OpenEXR fails.
// With a `placement`, the image is the data window at (x, y) of a frame_width×frame_height
// display window; it must lie inside the frame (std::invalid_argument otherwise).
// With a `film` (the exact sums the image was developed from, io/exact_film.h, of the
// image's size), each of its sums is also written, losslessly, as four 32-bit UINT channels
// "sums.NNwl", "sums.NNwh", "sums.NNfl", "sums.NNfh" (channel NN's whole and fraction parts,
// low and high words), with its kind as the attribute "lantern:film".
void write_exr(const std::string& path, const Image& rgb,
               const std::vector<ImageLayer>& extra_layers, const ImageMetadata& meta,
               const FramePlacement& placement = {}, const ExactFilm* film = nullptr);

struct ExrFile {
    Image rgb;                      // the data window
    std::vector<ImageLayer> layers; // sorted by name; "" (top-level channels) first
    ImageMetadata meta;             // every string and int attribute of the header
    FramePlacement placement;       // the data window within the display window
    std::optional<ExactFilm> film;  // the "sums.*" channels, when the file has them
};

// Reads R, G, B (any pixel type, converted to float) into `rgb`. Every other channel joins
// the layer named by its prefix before the last '.', or the unnamed layer when it has no
// '.'. EXR keeps channels sorted by name, so within a layer they come back in a canonical
// order: R, G, B, A, then X, Y, Z, then the rest alphabetically. Values are returned as
// stored (no sanitizing). The "sums.*" channels are read into `film` instead, and must be
// complete, UINT, and of the kind "lantern:film" names. Throws InputError(path, ...) when
// the file cannot be opened, is not a readable flat OpenEXR image, lacks R, G or B, or has
// sums that do not make a film.
ExrFile read_exr(const std::string& path);

// The checks read_exr makes before it lets OpenEXR open the file, for code that opens it
// itself: the file is a flat OpenEXR image, and no header attribute or data window claims
// more than the file can hold (OpenEXR allocates what a header claims, so a 1 KB file
// could otherwise cost gigabytes). Reads only the header. Throws InputError(path, ...).
void check_exr_header(const std::string& path);

} // namespace lantern
