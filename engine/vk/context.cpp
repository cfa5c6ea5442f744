#include "vk/context.h"

#include "vk/shader_compiler.h"

#include "core/error.h"
#include "vk/check.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>

namespace lantern::vk {

namespace {

const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool env_flag(const char* name) {
    const char* v = std::getenv(name);
    return v && *v && std::strcmp(v, "0") != 0;
}

std::string type_name(VkPhysicalDeviceType t) {
    switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
    default: return "other";
    }
}

int type_rank(VkPhysicalDeviceType t) {
    switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
    default: return 4;
    }
}

std::string version_string(uint32_t v) {
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) +
           "." + std::to_string(VK_API_VERSION_PATCH(v));
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

int compute_family(VkPhysicalDevice pd) {
    uint32_t n = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, families.data());
    for (uint32_t i = 0; i < n; ++i)
        if (families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) return int(i);
    return -1;
}

DeviceInfo describe(VkPhysicalDevice pd, uint32_t index) {
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    VkPhysicalDeviceProperties basic;
    vkGetPhysicalDeviceProperties(pd, &basic);
    DeviceInfo info;
    info.index = index;
    info.name = basic.deviceName;
    info.type = type_name(basic.deviceType);
    info.api_version = version_string(basic.apiVersion);
    if (basic.apiVersion >= VK_API_VERSION_1_2) {
        props.pNext = &driver;
        vkGetPhysicalDeviceProperties2(pd, &props);
        info.driver = std::string(driver.driverName) + " " + driver.driverInfo;
    }
    info.has_compute = compute_family(pd) >= 0;
    return info;
}

VKAPI_ATTR VkBool32 VKAPI_CALL on_debug_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                VkDebugUtilsMessageTypeFlagsEXT,
                                                const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                void* user) {
    if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
        std::string text = data && data->pMessage ? data->pMessage : "(no message)";
        static_cast<Context*>(user)->add_validation_message(text);
    }
    return VK_FALSE;
}

VkInstance create_instance(bool validation, VkDebugUtilsMessengerCreateInfoEXT* messenger_info) {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "lantern";
    app.pEngineName = "lantern";
    app.apiVersion = VK_API_VERSION_1_2;
    VkInstanceCreateInfo ci{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    ci.pApplicationInfo = &app;
    const char* extension = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
    if (validation) {
        ci.enabledLayerCount = 1;
        ci.ppEnabledLayerNames = &kValidationLayer;
        ci.enabledExtensionCount = 1;
        ci.ppEnabledExtensionNames = &extension;
        ci.pNext = messenger_info;
    }
    VkInstance instance = VK_NULL_HANDLE;
    check(vkCreateInstance(&ci, nullptr, &instance), "vkCreateInstance");
    return instance;
}

bool validation_layer_available() {
    uint32_t n = 0;
    vkEnumerateInstanceLayerProperties(&n, nullptr);
    std::vector<VkLayerProperties> layers(n);
    vkEnumerateInstanceLayerProperties(&n, layers.data());
    for (const auto& l : layers)
        if (std::strcmp(l.layerName, kValidationLayer) == 0) return true;
    return false;
}

std::vector<VkPhysicalDevice> physical_devices(VkInstance instance) {
    uint32_t n = 0;
    check(vkEnumeratePhysicalDevices(instance, &n, nullptr), "vkEnumeratePhysicalDevices");
    std::vector<VkPhysicalDevice> out(n);
    check(vkEnumeratePhysicalDevices(instance, &n, out.data()), "vkEnumeratePhysicalDevices");
    return out;
}

std::string device_list_text(const std::vector<DeviceInfo>& infos) {
    std::string s;
    for (const auto& d : infos)
        s += (s.empty() ? "" : ", ") + std::to_string(d.index) + ": " + d.name + " (" + d.type + ")";
    return s.empty() ? "none" : s;
}

bool has_device_extension(VkPhysicalDevice pd, const char* name) {
    uint32_t n = 0;
    vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, nullptr);
    std::vector<VkExtensionProperties> list(n);
    vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, list.data());
    for (const auto& e : list)
        if (std::strcmp(e.extensionName, name) == 0) return true;
    return false;
}

