// Read side by side with shaders/common/shading.glsl: same functions, same order.
#include "reference/shading.h"

#include "scene/metallic_roughness.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gbr::reference {

ShadingLight prepareLight(const Light& light) {
    ShadingLight g;
    g.position = light.position;
    g.range = light.range.value_or(0.0);
    const double len2 = glm::dot(light.direction, light.direction);
    g.direction = len2 > kMinSquaredLength ? light.direction / std::sqrt(len2)
                                           : glm::dvec3(0.0, -1.0, 0.0);
    g.one_minus_cos_cutoff = oneMinusCosDegrees(light.cutoff_deg);
    g.intensity = light.intensity;
    g.exponent = light.exponent;
    g.attenuation = light.attenuation;
    g.one_minus_cos_inner = light.inner_deg ? oneMinusCosDegrees(*light.inner_deg) : kUseExponent;
    g.casts_shadow = light.shadow.casts;
    return g;
}

ShadingScene prepareShadingScene(const Scene& scene, double cutoff) {
    ShadingScene out;
    out.ambient = scene.ambient;
    out.environment = scene.environment;
    out.cutoff = cutoff;
    out.eye = scene.camera.position;
    for (const LightKind& kind : kLightKinds) {
        for (const Light& light : scene.lights)
            if (light.type == kind.type) out.lights.push_back(prepareLight(light));
        out.light_ends[kindIndex(kind.type)] = unsigned(out.lights.size());
    }
    return out;
}

LightType ShadingScene::kindAt(unsigned index) const {
    std::size_t k = 0;
    while (k + 1 < kLightKindCount && index >= light_ends[k]) ++k;
    return kLightKinds[k].type;
}

ShadingMaterial surfaceMaterial(const Surface& s) {
    const Material& material = *s.material;
    ShadingMaterial m;
    m.specular_color = material.specular_color;
    m.k_ambient = material.k_ambient;
    m.k_diffuse = material.k_diffuse;
    m.k_specular = material.k_specular;
    m.shininess = material.shininess;
    m.toon = material.model == ShadingModel::Toon;
    m.toon_bands = material.toon_bands;
    if (material.metallic_roughness_texture.valid()) {
        const PhongTerms t =
            phongFromMetallicRoughness(s.diffuse_color, s.metallic_roughness.x, s.metallic_roughness.y);
        m.specular_color = t.specular_color;
        m.k_diffuse = t.k_diffuse;
        m.k_specular = t.k_specular;
        m.shininess = t.shininess;
    }
    return m;
}

double distanceFromEye(const glm::dvec3& p, const glm::dvec3& eye) {
    return glm::length(p - eye);
}

glm::dvec3 saturatedProduct(const glm::dvec3& intensity, const glm::dvec3& factor) {
    return glm::min(intensity * factor, glm::dvec3(std::numeric_limits<double>::max()));
}

double oneMinusCosBetween(const glm::dvec3& a, const glm::dvec3& b) {
    const glm::dvec3 diff = a - b;
    return std::min(0.5 * glm::dot(diff, diff), 1.0);
}

double logOfOneMinus(double v) { return std::log1p(-v); }

double powOfOneMinus(double v, double e) {
    if (e == 0.0 || v == 0.0) return 1.0;
    if (v >= 1.0) return 0.0;
    return std::exp(e * logOfOneMinus(v));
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
    const double one_minus_cos_phi = oneMinusCosBetween(l, light.direction);
    const double one_minus_cos_cutoff = light.one_minus_cos_cutoff;
    if (one_minus_cos_phi > one_minus_cos_cutoff) return 0.0;
    const double one_minus_cos_inner = light.one_minus_cos_inner;
    if (one_minus_cos_inner == kUseExponent) return powOfOneMinus(one_minus_cos_phi, light.exponent);
    const double t = std::clamp((one_minus_cos_cutoff - one_minus_cos_phi) /
                                    std::max(kMinSmoothConeWidth, one_minus_cos_cutoff - one_minus_cos_inner),
                                0.0, 1.0);
    return t * t;
}

double positionPrecision(const glm::dvec3& p, const glm::dvec3& eye) {
    return kOnThePoint * (1.0 + distanceFromEye(p, eye));
}

bool lightOnThePoint(double d, const glm::dvec3& p, const glm::dvec3& eye) {
    return d <= positionPrecision(p, eye);
}

bool lightInThePlane(const glm::dvec3& from_light, const glm::dvec3& normal, const glm::dvec3& p,
                     const glm::dvec3& eye) {
    return glm::dot(-from_light, normal) <= positionPrecision(p, eye);
}

glm::dvec3 travelDirection(const glm::dvec3& from_light, double d, const glm::dvec3& normal) {
    return d > 0.0 ? from_light / d : -normal;
}

double lightVisibility(const ShadingLight& light, LightType kind, const Surface& s, bool reaches,
                       const ShadowQuery& shadows, LightingTerms& terms) {
    if (!light.casts_shadow || !reaches) return 1.0;
    const double v = shadows.visibility(light, kind, s.position);
    if (v < 0.5) ++terms.shadowed;
    return v;
}

