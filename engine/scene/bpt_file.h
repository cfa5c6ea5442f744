// Bezier patch files (.bpt, the text format the Utah teapot's patches are usually published
// in): the number of patches, then for each patch its degrees in u and v ("3 3": Lantern
// reads bicubic patches only) and its 16 control points, one "x y z" per line. Lines that
// start with '#' are comments. Written here: the format is a list of numbers.
#pragma once

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace lantern {

// The control points, 16 per patch in file order (the scene's BezierPatchSet layout).
// InputError naming the file, line and column for anything else: a count that is not a positive
// integer, degrees other than 3 3, a missing or non-finite coordinate, text after the last
// patch, a count beyond the memory budget.
std::vector<glm::vec3> read_bpt_file(const std::string& path);
// The same over text already read (`path` names it in errors).
std::vector<glm::vec3> parse_bpt(const std::string& text, const std::string& path);

} // namespace lantern
