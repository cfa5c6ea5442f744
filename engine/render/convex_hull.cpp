#include "render/convex_hull.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <cstdio>
#include <cstdlib>

namespace lantern {

ConvexHull convex_hull(const std::vector<glm::dvec3>& points) {
    ConvexHull h;
    if (points.size() < 4) {
        h.error = "fewer than four vertices";
        return h;
    }
    std::vector<coordT> coords;
    coords.reserve(points.size() * 3);
    for (const glm::dvec3& q : points) coords.insert(coords.end(), {q.x, q.y, q.z});
    char* text = nullptr;
    size_t text_size = 0;
    FILE* errors = open_memstream(&text, &text_size);
    qhT qh_storage;
    qhT* qh = &qh_storage;
    qh_zero(qh, errors);
    char options[] = "qhull Qt FA"; // triangulated output, with its area and volume
    const int status = qh_new_qhull(qh, 3, int(points.size()), coords.data(), False, options, nullptr, errors);
    if (status == 0 && qh->hasAreaVolume) {
        h.ok = true;
        h.area = qh->totarea;
        h.volume = qh->totvol;
        vertexT* vertex;
        FORALLvertices {
            const coordT* c = vertex->point;
            h.vertices.emplace_back(c[0], c[1], c[2]);
        }
    }
    qh_freeqhull(qh, !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(qh, &curlong, &totlong);
    std::fclose(errors);
    if (!h.ok) {
        const std::string message = text ? std::string(text) : std::string();
        h.error = message.find("flat") != std::string::npos || message.find("coplanar") != std::string::npos
                      ? "the vertices are coplanar"
                      : "qhull failed: " + message.substr(0, message.find('\n'));
    }
    std::free(text);
    return h;
}

} // namespace lantern
