#include "scene/json.h"

#include "core/error.h"
#include "core/memory_budget.h"

#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <unordered_map>

namespace lantern {

const char* json_type_name(JsonType type) {
    switch (type) {
    case JsonType::null:
        return "null";
    case JsonType::boolean:
        return "boolean";
    case JsonType::number:
        return "number";
    case JsonType::string:
        return "string";
    case JsonType::array:
        return "array";
    case JsonType::object:
        return "object";
    }
    return "value";
}

const JsonMember* JsonValue::find_member(const std::string& key) const {
    if (type != JsonType::object) return nullptr;
    for (const JsonMember& member : members) {
        if (member.key == key) return &member;
    }
    return nullptr;
}

const JsonValue* JsonValue::find(const std::string& key) const {
    const JsonMember* member = find_member(key);
    return member ? &member->value : nullptr;
}

size_t JsonValue::size() const {
    if (type == JsonType::array) return items.size();
    if (type == JsonType::object) return members.size();
    return 0;
}

namespace {

// Deep enough for any scene; shallow enough that hostile input cannot exhaust the stack.
constexpr int max_depth = 256;

bool is_digit(char c) {
    return c >= '0' && c <= '9';
}

int hex_value(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

void append_utf8(std::string& out, uint32_t cp) {
    if (cp < 0x80) {
        out += char(cp);
    } else if (cp < 0x800) {
        out += char(0xC0 | (cp >> 6));
        out += char(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += char(0xE0 | (cp >> 12));
        out += char(0x80 | ((cp >> 6) & 0x3F));
        out += char(0x80 | (cp & 0x3F));
    } else {
        out += char(0xF0 | (cp >> 18));
        out += char(0x80 | ((cp >> 12) & 0x3F));
        out += char(0x80 | ((cp >> 6) & 0x3F));
        out += char(0x80 | (cp & 0x3F));
    }
}

std::string hex4(uint32_t v) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "%04X", unsigned(v));
    return buf;
}

class Parser {
  public:
    Parser(const std::string& text, const std::string& source)
        : text_(text), source_(source), budget_(memory_budget()) {
        charge(text.size());
    }

    JsonValue parse_document() {
        // A BOM is not JSON, but editors on some platforms add one; it carries no meaning.
        if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;
        skip_whitespace();
        JsonValue root = parse_value(0);
        skip_whitespace();
        if (!at_end())
            fail("expected end of input after the top-level value but found " + describe_here());
        return root;
    }

  private:
    const std::string& text_;
    const std::string& source_;
    size_t pos_ = 0;
    int line_ = 1;
    int column_ = 1;
    // The document's bytes in memory: its text, its strings and the capacity of its arrays
    // and member lists, charged as they grow, so that a huge document is refused before it
    // outgrows the memory budget (core/memory_budget.h).
    const uint64_t budget_;
    uint64_t used_ = 0;

    void charge(uint64_t bytes) {
        used_ += bytes;
        if (used_ > budget_)
            fail("the document needs more than the memory budget of " + format_bytes(budget_) +
                 " to read (" + memory_budget_source() + ")");
    }
    // Makes room for one more element, charging the growth before it is allocated.
    template <class T> void reserve_one_more(std::vector<T>& v) {
        if (v.size() < v.capacity()) return;
        const size_t next = v.capacity() ? 2 * v.capacity() : 1;
        charge((next - v.capacity()) * sizeof(T));
        v.reserve(next);
    }
    void charge_string(const std::string& s) {
        if (s.capacity() > 15) charge(s.capacity() + 1); // beyond the small-string buffer
    }

    bool at_end() const { return pos_ >= text_.size(); }
    char peek() const { return at_end() ? '\0' : text_[pos_]; }

    void advance() {
        unsigned char c = static_cast<unsigned char>(text_[pos_++]);
        if (c == '\n') {
            ++line_;
            column_ = 1;
        } else if ((c & 0xC0) != 0x80) {
            ++column_; // continuation bytes belong to the character already counted
        }
    }

    [[noreturn]] void fail(const std::string& message) const { fail_at(line_, column_, message); }
    [[noreturn]] void fail_at(int line, int column, const std::string& message) const {
        throw InputError(source_, "", line, column, message);
    }

    // What stands at the current position, for "but found ..." messages.
    std::string describe_here() const {
        if (at_end()) return "end of input";
        unsigned char c = static_cast<unsigned char>(text_[pos_]);
        if (c == '\n' || c == '\r') return "a line break";
        if (c < 0x20 || c == 0x7F) return "control character U+" + hex4(c);
        if (c >= 0x80) return "a non-ASCII character";
        if (std::isalpha(c)) {
            // A whole word reads better than its first letter: "found 'NaN'".
            size_t end = pos_;
            while (end < text_.size() && end - pos_ < 20 &&
                   (std::isalnum(static_cast<unsigned char>(text_[end])) || text_[end] == '_'))
                ++end;
            return "'" + text_.substr(pos_, end - pos_) + "'";
        }
        return std::string("'") + char(c) + "'";
    }

