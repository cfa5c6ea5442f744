// `lantern bench compare OLD.json NEW.json`: every figure two `bench --json` files share,
// with its change, flagged where it moved by more than the runs' own spread.
#pragma once

#include <string>

namespace lantern::cli {

struct BenchCompareOptions {
    std::string old_path, new_path;
    bool strict = false;        // exit 1 when a figure got worse beyond the spread
    bool flagged_only = false;  // print only the flagged figures (and those in one file only)
};

// Prints the comparison; returns the exit code (0, or 1 under `strict` with a figure worse).
// Throws InputError for a file that cannot be read or is not a bench report.
int run_bench_compare(const BenchCompareOptions& options);

} // namespace lantern::cli
