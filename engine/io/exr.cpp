#include "io/exr.h"

#include "core/error.h"
#include "core/memory_budget.h"
#include "io/atomic_file.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfCompression.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfTestFile.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

namespace lantern {
namespace {

constexpr size_t float_size = sizeof(float);

// OpenEXR's FrameBuffer takes non-const pointers for reading and writing alike; when
// writing it only reads through them.
char* as_slice_base(const float* data) {
    return reinterpret_cast<char*>(const_cast<float*>(data));
}

// The film's channels: channel c's sum is the words (whole low, whole high, fraction low,
// fraction high) of its i64vec2, in memory order on a little-endian host.
constexpr const char* kSumsPrefix = "sums.";
constexpr const char* kSumWords[4] = {"wl", "wh", "fl", "fh"};
static_assert(sizeof(glm::i64vec2) == 16, "a sum is four 32-bit words");

std::string sum_channel_name(uint32_t channel, int word) {
    char index[8];
    std::snprintf(index, sizeof index, "%02u", channel);
    return std::string(kSumsPrefix) + index + kSumWords[word];
}

bool is_sum_channel(const std::string& name) { return name.rfind(kSumsPrefix, 0) == 0; }

std::string full_channel_name(const ImageLayer& layer, const std::string& channel) {
    return layer.name.empty() ? channel : layer.name + "." + channel;
}

void check_layers(const Image& rgb, const std::vector<ImageLayer>& layers) {
    std::set<std::string> names = {"R", "G", "B"};
    for (const ImageLayer& layer : layers) {
        const std::string label = "EXR layer '" + layer.name + "'";
        if (layer.channels.empty()) throw std::invalid_argument(label + " has no channels");
        if (layer.data.size() != layer.channels.size() * rgb.pixel_count()) {
            throw std::invalid_argument(label + " holds " + std::to_string(layer.data.size()) +
                                        " floats, expected " +
                                        std::to_string(layer.channels.size() * rgb.pixel_count()));
        }
        for (const std::string& channel : layer.channels) {
            // A '.' would move the split point read_exr uses and so rename the layer.
            if (channel.empty() || channel.find('.') != std::string::npos) {
                throw std::invalid_argument(label + ": invalid channel name '" + channel + "'");
            }
            if (!names.insert(full_channel_name(layer, channel)).second) {
                throw std::invalid_argument("EXR channel '" + full_channel_name(layer, channel) +
                                            "' appears twice");
            }
        }
    }
}

void add_metadata(Imf::Header& header, const ImageMetadata& meta) {
    auto check_key = [&](const std::string& key) {
        if (key.empty()) throw std::invalid_argument("EXR metadata key is empty");
        if (header.find(key) != header.end()) {
            throw std::invalid_argument("EXR metadata key '" + key +
                                        "' clashes with a standard attribute");
        }
    };
    for (const auto& [key, value] : meta.strings) {
        check_key(key);
        header.insert(key, Imf::StringAttribute(value));
    }
    for (const auto& [key, value] : meta.ints) {
        check_key(key);
        if (value >= std::numeric_limits<int>::min() && value <= std::numeric_limits<int>::max()) {
            header.insert(key, Imf::IntAttribute(int(value)));
        } else {
            header.insert(key, Imf::StringAttribute(std::to_string(value)));
        }
    }
}

// The data to hand to OpenEXR: `data` itself when it is all finite (the common case, no
// copy), otherwise a sanitized copy kept alive in `scratch`.
const float* finite_view(const std::vector<float>& data, std::vector<float>& scratch) {
    if (std::all_of(data.begin(), data.end(), [](float v) { return std::isfinite(v); })) {
        return data.data();
    }
    scratch = data;
    for (float& v : scratch) {
        if (!std::isfinite(v)) v = 0.0f;
    }
    return scratch.data();
}

int channel_rank(const std::string& channel) {
    static const std::map<std::string, int> ranks = {{"R", 0}, {"G", 1}, {"B", 2}, {"A", 3},
                                                     {"X", 4}, {"Y", 5}, {"Z", 6}};
    auto it = ranks.find(channel);
    return it == ranks.end() ? int(ranks.size()) : it->second;
}

bool channel_before(const std::string& a, const std::string& b) {
    int ra = channel_rank(a), rb = channel_rank(b);
    return ra != rb ? ra < rb : a < b;
}

[[noreturn]] void input_error(const std::string& path, const std::string& message) {
    throw InputError(path, "", 0, 0, message);
}

void check_readable(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(path, ec)) input_error(path, "file does not exist");
    if (fs::is_directory(path, ec)) input_error(path, "is a directory, not an OpenEXR file");
    if (!std::ifstream(path, std::ios::binary)) input_error(path, "cannot open file for reading");
    bool tiled = false, deep = false;
    if (!Imf::isOpenExrFile(path.c_str(), tiled, deep)) input_error(path, "not an OpenEXR file");
    if (deep) input_error(path, "deep OpenEXR images are not supported");
}

// OpenEXR allocates what a header declares before it reads it: a string attribute claiming
// 2 GB, a preview image of a billion pixels or a data window of as many costs that much
// memory even in a 1 KB file (found by fuzz_texture). So the header is walked here first,
// the way OpenEXR 3.1 walks it (its channel list and fixed-size attributes ignore the size
// field, so the cursor must follow what each reader consumes), and every claim is checked
// against the bytes the file really has.
class HeaderScan {
  public:
    explicit HeaderScan(const std::string& path) : path_(path), in_(path, std::ios::binary) {
        in_.seekg(0, std::ios::end);
        size_ = int64_t(in_.tellg());
        in_.seekg(0);
    }

