// Provenance stored with a render (sample count, seed, scene, device, backend,
// integrator) so that an output file says how it was made.
//
// In an EXR each entry becomes a header attribute named by its key:
//   - `strings` become Imf::StringAttribute;
//   - `ints` become Imf::IntAttribute when they fit in 32 bits (EXR has no 64-bit integer
//     attribute), otherwise a StringAttribute holding the decimal value. Reading puts
//     IntAttributes into `ints` and StringAttributes into `strings`, so use find_int()
//     to get an integer back whichever way it was stored.
// Keys used by Lantern: "lantern:spp", "lantern:seed" (ints); "lantern:scene",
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
};

// The integer under `key`: from `ints`, or from `strings` when the whole string is a
// decimal integer (how values outside 32 bits come back from an EXR).
std::optional<int64_t> find_int(const ImageMetadata& meta, const std::string& key);

} // namespace lantern
