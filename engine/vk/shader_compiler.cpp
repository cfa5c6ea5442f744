#include "vk/shader_compiler.h"

#include "vk/embedded_shaders.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <spirv-tools/optimizer.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <deque>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace lantern::vk {
namespace {

constexpr uint32_t SPIRV_MAGIC = 0x07230203u;

// "a/./b/../c" -> "a/c"; include names are resolved against the tree, never the disk.
std::string normalize_path(const std::string& path) {
    std::vector<std::string> parts;
    std::stringstream in(path);
    std::string part;
    while (std::getline(in, part, '/')) {
        if (part.empty() || part == ".") continue;
        if (part == "..") {
            if (!parts.empty()) parts.pop_back();
            continue;
        }
        parts.push_back(part);
    }
    std::string out;
    for (const std::string& p : parts) out += (out.empty() ? "" : "/") + p;
    return out;
}

std::string directory_of(const std::string& path) {
    size_t slash = path.rfind('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash);
}

// The embedded tree with the caller's replacements on top.
class SourceTree {
  public:
    explicit SourceTree(const std::vector<ShaderFile>& files) {
        for (size_t i = 0; i < embedded_shader_file_count; ++i)
            texts_[embedded_shader_files[i].path] = embedded_shader_files[i].text;
        for (const ShaderFile& f : files) texts_[normalize_path(f.path)] = f.text;
    }
    const std::string* find(const std::string& path) const {
        auto it = texts_.find(normalize_path(path));
        return it == texts_.end() ? nullptr : &it->second;
    }

  private:
    std::map<std::string, std::string> texts_;
};

// #include "x": first beside the including file, then from the root of the tree (the -I of
// the build-time compile).
class TreeIncluder : public glslang::TShader::Includer {
  public:
    explicit TreeIncluder(const SourceTree& tree) : tree_(tree) {}

    IncludeResult* includeLocal(const char* name, const char* includer, size_t) override {
        std::string beside = normalize_path(directory_of(includer) + "/" + name);
        if (const std::string* text = tree_.find(beside)) return result(beside, *text);
        return includeSystem(name, includer, 0);
    }
    IncludeResult* includeSystem(const char* name, const char*, size_t) override {
        std::string path = normalize_path(name);
        if (const std::string* text = tree_.find(path)) return result(path, *text);
        return nullptr;
    }
    void releaseInclude(IncludeResult* r) override { delete r; }

  private:
    static IncludeResult* result(const std::string& path, const std::string& text) {
        return new IncludeResult(path, text.data(), text.size(), nullptr);
    }
    const SourceTree& tree_;
};

uint64_t fnv1a(uint64_t h, const std::string& s) {
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    // The length ends each string, so ("ab", "c") and ("a", "bc") differ.
    for (size_t n = s.size(), i = 0; i < 8; ++i, n >>= 8) h = (h ^ (n & 0xff)) * 1099511628211ull;
    return h;
}

std::string cache_key(const std::string& kernel_path, const std::vector<ShaderFile>& files) {
    // Two independently seeded 64-bit hashes: a 128-bit key.
    uint64_t a = 1469598103934665603ull;
    uint64_t b = 0x9e3779b97f4a7c15ull;
    std::string spv_version;
    glslang::GetSpirvVersion(spv_version);
    for (const std::string& s :
         {std::string(embedded_shader_tree_hash), spv_version,
          std::to_string(glslang::GetSpirvGeneratorVersion()), kernel_path}) {
        a = fnv1a(a, s);
        b = fnv1a(b, s);
    }
    for (const ShaderFile& f : files) {
        a = fnv1a(fnv1a(a, normalize_path(f.path)), f.text);
        b = fnv1a(fnv1a(b, normalize_path(f.path)), f.text);
    }
    char key[33];
    std::snprintf(key, sizeof key, "%016llx%016llx", static_cast<unsigned long long>(a),
                  static_cast<unsigned long long>(b));
    return key;
}

std::vector<uint32_t> compile_with_glslang(const std::string& kernel_path,
                                           const std::vector<ShaderFile>& files) {
    static std::once_flag initialized;
    std::call_once(initialized, [] { glslang::InitializeProcess(); });

    SourceTree tree(files);
    const std::string* source = tree.find(kernel_path);
    if (!source) throw std::runtime_error("shader compiler: no kernel " + kernel_path);

    glslang::TShader shader(EShLangCompute);
    const char* text = source->c_str();
    int length = static_cast<int>(source->size());
    const char* name = kernel_path.c_str();
    shader.setStringsWithLengthsAndNames(&text, &length, &name, 1);
    shader.setEnvInput(glslang::EShSourceGlsl, EShLangCompute, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_1);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_3);
    EShMessages messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
    TreeIncluder includer(tree);
    if (!shader.parse(GetDefaultResources(), 100, false, messages, includer))
        throw std::runtime_error("shader compiler: " + kernel_path + " does not compile:\n" +
                                 shader.getInfoLog());
    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(messages))
        throw std::runtime_error("shader compiler: " + kernel_path + " does not link:\n" +
                                 program.getInfoLog());
    std::vector<unsigned int> spirv;
    spv::SpvBuildLogger logger;
    glslang::SpvOptions options; // as glslangValidator -V: no optimiser, no debug info
    glslang::GlslangToSpv(*program.getIntermediate(EShLangCompute), spirv, &logger, &options);
    std::string log = logger.getAllMessages();
    if (spirv.empty() || spirv[0] != SPIRV_MAGIC)
        throw std::runtime_error("shader compiler: no SPIR-V for " + kernel_path + ": " + log);
    return std::vector<uint32_t>(spirv.begin(), spirv.end());
}