    void run() {
        skip(4); // magic
        const uint32_t version = uint32_t(read_int());
        const bool multipart = (version & 0x1000) != 0;
        std::string name, type;
        for (;;) {
            name = read_name();
            if (name.empty()) {
                // A multi-part file has one header per part and ends with an empty one.
                if (!multipart || in_.peek() == 0 || in_.peek() == EOF) break;
                continue;
            }
            type = read_name();
            const int64_t size = read_int();
            if (size < 0) fail("attribute '" + name + "' has a negative size");
            attribute(name, type, size);
        }
        // What read_exr allocates (4-byte floats for every channel of the data window),
        // line offsets and tile offsets all scale with the data window. Real files compress
        // floats far less than 1024 to 1; a claim beyond that, and beyond 256 MiB (a
        // 4096x4096 RGBA image, which any file may be), is a corrupt or hostile header.
        const double bytes = double(window_pixels_) * double(std::max<int64_t>(channels_, 3)) * 4.0;
        if (bytes > std::max(double(int64_t(256) << 20), 1024.0 * double(size_)))
            fail("a data window of " + std::to_string(window_pixels_) + " pixels in a file of " +
                 std::to_string(size_) + " bytes");
        // OpenEXR's own line and compressor buffers scale with it too, so the budget is
        // checked here, before an InputFile is opened, as well as where read_exr allocates.
        check_memory_budget(uint64_t(bytes),
                            "reading its data window of " + std::to_string(window_pixels_) +
                                " pixels",
                            path_);
        // So do its tile buffers, whatever the data window: OpenEXR sizes them from the
        // declared tile size when the file is opened (seen in fuzz_exr's profile: files of a
        // few hundred bytes spent most of their time in newTileCompressor's memsets).
        const double tile_bytes =
            double(max_tile_pixels_) * double(std::max<int64_t>(channels_, 3)) * 4.0;
        check_memory_budget(uint64_t(std::min(tile_bytes, 9e18)),
                            "reading its tiles of " + std::to_string(max_tile_pixels_) + " pixels",
                            path_);
        // Tile offset tables hold 8 bytes per tile of every level.
        if (tile_w_ > 0 && tile_h_ > 0 &&
            uint64_t(window_pixels_) / (uint64_t(tile_w_) * uint64_t(tile_h_)) * uint64_t(levels_) >
                (uint64_t(1) << 22))
            fail(std::to_string(tile_w_) + "x" + std::to_string(tile_h_) +
                 " tiles are too small for the data window");
    }

  private:
    [[noreturn]] void fail(const std::string& what) {
        input_error(path_, "corrupt header: " + what);
    }

    int64_t left() { return size_ - int64_t(in_.tellg()); }

