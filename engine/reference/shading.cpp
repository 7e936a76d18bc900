// Read side by side with shaders/common/shading.glsl: same functions, same order.
#include "reference/shading.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace gbr::reference {

namespace {
double radians(double deg) { return deg * std::numbers::pi / 180.0; }
}  // namespace

ShadingLight prepareLight(const Light& light) {
    ShadingLight g;
    g.position = light.position;
    g.range = light.range.value_or(0.0);
    const double len2 = glm::dot(light.direction, light.direction);
    g.direction = len2 > kMinSquaredLength ? light.direction / std::sqrt(len2)
                                           : glm::dvec3(0.0, -1.0, 0.0);
    g.cos_cutoff = std::cos(radians(light.cutoff_deg));
    g.intensity = light.intensity;
    g.exponent = light.exponent;
    g.attenuation = light.attenuation;
    g.cos_inner = light.inner_deg ? std::cos(radians(*light.inner_deg)) : kUseExponent;
    return g;
}

ShadingScene prepareShadingScene(const Scene& scene, double cutoff) {
    ShadingScene out;
    out.ambient = scene.ambient;
    out.cutoff = cutoff;
    for (LightType type : {LightType::Directional, LightType::Point, LightType::Spot}) {
        for (const Light& light : scene.lights)
            if (light.type == type) out.lights.push_back(prepareLight(light));
        const auto end = unsigned(out.lights.size());
        if (type == LightType::Directional) out.light_ranges.x = end;
        if (type == LightType::Point) out.light_ranges.y = end;
        if (type == LightType::Spot) out.light_ranges.z = end;
    }
    return out;
}

double safePow(double x, double e) {
    if (e == 0.0) return 1.0;
    return x <= 0.0 ? 0.0 : std::pow(x, e);
}

double distanceFalloff(const glm::dvec3& abc, double d) {
    return 1.0 / std::max(abc.x + abc.y * d + abc.z * d * d, kMinAttenuation);
}

double rangeWindow(double range, double d) {
    if (range <= 0.0) return 1.0;
    const double r = d / range;
    const double r2 = r * r;
    return std::clamp(1.0 - r2 * r2, 0.0, 1.0);
}

double spotCone(const ShadingLight& light, const glm::dvec3& l) {
    const double cos_phi = std::max(glm::dot(l, light.direction), 0.0);
    const double cos_cutoff = light.cos_cutoff;
    if (cos_phi < cos_cutoff) return 0.0;
    const double cos_inner = light.cos_inner;
    if (cos_inner == kUseExponent) return safePow(cos_phi, light.exponent);
    const double t =
        std::clamp((cos_phi - cos_cutoff) / std::max(1e-3, cos_inner - cos_cutoff), 0.0, 1.0);
    return t * t;
}

glm::dvec3 travelDirection(const glm::dvec3& from_light, double d, const glm::dvec3& normal) {
    return d * d > kMinSquaredLength ? from_light / d : -normal;
}

void addDirectLight(const glm::dvec3& l, const glm::dvec3& incident, const Surface& s,
                    const Material& m, LightingTerms& terms) {
    const double n_dot_l = glm::dot(-l, s.normal);
    if (n_dot_l <= kMinCosIncidence) return;  // light behind (or in) the surface: no diffuse, no highlight
    double f = n_dot_l;
    const bool toon = m.model == ShadingModel::Toon;
    const double bands = m.toon_bands;
    if (toon) f = std::ceil(f * bands) / bands;
    terms.diffuse += incident * m.k_diffuse * s.diffuse_color * f;
    const glm::dvec3 r = l - 2.0 * glm::dot(s.normal, l) * s.normal;
    double spec = safePow(std::max(glm::dot(r, s.to_eye), 0.0), m.shininess);
    if (toon) spec = spec >= 0.5 ? 1.0 : 0.0;
    terms.specular += incident * m.k_specular * m.specular_color * spec;
}

void addPointOrSpot(const ShadingLight& light, bool spot, const Surface& s, const Material& m,
                    double cutoff, LightingTerms& terms) {
    const glm::dvec3 from_light = s.position - light.position;
    const double d = glm::length(from_light);
    const double falloff = distanceFalloff(light.attenuation, d);
    // 4.4: with a cutoff, the light is zero wherever max(intensity) / D(d) < EPS.
    const glm::dvec3 intensity = light.intensity;
    if (falloff * std::max(intensity.r, std::max(intensity.g, intensity.b)) < cutoff) return;
    const glm::dvec3 l = travelDirection(from_light, d, s.normal);
    glm::dvec3 incident = intensity * (falloff * rangeWindow(light.range, d));
    if (spot) incident *= spotCone(light, l);
    addDirectLight(l, incident, s, m, terms);
}

void addLight(unsigned index, const Surface& s, const Material& m, const ShadingScene& scene,
              LightingTerms& terms) {
    const ShadingLight& light = scene.lights[index];
    if (index < scene.light_ranges.x) {
        addDirectLight(light.direction, light.intensity, s, m, terms);
        return;
    }
    addPointOrSpot(light, index >= scene.light_ranges.y, s, m, scene.cutoff, terms);
}

LightingTerms unlitTerms(const Surface& s, const Material& m, const glm::dvec3& ambient) {
    LightingTerms terms;
    terms.ambient = ambient * m.k_ambient * s.diffuse_color;
    terms.diffuse = glm::dvec3(0.0);
    terms.specular = glm::dvec3(0.0);
    (void)m;
    terms.emission = s.emission;
    return terms;
}

LightingTerms shadeAllLights(const Surface& s, const ShadingScene& scene) {
    const Material& m = *s.material;
    LightingTerms terms = unlitTerms(s, m, scene.ambient);
    for (unsigned i = 0; i < scene.light_ranges.x; ++i)
        addDirectLight(scene.lights[i].direction, scene.lights[i].intensity, s, m, terms);
    for (unsigned i = scene.light_ranges.x; i < scene.light_ranges.y; ++i)
        addPointOrSpot(scene.lights[i], false, s, m, scene.cutoff, terms);
    for (unsigned i = scene.light_ranges.y; i < scene.light_ranges.z; ++i)
        addPointOrSpot(scene.lights[i], true, s, m, scene.cutoff, terms);
    return terms;
}

glm::dvec3 totalRadiance(const LightingTerms& t) {
    return t.emission + t.ambient + t.diffuse + t.specular;
}

glm::dvec3 finiteRadiance(const glm::dvec3& c) {
    static constexpr double kMaxFloat = std::numeric_limits<float>::max();
    auto finite = [](double x) { return std::isnan(x) ? 0.0 : std::min(x, kMaxFloat); };
    return {finite(c.r), finite(c.g), finite(c.b)};
}

}  // namespace gbr::reference
