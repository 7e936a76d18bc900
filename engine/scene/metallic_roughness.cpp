#include "scene/metallic_roughness.h"

#include "util/shading_constants.h"

#include <algorithm>

namespace gbr {
namespace {
constexpr double kAmbient = 0.1;        // the scene-file default, so both kinds of scene agree
}  // namespace

PhongTerms phongFromMetallicRoughness(const glm::dvec3& base_color, double metallic,
                                      double roughness) {
    const glm::dvec3 base = glm::clamp(base_color, 0.0, 1.0);
    const double m = std::clamp(metallic, 0.0, 1.0);
    const double r = std::clamp(roughness, 0.0, 1.0);
    PhongTerms t;
    // Reflectance at normal incidence, split into magnitude (k_specular) and tint (colour).
    const glm::dvec3 f0 = glm::mix(glm::dvec3(kDielectricF0), base, m);
    const double e = std::max({f0.r, f0.g, f0.b});
    t.specular_color = e > 0.0 ? glm::clamp(f0 / e, 0.0, 1.0) : glm::dvec3(1.0);
    // Blinn-Phong exponent matching a Beckmann/GGX lobe of alpha = r^2, divided by 4 because
    // gbr's lobe is Phong (reflect(l, n) . v): the angle to the mirror direction is about
    // twice the half-vector angle.
    const double alpha = std::max(r * r, kMinRoughnessAlpha);
    t.shininess = std::clamp((2.0 / (alpha * alpha) - 2.0) / 4.0, 1.0, kMaxRoughnessShininess);
    // A Phong lobe k_s (r.v)^n reflects k_s * 2 / (n + 2) of the incident light (with k = 1
    // meaning a white Lambertian surface), so it carries the energy e when k_s = e (n + 2) / 2.
    // Smooth surfaces would need k_s > 1: cap it, leaving dielectrics at least 2/3 of the
    // budget for their diffuse term and giving metals all of it.
    t.k_ambient = kAmbient;
    const double cap = (1.0 - kAmbient) * (1.0 / 3.0 + (2.0 / 3.0) * m);
    t.k_specular = std::min(e * (t.shininess + 2.0) / 2.0, cap);
    // Metals have no diffuse term; the rest of the budget is the dielectric's diffuse.
    t.k_diffuse = (1.0 - m) * (1.0 - t.k_ambient - t.k_specular);
    return t;
}

}  // namespace gbr
