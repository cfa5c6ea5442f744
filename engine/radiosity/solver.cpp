#include "radiosity/solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

namespace lantern::radiosity {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

double channel_sum(glm::vec3 c) {
    return double(c.x) + double(c.y) + double(c.z);
}

// Power (area x radiance, summed over RGB) of the emission, the residual's yardstick.
double emitted_power(const std::vector<Element>& elements, const std::vector<glm::vec3>& e) {
    double total = 0.0;
    for (size_t i = 0; i < elements.size(); ++i)
        total += elements[i].area * channel_sum(glm::abs(e[i]));
    return total;
}

} // namespace

double SparseRows::row_sum(uint32_t row) const {
    double s = 0.0;
    for (uint64_t k = offsets[row]; k < offsets[row + 1]; ++k)
        s += values[k];
    return s;
}

SparseRows gather_rows(uint32_t n, uint32_t batch, const RowFn& rows) {
    SparseRows f;
    f.offsets.reserve(size_t(n) + 1);
    std::vector<float> out;
    std::vector<uint32_t> ids;
    batch = std::max(batch, 1u);
    for (uint32_t begin = 0; begin < n; begin += batch) {
        uint32_t count = std::min(batch, n - begin);
        ids.resize(count);
        std::iota(ids.begin(), ids.end(), begin);
        rows(ids, out);
        for (uint32_t r = 0; r < count; ++r) {
            const float* row = out.data() + size_t(r) * n;
            for (uint32_t j = 0; j < n; ++j) {
                if (row[j] > 0.0f) {
                    f.columns.push_back(j);
                    f.values.push_back(row[j]);
                }
            }
            f.offsets.push_back(f.values.size());
        }
    }
    return f;
}

std::vector<glm::vec3> solve_iterative(const std::vector<Element>& elements, const SparseRows& f,
                                       bool gauss_seidel, const RadiositySettings& settings,
                                       glm::vec3 background, std::vector<glm::vec3> initial,
                                       SolveStats& stats) {
    auto t0 = Clock::now();
    const size_t n = elements.size();
    // The background is one more emitter, seen through what the rows leave of the hemisphere.
    std::vector<glm::vec3> e(n);
    for (size_t i = 0; i < n; ++i) {
        float sky = std::max(0.0f, 1.0f - float(f.row_sum(uint32_t(i))));
        e[i] = elements[i].emission + elements[i].reflectance * sky * background;
    }
    std::vector<glm::vec3> l = initial.size() == n ? std::move(initial) : e;
    const double total = emitted_power(elements, e);
    stats = SolveStats{};
    if (!(total > 0.0)) {
        stats.converged = true;
        stats.seconds = seconds_since(t0);
        return std::vector<glm::vec3>(n, glm::vec3(0.0f));
    }
    std::vector<glm::vec3> next(n);
    for (uint32_t it = 0; it < settings.max_iterations; ++it) {
        std::vector<glm::vec3>& out = gauss_seidel ? l : next;
        double change = 0.0;
        for (size_t i = 0; i < n; ++i) {
            glm::vec3 gathered(0.0f);
            for (uint64_t k = f.offsets[i]; k < f.offsets[i + 1]; ++k)
                gathered += f.values[k] * l[f.columns[k]];
            glm::vec3 value = e[i] + elements[i].reflectance * gathered;
            change += elements[i].area * channel_sum(glm::abs(value - l[i]));
            out[i] = value;
        }
        if (!gauss_seidel) l.swap(next);
        stats.iterations = it + 1;
        stats.residual = change / total;
        if (stats.residual < settings.tolerance) {
            stats.converged = true;
            break;
        }
    }
    stats.seconds = seconds_since(t0);
    return l;
}

std::vector<glm::vec3> solve_progressive(const std::vector<Element>& elements, const RowFn& columns,
                                         const RadiositySettings& settings, SolveStats& stats) {
    auto t0 = Clock::now();
    const uint32_t n = uint32_t(elements.size());
    std::vector<glm::vec3> l(n), unshot(n);
    for (uint32_t i = 0; i < n; ++i)
        l[i] = unshot[i] = elements[i].emission;
    const double total = emitted_power(elements, l);
    stats = SolveStats{};
    if (!(total > 0.0)) {
        stats.converged = true;
        stats.seconds = seconds_since(t0);
        return l;
    }
    std::vector<uint32_t> order(n), shooters;
    std::vector<double> power(n);
    std::vector<glm::vec3> shot;
    std::vector<float> f;
    const uint32_t batch = std::min(std::max(settings.shoot_batch, 1u), n);
    for (uint32_t step = 0; step < settings.max_iterations; ++step) {
        double left = 0.0;
        for (uint32_t i = 0; i < n; ++i) {
            power[i] = elements[i].area * channel_sum(unshot[i]);
            left += power[i];
        }
        stats.residual = left / total;
        if (stats.residual < settings.tolerance) {
            stats.converged = true;
            break;
        }
        // The shooters: the patches holding the most unshot power.
        std::iota(order.begin(), order.end(), 0u);
        std::partial_sort(order.begin(), order.begin() + batch, order.end(),
                          [&](uint32_t a, uint32_t b) { return power[a] > power[b]; });
        shooters.clear();
        for (uint32_t k = 0; k < batch && power[order[k]] > 0.0; ++k)
            shooters.push_back(order[k]);
        auto tf = Clock::now();
        columns(shooters, f);
        stats.form_factor_seconds += seconds_since(tf);
        stats.form_factors += uint64_t(shooters.size()) * n;
        shot.resize(shooters.size());
        for (size_t s = 0; s < shooters.size(); ++s) {
            shot[s] = unshot[shooters[s]];
            unshot[shooters[s]] = glm::vec3(0.0f);
        }
        // What j receives from shooter s: rho_j F_js U_s.
        for (size_t s = 0; s < shooters.size(); ++s) {
            const float* column = f.data() + s * n;
            for (uint32_t j = 0; j < n; ++j) {
                if (!(column[j] > 0.0f)) continue;
                glm::vec3 d = elements[j].reflectance * column[j] * shot[s];
                l[j] += d;
                unshot[j] += d;
            }
        }
        stats.iterations = step + 1;
        stats.shots += uint32_t(shooters.size());
    }
    // Ambient: the unshot power spread evenly, with its interreflections at the mean
    // reflectance (a geometric series).
    glm::dvec3 unshot_area(0.0), reflect_area(0.0);
    double area = 0.0;
    for (uint32_t i = 0; i < n; ++i) {
        unshot_area += glm::dvec3(unshot[i]) * double(elements[i].area);
        reflect_area += glm::dvec3(elements[i].reflectance) * double(elements[i].area);
        area += elements[i].area;
    }
    glm::dvec3 mean_reflectance = glm::min(reflect_area / area, glm::dvec3(0.999));
    glm::vec3 ambient = glm::vec3(unshot_area / area / (glm::dvec3(1.0) - mean_reflectance));
    for (uint32_t i = 0; i < n; ++i)
        l[i] += elements[i].reflectance * ambient;
    stats.seconds = seconds_since(t0) - stats.form_factor_seconds;
    return l;
}

} // namespace lantern::radiosity