    void claim(const std::string& name, int64_t bytes) {
        if (bytes < 0 || bytes > left())
            fail("attribute '" + name + "' claims " + std::to_string(bytes) +
                 " bytes but the file has " + std::to_string(std::max<int64_t>(0, left())) +
                 " left");
    }

    void skip(int64_t bytes) {
        in_.seekg(bytes, std::ios::cur);
        if (!in_) fail("truncated");
    }

    int64_t read_int() {
        uint8_t b[4];
        if (!in_.read(reinterpret_cast<char*>(b), 4)) fail("truncated");
        return int32_t(uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 |
                       uint32_t(b[3]) << 24);
    }

    std::string read_name() {
        std::string out;
        for (int i = 0; i < 256; ++i) {
            char c;
            if (!in_.get(c)) fail("truncated");
            if (c == '\0') return out;
            out += c;
        }
        fail("a name is not terminated");
    }

    void attribute(const std::string& name, const std::string& type, int64_t size) {
        static const std::map<std::string, int64_t> fixed = {
            {"box2i", 16}, {"box2f", 16}, {"chromaticities", 32}, {"compression", 1},
            {"deepImageState", 1}, {"double", 8}, {"envmap", 1}, {"float", 4}, {"int", 4},
            {"keycode", 28}, {"lineOrder", 1}, {"m33f", 36}, {"m33d", 72}, {"m44f", 64},
            {"m44d", 128}, {"rational", 8}, {"tiledesc", 9}, {"timecode", 8}, {"v2i", 8},
            {"v2f", 8}, {"v2d", 16}, {"v3i", 12}, {"v3f", 12}, {"v3d", 24}};
        if (auto it = fixed.find(type); it != fixed.end()) {
            claim(name, it->second);
            const std::streampos at = in_.tellg();
            if (name == "dataWindow" && type == "box2i") {
                int64_t box[4];
                for (int64_t& v : box) v = read_int();
                const int64_t w = box[2] - box[0] + 1, h = box[3] - box[1] + 1;
                window_pixels_ = std::max(window_pixels_, w > 0 && h > 0 ? w * h : int64_t(0));
            } else if (name == "tiles" && type == "tiledesc") {
                tile_w_ = uint32_t(read_int());
                tile_h_ = uint32_t(read_int());
                max_tile_pixels_ = std::max(max_tile_pixels_, uint64_t(tile_w_) * uint64_t(tile_h_));
                const int mode = in_.get() & 0x0f;
                levels_ = mode == 2 ? 4 : mode == 1 ? 2 : 1; // rip, mip, one level
            } else if (name == "chunkCount" && type == "int") {
                if (read_int() > size_ / 8) fail("a chunk count larger than the file");
            }
            in_.seekg(at + std::streamoff(it->second));
        } else if (type == "chlist") {
            // Channels until an empty name, each a name and 16 bytes.
            for (;;) {
                if (read_name().empty()) break;
                claim(name, 16);
                skip(16);
                channels_++;
            }
        } else if (type == "preview") {
            claim(name, 8);
            const int64_t w = uint32_t(read_int()), h = uint32_t(read_int());
            claim(name, w * h * 4);
            skip(w * h * 4);
        } else if (type == "stringvector") {
            claim(name, size);
            const int64_t end = int64_t(in_.tellg()) + size;
            while (int64_t(in_.tellg()) < end) {
                const int64_t n = read_int();
                if (n < 0 || n > end - int64_t(in_.tellg())) claim(name, n < 0 ? -1 : size_);
                skip(n);
            }
        } else if (type == "idmanifest") {
            // Compressed, with a declared uncompressed size; we have no use for it.
            fail("ID manifests are not supported");
        } else {
            // string, floatvector and types OpenEXR does not know: `size` bytes.
            claim(name, size);
            skip(size);
        }
    }

