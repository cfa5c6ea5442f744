// Provenance stored with a render (sample count, seed, scene, device, backend,
// integrator) so that an output file says how it was made.
//
// In an EXR each entry becomes a header attribute named by its key:
//   - `strings` become Imf::StringAttribute;
//   - `ints` become Imf::IntAttribute when they fit in 32 bits (EXR has no 64-bit integer
//     attribute), otherwise a StringAttribute holding the decimal value. Reading puts
//     IntAttributes into `ints` and StringAttributes into `strings`, so use find_int()
//     to get an integer back whichever way it was stored.
// Keys used by Lantern: "lantern:spp", "lantern:seed", "lantern:frame" (ints); "lantern:scene",
// "lantern:device", "lantern:backend", "lantern:integrator" (strings).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace lantern {

struct ImageMetadata {
    std::map<std::string, std::string> strings;
    std::map<std::string, int64_t> ints;

    // Set a key, removing it from the other map: a key read from an input file as one type
    // (an EXR attribute can be either) must not meet the same key written as the other, which
    // the EXR writer refuses (found by fuzz_exr: an input's string "lantern:parts" beside
    // the int `assemble` writes).
    void set_int(const std::string& key, int64_t value) {
        strings.erase(key);
        ints[key] = value;
    }
    void set_string(const std::string& key, std::string value) {
        ints.erase(key);
        strings[key] = std::move(value);
    }
};

// The integer under `key`: from `ints`, or from `strings` when the whole string is a
// decimal integer (how values outside 32 bits come back from an EXR).
std::optional<int64_t> find_int(const ImageMetadata& meta, const std::string& key);

// "frame 12" or "no frame" (lantern:frame, which `lantern render --frame` records): merge and
// assemble refuse parts of different frames.
std::string frame_text(const ImageMetadata& meta);

} // namespace lantern
