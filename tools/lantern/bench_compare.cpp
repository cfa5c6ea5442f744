// `lantern bench compare`: rows are matched by section, scene, metric and variant. A figure
// is flagged when the ranges its runs spanned in the two files do not overlap: |new − old|
// > old × old spread + new × new spread (BenchRow::spread, the runs' relative half-range).
// A figure that does not vary (spread 0: counts, sizes) is flagged on any change; one timed
// once (spread null), or from a file written before spreads were recorded, is shown and
// never flagged. Whether a change is better or worse follows the unit: rates ("/s") and
// ratios ("×") are better higher, times ("ms", "s") lower; other units are "changed".
#include "bench_compare.h"

#include "core/error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>
#include <vector>

namespace lantern::cli {

namespace {

struct Figure {
    double value = 0.0;
    double spread = -1.0; // < 0: unknown (one run, or an older file)
    std::string unit;
};

using Key = std::tuple<std::string, std::string, std::string, std::string>; // section, scene, metric, variant

struct Report {
    std::string path, commit, date, device;
    std::vector<Key> order;
    std::map<Key, Figure> figures;
};

Report read_report(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", 0, 0, "cannot open file");
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(s);
    } catch (const nlohmann::json::parse_error& e) {
        const size_t at = std::min<size_t>(e.byte > 0 ? e.byte - 1 : 0, s.size());
        const int line = 1 + int(std::count(s.begin(), s.begin() + ptrdiff_t(at), '\n'));
        const size_t line_start = s.rfind('\n', at == 0 ? 0 : at - 1);
        const int column = int(at - (line_start == std::string::npos ? 0 : line_start + 1)) + 1;
        throw InputError(path, "", line, column, "not JSON (a `lantern bench --json` file was expected)");
    }
    if (!j.is_object() || !j.contains("rows") || !j["rows"].is_array())
        throw InputError(path, "", 0, 0, "not a `lantern bench --json` report: it has no \"rows\" array");
    Report r;
    r.path = path;
    auto text_of = [&](const nlohmann::json& o, const char* key) {
        return o.contains(key) && o[key].is_string() ? o[key].get<std::string>() : std::string();
    };
    r.commit = text_of(j, "commit");
    r.date = text_of(j, "date");
    r.device = text_of(j, "device");
    const nlohmann::json& rows = j["rows"];
    for (size_t i = 0; i < rows.size(); ++i) {
        const std::string where = "rows[" + std::to_string(i) + "]";
        const nlohmann::json& row = rows[i];
        if (!row.is_object()) throw InputError(path, where, 0, 0, "expected an object");
        for (const char* key : {"section", "scene", "metric", "variant", "unit"})
            if (!row.contains(key) || !row[key].is_string())
                throw InputError(path, where + "." + key, 0, 0, "expected a string");
        if (!row.contains("value") || !row["value"].is_number())
            throw InputError(path, where + ".value", 0, 0, "expected a number");
        Figure f;
        f.value = row["value"].get<double>();
        f.unit = row["unit"].get<std::string>();
        if (row.contains("spread") && !row["spread"].is_null()) {
            if (!row["spread"].is_number() || !(row["spread"].get<double>() >= 0.0 || row["spread"].get<double>() == -1.0))
                throw InputError(path, where + ".spread", 0, 0, "expected a number ≥ 0 or null");
            f.spread = row["spread"].get<double>();
        }
        Key k{row["section"].get<std::string>(), row["scene"].get<std::string>(), row["metric"].get<std::string>(),
              row["variant"].get<std::string>()};
        if (r.figures.emplace(k, f).second) r.order.push_back(k);
    }
    return r;
}

// +1 when higher is better, -1 when lower is, 0 when neither.
int better_direction(const std::string& unit) {
    if (unit.find("/s") != std::string::npos || unit.find("/cpu-s") != std::string::npos || unit == "×") return 1;
    if (unit == "ms" || unit == "s") return -1;
    return 0;
}

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return buf;
}

std::string percent(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%+.1f %%", v);
    return buf;
}

} // namespace

