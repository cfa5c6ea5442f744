#include "core/memory_budget.h"
#include "scene/json.h"

#include "scene_test_util.h"

using namespace lantern;
using lantern::test::expect_input_error;

namespace {

JsonValue parse(const std::string& text) {
    return parse_json(text, "test.json");
}

struct SyntaxCase {
    const char* text;
    int line;
    int column;
    const char* message;
};

} // namespace

TEST_CASE("json: scalars, arrays and objects", "[json]") {
    JsonValue v = parse(
        R"({"n": null, "t": true, "f": false, "x": -1.5e2, "s": "hi", "a": [1, [2]], "o": {}})");
    REQUIRE(v.is_object());
    CHECK(v.size() == 7);
    CHECK(v.find("n")->is_null());
    CHECK(v.find("t")->boolean);
    CHECK_FALSE(v.find("f")->boolean);
    CHECK(v.find("f")->is_boolean());
    CHECK(v.find("x")->number == -150.0);
    CHECK(v.find("s")->string == "hi");
    CHECK(v.find("a")->size() == 2);
    CHECK((*v.find("a"))[1][0].number == 2.0);
    CHECK(v.find("o")->is_object());
    CHECK(v.find("o")->size() == 0);
    CHECK(v.find("missing") == nullptr);
    CHECK_FALSE(v.has("missing"));
    CHECK(std::string(v.find("a")->type_name()) == "array");
    // Members keep document order, which decides material indices.
    REQUIRE(v.members.size() == 7);
    CHECK(v.members[0].key == "n");
    CHECK(v.members[6].key == "o");
}

TEST_CASE("json: every value and key records its line and column", "[json]") {
    const std::string text = "{\n"
                             "  \"camera\": {\n"
                             "    \"fov\": 40,\n"
                             "    \"up\": [0, 1, 0]\n"
                             "  }\n"
                             "}\n";
    JsonValue v = parse(text);
    CHECK(v.line == 1);
    CHECK(v.column == 1);
    const JsonMember* camera = v.find_member("camera");
    REQUIRE(camera);
    CHECK(camera->line == 2);
    CHECK(camera->column == 3);
    CHECK(camera->value.line == 2);
    CHECK(camera->value.column == 13);
    const JsonValue* fov = camera->value.find("fov");
    CHECK(fov->line == 3);
    CHECK(fov->column == 12);
    const JsonValue& up1 = (*camera->value.find("up"))[1];
    CHECK(up1.line == 4);
    CHECK(up1.column == 15);
}

TEST_CASE("json: columns count characters, not UTF-8 bytes", "[json]") {
    JsonValue v = parse("[\"\xC3\xA9\", 1]"); // ["é", 1]
    CHECK(v[0].string == "\xC3\xA9");
    CHECK(v[1].column == 7);
}

TEST_CASE("json: string escapes", "[json]") {
    JsonValue v = parse(R"(["\"\\\/\b\f\n\r\t", "\u00e9\u20AC", "\ud83d\ude00", "a\u0000b"])");
    CHECK(v[0].string == "\"\\/\b\f\n\r\t");
    CHECK(v[1].string == "\xC3\xA9\xE2\x82\xAC");
    CHECK(v[2].string == "\xF0\x9F\x98\x80"); // U+1F600 from its surrogate pair
    CHECK(v[3].string == std::string("a\0b", 3));
}

TEST_CASE("json: numbers", "[json]") {
    JsonValue v = parse("[0, -0, 12, 0.25, 1E3, 1e-2, -2.5e+1, 1e-400, 4294967295]");
    CHECK(v[0].number == 0.0);
    CHECK(v[1].number == 0.0);
    CHECK(v[2].number == 12.0);
    CHECK(v[3].number == 0.25);
    CHECK(v[4].number == 1000.0);
    CHECK(v[5].number == Approx(0.01));
    CHECK(v[6].number == -25.0);
    CHECK(v[7].number == 0.0); // underflow is harmless
    CHECK(v[8].number == 4294967295.0);
}

TEST_CASE("json: a byte-order mark and surrounding whitespace are accepted", "[json]") {
    CHECK(parse(" \t\r\n [1] \n").is_array());
    JsonValue v = parse("\xEF\xBB\xBF[1]");
    CHECK(v[0].column == 2); // the BOM is not a character of the text
}

