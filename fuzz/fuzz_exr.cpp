// Fuzzes the EXR inputs of `lantern merge`, `lantern assemble` and `lantern diff`: the input
// is read as a render with its layers, metadata and frame placement (read_exr, as
// read_exr_inputs does for the CLI), then goes through the code those commands run on what
// they read: merged with itself, assembled as the only part of its frame (with and without
// gaps allowed), compared with itself (statistics and FLIP), and the merged and assembled
// results written back out as the commands write their output. Any input must give a
// result or an InputError; anything else (a crash, another exception) is a bug.
// With LANTERN_FUZZ_VERBOSE set, each step's InputError (or success) is printed, to check
// what a seed reaches: LANTERN_FUZZ_VERBOSE=1 build-fuzz/fuzz/fuzz_exr fuzz/corpus/exr/*
#include "core/error.h"
#include "io/assemble.h"
#include "io/compare.h"
#include "io/exr.h"
#include "io/flip.h"
#include "io/merge.h"

#include "fuzz_support.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

void report(const char* step, const char* outcome) {
    static const bool verbose = std::getenv("LANTERN_FUZZ_VERBOSE") != nullptr;
    if (verbose) std::fprintf(stderr, "fuzz_exr: %s: %s\n", step, outcome);
}

const lantern::fuzz::ScratchDir& scratch() {
    static const lantern::fuzz::ScratchDir dir("exr");
    return dir;
}

const std::string& input_path() {
    static const std::string path = (scratch().path() / "input.exr").string();
    return path;
}

const std::string& output_path() {
    static const std::string path = (scratch().path() / "output.exr").string();
    return path;
}

void merge_with_itself(const lantern::ExrFile& file) {
    std::vector<std::string> warnings;
    const std::vector<lantern::NamedExr> inputs = {{"a.exr", file}, {"b.exr", file}};
    try {
        const lantern::ExrFile merged = lantern::merge_renders(inputs, warnings);
        lantern::write_exr(output_path(), merged.rgb, merged.layers, merged.meta,
                           merged.placement);
        report("merge", "ok");
    } catch (const lantern::InputError& e) {
        report("merge", e.what());
    }
}

void assemble_alone(const std::vector<lantern::NamedExr>& parts, bool allow_gaps) {
    std::vector<std::string> warnings;
    try {
        const lantern::ExrFile frame = lantern::assemble_parts(parts, allow_gaps, warnings);
        lantern::write_exr(output_path(), frame.rgb, frame.layers, frame.meta);
        report(allow_gaps ? "assemble --allow-gaps" : "assemble", "ok");
    } catch (const lantern::InputError& e) {
        report(allow_gaps ? "assemble --allow-gaps" : "assemble", e.what());
    }
}

// The FLIP-like error costs about a thousand operations per pixel (its filters), which the
// fuzzer's instrumentation makes slow: images beyond 2^12 pixels (the corpus holds 16x16
// ones) get the other metrics only, so that large but valid data windows are neither
// reported as hangs nor left to dominate the run.
constexpr uint64_t kMaxFlipPixels = uint64_t(1) << 12;

void diff_with_itself(const lantern::ExrFile& file) {
    lantern::compare_images(file.rgb, file.rgb);
    if (uint64_t(file.rgb.width) * file.rgb.height <= kMaxFlipPixels)
        lantern::flip_error(file.rgb, file.rgb);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string& path = input_path();
    if (!lantern::fuzz::write_input(path, data, size)) return 0;
    lantern::ExrFile file;
    try {
        file = lantern::read_exr(path);
        report("read", "ok");
    } catch (const lantern::InputError& e) {
        report("read", e.what());
        return 0;
    }
    diff_with_itself(file);
    merge_with_itself(file);
    const std::vector<lantern::NamedExr> alone = {{"part.exr", std::move(file)}};
    assemble_alone(alone, false);
    assemble_alone(alone, true);
    return 0;
}
