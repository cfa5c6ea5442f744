// Every BSDF's sampling against its pdf (chi-square, p = 0.01), sample weights against
// f·cos/pdf, energy conservation, and exact Fresnel values (../shared/reference/analytic.md).
#include "shared/math/bsdf.h"
#include "shared/math/rng.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace lantern::shader;

namespace {

GpuMaterial make_material(uint type, vec3 base, float roughness, float metallic = 0.0f,
                          float anisotropy = 0.0f) {
    GpuMaterial m;
    m.base_color = vec4(base, uintBitsToFloat(type));
    m.emission = vec4(0.0f);
    m.params = vec4(roughness, metallic, 1.5f, 0.0f);
    m.params2 = vec4(anisotropy, 20.0f, 0.4f, 1.0f);
    m.specular_color = vec4(1.0f);
    m.gooch_cool = vec4(0.0f, 0.0f, 0.6f, 0.3f);
    m.gooch_warm = vec4(0.6f, 0.0f, 0.0f, 0.3f);
    m.textures = vec4(uintBitsToFloat(NO_TEXTURE));
    m.alpha = vec4(1.0f, 0.5f, 0.0f, 0.0f);
    m.volume = vec4(0.0f);
    m.coat = vec4(0.0f);
    m.sheen = vec4(0.0f);
    m.layer_textures = vec4(uintBitsToFloat(NO_TEXTURE));
    m.layer_textures2 = vec4(uintBitsToFloat(NO_TEXTURE));
    m.coat_normal = vec4(0.0f);
    return m;
}

// metal_rough with glTF's layers: a clearcoat, a sheen, KHR_materials_specular.
GpuMaterial coated(float coat, float coat_roughness) {
    GpuMaterial m = make_material(MATERIAL_METAL_ROUGH, vec3(0.6f, 0.3f, 0.2f), 0.6f);
    m.coat = vec4(coat, coat_roughness, 0.0f, 0.0f);
    return m;
}
// A coat on a normal of its own (KHR_materials_clearcoat's clearcoatNormalTexture), tilted
// from the shading normal (0, 0, 1).
const vec3 kCoatNormal = normalize(vec3(0.35f, -0.2f, 1.0f));
GpuMaterial tilted_coat(float coat, float coat_roughness) {
    GpuMaterial m = coated(coat, coat_roughness);
    m.coat_normal = vec4(kCoatNormal, 1.0f);
    return m;
}
GpuMaterial sheened(vec3 colour, float roughness) {
    GpuMaterial m = make_material(MATERIAL_METAL_ROUGH, vec3(0.3f, 0.3f, 0.6f), 0.7f);
    m.sheen = vec4(colour, roughness);
    return m;
}
GpuMaterial specular(float factor, vec3 colour, float ior) {
    GpuMaterial m = make_material(MATERIAL_METAL_ROUGH, vec3(0.5f), 0.3f);
    m.specular_color = vec4(colour, factor);
    m.params.z = ior;
    return m;
}

struct Case {
    std::string name;
    GpuMaterial m;
};

std::vector<Case> cases() {
    return {
        {"diffuse", make_material(MATERIAL_DIFFUSE, vec3(0.7f), 0.5f)},
        {"phong", make_material(MATERIAL_PHONG, vec3(0.8f), 0.5f)},
        {"metal_rough dielectric", make_material(MATERIAL_METAL_ROUGH, vec3(0.9f, 0.5f, 0.2f), 0.4f)},
        {"metal_rough metal", make_material(MATERIAL_METAL_ROUGH, vec3(0.95f, 0.7f, 0.3f), 0.3f, 1.0f)},
        {"metal_rough anisotropic", make_material(MATERIAL_METAL_ROUGH, vec3(0.9f), 0.5f, 1.0f, 0.8f)},
        {"rough glass", make_material(MATERIAL_GLASS, vec3(1.0f), 0.4f)},
        {"metal_rough clearcoat", coated(1.0f, 0.3f)}, // (sharper lobes outrun the bins)
        {"metal_rough clearcoat on its own normal", tilted_coat(1.0f, 0.3f)},
        {"metal_rough sheen", sheened(vec3(0.9f, 0.7f, 0.5f), 0.4f)},
        {"metal_rough specular", specular(0.6f, vec3(1.0f, 0.6f, 0.4f), 1.8f)},
        {"metal_rough every layer", [] {
             GpuMaterial m = sheened(vec3(0.5f), 0.8f);
             m.coat = vec4(0.7f, 0.3f, 0.0f, 0.0f);
             m.specular_color = vec4(0.8f, 1.0f, 0.9f, 0.8f);
             return m;
         }()},
    };
}

SampleKey key(uint i) {
    SampleKey k;
    k.pixel = i;
    k.sample_index = i / 7919u;
    k.seed = 12345u;
    k.pad = 0u;
    return k;
}

vec3 random3(uint i) {
    return vec3(sample_1d(key(i), 0, 0), sample_1d(key(i), 0, 1), sample_1d(key(i), 0, 2));
}

vec3 incident(float theta_deg, float phi_deg = 30.0f) {
    float t = float(theta_deg) * PI / 180.0f, p = phi_deg * PI / 180.0f;
    return vec3(sin(t) * cos(p), sin(t) * sin(p), cos(t));
}

// Chi-square critical value (Wilson–Hilferty) at p = 0.01.
double chi2_critical(int dof) {
    double k = dof, z = 2.3263;
    double a = 1.0 - 2.0 / (9.0 * k) + z * std::sqrt(2.0 / (9.0 * k));
    return k * a * a * a;
}

} // namespace