TEST_CASE("json: syntax errors give the position and what was expected", "[json][errors]") {
    const SyntaxCase cases[] = {
        {"", 1, 1, "expected a value but found end of input"},
        {"{\"a\": 1", 1, 8, "expected ',' or '}' but found end of input"},
        {"{\"a\": 1,}", 1, 9, "expected a string key but found '}'"},
        {"[1, 2,]", 1, 7, "expected a value but found ']'"},
        {"[1 2]", 1, 4, "expected ',' or ']' but found '2'"},
        {"{\"a\" 1}", 1, 6, "expected ':' but found '1'"},
        {"{a: 1}", 1, 2, "expected a string key or '}' but found 'a'"},
        {"[01]", 1, 3, "leading zeros"},
        {"[1.]", 1, 4, "expected a digit after '.' but found ']'"},
        {"[-]", 1, 3, "expected a digit but found ']'"},
        {"[1e]", 1, 4, "expected a digit in the exponent"},
        {"[NaN]", 1, 2, "expected a value but found 'NaN'"},
        {"[-Infinity]", 1, 3, "expected a digit but found 'Infinity'"},
        {"[tru]", 1, 2, "expected a value but found 'tru'"},
        {"[nullx]", 1, 2, "expected a value but found 'nullx'"},
        {"\"abc", 1, 5, "expected a closing '\"' but found end of input"},
        {"\"a\nb\"", 1, 3, "found a line break"},
        {"\"a\x01\"", 1, 3, "control character U+0001"},
        {"\"\\x\"", 1, 3, "expected an escape"},
        {"\"\\u12G4\"", 1, 6, "expected 4 hex digits after \\u but found 'G4'"},
        {"\"\\udc00\"", 1, 2, "unpaired low surrogate \\uDC00"},
        {"\"\\ud800x\"", 1, 8, "expected a low surrogate"},
        {"\"\\ud800\\u0041\"", 1, 2,
         "expected a low surrogate (\\uDC00-\\uDFFF) after \\uD800 but found \\u0041"},
        {"{\"a\": 1, \"a\": 2}", 1, 10, "duplicate key 'a' (first at line 1, column 2)"},
        {"[1] 2", 1, 5, "expected end of input after the top-level value but found '2'"},
        {"{\n  \"a\": [1,\n    2,,\n  ]\n}", 3, 7, "expected a value but found ','"},
        {"[1e999]", 1, 2, "out of range"},
        {"[-1e999]", 1, 2, "out of range"},
    };
    for (const SyntaxCase& c : cases) {
        INFO("text: " << c.text);
        InputError e = expect_input_error([&] { parse(c.text); });
        INFO("error: " << e.what());
        CHECK(e.file == "test.json");
        CHECK(e.json_path.empty());
        CHECK(e.line == c.line);
        CHECK(e.column == c.column);
        CHECK_THAT(e.what_is_wrong, Catch::Contains(c.message));
        CHECK_THAT(std::string(e.what()), Catch::StartsWith("test.json:" + std::to_string(c.line) +
                                                            ":" + std::to_string(c.column) + ": "));
    }
}

TEST_CASE("json: hostile nesting is an error, not a stack overflow", "[json][errors]") {
    std::string deep(100000, '[');
    InputError e = expect_input_error([&] { parse(deep); });
    CHECK_THAT(e.what_is_wrong, Catch::Contains("nested"));
    // Reasonable depth is fine.
    std::string ok = std::string(100, '[') + std::string(100, ']');
    CHECK(parse(ok).is_array());
}

TEST_CASE("json: a document that would outgrow the memory budget is refused where it does",
          "[json]") {
    // 20000 numbers: 20000 values of sizeof(JsonValue) in the array, doubled as it grows.
    std::string text = "[";
    for (int i = 0; i < 20000; ++i)
        text += i ? ",1" : "1";
    text += "]";
    set_memory_budget(uint64_t(1) << 20); // 1 MiB: far less than the array needs
    try {
        parse_json(text, "big.json");
        FAIL("no refusal");
    } catch (const InputError& e) {
        INFO(e.what());
        CHECK(e.file == "big.json");
        CHECK(e.line == 1);
        // It stops near where 1 MiB runs out (about 1 MiB / sizeof(JsonValue) values, less
        // the doubling), not at the end.
        CHECK(e.column > 1000);
        CHECK(e.column < 2 * int(((1u << 20) / sizeof(JsonValue))) + 2);
        CHECK_THAT(e.what_is_wrong, Catch::Contains("memory budget of 1.0 MiB"));
    }
    // The same document within a budget that holds it.
    set_memory_budget(uint64_t(16) << 20);
    CHECK(parse_json(text, "big.json").items.size() == 20000);
    set_memory_budget(0);
}
