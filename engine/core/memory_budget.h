// The memory budget: how much a file or a command-line value may make Lantern allocate
// before it is refused with an InputError (exit 2), so that a hostile or mistaken input (a
// small file declaring a huge image, a scene of ten million shapes) gets a clear message
// rather than the kernel's out-of-memory killer. The readers charge what they are about to
// allocate (the JSON scene's document tree, decoded textures, EXR pixel buffers, the frame
// `assemble` builds) against it before allocating.
//
// The budget is a quarter of the machine's physical memory (the rest is left to the
// renderer: BVHs, GPU staging, film), lowered to the address-space limit (ulimit -v) where
// one is set. LANTERN_MEMORY_BUDGET overrides it: a byte count with an optional K, M, G or T
// suffix (powers of 1024), e.g. LANTERN_MEMORY_BUDGET=512M.
#pragma once

#include <cstdint>
#include <string>

namespace lantern {

// The budget in bytes (read once; set_memory_budget replaces it).
uint64_t memory_budget();

// Where the budget comes from, for messages: "LANTERN_MEMORY_BUDGET" or "a quarter of this
// machine's memory".
std::string memory_budget_source();

// Replaces the budget for this process (tests, fuzzers); 0 restores the default.
void set_memory_budget(uint64_t bytes);

// Parses "123", "64K", "512M", "2G", "1T" (case-insensitive); false when it is not one.
bool parse_byte_size(const std::string& text, uint64_t& bytes);

// "1.5 GiB", "640 MiB", "12 KiB", "100 bytes".
std::string format_bytes(uint64_t bytes);

// Throws InputError(file, json_path, line, column, "<what> needs N, more than the memory
// budget of M (...)") when `bytes` exceeds the budget.
void check_memory_budget(uint64_t bytes, const std::string& what, const std::string& file,
                         const std::string& json_path = "", int line = 0, int column = 0);

} // namespace lantern