TEST_CASE("BSDF sampling follows its pdf (chi-square, p = 0.01)") {
    const vec3 n(0.0f, 0.0f, 1.0f);
    const int theta_bins = 32, phi_bins = 32, n_samples = 400000;
    for (const Case& c : cases()) {
        for (float theta : {10.0f, 50.0f, 80.0f}) {
            for (float side : {1.0f, -1.0f}) {
                if (side < 0.0f && material_type(c.m) != MATERIAL_GLASS) continue;
                vec3 wo = incident(theta) * vec3(1.0f, 1.0f, side);
                std::vector<double> observed(theta_bins * phi_bins + 1, 0.0);
                for (int i = 0; i < n_samples; ++i) {
                    BsdfSample s;
                    if (!bsdf_sample(c.m, n, wo, random3(uint(i)), s)) {
                        observed.back() += 1.0;
                        continue;
                    }
                    float th = std::acos(clamp(s.wi.z, -1.0f, 1.0f));
                    int bt = std::min(int(th / PI * theta_bins), theta_bins - 1);
                    float ph = std::atan2(s.wi.y, s.wi.x);
                    if (ph < 0.0f) ph += TWO_PI;
                    int bp = std::min(int(ph / TWO_PI * phi_bins), phi_bins - 1);
                    observed[bt * phi_bins + bp] += 1.0;
                }
                // expected counts: integrate the pdf over each (θ, φ) bin numerically
                // (bins uniform in θ resolve the sharp lobes near the poles)
                std::vector<double> expected(observed.size(), 0.0);
                const int sub = 24;
                double total = 0.0;
                for (int bt = 0; bt < theta_bins; ++bt)
                    for (int bp = 0; bp < phi_bins; ++bp) {
                        double sum = 0.0;
                        for (int i = 0; i < sub; ++i)
                            for (int j = 0; j < sub; ++j) {
                                double th = PI * (bt + (i + 0.5) / sub) / theta_bins;
                                double ph = TWO_PI * (bp + (j + 0.5) / sub) / phi_bins;
                                double st = std::sin(th);
                                vec3 wi(float(st * std::cos(ph)), float(st * std::sin(ph)), float(std::cos(th)));
                                sum += bsdf_pdf(c.m, n, wo, wi) * st;
                            }
                        double area = (PI / theta_bins) * (TWO_PI / phi_bins);
                        expected[bt * phi_bins + bp] = sum / (sub * sub) * area * n_samples;
                        total += expected[bt * phi_bins + bp];
                    }
                expected.back() = std::max(0.0, n_samples - total);
                // pool bins with small expectations (Pearson's rule of thumb)
                double chi2 = 0.0, pool_obs = 0.0, pool_exp = 0.0;
                int dof = -1;
                for (size_t i = 0; i < observed.size(); ++i) {
                    if (expected[i] < 5.0) {
                        pool_obs += observed[i];
                        pool_exp += expected[i];
                        continue;
                    }
                    chi2 += (observed[i] - expected[i]) * (observed[i] - expected[i]) / expected[i];
                    dof++;
                }
                if (pool_exp >= 5.0) {
                    chi2 += (pool_obs - pool_exp) * (pool_obs - pool_exp) / pool_exp;
                    dof++;
                } else {
                    CHECK(pool_obs < 5.0 + 5.0 * std::sqrt(pool_exp + 1.0));
                }
                INFO(c.name << " at " << theta << "° side " << side << ": chi2 " << chi2 << " dof " << dof);
                CHECK(chi2 < chi2_critical(dof));
            }
        }
    }
}