std::vector<uint32_t> read_cached(const std::string& file) {
    std::ifstream in(file, std::ios::binary | std::ios::ate);
    if (!in) return {};
    std::streamoff bytes = in.tellg();
    if (bytes < 20 || bytes % 4 != 0) return {};
    std::vector<uint32_t> words(static_cast<size_t>(bytes) / 4);
    in.seekg(0);
    if (!in.read(reinterpret_cast<char*>(words.data()), bytes) || words[0] != SPIRV_MAGIC) return {};
    return words;
}

void write_cached(const std::string& dir, const std::string& file,
                  const std::vector<uint32_t>& words) {
    write_cache_file(dir, file, words.data(), words.size() * 4);
}

std::mutex compiler_mutex;
// The in-process cache keeps the most recent kernels only: a render compiles a handful, and
// a process that compiles without end (a fuzzer, a long bench over many scenes) must not
// keep every one.
constexpr size_t kMemoryCacheEntries = 64;
std::map<std::string, std::vector<uint32_t>> memory_cache;
std::deque<std::string> memory_cache_order; // oldest first
ShaderCompilerStats stats;

void remember(const std::string& key, const std::vector<uint32_t>& words) {
    if (memory_cache.emplace(key, words).second) memory_cache_order.push_back(key);
    while (memory_cache_order.size() > kMemoryCacheEntries) {
        memory_cache.erase(memory_cache_order.front());
        memory_cache_order.pop_front();
    }
}

} // namespace

bool write_cache_file(const std::string& dir, const std::string& file, const void* data,
                      size_t bytes) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return false;
    std::string tmp = file + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) return false;
        out.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
        if (!out) {
            out.close();
            std::filesystem::remove(tmp, ec);
            return false;
        }
    }
    std::filesystem::rename(tmp, file, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        return false;
    }
    return true;
}

std::string cache_directory(const std::string& kind) {
    const char* explicit_dir = std::getenv("LANTERN_SHADER_CACHE");
    if (explicit_dir && *explicit_dir) {
        std::string d = explicit_dir;
        if (d == "off") return {};
        return kind == "spirv" ? d : d + "/" + kind;
    }
    const char* xdg = std::getenv("XDG_CACHE_HOME");
    if (xdg && *xdg) return std::string(xdg) + "/lantern/" + kind;
    const char* home = std::getenv("HOME");
    if (home && *home) return std::string(home) + "/.cache/lantern/" + kind;
    return {};
}

std::string shader_cache_directory() { return cache_directory("spirv"); }

std::vector<uint32_t> compile_kernel(const std::string& kernel_path,
                                     const std::vector<ShaderFile>& files, bool optimize) {
    std::unique_lock<std::mutex> lock(compiler_mutex);
    std::string key = cache_key(kernel_path, files) + (optimize ? "-opt" : "");
    auto hit = memory_cache.find(key);
    if (hit != memory_cache.end()) {
        ++stats.memory_hits;
        return hit->second;
    }
    std::string dir = shader_cache_directory();
    std::string file = dir.empty() ? std::string() : dir + "/" + key + ".spv";
    std::vector<uint32_t> words;
    if (!file.empty()) words = read_cached(file);
    if (!words.empty()) {
        ++stats.disk_hits;
    } else {
        words = compile_with_glslang(kernel_path, files);
        ++stats.compiled;
        if (optimize) {
            // Outside the lock: kernels made on several threads optimise side by side.
            lock.unlock();
            std::vector<uint32_t> optimized;
            spvtools::Optimizer opt(SPV_ENV_VULKAN_1_1);
            opt.SetMessageConsumer([](spv_message_level_t, const char*, const spv_position_t&,
                                      const char*) {});
            opt.RegisterPerformancePasses();
            const bool ok = opt.Run(words.data(), words.size(), &optimized) && !optimized.empty();
            lock.lock();
            if (ok) {
                words = std::move(optimized);
                ++stats.optimized;
            }
        }
        if (!file.empty()) write_cached(dir, file, words);
    }
    remember(key, words);
    return words;
}

ShaderCompilerStats shader_compiler_stats() {
    std::lock_guard<std::mutex> lock(compiler_mutex);
    return stats;
}

} // namespace lantern::vk
