#include "io/render_files.h"

#include "io/aov.h"
#include "io/sanitize.h"

namespace lantern {

NonfiniteCounts write_render_files(const RenderFiles& files, Image& beauty,
                                   std::vector<ImageLayer>& layers, ImageMetadata meta) {
    NonfiniteCounts counts;
    counts.beauty = sanitize_nonfinite(beauty.rgb);
    for (ImageLayer& layer : layers)
        counts.layers += sanitize_nonfinite(layer.data);
    layers = conventional_layers(std::move(layers));
    meta.set_int("lantern:nonfinite", int64_t(counts.total()));
    if (!files.exr.empty())
        write_exr(files.exr, beauty, layers, meta, files.placement, files.film);
    if (!files.png.empty()) write_png(files.png, beauty, files.png_options);
    return counts;
}

} // namespace lantern
