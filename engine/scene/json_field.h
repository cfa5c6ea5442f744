// A JSON value seen together with its place: the file it came from and its JSON path. All
// reads are checked, and every failed check throws an InputError that names the file, the
// path and the line:column of the value, so schema code never formats a location itself.
#pragma once

#include "scene/json.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>

namespace lantern {

class JsonField {
  public:
    JsonField(const JsonValue& value, std::string path, const std::string* source)
        : value_(&value), path_(std::move(path)), source_(source) {}

    // The root of a parsed document; `source` must outlive every field derived from it.
    static JsonField root(const JsonValue& value, const std::string& source) {
        return JsonField(value, "", &source);
    }

    const JsonValue& value() const { return *value_; }
    const std::string& path() const { return path_; }
    const std::string& source() const { return *source_; }
    int line() const { return value_->line; }
    int column() const { return value_->column; }

    [[noreturn]] void fail(const std::string& message) const;
    // "expected <expected> but found a string" (or whatever this value is).
    [[noreturn]] void fail_type(const std::string& expected) const;

    // --- objects ---
    void require_object() const;
    // Fails at the first key not in `allowed`, naming it (and the closest allowed key).
    void expect_keys(std::initializer_list<const char*> allowed) const;
    bool has(const std::string& key) const { return value_->find(key) != nullptr; }
    std::optional<JsonField> find(const std::string& key) const;
    JsonField get(const std::string& key) const; // required key
    // The field of a key, positioned at the key itself (for "unknown"/"conflicting" errors).
    [[noreturn]] void fail_at_key(const std::string& key, const std::string& message) const;

    // --- arrays ---
    void require_array() const;
    size_t size() const; // requires an array
    JsonField at(size_t index) const;

    // --- scalars ---
    const std::string& as_string() const;
    bool as_bool() const;
    double as_number() const; // always finite
    float as_float() const;   // finite and within float range
    float as_float_min(float min, bool inclusive) const;
    float as_float_range(float min, float max) const; // inclusive
    // An integral number within [min, max].
    uint64_t as_integer(uint64_t min, uint64_t max) const;

    // --- vectors ---
    glm::vec3 as_vec3() const;                           // [x, y, z]
    glm::vec3 as_vec3_range(float min, float max) const; // each component within [min, max]
    glm::vec3 as_color() const;                          // [r, g, b], each >= 0

  private:
    const JsonValue* value_;
    std::string path_;
    const std::string* source_;

    void require_length(size_t n, const char* what) const;
};

// "a.b" or "a[\"odd key\"]": keys that are not plain identifiers are quoted so that the
// path stays unambiguous.
std::string json_path_key(const std::string& parent, const std::string& key);
std::string json_path_index(const std::string& parent, size_t index);

// "one, two, three" for messages listing the valid choices.
std::string join_names(std::initializer_list<const char*> names);

} // namespace lantern
