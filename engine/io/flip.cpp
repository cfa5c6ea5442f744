#include "io/flip.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace lantern {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Plane of one channel with clamp-to-edge reads.
struct Plane {
    int width = 0, height = 0;
    std::vector<float> v;
    Plane(int w, int h) : width(w), height(h), v(size_t(w) * size_t(h), 0.0f) {}
    float& at(int x, int y) { return v[size_t(y) * width + x]; }
    float get(int x, int y) const {
        x = std::clamp(x, 0, width - 1);
        y = std::clamp(y, 0, height - 1);
        return v[size_t(y) * width + x];
    }
};

// Separable convolution: `kx` along rows, then `ky` along columns (both centred).
Plane convolve(const Plane& in, const std::vector<float>& kx, const std::vector<float>& ky) {
    const int rx = int(kx.size() / 2), ry = int(ky.size() / 2);
    Plane tmp(in.width, in.height), out(in.width, in.height);
    for (int y = 0; y < in.height; ++y)
        for (int x = 0; x < in.width; ++x) {
            float s = 0.0f;
            for (int i = -rx; i <= rx; ++i)
                s += kx[size_t(i + rx)] * in.get(x + i, y);
            tmp.at(x, y) = s;
        }
    for (int y = 0; y < in.height; ++y)
        for (int x = 0; x < in.width; ++x) {
            float s = 0.0f;
            for (int i = -ry; i <= ry; ++i)
                s += ky[size_t(i + ry)] * tmp.get(x, y + i);
            out.at(x, y) = s;
        }
    return out;
}

// sRGB primaries, D65 white.
const glm::dmat3 kRgbToXyz =
    glm::transpose(glm::dmat3(0.4124564, 0.3575761, 0.1804375, 0.2126729, 0.7151522, 0.0721750,
                              0.0193339, 0.1191920, 0.9503041));
const glm::dmat3 kXyzToRgb = glm::inverse(kRgbToXyz);
const glm::dvec3 kWhite = kRgbToXyz * glm::dvec3(1.0);

// Linearized CIELab (no cube root): the opponent space in which FLIP filters.
glm::dvec3 xyz_to_ycxcz(glm::dvec3 xyz) {
    glm::dvec3 n = xyz / kWhite;
    return {116.0 * n.y - 16.0, 500.0 * (n.x - n.y), 200.0 * (n.y - n.z)};
}

glm::dvec3 ycxcz_to_xyz(glm::dvec3 c) {
    double y = (c.x + 16.0) / 116.0;
    return glm::dvec3(c.y / 500.0 + y, y, y - c.z / 200.0) * kWhite;
}

double lab_f(double t) {
    const double d = 6.0 / 29.0;
    return t > d * d * d ? std::cbrt(t) : t / (3.0 * d * d) + 4.0 / 29.0;
}

// CIELab with the Hunt effect (chroma scaled by lightness), as FLIP compares colours.
glm::dvec3 hunt_lab(glm::dvec3 rgb) {
    glm::dvec3 n = (kRgbToXyz * rgb) / kWhite;
    double fx = lab_f(n.x), fy = lab_f(n.y), fz = lab_f(n.z);
    double l = 116.0 * fy - 16.0, a = 500.0 * (fx - fy), b = 200.0 * (fy - fz);
    return {l, 0.01 * l * a, 0.01 * l * b};
}

double hyab(glm::dvec3 p, glm::dvec3 q) {
    glm::dvec3 d = p - q;
    return std::abs(d.x) + std::sqrt(d.y * d.y + d.z * d.z);
}

// One Gaussian term a·sqrt(pi/b)·exp(-pi² r²/b) of a contrast-sensitivity filter, sampled
// per pixel (r in degrees), as a 1D factor: the 2D term is the outer product with itself.
std::vector<float> csf_factor(double b, double ppd, int radius) {
    std::vector<float> k(size_t(2 * radius + 1));
    for (int i = -radius; i <= radius; ++i) {
        double r = double(i) / ppd;
        k[size_t(i + radius)] = float(std::exp(-kPi * kPi * r * r / b));
    }
    return k;
}

struct CsfTerm {
    double a, b;
};

