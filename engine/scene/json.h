// A small, strict JSON (RFC 8259) parser whose DOM remembers where every value and every
// object key starts. Scene errors must name the line:column of the offending value, which
// general-purpose JSON libraries do not record; that is the whole reason this exists.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace lantern {

enum class JsonType { null, boolean, number, string, array, object };

// "null", "boolean", "number", "string", "array" or "object", for messages.
const char* json_type_name(JsonType type);

struct JsonMember;

struct JsonValue {
    JsonType type = JsonType::null;
    int line = 0;   // 1-based position of the value's first character
    int column = 0; // 1-based, counted in code points (UTF-8 continuation bytes don't count)

    bool boolean = false;
    double number = 0.0;
    std::string string;              // decoded (escapes resolved), UTF-8
    std::vector<JsonValue> items;    // array elements
    std::vector<JsonMember> members; // object members, in document order (keys are unique)

    bool is_null() const { return type == JsonType::null; }
    bool is_boolean() const { return type == JsonType::boolean; }
    bool is_number() const { return type == JsonType::number; }
    bool is_string() const { return type == JsonType::string; }
    bool is_array() const { return type == JsonType::array; }
    bool is_object() const { return type == JsonType::object; }
    const char* type_name() const { return json_type_name(type); }

    // Object member lookup; nullptr when absent or when this is not an object.
    const JsonValue* find(const std::string& key) const;
    const JsonMember* find_member(const std::string& key) const;
    bool has(const std::string& key) const { return find(key) != nullptr; }

    // Elements of an array or members of an object; 0 for scalars.
    size_t size() const;
    const JsonValue& operator[](size_t index) const { return items.at(index); }
};

struct JsonMember {
    std::string key;
    int line = 0; // position of the key's opening quote
    int column = 0;
    JsonValue value;
};

// Parses a complete JSON text (one value, surrounded only by whitespace; a UTF-8 byte-order
// mark is tolerated). Syntax errors throw InputError(source, "", line, column,
// "expected ... but found ..."). Numbers that overflow a double (1e999) are errors too,
// since JSON cannot express infinities and a silent inf would poison the renderer.
JsonValue parse_json(const std::string& text, const std::string& source);

} // namespace lantern
