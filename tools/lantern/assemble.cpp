// `lantern assemble`: a frame from the crops or tiles it was rendered in.
#include "commands.h"
#include "image_inputs.h"

#include "io/assemble.h"

#include <cstdio>

namespace lantern::cli {

void add_assemble_command(CLI::App& app, AssembleArgs& a) {
    CLI::App* s = app.add_subcommand(
        "assemble", "Put a frame together from parts rendered with --crop or --tile (each EXR "
                    "knows its place in the frame)");
    s->add_option("parts", a.inputs, "EXR files of the parts")->required();
    s->add_option("-o,--output", a.output, "The whole frame as EXR")->required();
    s->add_flag("--allow-gaps", a.allow_gaps,
                "Leave pixels no part covers black instead of failing");
    s->add_flag("-q,--quiet", a.quiet, "No summary (warnings still appear)");
}

int run_assemble(const AssembleArgs& a) {
    require_exr_output(a.output, "-o");
    std::vector<NamedExr> parts = read_exr_inputs(a.inputs);
    std::vector<std::string> warnings;
    ExrFile frame = assemble_parts(parts, a.allow_gaps, warnings);
    print_warnings(warnings);
    write_exr(a.output, frame.rgb, frame.layers, frame.meta);
    if (!a.quiet)
        std::fprintf(stderr, "lantern: assembled %zu parts into %ux%u: wrote %s\n", parts.size(),
                     frame.rgb.width, frame.rgb.height, a.output.c_str());
    return kExitOk;
}

} // namespace lantern::cli
