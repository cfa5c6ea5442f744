#include "gpu_support.h"

namespace lantern::test {

vk::Context& gpu_context() {
    static vk::Context ctx([] {
        vk::ContextOptions o;
        o.validation = true;
        return o;
    }());
    return ctx;
}

} // namespace lantern::test
