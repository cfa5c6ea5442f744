// `lantern merge`: separate runs of one frame, weighted by their sample counts.
#include "commands.h"
#include "image_inputs.h"

#include "core/error.h"
#include "io/merge.h"

#include <cstdio>

namespace lantern::cli {

void add_merge_command(CLI::App& app, MergeArgs& a) {
    CLI::App* m = app.add_subcommand(
        "merge", "Merge renders of the same frame into one, weighting each by its sample count "
                 "(lantern:spp): runs of 8 spp at --seed-offset 0 and 8 equal one 16 spp run, bit for "
                 "bit when they were rendered with --sums, to float rounding otherwise");
    m->add_option("inputs", a.inputs, "Two or more EXR files written by lantern render")
        ->required()
        ->expected(2, 1 << 20);
    m->add_option("-o,--output", a.output, "The merged EXR")->required();
    m->add_flag("--sums", a.sums,
                "Also store the merged exact sums, when every input has them, for later merges");
    m->add_flag("-q,--quiet", a.quiet, "No summary (warnings still appear)");
}

int run_merge(const MergeArgs& a) {
    require_exr_output(a.output, "-o");
    std::vector<NamedExr> inputs = read_exr_inputs(a.inputs);
    std::vector<std::string> warnings;
    ExrFile merged = merge_renders(inputs, warnings);
    print_warnings(warnings);
    if (a.sums && !merged.film)
        throw InputError("--sums: not every input has exact sums of one kind (lantern render "
                         "--sums), so the merge has none to store");
    write_exr(a.output, merged.rgb, merged.layers, merged.meta, merged.placement,
              a.sums ? &*merged.film : nullptr);
    if (!a.quiet)
        std::fprintf(stderr, "lantern: merged %zu renders, %lld spp in all: wrote %s\n",
                     inputs.size(),
                     static_cast<long long>(find_int(merged.meta, "lantern:spp").value_or(0)),
                     a.output.c_str());
    return kExitOk;
}

} // namespace lantern::cli