    void skip_whitespace() {
        while (!at_end()) {
            char c = text_[pos_];
            if (c != ' ' && c != '\t' && c != '\n' && c != '\r') break;
            advance();
        }
    }

    JsonValue parse_value(int depth) {
        JsonValue value;
        value.line = line_;
        value.column = column_;
        char c = peek();
        if (at_end()) fail("expected a value but found end of input");
        if (c == '{' || c == '[') {
            if (depth >= max_depth)
                fail("expected at most " + std::to_string(max_depth) +
                     " nested arrays/objects but found deeper nesting");
            if (c == '{')
                parse_object(value, depth + 1);
            else
                parse_array(value, depth + 1);
        } else if (c == '"') {
            value.type = JsonType::string;
            value.string = parse_string();
            charge_string(value.string);
        } else if (c == '-' || is_digit(c)) {
            value.type = JsonType::number;
            value.number = parse_number();
        } else if (!parse_literal(value)) {
            fail("expected a value but found " + describe_here());
        }
        return value;
    }

    bool parse_literal(JsonValue& value) {
        auto matches = [&](const char* word, size_t n) {
            if (text_.compare(pos_, n, word) != 0) return false;
            // "nullx" is not "null" followed by garbage we would report oddly later.
            size_t end = pos_ + n;
            return end >= text_.size() || !std::isalnum(static_cast<unsigned char>(text_[end]));
        };
        if (matches("true", 4)) {
            value.type = JsonType::boolean;
            value.boolean = true;
            for (int i = 0; i < 4; ++i)
                advance();
        } else if (matches("false", 5)) {
            value.type = JsonType::boolean;
            value.boolean = false;
            for (int i = 0; i < 5; ++i)
                advance();
        } else if (matches("null", 4)) {
            value.type = JsonType::null;
            for (int i = 0; i < 4; ++i)
                advance();
        } else {
            return false;
        }
        return true;
    }

    void parse_object(JsonValue& value, int depth) {
        value.type = JsonType::object;
        advance(); // '{'
        skip_whitespace();
        if (peek() == '}' && !at_end()) {
            advance();
            return;
        }
        std::unordered_map<std::string, size_t> seen;
        bool after_comma = false;
        for (;;) {
            if (peek() != '"' || at_end()) {
                fail(std::string(after_comma ? "expected a string key"
                                             : "expected a string key or '}'") +
                     " but found " + describe_here());
            }
            JsonMember member;
            member.line = line_;
            member.column = column_;
            member.key = parse_string();
            charge_string(member.key);
            charge(member.key.size() + 48); // its entry in `seen` while the object is read
            auto [it, inserted] = seen.emplace(member.key, value.members.size());
            if (!inserted) {
                const JsonMember& first = value.members[it->second];
                fail_at(member.line, member.column,
                        "expected unique keys but found duplicate key '" + member.key +
                            "' (first at line " + std::to_string(first.line) + ", column " +
                            std::to_string(first.column) + ")");
            }
            skip_whitespace();
            if (peek() != ':' || at_end()) fail("expected ':' but found " + describe_here());
            advance();
            skip_whitespace();
            member.value = parse_value(depth);
            reserve_one_more(value.members);
            value.members.push_back(std::move(member));
            skip_whitespace();
            if (peek() == ',' && !at_end()) {
                advance();
                skip_whitespace();
                after_comma = true;
                continue;
            }
            if (peek() == '}' && !at_end()) {
                advance();
                return;
            }
            fail("expected ',' or '}' but found " + describe_here());
        }
    }

    void parse_array(JsonValue& value, int depth) {
        value.type = JsonType::array;
        advance(); // '['
        skip_whitespace();
        if (peek() == ']' && !at_end()) {
            advance();
            return;
        }
        for (;;) {
            char c = peek();
            if (c == ']' && !at_end()) fail("expected a value but found ']' (trailing comma?)");
            JsonValue item = parse_value(depth);
            reserve_one_more(value.items);
            value.items.push_back(std::move(item));
            skip_whitespace();
            if (peek() == ',' && !at_end()) {
                advance();
                skip_whitespace();
                continue;
            }
            if (peek() == ']' && !at_end()) {
                advance();
                return;
            }
            fail("expected ',' or ']' but found " + describe_here());
        }
    }

    uint32_t parse_hex4() {
        uint32_t v = 0;
        for (int i = 0; i < 4; ++i) {
            int h = at_end() ? -1 : hex_value(text_[pos_]);
            if (h < 0) fail("expected 4 hex digits after \\u but found " + describe_here());
            v = v * 16 + uint32_t(h);
            advance();
        }
        return v;
    }

