// The small sections that set how to render rather than what: film and integrator.
#include "scene/json_scene.h"

namespace lantern::scene_json {

namespace {

constexpr uint64_t max_resolution = 16384;

} // namespace

Film read_film(const JsonField& field) {
    field.expect_keys({"width", "height", "resolution", "spp", "seed"});
    for (const char* key : {"width", "height"}) {
        if (field.has("resolution") && field.has(key))
            field.fail_at_key("resolution", std::string("'resolution' cannot be combined with '") +
                                                key + "' (give one)");
    }
    Film film;
    if (auto f = field.find("width")) film.width = uint32_t(f->as_integer(1, max_resolution));
    if (auto f = field.find("height")) film.height = uint32_t(f->as_integer(1, max_resolution));
    if (auto f = field.find("resolution")) {
        if (f->size() != 2)
            f->fail("expected an array of 2 integers [width, height] but found " +
                    std::to_string(f->size()) + " elements");
        film.width = uint32_t(f->at(0).as_integer(1, max_resolution));
        film.height = uint32_t(f->at(1).as_integer(1, max_resolution));
    }
    if (auto f = field.find("spp")) film.spp = uint32_t(f->as_integer(1, 1000000));
    if (auto f = field.find("seed")) film.seed = uint32_t(f->as_integer(0, 0xFFFFFFFFull));
    return film;
}

void read_integrator(const JsonField& field, Scene& scene) {
    // The renderer owns the list of integrators, so the name is only checked for being one.
    auto read_type = [&](const JsonField& f) {
        const std::string& type = f.as_string();
        if (type.empty()) f.fail("expected an integrator name but found an empty string");
        scene.integrator = type;
    };
    if (field.value().is_string()) {
        read_type(field);
        return;
    }
    if (!field.value().is_object()) field.fail_type("a string or an object");
    field.expect_keys({"type", "max_depth"});
    if (auto f = field.find("type")) read_type(*f);
    if (auto f = field.find("max_depth")) scene.max_depth = uint32_t(f->as_integer(1, 1024));
}

} // namespace lantern::scene_json
