#include "scene/json_field.h"

#include "core/error.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace lantern {

namespace {

bool is_identifier(const std::string& key) {
    if (key.empty() || !(std::isalpha(static_cast<unsigned char>(key[0])) || key[0] == '_'))
        return false;
    return std::all_of(key.begin(), key.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
}

size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j)
        row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diagonal = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            size_t above = row[j];
            size_t substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
            row[j] = std::min({above + 1, row[j - 1] + 1, substitute});
            diagonal = above;
        }
    }
    return row[b.size()];
}

// "a string", "an array", ... for "expected X but found Y".
std::string with_article(const char* type_name) {
    std::string name = type_name;
    bool vowel = !name.empty() && std::string("aeiou").find(name[0]) != std::string::npos;
    return (vowel ? "an " : "a ") + name;
}

std::string format_number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

} // namespace

std::string json_path_key(const std::string& parent, const std::string& key) {
    if (is_identifier(key)) return parent.empty() ? key : parent + "." + key;
    std::string quoted = "[\"";
    for (char c : key) {
        if (c == '"' || c == '\\') quoted += '\\';
        quoted += c;
    }
    return parent + quoted + "\"]";
}

std::string json_path_index(const std::string& parent, size_t index) {
    return parent + "[" + std::to_string(index) + "]";
}

std::string join_names(std::initializer_list<const char*> names) {
    std::string out;
    for (const char* name : names) {
        if (!out.empty()) out += ", ";
        out += name;
    }
    return out;
}

void JsonField::fail(const std::string& message) const {
    throw InputError(*source_, path_, value_->line, value_->column, message);
}

void JsonField::fail_type(const std::string& expected) const {
    fail("expected " + expected + " but found " + with_article(value_->type_name()));
}

void JsonField::require_object() const {
    if (!value_->is_object()) fail_type("an object");
}

void JsonField::fail_at_key(const std::string& key, const std::string& message) const {
    const JsonMember* member = value_->find_member(key);
    int line = member ? member->line : value_->line;
    int column = member ? member->column : value_->column;
    throw InputError(*source_, json_path_key(path_, key), line, column, message);
}

void JsonField::expect_keys(std::initializer_list<const char*> allowed) const {
    require_object();
    for (const JsonMember& member : value_->members) {
        bool known = std::any_of(allowed.begin(), allowed.end(),
                                 [&](const char* name) { return member.key == name; });
        if (known) continue;
        // A near miss is almost always a typo; saying which key was meant saves a lookup.
        // Shortened names ("depth" for "max_depth") count as near misses too.
        std::string suggestion;
        size_t best = std::numeric_limits<size_t>::max();
        for (const char* name : allowed) {
            std::string candidate = name;
            bool contained =
                member.key.size() >= 3 && candidate.find(member.key) != std::string::npos;
            size_t d = contained ? 0 : edit_distance(member.key, candidate);
            if (d < best) {
                best = d;
                suggestion = candidate;
            }
        }
        std::string message = "unknown key '" + member.key + "'";
        if (best <= std::max<size_t>(1, member.key.size() / 3))
            message += " (did you mean '" + suggestion + "'?)";
        message += "; expected one of: " + join_names(allowed);
        fail_at_key(member.key, message);
    }
}

std::optional<JsonField> JsonField::find(const std::string& key) const {
    require_object();
    const JsonValue* child = value_->find(key);
    if (!child) return std::nullopt;
    return JsonField(*child, json_path_key(path_, key), source_);
}

JsonField JsonField::get(const std::string& key) const {
    std::optional<JsonField> child = find(key);
    if (!child) fail("missing required key '" + key + "'");
    return *child;
}

void JsonField::require_array() const {
    if (!value_->is_array()) fail_type("an array");
}

size_t JsonField::size() const {
    require_array();
    return value_->items.size();
}

JsonField JsonField::at(size_t index) const {
    require_array();
    return JsonField(value_->items.at(index), json_path_index(path_, index), source_);
}

const std::string& JsonField::as_string() const {
    if (!value_->is_string()) fail_type("a string");
    return value_->string;
}

bool JsonField::as_bool() const {
    if (!value_->is_boolean()) fail_type("true or false");
    return value_->boolean;
}

double JsonField::as_number() const {
    if (!value_->is_number()) fail_type("a number");
    // The parser already rejects overflow; this guards DOMs built by hand.
    if (!std::isfinite(value_->number)) fail("expected a finite number");
    return value_->number;
}

float JsonField::as_float() const {
    double v = as_number();
    if (std::abs(v) > double(std::numeric_limits<float>::max()))
        fail("expected a number within single-precision range but found " + format_number(v));
    return float(v);
}

float JsonField::as_float_min(float min, bool inclusive) const {
    float v = as_float();
    bool ok = inclusive ? v >= min : v > min;
    if (!ok)
        fail(std::string("expected a number ") + (inclusive ? ">= " : "> ") + format_number(min) +
             " but found " + format_number(value_->number));
    return v;
}

float JsonField::as_float_range(float min, float max) const {
    float v = as_float();
    if (!(v >= min && v <= max))
        fail("expected a number in [" + format_number(min) + ", " + format_number(max) +
             "] but found " + format_number(value_->number));
    return v;
}

uint64_t JsonField::as_integer(uint64_t min, uint64_t max) const {
    double v = as_number();
    if (v != std::floor(v)) fail("expected an integer but found " + format_number(v));
    if (v < double(min) || v > double(max))
        fail("expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
             "] but found " + format_number(v));
    return uint64_t(v);
}

void JsonField::require_length(size_t n, const char* what) const {
    if (!value_->is_array())
        fail("expected an array of " + std::to_string(n) + " " + what + " but found " +
             with_article(value_->type_name()));
    if (value_->items.size() != n)
        fail("expected an array of " + std::to_string(n) + " " + what + " but found " +
             std::to_string(value_->items.size()) + " element" +
             (value_->items.size() == 1 ? "" : "s"));
}

glm::vec3 JsonField::as_vec3() const {
    require_length(3, "numbers");
    return {at(0).as_float(), at(1).as_float(), at(2).as_float()};
}

glm::vec3 JsonField::as_vec3_range(float min, float max) const {
    require_length(3, "numbers");
    return {at(0).as_float_range(min, max), at(1).as_float_range(min, max),
            at(2).as_float_range(min, max)};
}

glm::vec3 JsonField::as_color() const {
    require_length(3, "numbers");
    return {at(0).as_float_min(0.0f, true), at(1).as_float_min(0.0f, true),
            at(2).as_float_min(0.0f, true)};
}

} // namespace lantern