void addDirectLight(const glm::dvec3& l, const glm::dvec3& intensity, double scale,
                    const Surface& s, const ShadingMaterial& m, LightingTerms& terms) {
    const double n_dot_l = glm::dot(-l, s.normal);
    if (n_dot_l <= kMinCosIncidence) return;  // light behind (or in) the surface: no diffuse, no highlight
    double f = n_dot_l;
    const bool toon = m.toon;
    const double bands = m.toon_bands;
    if (toon) f = std::ceil(f * bands) / bands;
    terms.diffuse += saturatedProduct(intensity, (scale * m.k_diffuse) * s.diffuse_color * f);
    const glm::dvec3 r = l - 2.0 * glm::dot(s.normal, l) * s.normal;
    double spec = powOfOneMinus(oneMinusCosBetween(r, s.to_eye), m.shininess);
    if (toon) spec = spec >= 0.5 ? 1.0 : 0.0;
    terms.specular +=
        saturatedProduct(intensity, (scale * m.k_specular) * m.specular_color * spec);
}

double largestChannel(const glm::dvec3& c) { return std::max(c.r, std::max(c.g, c.b)); }

void addDirectionalLight(const ShadingLight& light, const Surface& s, const ShadingMaterial& m,
                         const ShadowQuery& shadows, LightingTerms& terms) {
    const double v = lightVisibility(light, LightType::Directional, s, largestChannel(light.intensity) > 0.0,
                                     shadows, terms);
    addDirectLight(light.direction, light.intensity, v, s, m, terms);
}

// The GLSL returns for a light in (or behind) the surface's plane before its falloff; here
// that gate follows the visibility, because `shadowed` counts every light with I_e > 0,
// whichever side it is on (SPEC 7). The terms are the same either way.
void addLocalLight(const ShadingLight& light, LightType kind, const Surface& s, const ShadingMaterial& m,
                   const ShadingScene& scene, const ShadowQuery& shadows, LightingTerms& terms) {
    const glm::dvec3 from_light = s.position - light.position;
    double d = glm::length(from_light);
    const bool on_the_point = lightOnThePoint(d, s.position, scene.eye);
    if (on_the_point) d = 0.0;
    const double falloff = distanceFalloff(light.attenuation, d);
    // 4.4: with a cutoff, the light is zero wherever max(intensity) / D(d) < EPS.
    const glm::dvec3 intensity = light.intensity;
    if (falloff * largestChannel(intensity) < scene.cutoff) return;
    const glm::dvec3 l = travelDirection(from_light, d, s.normal);
    double scale = falloff * rangeWindow(light.range, d);
    if (kind == LightType::Spot) scale *= spotCone(light, l);
    const double v = lightVisibility(light, kind, s, scale * largestChannel(intensity) > 0.0, shadows, terms);
    if (!on_the_point && lightInThePlane(from_light, s.normal, s.position, scene.eye)) return;
    addDirectLight(l, intensity, scale * v, s, m, terms);
}

void addLight(unsigned index, const Surface& s, const ShadingMaterial& m, const ShadingScene& scene,
              const ShadowQuery& shadows, LightingTerms& terms) {
    const ShadingLight& light = scene.lights[index];
    const LightType kind = scene.kindAt(index);
    if (kind == LightType::Directional) {
        addDirectionalLight(light, s, m, shadows, terms);
        return;
    }
    addLocalLight(light, kind, s, m, scene, shadows, terms);
}

glm::dvec3 environmentTerm(const Surface& s, double environment) {
    return saturatedProduct(glm::dvec3(environment),
                            std::clamp(s.metallic_roughness.x, 0.0, 1.0) * s.diffuse_color);
}

LightingTerms unlitTerms(const Surface& s, const ShadingMaterial& m, const glm::dvec3& ambient,
                         double environment) {
    LightingTerms terms;
    terms.ambient = saturatedProduct(ambient, s.diffuse_color * m.k_ambient);
    if (environment > 0.0) terms.ambient += environmentTerm(s, environment);
    terms.diffuse = glm::dvec3(0.0);
    terms.specular = glm::dvec3(0.0);
    terms.emission = s.emission;
    return terms;
}

LightingTerms shadeAllLights(const Surface& s, const ShadingScene& scene, const ShadowQuery& shadows) {
    const ShadingMaterial m = surfaceMaterial(s);
    LightingTerms terms = unlitTerms(s, m, scene.ambient, scene.environment);
    for (unsigned i = scene.begin(LightType::Directional); i < scene.end(LightType::Directional); ++i)
        addDirectionalLight(scene.lights[i], s, m, shadows, terms);
    for (unsigned i = scene.begin(LightType::Point); i < scene.end(LightType::Point); ++i)
        addLocalLight(scene.lights[i], LightType::Point, s, m, scene, shadows, terms);
    for (unsigned i = scene.begin(LightType::Spot); i < scene.end(LightType::Spot); ++i)
        addLocalLight(scene.lights[i], LightType::Spot, s, m, scene, shadows, terms);
    return terms;
}

glm::dvec3 totalRadiance(const LightingTerms& t) {
    return t.emission + t.ambient + t.diffuse + t.specular;
}

glm::dvec3 finiteRadiance(const glm::dvec3& c) {
    auto finite = [](double x) { return std::isnan(x) ? 0.0 : std::min(x, kMaxFloat); };
    return {finite(c.r), finite(c.g), finite(c.b)};
}

}  // namespace gbr::reference
