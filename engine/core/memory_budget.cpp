#include "core/memory_budget.h"

#include "core/error.h"

#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace lantern {

namespace {

std::atomic<uint64_t> g_override{0};

uint64_t default_budget() {
    const long pages = sysconf(_SC_PHYS_PAGES);
    const long page_size = sysconf(_SC_PAGE_SIZE);
    uint64_t budget = pages > 0 && page_size > 0 ? uint64_t(pages) * uint64_t(page_size) / 4
                                                 : uint64_t(1) << 30;
    rlimit limit{};
    if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
        budget = std::min<uint64_t>(budget, uint64_t(limit.rlim_cur) / 2);
    return budget;
}

struct EnvBudget {
    bool set = false;
    uint64_t bytes = 0;
};

const EnvBudget& env_budget() {
    static const EnvBudget env = [] {
        EnvBudget e;
        const char* text = std::getenv("LANTERN_MEMORY_BUDGET");
        if (text && *text) {
            if (!parse_byte_size(text, e.bytes) || e.bytes == 0)
                throw InputError("LANTERN_MEMORY_BUDGET", "", 0, 0,
                                 std::string("expected a size in bytes such as 512M or 4G but "
                                             "found '") +
                                     text + "'");
            e.set = true;
        }
        return e;
    }();
    return env;
}

} // namespace

uint64_t memory_budget() {
    if (uint64_t o = g_override.load()) return o;
    if (env_budget().set) return env_budget().bytes;
    static const uint64_t machine = default_budget();
    return machine;
}

std::string memory_budget_source() {
    if (g_override.load()) return "set by the program";
    if (env_budget().set) return "set by LANTERN_MEMORY_BUDGET";
    return "a quarter of this machine's memory; LANTERN_MEMORY_BUDGET raises it";
}

void set_memory_budget(uint64_t bytes) {
    g_override.store(bytes);
}

bool parse_byte_size(const std::string& text, uint64_t& bytes) {
    size_t i = 0;
    uint64_t value = 0;
    if (text.empty() || !std::isdigit(static_cast<unsigned char>(text[0]))) return false;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) {
        const uint64_t digit = uint64_t(text[i] - '0');
        if (value > (std::numeric_limits<uint64_t>::max() - digit) / 10) return false;
        value = value * 10 + digit;
        ++i;
    }
    int shift = 0;
    if (i < text.size()) {
        switch (std::toupper(static_cast<unsigned char>(text[i]))) {
        case 'K': shift = 10; break;
        case 'M': shift = 20; break;
        case 'G': shift = 30; break;
        case 'T': shift = 40; break;
        default: return false;
        }
        ++i;
        // "512M", "512MB" and "512MiB" all mean 512 × 2^20.
        if (i < text.size() && (text[i] == 'i' || text[i] == 'I')) ++i;
        if (i < text.size() && (text[i] == 'b' || text[i] == 'B')) ++i;
    }
    if (i != text.size()) return false;
    if (shift && value > (std::numeric_limits<uint64_t>::max() >> shift)) return false;
    bytes = value << shift;
    return true;
}

std::string format_bytes(uint64_t bytes) {
    static const char* units[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    if (bytes < 1024) return std::to_string(bytes) + " bytes";
    double v = double(bytes) / 1024.0;
    int unit = 0;
    while (v >= 1024.0 && unit < 5) {
        v /= 1024.0;
        ++unit;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, v < 10.0 ? "%.1f %s" : "%.0f %s", v, units[unit]);
    return buf;
}

void check_memory_budget(uint64_t bytes, const std::string& what, const std::string& file,
                         const std::string& json_path, int line, int column) {
    const uint64_t budget = memory_budget();
    if (bytes <= budget) return;
    throw InputError(file, json_path, line, column,
                     what + " needs " + format_bytes(bytes) + ", more than the memory budget of " +
                         format_bytes(budget) + " (" + memory_budget_source() + ")");
}

} // namespace lantern