TEST_CASE("BSDF sample weights equal f·cos/pdf, and directional albedo is at most 1") {
    const vec3 n(0.0f, 0.0f, 1.0f);
    for (Case c : cases()) {
        c.m.base_color = vec4(vec3(1.0f), c.m.base_color.w);
        c.m.specular_color = vec4(1.0f);
        for (float theta : {0.0f, 30.0f, 60.0f, 85.0f}) {
            vec3 wo = incident(theta);
            double albedo = 0.0;
            const int n_samples = 100000;
            for (int i = 0; i < n_samples; ++i) {
                BsdfSample s;
                if (!bsdf_sample(c.m, n, wo, random3(uint(i) + 999u), s)) continue;
                vec3 expected = bsdf_eval(c.m, n, wo, s.wi) / bsdf_pdf(c.m, n, wo, s.wi);
                REQUIRE(s.weight.x == Approx(expected.x).epsilon(1e-3));
                albedo += s.weight.y;
            }
            albedo /= n_samples;
            INFO(c.name << " at " << theta << "°: albedo " << albedo);
            CHECK(albedo <= 1.01);
            CHECK(albedo > 0.3);
        }
    }
}

TEST_CASE("smooth glass and mirror: delta lobes with Fresnel-weighted choice") {
    const vec3 n(0.0f, 0.0f, 1.0f);
    GpuMaterial glass = make_material(MATERIAL_GLASS, vec3(1.0f), 0.0f);
    vec3 wo = incident(45.0f, 0.0f);
    int reflected = 0;
    const int n_samples = 200000;
    for (int i = 0; i < n_samples; ++i) {
        BsdfSample s;
        REQUIRE(bsdf_sample(glass, n, wo, random3(uint(i)), s));
        CHECK((s.flags & BSDF_DELTA) != 0u);
        if ((s.flags & BSDF_TRANSMISSION) == 0u) {
            reflected++;
        } else if (i < 100) {
            // Snell: 45° in air → 28.1255° in glass
            CHECK(std::acos(-s.wi.z) * 180.0 / PI == Approx(28.1255).margin(1e-3));
        }
    }
    CHECK(double(reflected) / n_samples == Approx(0.050240).margin(0.002));
    // from inside beyond the critical angle: always reflected
    vec3 inside = incident(50.0f) * vec3(1.0f, 1.0f, -1.0f);
    BsdfSample s;
    REQUIRE(bsdf_sample(glass, n, inside, vec3(0.99f), s));
    CHECK((s.flags & BSDF_TRANSMISSION) == 0u);
    GpuMaterial mirror = make_material(MATERIAL_MIRROR, vec3(0.9f), 0.0f);
    REQUIRE(bsdf_sample(mirror, n, wo, vec3(0.5f), s));
    CHECK(s.wi.x == Approx(-wo.x));
    CHECK(s.wi.z == Approx(wo.z));
    CHECK(s.weight.x == Approx(0.9f));
}