    std::string parse_string() {
        advance(); // opening quote
        std::string out;
        for (;;) {
            if (at_end()) fail("expected a closing '\"' but found end of input");
            unsigned char c = static_cast<unsigned char>(text_[pos_]);
            if (c == '"') {
                advance();
                return out;
            }
            if (c < 0x20) {
                fail("expected a closing '\"' or more text but found " + describe_here() +
                     " (control characters in strings must be escaped)");
            }
            if (c != '\\') {
                out += char(c);
                advance();
                continue;
            }
            advance(); // backslash
            if (at_end()) fail("expected an escape character after '\\' but found end of input");
            char e = text_[pos_];
            switch (e) {
            case '"':
                out += '"';
                break;
            case '\\':
                out += '\\';
                break;
            case '/':
                out += '/';
                break;
            case 'b':
                out += '\b';
                break;
            case 'f':
                out += '\f';
                break;
            case 'n':
                out += '\n';
                break;
            case 'r':
                out += '\r';
                break;
            case 't':
                out += '\t';
                break;
            case 'u':
                break;
            default:
                fail(
                    "expected an escape (one of \\\" \\\\ \\/ \\b \\f \\n \\r \\t \\u) but found " +
                    (std::isprint(static_cast<unsigned char>(e)) ? "'\\" + std::string(1, e) + "'"
                                                                 : describe_here()));
            }
            if (e != 'u') {
                advance();
                continue;
            }
            int esc_line = line_, esc_column = column_ - 1; // position of the backslash
            advance();
            uint32_t cp = parse_hex4();
            if (cp >= 0xDC00 && cp <= 0xDFFF) {
                fail_at(esc_line, esc_column,
                        "expected a character or a high surrogate but found the unpaired low "
                        "surrogate \\u" +
                            hex4(cp));
            }
            if (cp >= 0xD800 && cp <= 0xDBFF) {
                // Characters beyond the BMP arrive as a UTF-16 pair: \uD83D\uDE00.
                if (text_.compare(pos_, 2, "\\u") != 0) {
                    fail("expected a low surrogate (\\uDC00-\\uDFFF) after \\u" + hex4(cp) +
                         " but found " + describe_here());
                }
                advance();
                advance();
                uint32_t low = parse_hex4();
                if (low < 0xDC00 || low > 0xDFFF) {
                    fail_at(esc_line, esc_column,
                            "expected a low surrogate (\\uDC00-\\uDFFF) after \\u" + hex4(cp) +
                                " but found \\u" + hex4(low));
                }
                cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
            }
            append_utf8(out, cp);
        }
    }

    double parse_number() {
        const int start_line = line_, start_column = column_;
        const size_t start = pos_;
        if (peek() == '-') advance();
        if (at_end() || !is_digit(peek())) fail("expected a digit but found " + describe_here());
        bool exponent_negative = false, has_exponent = false, int_part_zero = false;
        if (peek() == '0') {
            int_part_zero = true;
            advance();
            if (!at_end() && is_digit(peek()))
                fail("expected '.', 'e' or the end of the number but found '" +
                     std::string(1, peek()) + "' (numbers cannot have leading zeros)");
        } else {
            while (!at_end() && is_digit(peek()))
                advance();
        }
        if (peek() == '.' && !at_end()) {
            advance();
            if (at_end() || !is_digit(peek()))
                fail("expected a digit after '.' but found " + describe_here());
            while (!at_end() && is_digit(peek()))
                advance();
        }
        if (!at_end() && (peek() == 'e' || peek() == 'E')) {
            has_exponent = true;
            advance();
            if (!at_end() && (peek() == '+' || peek() == '-')) {
                exponent_negative = peek() == '-';
                advance();
            }
            if (at_end() || !is_digit(peek()))
                fail("expected a digit in the exponent but found " + describe_here());
            while (!at_end() && is_digit(peek()))
                advance();
        }
        const char* first = text_.data() + start;
        const char* last = text_.data() + pos_;
        double v = 0.0;
        auto [ptr, ec] = std::from_chars(first, last, v);
        if (ec == std::errc::result_out_of_range) {
            // Underflow is harmless (the value is 0 to double precision); overflow is not.
            bool underflow = has_exponent ? exponent_negative : int_part_zero;
            if (!underflow) {
                fail_at(start_line, start_column,
                        "expected a number that fits a double but found " +
                            std::string(first, last) + " (out of range)");
            }
            v = (*first == '-') ? -0.0 : 0.0;
        } else if (ec != std::errc() || ptr != last) {
            fail_at(start_line, start_column,
                    "expected a number but found '" + std::string(first, last) + "'");
        }
        return v;
    }
};

} // namespace

JsonValue parse_json(const std::string& text, const std::string& source) {
    return Parser(text, source).parse_document();
}

} // namespace lantern