    const std::string& path_;
    std::ifstream in_;
    int64_t size_ = 0;
    int64_t window_pixels_ = 0;
    int64_t channels_ = 0;
    int64_t tile_w_ = 0, tile_h_ = 0, levels_ = 1;
    uint64_t max_tile_pixels_ = 0; // over every part
};

void check_header_sizes(const std::string& path) { HeaderScan(path).run(); }

struct ChannelGroup {
    std::vector<std::string> channels;      // short names, canonical order
    std::vector<std::string> full_names;    // as in the file, same order
};

ExrFile read_opened(const std::string& path, Imf::InputFile& file) {
    const Imf::Header& header = file.header();
    const Imath::Box2i window = header.dataWindow();
    const int64_t width = int64_t(window.max.x) - window.min.x + 1;
    const int64_t height = int64_t(window.max.y) - window.min.y + 1;
    // Guards against corrupt headers turning into huge allocations.
    constexpr int64_t max_side = 1 << 20;
    if (width <= 0 || height <= 0 || width > max_side || height > max_side ||
        width * height > (int64_t(1) << 30)) {
        input_error(path, "unsupported data window size " + std::to_string(width) + "x" +
                              std::to_string(height));
    }

    bool has_r = false, has_g = false, has_b = false;
    std::map<std::string, ChannelGroup> groups;
    std::set<std::string> sum_channels;
    for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
        const std::string name = it.name();
        if (it.channel().xSampling != 1 || it.channel().ySampling != 1) {
            input_error(path, "subsampled channel '" + name + "' is not supported");
        }
        if (is_sum_channel(name)) {
            if (it.channel().type != Imf::UINT)
                input_error(path, "channel '" + name + "' holds exact sums but is not UINT");
            sum_channels.insert(name);
            continue;
        }
        if (name == "R" || name == "G" || name == "B") {
            has_r |= name == "R";
            has_g |= name == "G";
            has_b |= name == "B";
            continue;
        }
        size_t dot = name.rfind('.');
        std::string layer = dot == std::string::npos ? "" : name.substr(0, dot);
        std::string channel = dot == std::string::npos ? name : name.substr(dot + 1);
        // "N." (no channel) or ".X" (no layer) cannot be told apart from other channels when
        // written back as "<layer>.<channel>" (found by fuzz_exr: merge wrote "NX." and
        // failed with an internal error).
        if (channel.empty() || (dot != std::string::npos && layer.empty()))
            input_error(path, "channel '" + name + "' has an empty " +
                                  (channel.empty() ? "name after" : "layer name before") +
                                  " its '.'");
        ChannelGroup& group = groups[layer];
        group.channels.push_back(channel);
        group.full_names.push_back(name);
    }
    if (!has_r || !has_g || !has_b) {
        input_error(path, "missing channel(s)" + std::string(has_r ? "" : " R") +
                              (has_g ? "" : " G") + (has_b ? "" : " B") +
                              "; an RGB image is required");
    }

    ExrFile out;
    const Imath::Box2i display = header.displayWindow();
    // In 64 bits: a corrupt header may hold windows whose differences overflow an int.
    const int64_t frame_w = int64_t(display.max.x) - display.min.x + 1;
    const int64_t frame_h = int64_t(display.max.y) - display.min.y + 1;
    const int64_t offset_x = int64_t(window.min.x) - display.min.x;
    const int64_t offset_y = int64_t(window.min.y) - display.min.y;
    if (frame_w <= 0 || frame_h <= 0 || frame_w > max_side || frame_h > max_side ||
        std::abs(offset_x) > max_side || std::abs(offset_y) > max_side) {
        input_error(path, "unsupported display window");
    }
    out.placement.frame_width = uint32_t(frame_w);
    out.placement.frame_height = uint32_t(frame_h);
    out.placement.x = int32_t(offset_x);
    out.placement.y = int32_t(offset_y);
    size_t channels = 3 + sum_channels.size();
    for (const auto& group : groups)
        channels += group.second.channels.size();
    std::optional<FilmKind> film_kind;
    if (!sum_channels.empty()) {
        auto kind = header.findTypedAttribute<Imf::StringAttribute>("lantern:film");
        if (!kind)
            input_error(path, "has exact-sum channels (sums.*) but no lantern:film attribute");
        film_kind = parse_film_kind(kind->value());
        if (!film_kind)
            input_error(path, "lantern:film is '" + kind->value() +
                                  "', not radiance, path or path+steps");
        std::set<std::string> expected;
        for (uint32_t c = 0; c < film_channels(*film_kind); ++c)
            for (int w = 0; w < 4; ++w) expected.insert(sum_channel_name(c, w));
        if (expected != sum_channels)
            input_error(path, "its exact-sum channels are not the " +
                                  std::to_string(expected.size()) + " of a '" + kind->value() +
                                  "' film (sums.00wl to " + *expected.rbegin() + "), but " +
                                  std::to_string(sum_channels.size()) + " others");
    }
    check_memory_budget(uint64_t(width) * uint64_t(height) * channels * float_size,
                        "reading its " + std::to_string(width) + "x" + std::to_string(height) +
                            " data window of " + std::to_string(channels) + " channels",
                        path);
    out.rgb = make_image(uint32_t(width), uint32_t(height));
    Imf::FrameBuffer frame;
    const size_t rgb_row = 3 * float_size * size_t(width);
    const char* rgb_names[3] = {"R", "G", "B"};
    for (int c = 0; c < 3; ++c) {
        frame.insert(rgb_names[c], Imf::Slice::Make(Imf::FLOAT, out.rgb.rgb.data() + c, window,
                                                    3 * float_size, rgb_row));
    }

