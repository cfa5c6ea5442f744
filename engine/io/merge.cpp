#include "io/merge.h"

#include "core/error.h"

#include <algorithm>
#include <limits>

namespace lantern {
namespace {

[[noreturn]] void fail(const NamedExr& in, const std::string& message) {
    throw InputError(in.path, "", 0, 0, message);
}

int64_t sample_count(const NamedExr& in) {
    std::optional<int64_t> spp = find_int(in.file.meta, "lantern:spp");
    if (!spp)
        fail(in, "has no lantern:spp attribute, so it cannot be weighted (was it made by "
                 "lantern render?)");
    if (*spp <= 0) fail(in, "lantern:spp is " + std::to_string(*spp) + ", not a positive count");
    return *spp;
}

std::string size_text(const ExrFile& f) {
    return std::to_string(f.rgb.width) + "x" + std::to_string(f.rgb.height) + " at (" +
           std::to_string(f.placement.x) + "," + std::to_string(f.placement.y) + ") of " +
           std::to_string(f.placement.frame_width) + "x" + std::to_string(f.placement.frame_height);
}

std::string layer_text(const std::vector<ImageLayer>& layers) {
    std::string s;
    for (const ImageLayer& l : layers)
        for (const std::string& c : l.channels)
            s += (s.empty() ? "" : " ") + (l.name.empty() ? c : l.name + "." + c);
    return s.empty() ? "none" : s;
}

bool same_layout(const ExrFile& a, const ExrFile& b) {
    if (a.layers.size() != b.layers.size()) return false;
    for (size_t i = 0; i < a.layers.size(); ++i)
        if (a.layers[i].name != b.layers[i].name || a.layers[i].channels != b.layers[i].channels)
            return false;
    return true;
}

std::string text_of(const ExrFile& f, const std::string& key) {
    auto it = f.meta.strings.find(key);
    return it == f.meta.strings.end() ? "" : it->second;
}

} // namespace

ExrFile merge_renders(const std::vector<NamedExr>& inputs, std::vector<std::string>& warnings) {
    if (inputs.size() < 2)
        throw InputError("merge needs at least two EXR files, got " +
                         std::to_string(inputs.size()));
    const NamedExr& first = inputs[0];
    std::vector<int64_t> spp;
    for (const NamedExr& in : inputs) {
        spp.push_back(sample_count(in));
        const ExrFile& f = in.file;
        if (f.rgb.width != first.file.rgb.width || f.rgb.height != first.file.rgb.height ||
            f.placement.x != first.file.placement.x || f.placement.y != first.file.placement.y ||
            f.placement.frame_width != first.file.placement.frame_width ||
            f.placement.frame_height != first.file.placement.frame_height)
            fail(in, "is " + size_text(f) + " but " + first.path + " is " + size_text(first.file) +
                         "; only renders of the same pixels merge");
        const uint32_t fw = f.placement.frame_width ? f.placement.frame_width : f.rgb.width;
        const uint32_t fh = f.placement.frame_height ? f.placement.frame_height : f.rgb.height;
        if (f.placement.x < 0 || f.placement.y < 0 ||
            int64_t(f.placement.x) + f.rgb.width > int64_t(fw) ||
            int64_t(f.placement.y) + f.rgb.height > int64_t(fh) || fw > uint32_t(INT32_MAX) ||
            fh > uint32_t(INT32_MAX))
            fail(in, "its pixels (" + size_text(f) + ") reach outside its frame");
        if (!same_layout(f, first.file))
            fail(in, "has the channels " + layer_text(f.layers) + " but " + first.path + " has " +
                         layer_text(first.file.layers));
        if (frame_text(f.meta) != frame_text(first.file.meta))
            fail(in, "is " + frame_text(f.meta) + " of an animation but " + first.path + " is " +
                         frame_text(first.file.meta) + "; only renders of one frame merge");
        for (const char* key : {"lantern:scene", "lantern:integrator"})
            if (text_of(f, key) != text_of(first.file, key))
                warnings.push_back(in.path + ": " + key + " is '" + text_of(f, key) + "' but " +
                                   first.path + " has '" + text_of(first.file, key) + "'");
    }
    int64_t total = 0;
    for (int64_t s : spp) {
        if (total > std::numeric_limits<int64_t>::max() - s)
            throw InputError("the sample counts of the inputs overflow");
        total += s;
    }

    ExrFile out = first.file;
    // Exact sums in every input: their sum is the film of the one longer run, and its images
    // are that run's, bit for bit.
    bool exact = true;
    for (const NamedExr& in : inputs)
        exact = exact && in.file.film && in.file.film->kind == first.file.film->kind;
    if (exact) {
        for (size_t i = 1; i < inputs.size(); ++i) {
            try {
                add_films(*out.film, *inputs[i].file.film);
            } catch (const std::overflow_error& e) {
                fail(inputs[i], e.what());
            }
        }
        DevelopedFilm developed = develop(*out.film);
        out.rgb = std::move(developed.beauty);
        out.layers = std::move(developed.layers);
        std::sort(out.layers.begin(), out.layers.end(),
                  [](const ImageLayer& a, const ImageLayer& b) { return a.name < b.name; });
        if (!same_layout(out, first.file))
            fail(first, "has the channels " + layer_text(first.file.layers) +
                            " but its exact sums make " + layer_text(out.layers));
    } else {
        out.film.reset();
        bool some = false;
        for (const NamedExr& in : inputs) some = some || in.file.film.has_value();
        if (some)
            warnings.push_back("not every input has exact sums of one kind (lantern render "
                               "--sums), so the merge weights their images: equal to one "
                               "longer run up to float rounding, not bit for bit");
        std::fill(out.rgb.rgb.begin(), out.rgb.rgb.end(), 0.0f);
        for (ImageLayer& l : out.layers)
            std::fill(l.data.begin(), l.data.end(), 0.0f);
        // Weighted sums in double: the inputs are means, and a 16-spp run is their weighted mean.
        std::vector<double> rgb(out.rgb.rgb.size(), 0.0);
        std::vector<std::vector<double>> layers;
        for (const ImageLayer& l : out.layers)
            layers.emplace_back(l.data.size(), 0.0);
        for (size_t i = 0; i < inputs.size(); ++i) {
            const double w = double(spp[i]) / double(total);
            const ExrFile& f = inputs[i].file;
            for (size_t k = 0; k < rgb.size(); ++k)
                rgb[k] += w * f.rgb.rgb[k];
            for (size_t l = 0; l < layers.size(); ++l)
                for (size_t k = 0; k < layers[l].size(); ++k)
                    layers[l][k] += w * f.layers[l].data[k];
        }
        for (size_t k = 0; k < rgb.size(); ++k)
            out.rgb.rgb[k] = float(rgb[k]);
        for (size_t l = 0; l < layers.size(); ++l)
            for (size_t k = 0; k < layers[l].size(); ++k)
                out.layers[l].data[k] = float(layers[l][k]);
    }

    // Provenance: which samples the result holds.
    struct Range {
        std::optional<int64_t> seed;
        int64_t begin, end;
        const std::string* path;
    };
    std::vector<Range> ranges;
    bool offsets_known = true, same_seed = true;
    int64_t nonfinite = 0;
    for (size_t i = 0; i < inputs.size(); ++i) {
        const ImageMetadata& m = inputs[i].file.meta;
        std::optional<int64_t> offset = find_int(m, "lantern:sample_offset");
        std::optional<int64_t> seed = find_int(m, "lantern:seed");
        if (seed != find_int(first.file.meta, "lantern:seed")) same_seed = false;
        if (!offset) offsets_known = false;
        ranges.push_back({seed, offset.value_or(0), offset.value_or(0) + spp[i], &inputs[i].path});
        nonfinite += find_int(m, "lantern:nonfinite").value_or(0);
    }
    for (size_t i = 0; i < ranges.size(); ++i)
        for (size_t j = i + 1; j < ranges.size(); ++j)
            if (offsets_known && ranges[i].seed == ranges[j].seed &&
                ranges[i].begin < ranges[j].end && ranges[j].begin < ranges[i].end)
                warnings.push_back(*ranges[i].path + " and " + *ranges[j].path + " share samples " +
                                   std::to_string(std::max(ranges[i].begin, ranges[j].begin)) +
                                   " to " +
                                   std::to_string(std::min(ranges[i].end, ranges[j].end) - 1) +
                                   " of the same seed, which the merge counts twice (give "
                                   "separate runs different --seed-offset values)");
    std::sort(ranges.begin(), ranges.end(),
              [](const Range& a, const Range& b) { return a.begin < b.begin; });
    bool contiguous = offsets_known && same_seed;
    for (size_t i = 1; contiguous && i < ranges.size(); ++i)
        contiguous = ranges[i].begin == ranges[i - 1].end;
    // An int key must not also linger as a string (how values beyond 32 bits are stored).
    for (const char* key : {"lantern:spp", "lantern:nonfinite", "lantern:merged_runs"})
        out.meta.strings.erase(key);
    out.meta.set_int("lantern:spp", total);
    out.meta.set_int("lantern:nonfinite", nonfinite);
    out.meta.set_int("lantern:merged_runs", int64_t(inputs.size()));
    if (contiguous)
        out.meta.set_int("lantern:sample_offset", ranges.front().begin);
    else
        out.meta.ints.erase("lantern:sample_offset");
    if (!same_seed) {
        out.meta.ints.erase("lantern:seed");
        out.meta.strings.erase("lantern:seed");
    }
    out.meta.strings.erase("lantern:sample_offset");
    return out;
}

} // namespace lantern