TEST_CASE("exact Fresnel reflectance (analytic.md)") {
    auto at = [](double deg, float eta) { return fresnel_dielectric(float(std::cos(deg * PI / 180.0)), eta); };
    CHECK(at(0, 1.5f) == Approx(0.040000).margin(1e-6));
    CHECK(at(30, 1.5f) == Approx(0.041523).margin(1e-6));
    CHECK(at(45, 1.5f) == Approx(0.050240).margin(1e-6));
    CHECK(at(60, 1.5f) == Approx(0.089187).margin(1e-6));
    CHECK(at(75, 1.5f) == Approx(0.253061).margin(1e-6));
    CHECK(at(89, 1.5f) == Approx(0.904185).margin(2e-6));
    CHECK(at(0, 1.33f) == Approx(0.020059).margin(1e-6));
    // Brewster: p-polarised reflectance vanishes at atan(1.5)
    vec2 sp = fresnel_dielectric_sp(float(std::cos(56.3099 * PI / 180.0)), 1.5f);
    CHECK(sp.y == Approx(0.0).margin(1e-8));
    // from inside: 30° gives 0.055190; beyond the critical angle 41.8103°, TIR
    CHECK(at(30, 1.0f / 1.5f) == Approx(0.055190).margin(1e-6));
    CHECK(at(41.80, 1.0f / 1.5f) < 1.0f);
    CHECK(at(41.82, 1.0f / 1.5f) == 1.0f);
    vec3 t;
    CHECK_FALSE(refract_direction(incident(42.0f), vec3(0, 0, 1), 1.0f / 1.5f, t));
}

TEST_CASE("Gooch shading goes from cool to warm with the light") {
    GpuMaterial m = make_material(MATERIAL_GOOCH, vec3(0.5f), 0.5f);
    vec3 n(0, 0, 1), wo = incident(30.0f);
    vec3 lit = gooch_shade(m, n, wo, vec3(0, 0, 1));
    vec3 unlit = gooch_shade(m, n, wo, vec3(0, 0, -1));
    CHECK(lit.x > unlit.x);  // warm = red
    CHECK(unlit.z > lit.z);  // cool = blue
    CHECK(unlit.z == Approx(std::min(0.6f + 0.3f * 0.5f, 1.0f)).margin(1e-3));
}

// Directional albedo by quadrature over the hemisphere (midpoint, fine in theta).
double quadrature_albedo(const GpuMaterial& m, vec3 wo) {
    const int nt = 1200, np = 400;
    double sum = 0.0;
    for (int i = 0; i < nt; ++i) {
        double th = 0.5 * PI * (i + 0.5) / nt;
        for (int j = 0; j < np; ++j) {
            double ph = TWO_PI * (j + 0.5) / np;
            vec3 wi(float(std::sin(th) * std::cos(ph)), float(std::sin(th) * std::sin(ph)), float(std::cos(th)));
            sum += bsdf_eval(m, vec3(0.0f, 0.0f, 1.0f), wo, wi).y * std::sin(th);
        }
    }
    return sum * (0.5 * PI / nt) * (TWO_PI / np);
}

TEST_CASE("glTF layers: a clearcoat over black reflects as a bare dielectric of its roughness") {
    // Over a black, specular-free base only the coat reflects: GGX with Schlick's F0 0.04
    // (ior 1.5), which is what a bare dielectric metal_rough of the coat's roughness is.
    for (float r : {0.15f, 0.4f}) {
        GpuMaterial coat = coated(1.0f, r);
        coat.base_color = vec4(vec3(0.0f), coat.base_color.w);
        coat.specular_color = vec4(1.0f, 1.0f, 1.0f, 0.0f);
        GpuMaterial bare = make_material(MATERIAL_METAL_ROUGH, vec3(0.0f), r);
        for (float theta : {0.0f, 60.0f}) {
            INFO("roughness " << r << " at " << theta << " degrees");
            const double e = quadrature_albedo(bare, incident(theta));
            CHECK(quadrature_albedo(coat, incident(theta)) == Approx(e).epsilon(1e-4));
            coat.coat.x = 0.5f; // half a coat reflects half as much
            CHECK(quadrature_albedo(coat, incident(theta)) == Approx(0.5 * e).epsilon(1e-4));
            coat.coat.x = 1.0f;
            // (and about Schlick's 0.04 at normal incidence)
            if (theta == 0.0f && r < 0.2f) CHECK(e == Approx(0.04).epsilon(0.02));
        }
    }
}