int run_bench_compare(const BenchCompareOptions& options) {
    const Report a = read_report(options.old_path), b = read_report(options.new_path);
    std::printf("old: %s (commit %s, %s, %s)\nnew: %s (commit %s, %s, %s)\n", a.path.c_str(),
                a.commit.c_str(), a.date.c_str(), a.device.c_str(), b.path.c_str(), b.commit.c_str(),
                b.date.c_str(), b.device.c_str());
    if (a.device != b.device)
        std::printf("warning: the files come from different devices; their figures do not compare\n");
    struct Line {
        std::string section, label, old_value, new_value, change, spread, verdict;
    };
    std::vector<Line> lines;
    int worse = 0, better = 0, changed = 0, unflagged = 0;
    for (const Key& k : a.order) {
        const auto& [section, scene, metric, variant] = k;
        const std::string label = scene + " | " + metric + " | " + variant;
        const Figure& o = a.figures.at(k);
        auto it = b.figures.find(k);
        if (it == b.figures.end()) {
            lines.push_back({section, label, number(o.value), "-", "", "", "only in old"});
            continue;
        }
        const Figure& n = it->second;
        const double delta = n.value - o.value;
        const std::string change = o.value != 0.0 ? percent(100.0 * delta / std::abs(o.value)) : (delta == 0.0 ? "0" : "new ≠ 0");
        std::string spread, verdict;
        bool flagged = false;
        if (o.spread < 0.0 || n.spread < 0.0) {
            spread = "one run";
        } else {
            const double allowed = std::abs(o.value) * o.spread + std::abs(n.value) * n.spread;
            char buf[48];
            std::snprintf(buf, sizeof buf, "±%.1f / ±%.1f %%", 100.0 * o.spread, 100.0 * n.spread);
            spread = buf;
            flagged = allowed > 0.0 ? std::abs(delta) > allowed
                                    : std::abs(delta) > 1e-12 * std::max(std::abs(o.value), std::abs(n.value));
        }
        if (flagged) {
            const int dir = better_direction(o.unit) * (delta > 0.0 ? 1 : -1);
            verdict = dir > 0 ? "BETTER" : dir < 0 ? "WORSE" : "CHANGED";
            (dir > 0 ? better : dir < 0 ? worse : changed) += 1;
        } else {
            ++unflagged;
        }
        if (!options.flagged_only || flagged)
            lines.push_back({section, label, number(o.value) + " " + o.unit, number(n.value) + " " + n.unit, change,
                             spread, verdict});
    }
    for (const Key& k : b.order)
        if (!a.figures.count(k)) {
            const auto& [section, scene, metric, variant] = k;
            lines.push_back({section, scene + " | " + metric + " | " + variant, "-",
                             number(b.figures.at(k).value), "", "", "only in new"});
        }
    size_t w[6] = {7, 6, 3, 3, 6, 6};
    for (const Line& l : lines) {
        w[0] = std::max(w[0], l.section.size());
        w[1] = std::max(w[1], l.label.size());
        w[2] = std::max(w[2], l.old_value.size());
        w[3] = std::max(w[3], l.new_value.size());
        w[4] = std::max(w[4], l.change.size());
        w[5] = std::max(w[5], l.spread.size());
    }
    std::printf("%-*s  %-*s  %*s  %*s  %*s  %-*s  %s\n", int(w[0]), "section", int(w[1]), "figure", int(w[2]),
                "old", int(w[3]), "new", int(w[4]), "change", int(w[5]), "spread", "");
    for (const Line& l : lines)
        std::printf("%-*s  %-*s  %*s  %*s  %*s  %-*s  %s\n", int(w[0]), l.section.c_str(), int(w[1]), l.label.c_str(),
                    int(w[2]), l.old_value.c_str(), int(w[3]), l.new_value.c_str(), int(w[4]), l.change.c_str(),
                    int(w[5]), l.spread.c_str(), l.verdict.c_str());
    std::printf("%d worse, %d better, %d changed beyond the runs' spread; %d within it or timed once\n", worse,
                better, changed, unflagged);
    return options.strict && worse > 0 ? 1 : 0;
}

} // namespace lantern::cli
