#include "core/error.h"
#include "io/atomic_file.h"
#include "support.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace lantern;

namespace {

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

size_t entries_in(const std::string& dir) {
    return size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

} // namespace

TEST_CASE("Atomic write replaces the file in one step") {
    const std::string dir = test::temp_dir("atomic-ok");
    const std::string path = dir + "/out.exr";
    std::ofstream(path) << "old";
    std::string seen_temp;
    write_atomically(path, [&](const std::string& temp) {
        seen_temp = temp;
        CHECK(slurp(path) == "old"); // untouched while the new one is written
        std::ofstream(temp) << "new";
    });
    CHECK(slurp(path) == "new");
    CHECK(fs::path(seen_temp).parent_path() == fs::path(dir));
    CHECK(fs::path(seen_temp).extension() == ".exr");
    CHECK(entries_in(dir) == 1);
}

TEST_CASE("Atomic write keeps the old file and no temp file when the writer throws") {
    const std::string dir = test::temp_dir("atomic-throw");
    const std::string path = dir + "/out.png";
    std::ofstream(path) << "precious";
    CHECK_THROWS_WITH(write_atomically(path,
                                       [](const std::string& temp) {
                                           std::ofstream(temp) << "half-writ";
                                           throw std::runtime_error("disk on fire");
                                       }),
                      "disk on fire");
    CHECK(slurp(path) == "precious");
    CHECK(entries_in(dir) == 1);
}

TEST_CASE("Atomic write fails cleanly when the writer produces nothing") {
    const std::string dir = test::temp_dir("atomic-empty");
    CHECK_THROWS_AS(write_atomically(dir + "/out.exr", [](const std::string&) {}),
                    std::runtime_error);
    CHECK(entries_in(dir) == 0);
}

TEST_CASE("Atomic write names a missing output directory") {
    const std::string dir = test::temp_dir("atomic-nodir") + "/renders";
    bool called = false;
    try {
        write_atomically(dir + "/out.exr", [&](const std::string&) { called = true; });
        FAIL("expected an InputError");
    } catch (const InputError& e) {
        CHECK_THAT(e.what(), Catch::Contains(dir));
        CHECK_THAT(e.what(), Catch::Contains("does not exist"));
    }
    CHECK_FALSE(called);
}

TEST_CASE("Temporary paths keep the extension last and never repeat") {
    const std::string a = temporary_path_for("/x/out.exr");
    const std::string b = temporary_path_for("/x/out.exr");
    CHECK(a != b);
    CHECK(fs::path(a).parent_path() == fs::path("/x"));
    CHECK(fs::path(a).extension() == ".exr");
    CHECK_THAT(fs::path(a).filename().string(), Catch::StartsWith("out.tmp-"));
    CHECK(fs::path(temporary_path_for("plain")).parent_path().empty());
}
