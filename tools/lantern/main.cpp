// lantern: the command-line renderer. Subcommands: render, devices.
#include "commands.h"

#include "core/error.h"

#include <CLI/CLI.hpp>

#include <cstdio>

int main(int argc, char** argv) {
    CLI::App app{"Lantern: a GPU path tracer in Vulkan compute shaders, checked against an "
                 "Embree CPU reference.\nExit codes: 0 success, 1 device or internal error, "
                 "2 bad input (scene, model, option)."};
    app.require_subcommand(1);
    app.set_help_all_flag("--help-all", "Print the help of every subcommand");
    lantern::cli::RenderArgs render_args;
    lantern::cli::add_render_command(app, render_args);
    lantern::cli::BenchArgs bench_args;
    lantern::cli::add_bench_command(app, bench_args);
    lantern::cli::add_devices_command(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return 2;
    }
    return lantern::cli::run_selected(app, render_args, bench_args);
}