// The GPUs (every device with a compute queue but lavapipe-like CPU devices), ordered by
// PCI address where the driver tells it (VK_EXT_pci_bus_info), which is the order of
// nvidia-smi's indices and of the indices Slurm puts in CUDA_VISIBLE_DEVICES; devices that
// do not tell come after, in the loader's order.
std::vector<uint32_t> gpus_by_pci_address(const std::vector<DeviceInfo>& infos,
                                          const std::vector<VkPhysicalDevice>& pds) {
    struct Gpu {
        uint32_t index;
        bool known;
        std::array<uint32_t, 4> address;
    };
    std::vector<Gpu> gpus;
    for (const auto& d : infos) {
        if (!d.has_compute || d.type == "cpu") continue;
        Gpu g{d.index, false, {0, 0, 0, 0}};
        if (has_device_extension(pds[d.index], VK_EXT_PCI_BUS_INFO_EXTENSION_NAME)) {
            VkPhysicalDevicePCIBusInfoPropertiesEXT pci{
                VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PCI_BUS_INFO_PROPERTIES_EXT};
            VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
            props.pNext = &pci;
            vkGetPhysicalDeviceProperties2(pds[d.index], &props);
            g.known = true;
            g.address = {pci.pciDomain, pci.pciBus, pci.pciDevice, pci.pciFunction};
        }
        gpus.push_back(g);
    }
    std::stable_sort(gpus.begin(), gpus.end(), [](const Gpu& a, const Gpu& b) {
        if (a.known != b.known) return a.known;
        return a.known && a.address < b.address;
    });
    std::vector<uint32_t> out;
    for (const Gpu& g : gpus) out.push_back(g.index);
    return out;
}

uint32_t choose_device(const std::vector<DeviceInfo>& infos, const std::vector<VkPhysicalDevice>& pds,
                       std::string choice) {
    if (choice.empty()) {
        const char* env = std::getenv("LANTERN_DEVICE");
        if (env) choice = env;
    }
    if (choice.rfind("gpu:", 0) == 0) {
        const std::string k = choice.substr(4);
        if (k.empty() || k.size() > 6 || !std::all_of(k.begin(), k.end(), ::isdigit))
            throw InputError("device '" + choice + "': expected gpu:K, K a GPU's number");
        const std::vector<uint32_t> gpus = gpus_by_pci_address(infos, pds);
        const size_t i = std::stoul(k);
        if (i >= gpus.size())
            throw InputError("device '" + choice + "' (from --device or LANTERN_DEVICE): " +
                             (gpus.empty() ? std::string("there is no GPU")
                                           : "there are " + std::to_string(gpus.size()) +
                                                 " GPUs") +
                             " among the Vulkan devices (" + device_list_text(infos) + ")");
        return gpus[i];
    }
    if (!choice.empty()) {
        bool numeric = std::all_of(choice.begin(), choice.end(), ::isdigit);
        for (const auto& d : infos) {
            bool match = numeric ? std::to_string(d.index) == choice
                                 : lower(d.name).find(lower(choice)) != std::string::npos;
            if (match) {
                if (!d.has_compute)
                    throw InputError("device '" + choice + "' (" + d.name + ") has no compute queue");
                return d.index;
            }
        }
        throw InputError("no Vulkan device matches '" + choice + "' (from --device or " +
                         "LANTERN_DEVICE); available: " + device_list_text(infos));
    }
    int best = -1;
    for (const auto& d : infos) {
        if (!d.has_compute) continue;
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(pds[d.index], &p);
        VkPhysicalDeviceProperties bp;
        if (best >= 0) vkGetPhysicalDeviceProperties(pds[best], &bp);
        if (best < 0 || type_rank(p.deviceType) < type_rank(bp.deviceType)) best = int(d.index);
    }
    if (best < 0)
        throw DeviceError("no Vulkan device with a compute queue was found (on Debian: "
                          "apt-get install mesa-vulkan-drivers for the lavapipe CPU device)");
    return uint32_t(best);
}

// LANTERN_INJECT_FAULT=KIND[:SKIP]; see Context::inject_fault.
void parse_fault_env(InjectedFault& fault, uint32_t& skip) {
    const char* env = std::getenv("LANTERN_INJECT_FAULT");
    if (!env || !*env) return;
    std::string text = env, kind = text, count;
    if (size_t colon = text.find(':'); colon != std::string::npos) {
        kind = text.substr(0, colon);
        count = text.substr(colon + 1);
    }
    if (kind == "device-lost")
        fault = InjectedFault::device_lost;
    else if (kind == "out-of-memory")
        fault = InjectedFault::out_of_device_memory;
    else
        throw InputError("LANTERN_INJECT_FAULT='" + text +
                         "': expected device-lost[:SKIP] or out-of-memory[:SKIP]");
    if (!count.empty()) {
        if (count.size() > 9 || !std::all_of(count.begin(), count.end(), ::isdigit))
            throw InputError("LANTERN_INJECT_FAULT='" + text + "': SKIP must be a number");
        skip = uint32_t(std::stoul(count));
    }
}

} // namespace

std::vector<DeviceInfo> Context::list_devices() {
    VkInstance instance = create_instance(false, nullptr);
    std::vector<DeviceInfo> out;
    try {
        auto pds = physical_devices(instance);
        for (uint32_t i = 0; i < pds.size(); ++i) out.push_back(describe(pds[i], i));
    } catch (...) {
        vkDestroyInstance(instance, nullptr);
        throw;
    }
    vkDestroyInstance(instance, nullptr);
    return out;
}