TEST_CASE("glTF layers: a coat on its own normal reflects as the coat turned to that normal") {
    // Over a black, specular-free base only the coat reflects, so the material with the coat
    // tilted to kCoatNormal (and the shading normal +z) is the plain coat whose shading
    // normal is kCoatNormal.
    GpuMaterial own = tilted_coat(1.0f, 0.3f);
    own.base_color = vec4(vec3(0.0f), own.base_color.w);
    own.specular_color = vec4(1.0f, 1.0f, 1.0f, 0.0f);
    GpuMaterial plain = own;
    plain.coat_normal = vec4(0.0f);
    const vec3 n(0.0f, 0.0f, 1.0f);
    int compared = 0;
    for (float to : {5.0f, 40.0f, 70.0f})
        for (float ti : {10.0f, 35.0f, 60.0f})
            for (float phi : {0.0f, 110.0f, 200.0f, 290.0f}) {
                vec3 wo = incident(to, 30.0f);
                vec3 wi = incident(ti, phi);
                if (dot(wo, kCoatNormal) <= 0.0f || dot(wi, kCoatNormal) <= 0.0f) continue;
                vec3 turned = bsdf_eval(plain, kCoatNormal, wo, wi);
                INFO(to << "° to " << ti << "° at " << phi << "°");
                CHECK(bsdf_eval(own, n, wo, wi).y == Approx(turned.y).epsilon(1e-5).margin(1e-9));
                ++compared;
            }
    CHECK(compared > 20);
    // ...and unlike the coat on the shading normal.
    vec3 wo = incident(40.0f, 30.0f);
    vec3 wi = incident(40.0f, 210.0f);
    CHECK(std::abs(bsdf_eval(own, n, wo, wi).y - bsdf_eval(plain, n, wo, wi).y) >
          0.2f * bsdf_eval(plain, n, wo, wi).y);
}

TEST_CASE("glTF layers: the sheen's albedo fit is the sheen lobe's directional albedo") {
    // (tools/tables/make_sheen_albedo.py fits log E per roughness row; it says 0.0205 at worst.)
    for (float r : {0.2f, 0.4667f, 0.8f, 1.0f})
        for (float mu : {0.2f, 0.4667f, 0.8667f, 1.0f}) {
            GpuMaterial m = sheened(vec3(1.0f), r);
            m.base_color = vec4(vec3(0.0f), m.base_color.w);
            m.specular_color = vec4(1.0f, 1.0f, 1.0f, 0.0f);
            vec3 wo(std::sqrt(1.0f - mu * mu), 0.0f, mu);
            // (What is under the sheen is black: this is the lobe alone.)
            double e = quadrature_albedo(m, wo);
            INFO("roughness " << r << ", cos " << mu << ": quadrature " << e << ", table "
                              << sheen_albedo(mu, r));
            CHECK(sheen_albedo(mu, r) == Approx(e).margin(0.025));
        }
}

TEST_CASE("glTF layers: KHR_materials_specular scales and tints the dielectric reflection") {
    // A black dielectric at normal incidence reflects its F0 (less a little shadowing):
    // ((ior - 1) / (ior + 1))^2 x colour x factor, what green has here, against glTF's
    // default 0.04 (ior 1.5) measured the same way.
    auto black = [](GpuMaterial m) {
        m.base_color = vec4(vec3(0.0f), m.base_color.w);
        m.params.x = 0.2f;
        return m;
    };
    const double plain = quadrature_albedo(black(specular(1.0f, vec3(1.0f), 1.5f)), incident(0.0f));
    CHECK(plain == Approx(0.04).epsilon(0.02));
    const double tinted =
        quadrature_albedo(black(specular(0.5f, vec3(1.0f, 2.0f, 0.5f), 2.0f)), incident(0.0f));
    CHECK(tinted / plain == Approx((2.0 / 9.0 * 0.5) / 0.04).epsilon(0.01));
}