    out.layers.reserve(groups.size());
    for (auto& [layer_name, group_binding] : groups) {
        // C++17 lambdas cannot capture structured bindings (clang refuses).
        ChannelGroup& group = group_binding;
        // Sort the (short, full) name pairs together into canonical order.
        std::vector<size_t> order(group.channels.size());
        for (size_t i = 0; i < order.size(); ++i) order[i] = i;
        std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
            return channel_before(group.channels[a], group.channels[b]);
        });
        ImageLayer layer;
        layer.name = layer_name;
        std::vector<std::string> full_names;
        for (size_t i : order) {
            layer.channels.push_back(group.channels[i]);
            full_names.push_back(group.full_names[i]);
        }
        out.layers.push_back(std::move(layer));
        group.full_names = std::move(full_names);
    }
    // Slices point into layer data, so insert them only once out.layers stops growing.
    size_t layer_index = 0;
    for (auto& [layer_name, group] : groups) {
        ImageLayer& layer = out.layers[layer_index++];
        const size_t n = layer.channels.size();
        layer.data.assign(n * size_t(width) * size_t(height), 0.0f);
        for (size_t c = 0; c < n; ++c) {
            frame.insert(group.full_names[c],
                         Imf::Slice::Make(Imf::FLOAT, layer.data.data() + c, window,
                                          n * float_size, n * float_size * size_t(width)));
        }
    }

    if (film_kind) {
        out.film = make_film(*film_kind, uint32_t(width), uint32_t(height));
        const uint32_t n = film_channels(*film_kind);
        const size_t pixel = n * sizeof(glm::i64vec2);
        for (uint32_t c = 0; c < n; ++c)
            for (int w = 0; w < 4; ++w)
                frame.insert(sum_channel_name(c, w),
                             Imf::Slice::Make(Imf::UINT,
                                              reinterpret_cast<char*>(out.film->sums.data() + c) +
                                                  4 * w,
                                              window, pixel, pixel * size_t(width)));
    }
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);

    for (auto it = header.begin(); it != header.end(); ++it) {
        const Imf::Attribute& attribute = it.attribute();
        if (auto* s = dynamic_cast<const Imf::StringAttribute*>(&attribute)) {
            // The film's kind belongs to its channels: out.film has it.
            if (std::string(it.name()) != "lantern:film") out.meta.strings[it.name()] = s->value();
        } else if (auto* i = dynamic_cast<const Imf::IntAttribute*>(&attribute)) {
            out.meta.ints[it.name()] = i->value();
        }
    }
    return out;
}

} // namespace

