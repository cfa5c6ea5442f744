#include "io/aov.h"

#include <algorithm>
#include <cctype>

namespace lantern {
namespace {

struct AovNames {
    Aov kind;
    const char* alias; // what an integrator might call it
    const char* layer; // EXR layer ("" for top-level channels)
    std::vector<std::string> channels;
};

const std::vector<AovNames>& aov_table() {
    static const std::vector<AovNames> table = {
        {Aov::alpha, "alpha", "", {"A"}},
        {Aov::albedo, "albedo", "albedo", {"R", "G", "B"}},
        {Aov::normal, "normal", "N", {"X", "Y", "Z"}},
        {Aov::depth, "depth", "", {"Z"}},
        {Aov::ao, "ao", "", {"ao"}},
        {Aov::steps, "steps", "", {"steps"}},
    };
    return table;
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

} // namespace

ImageLayer make_aov_layer(Aov kind, size_t pixels) {
    for (const AovNames& names : aov_table()) {
        if (names.kind != kind) continue;
        ImageLayer layer{names.layer, names.channels, {}};
        layer.data.assign(pixels * names.channels.size(), 0.0f);
        return layer;
    }
    return {};
}

ImageLayer conventional_layer(ImageLayer layer) {
    std::string name = lower(layer.name);
    if (name == "normals") name = "normal";
    for (const AovNames& names : aov_table()) {
        if (name != names.alias || layer.channels.size() != names.channels.size()) continue;
        // A one-channel layer's channel name says nothing ("depth" as {"value"}); a
        // multi-channel one is renamed only when it is of the expected shape.
        layer.name = names.layer;
        layer.channels = names.channels;
        return layer;
    }
    return layer;
}

std::vector<ImageLayer> conventional_layers(std::vector<ImageLayer> layers) {
    for (ImageLayer& layer : layers)
        layer = conventional_layer(std::move(layer));
    return layers;
}

} // namespace lantern