Context::Context(const ContextOptions& options) {
    validation_ = options.validation || env_flag("LANTERN_VALIDATION");
    if (validation_ && !validation_layer_available())
        throw DeviceError("the Khronos validation layer was requested but is not installed "
                          "(on Debian: apt-get install vulkan-validationlayers)");
    VkDebugUtilsMessengerCreateInfoEXT mi{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    mi.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    mi.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    mi.pfnUserCallback = on_debug_message;
    mi.pUserData = this;
    parse_fault_env(fault_, fault_skip_);
    instance_ = create_instance(validation_, &mi);
    try {
        if (validation_) {
            auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
                vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
            if (!create) throw DeviceError("VK_EXT_debug_utils is not available");
            check(create(instance_, &mi, nullptr, &messenger_), "vkCreateDebugUtilsMessengerEXT");
        }
        auto pds = physical_devices(instance_);
        std::vector<DeviceInfo> infos;
        for (uint32_t i = 0; i < pds.size(); ++i) infos.push_back(describe(pds[i], i));
        uint32_t chosen = choose_device(infos, pds, options.device);
        physical_ = pds[chosen];
        info_ = infos[chosen];
        vkGetPhysicalDeviceProperties(physical_, &properties_);
        vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
        queue_family_ = uint32_t(compute_family(physical_));
        // The kernels add samples as 64-bit integers (shaders/shared/math/exact_sum.h).
        VkPhysicalDeviceFeatures supported{};
        vkGetPhysicalDeviceFeatures(physical_, &supported);
        if (!supported.shaderInt64)
            throw DeviceError("the Vulkan device " + info_.name +
                              " lacks shaderInt64, which Lantern's kernels need to add samples "
                              "exactly (64-bit integers); choose another with --device");
        VkPhysicalDeviceFeatures enabled{};
        enabled.shaderInt64 = VK_TRUE;
        // 64-bit atomic adds to storage buffers, where the device has them (the wavefront
        // path tracer's sums, kernels/wavefront.glsl).
        VkPhysicalDeviceShaderAtomicInt64Features atomics{
            VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_ATOMIC_INT64_FEATURES};
        if (properties_.apiVersion >= VK_API_VERSION_1_2) {
            VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
            f2.pNext = &atomics;
            vkGetPhysicalDeviceFeatures2(physical_, &f2);
        }
        int64_atomics_ = atomics.shaderBufferInt64Atomics == VK_TRUE;
        atomics.shaderSharedInt64Atomics = VK_FALSE;

        float priority = 1.0f;
        VkDeviceQueueCreateInfo qi{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
        qi.queueFamilyIndex = queue_family_;
        qi.queueCount = 1;
        qi.pQueuePriorities = &priority;
        VkDeviceCreateInfo di{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
        di.queueCreateInfoCount = 1;
        di.pQueueCreateInfos = &qi;
        di.pEnabledFeatures = &enabled;
        if (int64_atomics_) di.pNext = &atomics;
        check(vkCreateDevice(physical_, &di, nullptr, &device_), "vkCreateDevice");
        vkGetDeviceQueue(device_, queue_family_, 0, &queue_);

        open_pipeline_cache();

        VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        pi.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
        pi.queueFamilyIndex = queue_family_;
        check(vkCreateCommandPool(device_, &pi, nullptr, &command_pool_), "vkCreateCommandPool");
        VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        check(vkCreateFence(device_, &fi, nullptr, &fence_), "vkCreateFence");
    } catch (...) {
        release();
        throw;
    }
}

Context::~Context() { release(); }

void Context::release() {
    if (device_) {
        vkDeviceWaitIdle(device_);
        save_pipeline_cache();
        if (pipeline_cache_) vkDestroyPipelineCache(device_, pipeline_cache_, nullptr);
        pipeline_cache_ = VK_NULL_HANDLE;
        if (fence_) vkDestroyFence(device_, fence_, nullptr);
        if (command_pool_) vkDestroyCommandPool(device_, command_pool_, nullptr);
        vkDestroyDevice(device_, nullptr);
        device_ = VK_NULL_HANDLE;
        fence_ = VK_NULL_HANDLE;
        command_pool_ = VK_NULL_HANDLE;
    }
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(instance_, messenger_, nullptr);
        messenger_ = VK_NULL_HANDLE;
    }
    if (instance_) {
        vkDestroyInstance(instance_, nullptr);
        instance_ = VK_NULL_HANDLE;
    }
}

// The pipeline cache lives in a file per device and driver (the data's header names them
// too; a driver refuses data of another, and so does this reader before it).
void Context::open_pipeline_cache() {
    const std::string dir = cache_directory("pipelines");
    std::vector<char> data;
    if (!dir.empty()) {
        char name[96];
        std::snprintf(name, sizeof name, "%08x-%08x-%08x.bin", properties_.vendorID,
                      properties_.deviceID, properties_.driverVersion);
        pipeline_cache_file_ = dir + "/" + name;
        std::ifstream in(pipeline_cache_file_, std::ios::binary);
        data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        VkPipelineCacheHeaderVersionOne header{};
        if (data.size() < sizeof header) {
            data.clear();
        } else {
            std::memcpy(&header, data.data(), sizeof header);
            if (header.headerVersion != VK_PIPELINE_CACHE_HEADER_VERSION_ONE ||
                header.vendorID != properties_.vendorID || header.deviceID != properties_.deviceID ||
                std::memcmp(header.pipelineCacheUUID, properties_.pipelineCacheUUID, VK_UUID_SIZE) != 0)
                data.clear();
        }
    }
    VkPipelineCacheCreateInfo ci{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
    ci.initialDataSize = data.size();
    ci.pInitialData = data.empty() ? nullptr : data.data();
    if (vkCreatePipelineCache(device_, &ci, nullptr, &pipeline_cache_) != VK_SUCCESS) {
        // Data a driver refuses is no reason to fail: start empty.
        ci.initialDataSize = 0;
        ci.pInitialData = nullptr;
        check(vkCreatePipelineCache(device_, &ci, nullptr, &pipeline_cache_), "vkCreatePipelineCache");
    }
    pipeline_cache_size_ = data.size();
}

void Context::save_pipeline_cache() {
    if (!pipeline_cache_ || pipeline_cache_file_.empty() || pipelines_created_ == 0) return;
    size_t size = 0;
    if (vkGetPipelineCacheData(device_, pipeline_cache_, &size, nullptr) != VK_SUCCESS || size == 0 ||
        size == pipeline_cache_size_)
        return; // nothing new (or a driver that keeps nothing)
    std::vector<char> data(size);
    if (vkGetPipelineCacheData(device_, pipeline_cache_, &size, data.data()) != VK_SUCCESS) return;
    const std::string dir = pipeline_cache_file_.substr(0, pipeline_cache_file_.rfind('/'));
    write_cache_file(dir, pipeline_cache_file_, data.data(), size);
}

VkPipelineCache Context::pipeline_cache() {
    ++pipelines_created_;
    return pipeline_cache_;
}

uint32_t Context::find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags wanted,
                                   VkMemoryPropertyFlags fallback) const {
    for (VkMemoryPropertyFlags flags : {wanted, fallback})
        for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
            if ((type_bits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & flags) == flags)
                return i;
    throw DeviceError("no suitable Vulkan memory type");
}

void Context::submit_and_wait(const std::function<void(VkCommandBuffer)>& record) {
    VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = command_pool_;
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    check(vkAllocateCommandBuffers(device_, &ai, &cmd), "vkAllocateCommandBuffers");
    struct Free {
        VkDevice d;
        VkCommandPool p;
        VkCommandBuffer c;
        ~Free() { vkFreeCommandBuffers(d, p, 1, &c); }
    } free_guard{device_, command_pool_, cmd};
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    check(vkBeginCommandBuffer(cmd, &bi), "vkBeginCommandBuffer");
    record(cmd);
    check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
    VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    si.commandBufferCount = 1;
    si.pCommandBuffers = &cmd;
    check(vkResetFences(device_, 1, &fence_), "vkResetFences");
    check(vkQueueSubmit(queue_, 1, &si, fence_), "vkQueueSubmit");
    VkResult waited = vkWaitForFences(device_, 1, &fence_, VK_TRUE, UINT64_MAX);
    if (waited == VK_SUCCESS) waited = take_injected_fault(InjectedFault::device_lost);
    check(waited, "vkWaitForFences");
}

void Context::inject_fault(InjectedFault fault, uint32_t skip) {
    fault_ = fault;
    fault_skip_ = skip;
}

VkResult Context::take_injected_fault(InjectedFault kind) {
    if (fault_ != kind) return VK_SUCCESS;
    if (fault_skip_ > 0) {
        fault_skip_--;
        return VK_SUCCESS;
    }
    fault_ = InjectedFault::none;
    return kind == InjectedFault::device_lost ? VK_ERROR_DEVICE_LOST
                                              : VK_ERROR_OUT_OF_DEVICE_MEMORY;
}

std::vector<std::string> Context::validation_messages() const {
    std::lock_guard<std::mutex> lock(messages_mutex_);
    return messages_;
}

void Context::clear_validation_messages() {
    std::lock_guard<std::mutex> lock(messages_mutex_);
    messages_.clear();
}

void Context::add_validation_message(const std::string& message) {
    std::lock_guard<std::mutex> lock(messages_mutex_);
    messages_.push_back(message);
}

} // namespace lantern::vk
