// The memory budget (core/memory_budget.h): sizes as users write them, the message of a
// refusal, and the default a quarter of the machine's memory.
#include "core/error.h"
#include "core/memory_budget.h"

#include <catch2/catch.hpp>

#include <unistd.h>

using namespace lantern;

TEST_CASE("memory budget: sizes parse with K, M, G and T suffixes, and nothing else") {
    uint64_t b = 0;
    CHECK((parse_byte_size("123", b) && b == 123));
    CHECK((parse_byte_size("64K", b) && b == (uint64_t(64) << 10)));
    CHECK((parse_byte_size("512m", b) && b == (uint64_t(512) << 20)));
    CHECK((parse_byte_size("4G", b) && b == (uint64_t(4) << 30)));
    CHECK((parse_byte_size("2GiB", b) && b == (uint64_t(2) << 30)));
    CHECK((parse_byte_size("1TB", b) && b == (uint64_t(1) << 40)));
    for (const char* bad : {"", "G", "-1", "1.5G", "12 G", "1X", "1GG", "99999999999999999999",
                            "20000000000T"})
        CHECK_FALSE(parse_byte_size(bad, b));
}

TEST_CASE("memory budget: bytes print in binary units") {
    CHECK(format_bytes(100) == "100 bytes");
    CHECK(format_bytes(12 * 1024) == "12 KiB");
    CHECK(format_bytes(uint64_t(384) << 20) == "384 MiB");
    CHECK(format_bytes(uint64_t(3) << 29) == "1.5 GiB");
    CHECK(format_bytes(uint64_t(16) << 40) == "16 TiB");
}

TEST_CASE("memory budget: the default is a quarter of physical memory, and a refusal names the "
          "file, the need and the budget") {
    set_memory_budget(0);
    const uint64_t physical = uint64_t(sysconf(_SC_PHYS_PAGES)) * uint64_t(sysconf(_SC_PAGE_SIZE));
    if (!std::getenv("LANTERN_MEMORY_BUDGET")) {
        // Lower only where an address-space limit is set.
        CHECK(memory_budget() <= physical / 4);
        CHECK(memory_budget() >= physical / 4 - 4096);
    }
    set_memory_budget(uint64_t(64) << 20);
    CHECK_NOTHROW(check_memory_budget(uint64_t(64) << 20, "x", "f"));
    try {
        check_memory_budget((uint64_t(64) << 20) + 1, "decoding the image", "big.png", "textures.t");
        FAIL("no refusal");
    } catch (const InputError& e) {
        CHECK(std::string(e.what()) ==
              "big.png: at textures.t: decoding the image needs 64 MiB, more than the memory "
              "budget of 64 MiB (set by the program)");
    }
    set_memory_budget(0);
}
