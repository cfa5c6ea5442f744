// PLY files, read here (scene/mesh_formats.h says why not by a library): the header's
// elements and typed properties, then their rows, ASCII one row a line or binary in either
// byte order. Only the vertex element's positions, normals and texture coordinates and the
// face element's vertex lists are kept; every other row is read past, so that the file's
// whole body is checked against its header.
#include "scene/mesh_formats.h"

#include "core/error.h"
#include "core/memory_budget.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <string_view>

namespace lantern {

namespace {

class PlyReader {
  public:
    explicit PlyReader(const std::string& path) : path_(path) {}

    PolygonMesh run() {
        std::ifstream in(path_, std::ios::binary);
        if (!in) throw InputError(path_, "", 0, 0, "cannot open file");
        std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const size_t header_end = read_header(file);
        if (format_ != "ascii" && format_ != "binary_little_endian" && format_ != "binary_big_endian")
            fail(format_line_, format_.empty() ? "the PLY header has no format line"
                                              : "unknown PLY format '" + format_.substr(0, 40) +
                                                    "' (expected ascii, binary_little_endian or "
                                                    "binary_big_endian)");
        if (vertex_ == nullptr) fail(body_line_ - 1, "the PLY file has no vertex element");
        for (const char* axis : {"x", "y", "z"})
            if (role_index(*vertex_, axis) < 0)
                fail(body_line_ - 1, std::string("the PLY vertex element has no property '") + axis + "'");
        if (vertex_->count > UINT32_MAX)
            fail(body_line_ - 1, "the PLY file declares " + std::to_string(vertex_->count) +
                                     " vertices; at most 2^32 - 1 are supported");
        plan_vertex();
        body_ = std::string_view(file).substr(header_end);
        if (format_ == "ascii")
            read_ascii();
        else
            read_binary(format_ == "binary_big_endian");
        return std::move(mesh_);
    }

  private:
    struct Property {
        std::string name;
        int size = 0;       // bytes of a scalar, or of a list's items
        int count_size = 0; // > 0: a list, whose length has this many bytes
        bool is_float = false;
        bool is_signed = false;
    };
    struct Element {
        std::string name;
        uint64_t count = 0;
        std::vector<Property> properties;
    };
    // Where a vertex property goes: a position, normal or uv component, or nowhere (-1).
    enum Slot { none = -1, px, py, pz, nx, ny, nz, tu, tv, slots };

    const std::string& path_;
    std::string format_;
    int format_line_ = 0;
    std::vector<Element> elements_;
    const Element* vertex_ = nullptr;
    std::vector<int> vertex_slots_; // per vertex property
    bool normals_ = false, uvs_ = false;
    int body_line_ = 0;
    std::string_view body_;
    PolygonMesh mesh_;

    [[noreturn]] void fail(int line, const std::string& message) const {
        throw InputError(path_, "", line, 0, message);
    }

    // The header, within the file's first 64 KiB (Assimp 5.2 looped for ever on one without
    // end_header: fuzz_mesh found it). Returns where the body begins.
    size_t read_header(const std::string& file) {
        const size_t limit = std::min<size_t>(file.size(), 65536);
        size_t pos = 0;
        for (int line = 1;; ++line) {
            const size_t end = file.find('\n', pos);
            if (end == std::string::npos || end >= limit)
                fail(line, "the PLY header has no end_header line (within its first 64 KiB)");
            std::string text = file.substr(pos, end - pos);
            if (!text.empty() && text.back() == '\r') text.pop_back();
            pos = end + 1;
            const std::string word = text.substr(0, text.find(' '));
            if (line == 1) {
                if (text != "ply") fail(1, "a PLY file must begin with 'ply'");
            } else if (word == "end_header") {
                body_line_ = line + 1;
                for (const Element& e : elements_)
                    if (e.name == "vertex" && vertex_ == nullptr) vertex_ = &e;
                return pos;
            } else if (word == "format" || word == "element" || word == "property") {
                header_line(text, line);
            } else if (word != "comment" && word != "obj_info") {
                fail(line, "unexpected PLY header line '" + text.substr(0, 40) +
                               "' (expected format, comment, obj_info, element, property or "
                               "end_header)");
            }
        }
    }

    static bool type_of(const std::string& t, Property& p, bool count) {
        static const std::map<std::string, std::pair<int, int>> types = {
            // bytes, kind (0 unsigned, 1 signed, 2 float)
            {"char", {1, 1}},   {"int8", {1, 1}},     {"uchar", {1, 0}},  {"uint8", {1, 0}},
            {"short", {2, 1}},  {"int16", {2, 1}},    {"ushort", {2, 0}}, {"uint16", {2, 0}},
            {"int", {4, 1}},    {"int32", {4, 1}},    {"uint", {4, 0}},   {"uint32", {4, 0}},
            {"float", {4, 2}},  {"float32", {4, 2}},  {"double", {8, 2}}, {"float64", {8, 2}}};
        auto it = types.find(t);
        if (it == types.end()) return false;
        if (count) {
            p.count_size = it->second.first;
            return it->second.second != 2; // a list's length is an integer
        }
        p.size = it->second.first;
        p.is_float = it->second.second == 2;
        p.is_signed = it->second.second == 1;
        return true;
    }

