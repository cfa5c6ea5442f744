#include "scene/bpt_file.h"

#include "core/error.h"
#include "core/memory_budget.h"
#include "scene/file.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace lantern {

namespace {

class Tokens {
  public:
    Tokens(const std::string& text, const std::string& path) : text_(text), path_(path) {}

    // The next token, or "" at the end; line() and column() are then where it starts.
    std::string next() {
        skip_space();
        const size_t begin = pos_;
        column_ = int(begin - line_start_) + 1;
        while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
        return text_.substr(begin, pos_ - begin);
    }
    bool at_end() {
        skip_space();
        column_ = int(pos_ - line_start_) + 1;
        return pos_ >= text_.size();
    }
    int line() const { return line_; }
    int column() const { return column_; }
    [[noreturn]] void fail(const std::string& message) const {
        throw InputError(path_, "", line_, column_, message);
    }

    uint64_t integer(const char* what) {
        const std::string t = next();
        if (t.empty()) fail(std::string("expected ") + what + " but the file ends");
        char* end = nullptr;
        errno = 0;
        const unsigned long long v = std::strtoull(t.c_str(), &end, 10);
        if (*end != '\0' || t[0] == '-' || t[0] == '+' || errno == ERANGE)
            fail(std::string("expected ") + what + " (a whole number) but found '" + t + "'");
        return v;
    }
    float number(const char* what) {
        const std::string t = next();
        if (t.empty()) fail(std::string("expected ") + what + " but the file ends");
        char* end = nullptr;
        const float v = std::strtof(t.c_str(), &end);
        if (*end != '\0' || !std::isfinite(v))
            fail(std::string("expected ") + what + " (a finite number) but found '" + t + "'");
        return v;
    }

  private:
    static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
    void skip_space() {
        while (pos_ < text_.size()) {
            const char c = text_[pos_];
            if (c == '\n') {
                ++line_;
                ++pos_;
                line_start_ = pos_;
            } else if (is_space(c)) {
                ++pos_;
            } else if (c == '#' && (pos_ == 0 || text_[pos_ - 1] == '\n')) {
                while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
            } else {
                break;
            }
        }
    }
    const std::string& text_;
    const std::string& path_;
    size_t pos_ = 0;
    size_t line_start_ = 0;
    int line_ = 1;
    int column_ = 1;
};

} // namespace

std::vector<glm::vec3> parse_bpt(const std::string& text, const std::string& path) {
    Tokens tokens(text, path);
    const uint64_t count = tokens.integer("the number of patches");
    const int count_line = tokens.line(), count_column = tokens.column();
    if (count == 0) tokens.fail("expected at least one patch but the file declares 0");
    // Each patch takes at least 16 lines of three numbers: a count the text cannot hold is
    // refused before anything is allocated for it.
    if (count > text.size() / 32 + 1)
        throw InputError(path, "", count_line, count_column,
                         "the file declares " + std::to_string(count) +
                             " patches but is too short to hold them");
    check_memory_budget(count * 16 * sizeof(glm::vec3), "the control points", path, "",
                        count_line, count_column);
    std::vector<glm::vec3> points;
    points.reserve(count * 16);
    for (uint64_t p = 0; p < count; ++p) {
        const uint64_t du = tokens.integer("a patch's degree in u");
        const uint64_t dv = tokens.integer("a patch's degree in v");
        if (du != 3 || dv != 3)
            tokens.fail("patch " + std::to_string(p) + " has degrees " + std::to_string(du) + " " +
                        std::to_string(dv) + "; only bicubic patches (3 3) are read");
        for (int i = 0; i < 16; ++i) {
            glm::vec3 c;
            for (int a = 0; a < 3; ++a)
                c[a] = tokens.number("a control point coordinate");
            points.push_back(c);
        }
    }
    if (!tokens.at_end())
        tokens.fail("unexpected text after the last of the " + std::to_string(count) + " patches");
    return points;
}

std::vector<glm::vec3> read_bpt_file(const std::string& path) {
    return parse_bpt(read_whole_file(path), path);
}

} // namespace lantern
