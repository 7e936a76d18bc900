// The shading model of SPEC 4 in double: the mirror of shaders/common/shading.glsl, function
// for function, in the same order and under the same names, so the two can be read side by
// side. The only differences are the ones of the language: the GLSL reads its lights and
// materials from buffers by index, this reads them from ShadingScene and Material (as a
// ShadingMaterial); the GLSL works in shading space (view axes, an origin near the visible
// geometry), this in world space (double keeps far-away scenes precise, 4.3); the GLSL compiles out light types and specular that a scene lacks, this always evaluates them
// (an absent type contributes nothing either way).
#pragma once

#include "scene/scene.h"
#include "util/shading_constants.h"

#include <glm/glm.hpp>

#include <array>
#include <vector>

namespace gbr::reference {

// The constants both sides use (kUseExponent, kMinAttenuation, kOnThePoint, ...) come from
// util/shading_constants.h, from which the GLSL's are generated.

// GpuLight in double: a Scene light with its cone as 1 - cos, computed once.
struct ShadingLight {
    glm::dvec3 position{0.0};   // point, spot
    double range = 0.0;         // 0 = no window
    glm::dvec3 direction{0.0, -1.0, 0.0};  // unit direction of travel (directional, spot)
    double one_minus_cos_cutoff = 1.0;     // spot
    glm::dvec3 intensity{1.0};
    double exponent = 1.0;      // spot
    glm::dvec3 attenuation{1.0, 0.0, 1.0};  // (a, b, c)
    double one_minus_cos_inner = kUseExponent;  // spot: smooth cone, or kUseExponent
    bool casts_shadow = false;  // SPEC 4.5 (the GLSL's extras.x >= 0: a shadow map)
};

// The lights in the order the GL light buffer holds them: one run per kind, in kLightKinds'
// order (light_ends are the ends of the runs, as u_light_ranges), so sums round alike.
struct ShadingScene {
    std::vector<ShadingLight> lights;
    std::array<unsigned, kLightKindCount> light_ends{};
    unsigned begin(LightType kind) const { return kindIndex(kind) == 0 ? 0u : light_ends[kindIndex(kind) - 1]; }
    unsigned end(LightType kind) const { return light_ends[kindIndex(kind)]; }
    LightType kindAt(unsigned index) const;  // the kind whose run holds light `index`
    glm::dvec3 ambient{0.0};
    double environment = 0.0;  // I_env for metals (Scene::environment); 0 = none
    double cutoff = 0.0;  // EPS of 4.4; 0 = exact
    glm::dvec3 eye{0.0};  // the camera position, e of 4.1's on-the-point rule
};

ShadingLight prepareLight(const Light& light);
ShadingScene prepareShadingScene(const Scene& scene, double cutoff);

// A surface point ready to be lit: position, unit shading normal (already facing the viewer
// for double-sided materials), unit direction towards the eye, and its material.
struct Surface {
    glm::dvec3 position{0.0};
    glm::dvec3 normal{0.0, 1.0, 0.0};
    glm::dvec3 to_eye{0.0, 1.0, 0.0};
    glm::dvec3 diffuse_color{1.0};  // C_dif = colour x texture x vertex colour
    glm::dvec3 emission{0.0};       // material emission x emissive texture
    const Material* material = nullptr;
    glm::dvec2 metallic_roughness{0.0, 1.0};  // glTF factors x texture, where the material samples one
};

// GpuMaterial in double: the Phong parameters the light loop reads.
struct ShadingMaterial {
    glm::dvec3 specular_color{1.0};
    double k_ambient = 0.1;
    double k_diffuse = 0.6;
    double k_specular = 0.3;
    double shininess = 12.0;
    bool toon = false;
    double toon_bands = 4.0;
};

// The material's parameters for s, with its Phong terms derived from the hit's metallic and
// roughness where the material samples a metallicRoughness texture (scene/metallic_roughness.h).
ShadingMaterial surfaceMaterial(const Surface& s);

// The four terms of 4.2, kept apart for `gbr dump`; their sum is the pixel. `shadowed` is the
// dump's channel of SPEC 7: the shadow-casting lights that reach the point (I_e > 0) but are
// occluded (V < 0.5). (The GLSL struct gets it with the GL shadow maps.)
struct LightingTerms {
    glm::dvec3 ambient{0.0};
    glm::dvec3 diffuse{0.0};
    glm::dvec3 specular{0.0};
    glm::dvec3 emission{0.0};
    int shadowed = 0;
};

// V_L of SPEC 4.5 at one shaded point, for a light that casts shadows: the reference traces a
// shadow ray (reference/shadow_rays.h); NoShadows (every light visible) is what a caller
// without geometry passes. The GLSL side reads V from the light's shadow map.
class ShadowQuery {
public:
    virtual double visibility(const ShadingLight& light, LightType kind, const glm::dvec3& p) const = 0;

protected:
    ~ShadowQuery() = default;
};
class NoShadows final : public ShadowQuery {
public:
    double visibility(const ShadingLight&, LightType, const glm::dvec3&) const override { return 1.0; }
};
inline constexpr NoShadows kNoShadows{};

// |p - e| of 4.1's on-the-point rule.
double distanceFromEye(const glm::dvec3& p, const glm::dvec3& eye);
// intensity x factor saturated at the largest double (a 1e300 light over 1e-8 would be Inf),
// so a later zero factor still gives exactly zero.
glm::dvec3 saturatedProduct(const glm::dvec3& intensity, const glm::dvec3& factor);
// 1 - max(dot(a, b), 0) for unit a and b, as |a - b|^2 / 2 (precise for small angles).
double oneMinusCosBetween(const glm::dvec3& a, const glm::dvec3& b);
// log(1 - v) for v in [0, 1): std::log1p(-v) (the GLSL spells it out).
double logOfOneMinus(double v);
// (1 - v)^e for v in [0, 1], with x^0 = 1 for every x >= 0 and 0^e = 0 otherwise (4.3).
double powOfOneMinus(double v, double e);
// 1 / D(d) with D(d) = max(a + b d + c d^2, 1e-8).
double distanceFalloff(const glm::dvec3& abc, double d);
// w(d) = clamp(1 - (d / range)^4, 0, 1); range 0 means no window.
double rangeWindow(double range, double d);
// The cone factor of a spot light for unit direction of travel l, in 1 - cos throughout.
double spotCone(const ShadingLight& light, const glm::dvec3& l);
// 4.1: a light at distance d from p lies on it, within position precision.
// SPEC 4.1's precision of positions near p: kOnThePoint (1 + |p - e|).
double positionPrecision(const glm::dvec3& p, const glm::dvec3& eye);
bool lightOnThePoint(double d, const glm::dvec3& p, const glm::dvec3& eye);
// 4.2: a light within position precision of p's tangent plane (or behind it) adds nothing.
bool lightInThePlane(const glm::dvec3& from_light, const glm::dvec3& normal, const glm::dvec3& p,
                     const glm::dvec3& eye);
// Direction of travel from the light to p; d = 0 (on the point) shines down the normal.
glm::dvec3 travelDirection(const glm::dvec3& from_light, double d, const glm::dvec3& normal);
// 4.5: V_L at s for a light whose I_e at s is `reaches` (> 0) or not; 1 for a light that casts
// no shadow, and for one that does not reach s (its terms are zero anyway: no ray is traced).
// Counts the light in terms.shadowed where it reaches s and V < 0.5 (SPEC 7).
double lightVisibility(const ShadingLight& light, LightType kind, const Surface& s, bool reaches,
                       const ShadowQuery& shadows, LightingTerms& terms);
// 4.2 for one light of intensity I travelling along l, scaled by `scale` (1 / D, the range
// window, the cone and the visibility V).
void addDirectLight(const glm::dvec3& l, const glm::dvec3& intensity, double scale,
                    const Surface& s, const ShadingMaterial& m, LightingTerms& terms);
// A directional light (its direction of travel and intensity, times V).
void addDirectionalLight(const ShadingLight& light, const Surface& s, const ShadingMaterial& m,
                         const ShadowQuery& shadows, LightingTerms& terms);
// A light of a positioned kind (point, spot: LightKind::positioned) at its position.
void addLocalLight(const ShadingLight& light, LightType kind, const Surface& s, const ShadingMaterial& m,
                   const ShadingScene& scene, const ShadowQuery& shadows, LightingTerms& terms);
// Light `index` of scene.lights, its kind given by the run it lies in (ShadingScene::kindAt).
void addLight(unsigned index, const Surface& s, const ShadingMaterial& m, const ShadingScene& scene,
              const ShadowQuery& shadows, LightingTerms& terms);
// The default rig's environment reflected by a metal, m I_env C_dif (docs/gltf.md).
glm::dvec3 environmentTerm(const Surface& s, double environment);
// Ambient (with environmentTerm) and emission: the terms that need no light (never shadowed:
// 4.5).
LightingTerms unlitTerms(const Surface& s, const ShadingMaterial& m, const glm::dvec3& ambient,
                         double environment);
// Every light of the scene, each shadow-casting one times its V from `shadows`.
LightingTerms shadeAllLights(const Surface& s, const ShadingScene& scene,
                             const ShadowQuery& shadows = kNoShadows);
glm::dvec3 totalRadiance(const LightingTerms& t);
// Saturates to the largest finite float so no pixel is ever Inf; NaN is mapped to 0.
glm::dvec3 finiteRadiance(const glm::dvec3& c);

}  // namespace gbr::reference