void write_exr(const std::string& path, const Image& rgb,
               const std::vector<ImageLayer>& extra_layers, const ImageMetadata& meta,
               const FramePlacement& placement, const ExactFilm* film) {
    check_image(rgb, "EXR image for " + path);
    if (film && (film->width != rgb.width || film->height != rgb.height ||
                 film->sums.size() != film->pixel_count() * film_channels(film->kind)))
        throw std::invalid_argument("the exact sums for " + path + " are not of its image's size");
    for (const ImageLayer& layer : extra_layers)
        for (const std::string& c : layer.channels)
            if (is_sum_channel(full_channel_name(layer, c)))
                throw std::invalid_argument("EXR channel '" + full_channel_name(layer, c) +
                                            "' for " + path + " takes the exact sums' name");
    if (rgb.width == 0 || rgb.height == 0) {
        throw std::invalid_argument("cannot write an empty image to " + path);
    }
    if (rgb.width > uint32_t(std::numeric_limits<int>::max()) ||
        rgb.height > uint32_t(std::numeric_limits<int>::max())) {
        throw std::invalid_argument("image too large for OpenEXR: " + path);
    }
    check_layers(rgb, extra_layers);

    const uint32_t frame_w = placement.frame_width ? placement.frame_width : rgb.width;
    const uint32_t frame_h = placement.frame_height ? placement.frame_height : rgb.height;
    if (placement.x < 0 || placement.y < 0 || uint64_t(placement.x) + rgb.width > frame_w ||
        uint64_t(placement.y) + rgb.height > frame_h || frame_w > uint32_t(INT32_MAX) ||
        frame_h > uint32_t(INT32_MAX)) {
        throw std::invalid_argument("EXR image for " + path + " does not lie inside its frame");
    }
    const Imath::Box2i display(Imath::V2i(0, 0), Imath::V2i(int(frame_w) - 1, int(frame_h) - 1));
    const Imath::Box2i data(Imath::V2i(placement.x, placement.y),
                            Imath::V2i(placement.x + int(rgb.width) - 1,
                                       placement.y + int(rgb.height) - 1));
    Imf::Header header(display, data);
    header.compression() = Imf::ZIP_COMPRESSION;
    header.lineOrder() = Imf::INCREASING_Y;
    add_metadata(header, meta);

    Imf::FrameBuffer frame;
    const size_t width = rgb.width;
    std::vector<std::vector<float>> scratch(1 + extra_layers.size());
    const float* rgb_data = finite_view(rgb.rgb, scratch[0]);
    const char* rgb_names[3] = {"R", "G", "B"};
    for (int c = 0; c < 3; ++c) {
        header.channels().insert(rgb_names[c], Imf::Channel(Imf::FLOAT));
        frame.insert(rgb_names[c], Imf::Slice::Make(Imf::FLOAT, as_slice_base(rgb_data + c), data,
                                                    3 * float_size, 3 * float_size * width));
    }
    for (size_t l = 0; l < extra_layers.size(); ++l) {
        const ImageLayer& layer = extra_layers[l];
        const float* values = finite_view(layer.data, scratch[l + 1]);
        const size_t n = layer.channels.size();
        for (size_t c = 0; c < n; ++c) {
            const std::string name = full_channel_name(layer, layer.channels[c]);
            header.channels().insert(name, Imf::Channel(Imf::FLOAT));
            frame.insert(name, Imf::Slice::Make(Imf::FLOAT, as_slice_base(values + c), data,
                                                n * float_size, n * float_size * width));
        }
    }

    if (film) {
        header.insert("lantern:film", Imf::StringAttribute(film_kind_name(film->kind)));
        const uint32_t n = film_channels(film->kind);
        const size_t pixel = n * sizeof(glm::i64vec2);
        for (uint32_t c = 0; c < n; ++c)
            for (int w = 0; w < 4; ++w) {
                const std::string name = sum_channel_name(c, w);
                header.channels().insert(name, Imf::Channel(Imf::UINT));
                frame.insert(name, Imf::Slice::Make(
                                       Imf::UINT,
                                       reinterpret_cast<const char*>(film->sums.data() + c) + 4 * w,
                                       data, pixel, pixel * width));
            }
    }

    write_atomically(path, [&](const std::string& temp_path) {
        try {
            // Scoped so that the destructor finishes the file (offset table) before the
            // rename makes it visible.
            Imf::OutputFile file(temp_path.c_str(), header);
            file.setFrameBuffer(frame);
            file.writePixels(int(rgb.height));
        } catch (const std::exception& e) {
            throw std::runtime_error("cannot write OpenEXR file " + path + ": " + e.what());
        }
    });
}

void check_exr_header(const std::string& path) {
    check_readable(path);
    check_header_sizes(path);
}

ExrFile read_exr(const std::string& path) {
    check_exr_header(path);
    try {
        Imf::InputFile file(path.c_str());
        return read_opened(path, file);
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        input_error(path, std::string("cannot read OpenEXR file: ") + e.what());
    }
}

} // namespace lantern