// Filters one channel by sum_i a_i sqrt(pi/b_i) G_i, normalized to unit sum. The paper's
// constants: achromatic (1, 0.0047), red-green (1, 0.0053), blue-yellow (34.1, 0.04) +
// (13.5, 0.025); b in degrees².
Plane csf_filter(const Plane& in, const std::vector<CsfTerm>& terms, double ppd, int radius) {
    Plane out(in.width, in.height);
    double total = 0.0;
    std::vector<std::pair<double, std::vector<float>>> factors;
    for (const CsfTerm& t : terms) {
        std::vector<float> k = csf_factor(t.b, ppd, radius);
        double s = 0.0;
        for (float v : k)
            s += v;
        double weight = t.a * std::sqrt(kPi / t.b);
        total += weight * s * s;
        factors.push_back({weight, std::move(k)});
    }
    for (auto& [weight, k] : factors) {
        Plane part = convolve(in, k, k);
        const float w = float(weight / total);
        for (size_t i = 0; i < out.v.size(); ++i)
            out.v[i] += w * part.v[i];
    }
    return out;
}

// Derivative-of-Gaussian filters for edges (first) and points (second derivative), each
// scaled so that its positive weights sum to 1 and its negative ones to -1.
std::vector<float> normalized_signed(std::vector<float> k) {
    double pos = 0.0, neg = 0.0;
    for (float v : k)
        (v > 0 ? pos : neg) += v;
    for (float& v : k)
        v = float(v > 0 ? v / pos : (neg < 0 ? -v / neg : 0.0));
    return k;
}

struct FeatureKernels {
    std::vector<float> gauss, edge, point;
};

FeatureKernels feature_kernels(double ppd) {
    const double sigma = 0.5 * 0.082 * ppd; // w = 0.082 degrees
    const int radius = int(std::ceil(3.0 * sigma));
    FeatureKernels k;
    double gsum = 0.0;
    for (int i = -radius; i <= radius; ++i) {
        double g = std::exp(-double(i) * i / (2.0 * sigma * sigma));
        k.gauss.push_back(float(g));
        k.edge.push_back(float(-double(i) * g));
        k.point.push_back(float((double(i) * i / (sigma * sigma) - 1.0) * g));
        gsum += g;
    }
    for (float& v : k.gauss)
        v = float(v / gsum);
    k.edge = normalized_signed(k.edge);
    k.point = normalized_signed(k.point);
    return k;
}

struct Features {
    Plane edge, point; // gradient magnitudes
};

Features features(const Plane& y, const FeatureKernels& k) {
    Plane ex = convolve(y, k.edge, k.gauss), ey = convolve(y, k.gauss, k.edge);
    Plane px = convolve(y, k.point, k.gauss), py = convolve(y, k.gauss, k.point);
    Features f{Plane(y.width, y.height), Plane(y.width, y.height)};
    for (size_t i = 0; i < y.v.size(); ++i) {
        f.edge.v[i] = std::hypot(ex.v[i], ey.v[i]);
        f.point.v[i] = std::hypot(px.v[i], py.v[i]);
    }
    return f;
}

struct Opponent {
    Plane y, cx, cz;
};

Opponent to_opponent(const Image& image, const PngOptions& display) {
    const int w = int(image.width), h = int(image.height);
    Opponent o{Plane(w, h), Plane(w, h), Plane(w, h)};
    const double scale = std::exp2(double(display.exposure));
    for (size_t i = 0; i < image.pixel_count(); ++i) {
        glm::dvec3 rgb;
        for (int c = 0; c < 3; ++c) {
            float v = image.rgb[3 * i + size_t(c)];
            rgb[c] = std::isfinite(v) ? tonemap_value(float(v * scale), display.tonemap) : 0.0;
        }
        glm::dvec3 c = xyz_to_ycxcz(kRgbToXyz * rgb);
        o.y.v[i] = float(c.x);
        o.cx.v[i] = float(c.y);
        o.cz.v[i] = float(c.z);
    }
    return o;
}

Opponent filtered(const Opponent& o, double ppd) {
    const double b_max = 0.04;
    const int radius = int(std::ceil(3.0 * std::sqrt(b_max / (2.0 * kPi * kPi)) * ppd));
    return {csf_filter(o.y, {{1.0, 0.0047}}, ppd, radius),
            csf_filter(o.cx, {{1.0, 0.0053}}, ppd, radius),
            csf_filter(o.cz, {{34.1, 0.04}, {13.5, 0.025}}, ppd, radius)};
}

} // namespace

