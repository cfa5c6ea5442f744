// lantern: the command-line renderer. Subcommands: render, merge, assemble, diff, farm,
// mesh-info, devices, bench.
#include "commands.h"

#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
    CLI::App app{"Lantern: a GPU path tracer in Vulkan compute shaders, checked against an "
                 "Embree CPU reference.\nExit codes: 0 success, 1 device or internal error, "
                 "2 bad input (scene, model, image, option), 3 `diff` over its threshold, "
                 "130 interrupted (the image so far is written)."};
    app.footer("Environment: LANTERN_DEVICE picks the Vulkan device, LANTERN_VALIDATION=1 turns on "
               "the validation layer, LANTERN_SHADER_CACHE=DIR|off places or disables the "
               "compiled-kernel cache, LANTERN_MEMORY_BUDGET=SIZE (512M, 4G; default a quarter "
               "of this machine's memory) is the most an input may make Lantern allocate: "
               "larger scene documents, images, EXR data windows and assembled frames are "
               "refused (exit 2).");
    app.require_subcommand(1);
    app.set_help_all_flag("--help-all", "Print the help of every subcommand");
    lantern::cli::CliArgs args;
    lantern::cli::add_render_command(app, args.render);
    lantern::cli::add_merge_command(app, args.merge);
    lantern::cli::add_assemble_command(app, args.assemble);
    lantern::cli::add_diff_command(app, args.diff);
    lantern::cli::add_farm_command(app, args.farm);
    lantern::cli::add_mesh_info_command(app, args.mesh_info);
    lantern::cli::add_bench_command(app, args.bench);
    lantern::cli::add_devices_command(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return lantern::cli::kExitBadInput;
    }
    return lantern::cli::run_selected(app, args);
}
