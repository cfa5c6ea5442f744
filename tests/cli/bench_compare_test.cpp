// `lantern bench compare`: which changes are flagged (beyond the two runs' spreads together,
// any change of a figure that does not vary, never one timed once), which way (rates and
// ratios better higher, times lower), rows in one file only, --strict, and bad files.
#include "cli_support.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <sstream>

using namespace lantern::test;
namespace fs = std::filesystem;

namespace {

std::string row(const std::string& scene, const std::string& metric, double value, const std::string& unit,
                const std::string& spread) {
    std::ostringstream s;
    s << R"({"section": "traversal", "scene": ")" << scene << R"(", "metric": ")" << metric
      << R"(", "variant": "gpu", "value": )" << value << R"(, "unit": ")" << unit << R"(", "spread": )" << spread
      << "}";
    return s.str();
}

void write_report(const fs::path& path, const std::vector<std::string>& rows) {
    std::ofstream f(path);
    f << R"({"date": "2026-12-21", "commit": "abc", "device": "llvmpipe", "rows": [)";
    for (size_t i = 0; i < rows.size(); ++i)
        f << (i ? ",\n" : "\n") << rows[i];
    f << "]}\n";
}

// The verdict column of the line that names `scene` ("" when it has none).
std::string verdict_of(const std::string& output, const std::string& scene) {
    std::istringstream lines(output);
    for (std::string line; std::getline(lines, line);)
        if (line.find(scene + " |") != std::string::npos) {
            for (const char* v : {"WORSE", "BETTER", "CHANGED", "only in old", "only in new"})
                if (line.find(v) != std::string::npos) return v;
            return "";
        }
    return "missing";
}

} // namespace

TEST_CASE("cli: bench compare flags what moved beyond the runs' spread, and which way", "[cli][bench]") {
    const fs::path dir = temp_dir("bench-compare");
    // spread 0.05: the runs spanned ±5 % of the median.
    write_report(dir / "old.json", {row("noise", "Mrays/s", 100, "Mrays/s", "0.05"),
                                    row("slower", "Mrays/s", 100, "Mrays/s", "0.02"),
                                    row("faster", "build ms", 10, "ms", "0.01"),
                                    row("count", "nodes", 1000, "", "0"),
                                    row("same count", "nodes", 1000, "", "0"),
                                    row("once", "total s", 2, "s", "null"),
                                    row("gone", "Mrays/s", 5, "Mrays/s", "0.1")});
    write_report(dir / "new.json", {row("noise", "Mrays/s", 92, "Mrays/s", "0.04"),   // 8 % < 5 + 3.7
                                    row("slower", "Mrays/s", 95, "Mrays/s", "0.02"),  // 5 % > 2 + 1.9
                                    row("faster", "build ms", 9, "ms", "0.01"),
                                    row("count", "nodes", 1001, "", "0"),
                                    row("same count", "nodes", 1000, "", "0"),
                                    row("once", "total s", 4, "s", "null"),
                                    row("added", "Mrays/s", 5, "Mrays/s", "0.1")});
    const std::string files = quoted(dir / "old.json") + " " + quoted(dir / "new.json");
    RunResult r = run_lantern("bench compare " + files);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK(verdict_of(r.output, "noise") == "");
    CHECK(verdict_of(r.output, "slower") == "WORSE");
    CHECK(verdict_of(r.output, "faster") == "BETTER");
    CHECK(verdict_of(r.output, "count") == "CHANGED");
    CHECK(verdict_of(r.output, "same count") == "");
    CHECK(verdict_of(r.output, "once") == "");
    CHECK(verdict_of(r.output, "gone") == "only in old");
    CHECK(verdict_of(r.output, "added") == "only in new");
    CHECK_THAT(r.output, Catch::Contains("-5.0 %") && Catch::Contains("one run"));
    CHECK_THAT(r.output, Catch::Contains("1 worse, 1 better, 1 changed beyond the runs' spread"));
    // --strict fails on a figure that got worse, and --flagged leaves out the rest.
    r = run_lantern("bench compare --strict --flagged " + files);
    CHECK(r.exit_code == 1);
    CHECK(verdict_of(r.output, "noise") == "missing");
    CHECK(verdict_of(r.output, "slower") == "WORSE");
    r = run_lantern("bench compare --strict " + quoted(dir / "new.json") + " " + quoted(dir / "new.json"));
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.output, Catch::Contains("0 worse, 0 better, 0 changed"));
}

TEST_CASE("cli: bench --json records each figure's spread, and compares with itself unflagged", "[cli][bench]") {
    const fs::path dir = temp_dir("bench-spread");
    const fs::path json = dir / "bvh.json";
    // --quick times once: the timed figures' spread is unknown (null), a count's is 0.
    RunResult r = run_lantern("bench --only bvh --quick --json " + quoted(json));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    std::ifstream f(json);
    std::stringstream text;
    text << f.rdbuf();
    CHECK(std::regex_search(text.str(), std::regex(R"("metric": "build ms",\s*"scene": "[^"]*",\s*"section": "bvh",\s*"spread": null,)")));
    CHECK(std::regex_search(text.str(), std::regex(R"("metric": "nodes",\s*"scene": "[^"]*",\s*"section": "bvh",\s*"spread": 0\.0,)")));
    r = run_lantern("bench compare " + quoted(json) + " " + quoted(json));
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.output, Catch::Contains("0 worse, 0 better, 0 changed"));
}

TEST_CASE("cli: bench compare refuses files that are not bench reports, naming the place", "[cli][bench][errors]") {
    const fs::path dir = temp_dir("bench-compare-bad");
    {
        std::ofstream(dir / "broken.json") << "{\"rows\": [\n  {\"value\": 1,,}\n]}\n";
        std::ofstream(dir / "norows.json") << "{\"date\": \"x\"}\n";
        std::ofstream(dir / "novalue.json")
            << R"({"rows": [{"section": "a", "scene": "b", "metric": "c", "variant": "d", "unit": "ms"}]})";
    }
    write_report(dir / "ok.json", {row("x", "Mrays/s", 1, "Mrays/s", "0")});
    RunResult r = run_lantern("bench compare " + quoted(dir / "broken.json") + " " + quoted(dir / "ok.json"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("broken.json:2:") && Catch::Contains("not JSON"));
    r = run_lantern("bench compare " + quoted(dir / "ok.json") + " " + quoted(dir / "norows.json"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("norows.json") && Catch::Contains("no \"rows\" array"));
    r = run_lantern("bench compare " + quoted(dir / "novalue.json") + " " + quoted(dir / "ok.json"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("novalue.json") && Catch::Contains("rows[0].value"));
    r = run_lantern("bench compare " + quoted(dir / "missing.json") + " " + quoted(dir / "ok.json"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("missing.json") && Catch::Contains("cannot open"));
}
