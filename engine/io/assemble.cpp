#include "io/assemble.h"

#include "core/error.h"
#include "core/memory_budget.h"

#include <algorithm>

namespace lantern {
namespace {

[[noreturn]] void fail(const NamedExr& in, const std::string& message) {
    throw InputError(in.path, "", 0, 0, message);
}

std::string channel_list(const std::vector<ImageLayer>& layers) {
    std::string s;
    for (const ImageLayer& l : layers)
        for (const std::string& c : l.channels)
            s += (s.empty() ? "" : " ") + (l.name.empty() ? c : l.name + "." + c);
    return s.empty() ? "R G B only" : s;
}

} // namespace

ExrFile assemble_parts(const std::vector<NamedExr>& parts, bool allow_gaps,
                       std::vector<std::string>& warnings) {
    if (parts.empty()) throw InputError("assemble needs at least one part");
    const NamedExr& first = parts[0];
    const uint32_t fw =
        first.file.placement.frame_width ? first.file.placement.frame_width : first.file.rgb.width;
    const uint32_t fh = first.file.placement.frame_height ? first.file.placement.frame_height
                                                          : first.file.rgb.height;
    // The frame's pixels (RGB and every layer's channels) and who covers each of them, before
    // they are allocated: a part may declare a frame far larger than itself.
    size_t channels = 3;
    for (const ImageLayer& l : first.file.layers)
        channels += l.channels.size();
    check_memory_budget(uint64_t(fw) * fh * (channels * sizeof(float) + sizeof(int)),
                        "assembling its " + std::to_string(fw) + "x" + std::to_string(fh) +
                            " frame",
                        first.path);
    ExrFile out;
    out.meta = first.file.meta;
    out.rgb = make_image(fw, fh);
    const size_t pixels = out.rgb.pixel_count();
    for (const ImageLayer& l : first.file.layers) {
        out.layers.push_back({l.name, l.channels, {}});
        out.layers.back().data.assign(l.channels.size() * pixels, 0.0f);
    }
    // Which part covers each pixel (-1: none yet).
    std::vector<int> owner(pixels, -1);
    int64_t min_spp = -1, max_spp = -1, nonfinite = 0;
    for (size_t p = 0; p < parts.size(); ++p) {
        const NamedExr& part = parts[p];
        const ExrFile& f = part.file;
        const uint32_t pw = f.placement.frame_width ? f.placement.frame_width : f.rgb.width;
        const uint32_t ph = f.placement.frame_height ? f.placement.frame_height : f.rgb.height;
        if (pw != fw || ph != fh)
            fail(part, "belongs to a " + std::to_string(pw) + "x" + std::to_string(ph) +
                           " frame but " + first.path + " to a " + std::to_string(fw) + "x" +
                           std::to_string(fh) + " one");
        if (frame_text(f.meta) != frame_text(first.file.meta))
            fail(part, "is " + frame_text(f.meta) + " of an animation but " + first.path +
                           " is " + frame_text(first.file.meta) +
                           "; only parts of one frame assemble");
        if (f.placement.x < 0 || f.placement.y < 0 || int64_t(f.placement.x) + f.rgb.width > fw ||
            int64_t(f.placement.y) + f.rgb.height > fh)
            fail(part, "its pixels reach outside the frame");
        bool same_channels = f.layers.size() == first.file.layers.size();
        for (size_t l = 0; same_channels && l < f.layers.size(); ++l)
            same_channels = f.layers[l].name == first.file.layers[l].name &&
                            f.layers[l].channels == first.file.layers[l].channels;
        if (!same_channels)
            fail(part, "has the channels " + channel_list(f.layers) + " but " + first.path +
                           " has " + channel_list(first.file.layers));
        if (auto spp = find_int(f.meta, "lantern:spp")) {
            min_spp = min_spp < 0 ? *spp : std::min(min_spp, *spp);
            max_spp = std::max(max_spp, *spp);
        }
        nonfinite += find_int(f.meta, "lantern:nonfinite").value_or(0);
        for (uint32_t y = 0; y < f.rgb.height; ++y)
            for (uint32_t x = 0; x < f.rgb.width; ++x) {
                const size_t src = size_t(y) * f.rgb.width + x;
                const size_t dst =
                    size_t(y + uint32_t(f.placement.y)) * fw + x + uint32_t(f.placement.x);
                if (owner[dst] >= 0)
                    fail(part, "overlaps " + parts[size_t(owner[dst])].path + " at pixel (" +
                                   std::to_string(x + uint32_t(f.placement.x)) + "," +
                                   std::to_string(y + uint32_t(f.placement.y)) + ")");
                owner[dst] = int(p);
                for (int c = 0; c < 3; ++c)
                    out.rgb.rgb[3 * dst + size_t(c)] = f.rgb.rgb[3 * src + size_t(c)];
                for (size_t l = 0; l < f.layers.size(); ++l) {
                    const size_t n = f.layers[l].channels.size();
                    for (size_t c = 0; c < n; ++c)
                        out.layers[l].data[n * dst + c] = f.layers[l].data[n * src + c];
                }
            }
    }
    const size_t missing = size_t(std::count(owner.begin(), owner.end(), -1));
    if (missing > 0 && !allow_gaps) {
        const size_t at = size_t(std::find(owner.begin(), owner.end(), -1) - owner.begin());
        throw InputError("the parts leave " + std::to_string(missing) + " of the " +
                         std::to_string(pixels) + " pixels of the " + std::to_string(fw) + "x" +
                         std::to_string(fh) + " frame uncovered, the first at (" +
                         std::to_string(at % fw) + "," + std::to_string(at / fw) +
                         "); render the missing parts or pass --allow-gaps");
    }
    if (missing > 0)
        warnings.push_back(std::to_string(missing) + " pixels are not covered by any part and "
                                                     "are black");
    if (min_spp != max_spp)
        warnings.push_back("the parts have from " + std::to_string(min_spp) + " to " +
                           std::to_string(max_spp) +
                           " samples per pixel; lantern:spp records the "
                           "smallest");
    for (const char* key : {"lantern:spp", "lantern:nonfinite"})
        out.meta.strings.erase(key);
    if (min_spp >= 0) out.meta.set_int("lantern:spp", min_spp);
    out.meta.set_int("lantern:nonfinite", nonfinite);
    out.meta.set_int("lantern:parts", int64_t(parts.size()));
    return out;
}

} // namespace lantern