FlipResult flip_error(const Image& test, const Image& reference, const FlipOptions& options) {
    check_image(test, "FLIP test image");
    check_image(reference, "FLIP reference image");
    if (test.width != reference.width || test.height != reference.height)
        throw std::invalid_argument("FLIP needs images of the same size, not " +
                                    std::to_string(test.width) + "x" + std::to_string(test.height) +
                                    " and " + std::to_string(reference.width) + "x" +
                                    std::to_string(reference.height));
    if (!(options.pixels_per_degree > 0.0) || !std::isfinite(options.pixels_per_degree))
        throw std::invalid_argument("FLIP pixels per degree must be positive");
    FlipResult result;
    const size_t n = test.pixel_count();
    result.error.assign(n, 0.0f);
    if (n == 0) return result;
    const double ppd = options.pixels_per_degree;

    const Opponent t = to_opponent(test, options.display),
                   r = to_opponent(reference, options.display);
    const Opponent tf = filtered(t, ppd), rf = filtered(r, ppd);

    // Feature detection runs on normalized lightness of the unfiltered images.
    const FeatureKernels fk = feature_kernels(ppd);
    auto normalized_y = [](const Plane& y) {
        Plane out = y;
        for (float& v : out.v)
            v = (v + 16.0f) / 116.0f;
        return out;
    };
    const Features ft = features(normalized_y(t.y), fk), fr = features(normalized_y(r.y), fk);

    const double qc = 0.7, qf = 0.5, pc = 0.4, pt = 0.95;
    const double cmax = std::pow(hyab(hunt_lab({0, 1, 0}), hunt_lab({0, 0, 1})), qc);
    auto back_to_rgb = [](const Opponent& o, size_t i) {
        glm::dvec3 rgb = kXyzToRgb * ycxcz_to_xyz({o.y.v[i], o.cx.v[i], o.cz.v[i]});
        return glm::clamp(rgb, glm::dvec3(0.0), glm::dvec3(1.0));
    };
    double sum = 0.0;
    for (size_t i = 0; i < n; ++i) {
        double color =
            std::pow(hyab(hunt_lab(back_to_rgb(tf, i)), hunt_lab(back_to_rgb(rf, i))), qc);
        // Compresses large differences, which look alike, into the top of the range.
        double dc = color < pc * cmax ? pt / (pc * cmax) * color
                                      : pt + (color - pc * cmax) / (cmax - pc * cmax) * (1.0 - pt);
        dc = std::clamp(dc, 0.0, 1.0);
        double df = std::pow(std::max(std::abs(ft.edge.v[i] - fr.edge.v[i]),
                                      std::abs(ft.point.v[i] - fr.point.v[i])) /
                                 std::sqrt(2.0),
                             qf);
        df = std::clamp(df, 0.0, 1.0);
        double e = std::pow(dc, 1.0 - df);
        result.error[i] = float(e);
        sum += e;
        result.max = std::max(result.max, e);
    }
    result.mean = sum / double(n);
    return result;
}

std::vector<uint8_t> error_heatmap(const std::vector<float>& error) {
    // Stops of a dark-to-bright ramp whose lightness rises steadily, so that the picture
    // reads in grey too.
    static const glm::dvec3 stops[] = {{0.00, 0.00, 0.02}, {0.25, 0.06, 0.45}, {0.62, 0.16, 0.50},
                                       {0.92, 0.36, 0.32}, {0.99, 0.68, 0.35}, {0.99, 0.96, 0.74}};
    const int last = int(sizeof stops / sizeof stops[0]) - 1;
    std::vector<uint8_t> bytes(error.size() * 3);
    for (size_t i = 0; i < error.size(); ++i) {
        double e = std::isfinite(error[i]) ? std::clamp(double(error[i]), 0.0, 1.0) : 1.0;
        double pos = e * last;
        int k = std::min(int(pos), last - 1);
        glm::dvec3 c = glm::mix(stops[k], stops[k + 1], pos - k);
        for (int ch = 0; ch < 3; ++ch)
            bytes[3 * i + size_t(ch)] = uint8_t(std::lround(c[ch] * 255.0));
    }
    return bytes;
}

} // namespace lantern
