// STL files, read here (scene/mesh_formats.h says why not by a library). A file is binary
// when its size is exactly 84 bytes plus 50 a facet for the count at byte 80 (binary files
// may begin with "solid" too), else ASCII when it begins with "solid", else refused.
// Every facet becomes three vertices of its own, as the format stores them.
#include "scene/mesh_formats.h"

#include "core/error.h"

#include <cctype>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>

namespace lantern {

namespace {

float little_float(const unsigned char* b) {
    const uint32_t u = uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24;
    float f;
    std::memcpy(&f, &u, 4);
    return f;
}

class AsciiStl {
  public:
    AsciiStl(const std::string& path, const std::string& text) : path_(path), text_(text) {}

    PolygonMesh run() {
        expect("solid");
        rest_of_line(); // the solid's name, if any
        mesh_.first_line = line_;
        for (;;) {
            const std::string word = next_word();
            if (word == "endsolid") { // and perhaps another solid after it
                rest_of_line();
                const std::string after = next_word();
                if (after.empty()) break;
                if (after != "solid") fail("expected 'solid' or the end of the file but found " + shown(after));
                rest_of_line();
                continue;
            }
            if (word != "facet") fail("expected 'facet' or 'endsolid' but found " + shown(word));
            expect("normal");
            for (int k = 0; k < 3; ++k)
                number(); // the facet's normal: not kept
            expect("outer");
            expect("loop");
            for (int corner = 0; corner < 3; ++corner) {
                expect("vertex");
                const float x = number(), y = number(), z = number();
                mesh_.corners.push_back(uint32_t(mesh_.positions.size()));
                mesh_.positions.emplace_back(x, y, z);
            }
            expect("endloop");
            expect("endfacet");
            mesh_.face_sizes.push_back(3);
        }
        return std::move(mesh_);
    }

  private:
    const std::string& path_;
    const std::string& text_;
    size_t pos_ = 0;
    int line_ = 1;
    PolygonMesh mesh_;

    [[noreturn]] void fail(const std::string& message) const {
        throw InputError(path_, "", line_, 0, message);
    }

    static std::string shown(const std::string& word) {
        return word.empty() ? std::string("the end of the file") : "'" + word.substr(0, 40) + "'";
    }

    std::string next_word() {
        while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_])))
            if (text_[pos_++] == '\n') ++line_;
        const size_t start = pos_;
        while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])))
            ++pos_;
        return text_.substr(start, pos_ - start);
    }

    void rest_of_line() {
        while (pos_ < text_.size() && text_[pos_] != '\n')
            ++pos_;
    }

    void expect(const char* word) {
        const std::string found = next_word();
        if (found != word) fail(std::string("expected '") + word + "' but found " + shown(found));
    }

    float number() {
        const std::string word = next_word();
        char* end = nullptr;
        const float v = std::strtof(word.c_str(), &end);
        if (word.empty() || end != word.c_str() + word.size())
            fail("expected a number but found " + shown(word));
        return v;
    }
};

} // namespace

PolygonMesh read_stl(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", 0, 0, "cannot open file");
    const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto* bytes = reinterpret_cast<const unsigned char*>(file.data());
    if (file.size() >= 84) {
        const uint64_t count = uint64_t(bytes[80]) | uint64_t(bytes[81]) << 8 | uint64_t(bytes[82]) << 16 |
                               uint64_t(bytes[83]) << 24;
        if (84 + 50 * count == file.size()) {
            PolygonMesh mesh;
            mesh.positions.reserve(size_t(count) * 3);
            for (uint64_t f = 0; f < count; ++f) {
                const unsigned char* facet = bytes + 84 + 50 * f; // normal, 3 vertices, 2 bytes
                for (int corner = 0; corner < 3; ++corner) {
                    const unsigned char* v = facet + 12 + 12 * corner;
                    mesh.corners.push_back(uint32_t(mesh.positions.size()));
                    mesh.positions.emplace_back(little_float(v), little_float(v + 4), little_float(v + 8));
                }
                mesh.face_sizes.push_back(3);
            }
            return mesh;
        }
        if (file.compare(0, 5, "solid") != 0)
            throw InputError(path, "", 0, 0,
                             "not an STL file: a binary one of " + std::to_string(count) + " facets has " +
                                 std::to_string(84 + 50 * count) + " bytes, this one " +
                                 std::to_string(file.size()) + ", and it does not begin with 'solid'");
    } else if (file.compare(0, 5, "solid") != 0) {
        throw InputError(path, "", 0, 0,
                         "not an STL file: shorter than a binary one's 84-byte header, and it does not "
                         "begin with 'solid'");
    }
    return AsciiStl(path, file).run();
}

} // namespace lantern