    void header_line(const std::string& text, int line) {
        std::vector<std::string> w;
        for (size_t i = 0; i < text.size();) {
            size_t j = text.find(' ', i);
            if (j == std::string::npos) j = text.size();
            if (j > i) w.push_back(text.substr(i, j - i));
            i = j + 1;
        }
        if (w[0] == "format") {
            if (w.size() != 3) fail(line, "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
            format_ = w[1];
            format_line_ = line;
        } else if (w[0] == "element") {
            if (w.size() != 3) fail(line, "expected 'element NAME COUNT'");
            Element e;
            e.name = w[1];
            char* end = nullptr;
            errno = 0;
            e.count = std::strtoull(w[2].c_str(), &end, 10);
            if (w[2].empty() || *end != '\0' || !std::isdigit(static_cast<unsigned char>(w[2][0])) || errno == ERANGE)
                fail(line, "element '" + w[1].substr(0, 40) + "' has no count");
            elements_.push_back(e);
        } else { // property
            if (elements_.empty()) fail(line, "a property before any element");
            Property p;
            const bool ok = w.size() == 3 ? type_of(w[1], p, false)
                            : w.size() == 5 && w[1] == "list"
                                ? type_of(w[2], p, true) && type_of(w[3], p, false)
                                : false;
            if (!ok) fail(line, "unknown PLY property '" + text.substr(0, 60) + "'");
            p.name = w.back();
            elements_.back().properties.push_back(p);
        }
    }

    static int role_index(const Element& e, const char* name) {
        for (size_t i = 0; i < e.properties.size(); ++i)
            if (e.properties[i].name == name && e.properties[i].count_size == 0) return int(i);
        return -1;
    }

    // Which vertex properties fill which slot: the first of each name's spellings.
    void plan_vertex() {
        vertex_slots_.assign(vertex_->properties.size(), none);
        const std::vector<std::pair<Slot, std::vector<const char*>>> names = {
            {px, {"x"}},
            {py, {"y"}},
            {pz, {"z"}},
            {nx, {"nx"}},
            {ny, {"ny"}},
            {nz, {"nz"}},
            {tu, {"u", "s", "texture_u", "texture_s"}},
            {tv, {"v", "t", "texture_v", "texture_t"}}};
        bool found[slots] = {};
        for (const auto& [slot, spellings] : names)
            for (const char* name : spellings) {
                const int i = role_index(*vertex_, name);
                if (i >= 0 && vertex_slots_[size_t(i)] == none) {
                    vertex_slots_[size_t(i)] = slot;
                    found[slot] = true;
                    break;
                }
            }
        normals_ = found[nx] && found[ny] && found[nz];
        uvs_ = found[tu] && found[tv];
        if (!normals_)
            for (int& s : vertex_slots_)
                if (s == nx || s == ny || s == nz) s = none;
        if (!uvs_)
            for (int& s : vertex_slots_)
                if (s == tu || s == tv) s = none;
    }

    static bool is_index_list(const Element& e, const Property& p) {
        return e.name == "face" && p.count_size > 0 &&
               (p.name == "vertex_indices" || p.name == "vertex_index");
    }

    // A face's vertex name: an integer below the vertex count.
    uint32_t vertex_name(double index, const Element& e, uint64_t row, int line) const {
        const uint64_t count = vertex_->count;
        if (!(index >= 0.0) || index >= double(count) || index != std::floor(index))
            fail(line, "PLY " + e.name + " " + std::to_string(row) + " names vertex " +
                           (std::isfinite(index) ? std::to_string(int64_t(index)) : std::string("NaN")) +
                           ", but there are " + std::to_string(count) + " vertices");
        return uint32_t(index);
    }

    // A vertex row's values, by slot, into the mesh.
    void add_vertex(const double* values) {
        mesh_.positions.emplace_back(float(values[px]), float(values[py]), float(values[pz]));
        if (normals_) mesh_.normals.emplace_back(float(values[nx]), float(values[ny]), float(values[nz]));
        if (uvs_) mesh_.uvs.emplace_back(float(values[tu]), float(values[tv]));
    }

    // Rows one a line, as the format has them, with exactly the values their properties need.
    void read_ascii() {
        size_t pos = 0;
        int line = body_line_ - 1;
        std::vector<std::string_view> values;
        std::string number;
        for (const Element& e : elements_) {
            const bool is_vertex = &e == vertex_;
            for (uint64_t row = 0; row < e.count; ++row) {
                values.clear();
                while (values.empty()) { // (blank lines hold no row)
                    if (pos >= body_.size())
                        fail(line, "the PLY body ends in " + e.name + " " + std::to_string(row) +
                                       " of the " + std::to_string(e.count) + " its header declares");
                    size_t end = body_.find('\n', pos);
                    if (end == std::string::npos) end = body_.size();
                    ++line;
                    for (size_t i = pos; i < end;) {
                        while (i < end && std::isspace(static_cast<unsigned char>(body_[i]))) ++i;
                        size_t j = i;
                        while (j < end && !std::isspace(static_cast<unsigned char>(body_[j]))) ++j;
                        if (j > i) values.push_back(body_.substr(i, j - i));
                        i = j;
                    }
                    pos = end + 1;
                }
                size_t k = 0;
                auto next = [&]() -> double {
                    if (k >= values.size())
                        fail(line, "PLY " + e.name + " " + std::to_string(row) + " has " +
                                       std::to_string(values.size()) + " values, fewer than its properties need");
                    number.assign(values[k].data(), values[k].size());
                    ++k;
                    char* end = nullptr;
                    const double v = std::strtod(number.c_str(), &end);
                    if (end != number.c_str() + number.size())
                        fail(line, "PLY " + e.name + " " + std::to_string(row) + ": '" +
                                       number.substr(0, 40) + "' is not a number");
                    return v;
                };
                double slot_values[slots] = {};
                for (size_t p = 0; p < e.properties.size(); ++p) {
                    const Property& prop = e.properties[p];
                    if (prop.count_size == 0) {
                        const double v = next();
                        if (is_vertex && vertex_slots_[p] != none) slot_values[vertex_slots_[p]] = v;
                        continue;
                    }
                    const double n = next();
                    if (!(n >= 0.0) || n > double(values.size()) || n != std::floor(n))
                        fail(line, "PLY " + e.name + " " + std::to_string(row) + " has a list of " +
                                       (std::isfinite(n) ? std::to_string(int64_t(n)) : std::string("NaN")) +
                                       " items in a line of " + std::to_string(values.size()) + " values");
                    const bool indices = is_index_list(e, prop);
                    for (int64_t i = 0; i < int64_t(n); ++i) {
                        const double v = next();
                        if (indices) mesh_.corners.push_back(vertex_name(v, e, row, line));
                    }
                    if (indices) mesh_.face_sizes.push_back(uint32_t(n));
                }
                if (k != values.size())
                    fail(line, "PLY " + e.name + " " + std::to_string(row) + " has " +
                                   std::to_string(values.size()) + " values where its properties need " +
                                   std::to_string(k));
                if (is_vertex) add_vertex(slot_values);
            }
        }
    }

    void read_binary(bool big_endian) {
        size_t pos = 0;
        auto read = [&](const Element& e, uint64_t row, int size, bool is_float, bool is_signed) -> double {
            if (body_.size() - pos < size_t(size))
                throw InputError(path_, "", 0, 0,
                                 "the PLY body ends in " + e.name + " " + std::to_string(row) + " of the " +
                                     std::to_string(e.count) + " its header declares (at byte " +
                                     std::to_string(pos) + " of the body)");
            unsigned char b[8];
            for (int k = 0; k < size; ++k)
                b[k] = static_cast<unsigned char>(body_[pos + size_t(big_endian ? size - 1 - k : k)]);
            pos += size_t(size);
            uint64_t u = 0;
            for (int k = size - 1; k >= 0; --k)
                u = (u << 8) | b[k];
            if (is_float) {
                if (size == 4) {
                    float x;
                    const uint32_t v = uint32_t(u);
                    std::memcpy(&x, &v, 4);
                    return x;
                }
                double x;
                std::memcpy(&x, &u, 8);
                return x;
            }
            if (is_signed && (u >> (8 * size - 1)) != 0) return double(int64_t(u) - (int64_t(1) << (8 * size)));
            return double(u);
        };
        for (const Element& e : elements_) {
            const bool is_vertex = &e == vertex_;
            for (uint64_t row = 0; row < e.count; ++row) {
                double slot_values[slots] = {};
                for (size_t p = 0; p < e.properties.size(); ++p) {
                    const Property& prop = e.properties[p];
                    if (prop.count_size == 0) {
                        const double v = read(e, row, prop.size, prop.is_float, prop.is_signed);
                        if (is_vertex && vertex_slots_[p] != none) slot_values[vertex_slots_[p]] = v;
                        continue;
                    }
                    const double n = read(e, row, prop.count_size, false, false);
                    if (n * prop.size > double(body_.size() - pos))
                        throw InputError(path_, "", 0, 0,
                                         "the PLY body ends in " + e.name + " " + std::to_string(row) + " of the " +
                                             std::to_string(e.count) + " its header declares (its list of " +
                                             std::to_string(uint64_t(n)) + " items runs past the end, at byte " +
                                             std::to_string(pos) + " of the body)");
                    const bool indices = is_index_list(e, prop);
                    for (int64_t k = 0; k < int64_t(n); ++k) {
                        const double v = read(e, row, prop.size, prop.is_float, prop.is_signed);
                        if (indices) mesh_.corners.push_back(vertex_name(v, e, row, 0));
                    }
                    if (indices) mesh_.face_sizes.push_back(uint32_t(n));
                }
                if (is_vertex) add_vertex(slot_values);
            }
        }
    }
};

} // namespace

PolygonMesh read_ply(const std::string& path) {
    return PlyReader(path).run();
}

} // namespace lantern
