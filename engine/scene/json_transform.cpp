#include "scene/json_scene.h"

#include "scene/transform.h"

namespace lantern::scene_json {

namespace {

glm::vec3 read_scale(const JsonField& field) {
    glm::vec3 s = field.value().is_number() ? glm::vec3(field.as_float()) : field.as_vec3();
    // A zero scale flattens geometry into something that cannot be hit or lit sensibly.
    if (s.x == 0.0f || s.y == 0.0f || s.z == 0.0f) field.fail("expected a nonzero scale");
    return s;
}

} // namespace

glm::mat4 read_transform(const JsonField& field) {
    field.expect_keys({"matrix", "translate", "rotate", "scale"});
    glm::mat4 m(1.0f);
    if (auto f = field.find("matrix")) {
        for (const char* key : {"translate", "rotate", "scale"}) {
            if (field.has(key))
                field.fail_at_key(key, std::string("'") + key +
                                           "' cannot be combined with 'matrix' (give one)");
        }
        if (f->size() != 16)
            f->fail("expected an array of 16 numbers (column-major) but found " +
                    std::to_string(f->size()) + " elements");
        for (size_t i = 0; i < 16; ++i)
            m[i / 4][i % 4] = f->at(i).as_float();
        if (m[0][3] != 0.0f || m[1][3] != 0.0f || m[2][3] != 0.0f || m[3][3] != 1.0f)
            f->fail("expected an affine matrix (its last row must be 0, 0, 0, 1)");
    } else {
        glm::vec3 translate(0.0f), rotate(0.0f), scale(1.0f);
        if (auto f = field.find("translate")) translate = f->as_vec3();
        if (auto f = field.find("rotate")) rotate = f->as_vec3();
        if (auto f = field.find("scale")) scale = read_scale(*f);
        m = compose_trs(translate, euler_rotation_degrees(rotate), scale);
    }
    if (glm::determinant(glm::mat3(m)) == 0.0f) field.fail("transform is singular");
    return m;
}

glm::mat4 read_similarity(const JsonField& field, const std::string& what, float& scale,
                          const std::string& why) {
    const glm::mat4 m = read_transform(field);
    scale = 1.0f;
    if (!is_similarity(m, &scale))
        field.fail(what + " accept only a uniform scale, rotation and translation" + why);
    return m;
}

} // namespace lantern::scene_json
