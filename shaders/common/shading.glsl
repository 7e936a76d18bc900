// The shading model of SPEC 4, the one GLSL copy used by every pass that lights a surface.
// engine/reference/shading.cpp implements the same equations in double, function for
// function and in the same order, so the two can be read side by side.
//
// Everything is in shading space: view space's axes, an origin near the visible geometry
// (chosen per frame on the CPU), the eye at u_eye. Lighting relative to an origin near what
// it lights keeps the precision of scenes far from the world origin and of cameras far from
// their scene (4.3).
//
// The numerics of 4.3, in short: every product that can overflow is one multiplication of the
// light's intensity by a finite factor, saturated at the largest float, so a zero factor
// gives an exact zero and an overflow gives FLT_MAX, never inf * 0 = NaN; cones and powers
// work on 1 - cos, computed from the vectors themselves, never on a cos that rounds to 1.
//
// Variant defines (from ShaderFeatures, engine/frame/shader_variant.h): GBR_HAS_DIRECTIONAL,
// GBR_HAS_POINT, GBR_HAS_SPOT, GBR_HAS_SPECULAR, GBR_HAS_TOON,
// GBR_HAS_METALLIC_ROUGHNESS_TEXTURE, GBR_HAS_SHADOWS, GBR_HAS_UNSHADOWED.
//
// The constants shared with the C++ (GBR_USE_EXPONENT, GBR_MIN_ATTENUATION,
// GBR_MIN_SQUARED_LENGTH, GBR_MAX_FLOAT, GBR_ON_THE_POINT, GBR_MIN_COS_INCIDENCE,
// GBR_MIN_SMOOTH_CONE_WIDTH, GBR_OCT_SCALE) are generated from engine/util/shading_constants.h,
// which says what each one means.
#include "generated/shading_constants.glsl"

// A surface point ready to be lit: position, unit shading normal (already facing the viewer
// for double-sided materials), unit direction towards the eye, and its material.
struct Surface {
    vec3 position;
    vec3 normal;
    vec3 to_eye;
    vec3 diffuse_color;  // C_dif = colour x texture x vertex colour
    vec3 emission;       // material emission x emissive texture
    uint material;
    vec2 metallic_roughness;  // glTF factors x texture, where the material samples one
};

#include "common/metallic_roughness.glsl"

// The material table's entry for s, with its Phong terms derived from the pixel's metallic
// and roughness where the material samples a metallicRoughness texture. Every loop over
// lights starts from this, not from materialAt(s.material) directly.
GpuMaterial surfaceMaterial(Surface s) {
    GpuMaterial m = materialAt(s.material);
#ifdef GBR_HAS_METALLIC_ROUGHNESS_TEXTURE
    if (m.metallic_roughness.z == 1.0) m = withMetallicRoughness(m, s.diffuse_color, s.metallic_roughness);
#endif
    return m;
}

// The four terms of 4.2, kept apart for `gbr dump`; their sum is the pixel.
struct LightingTerms {
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    vec3 emission;
};

// v of 4.2 in shading space: orthographic cameras look along -z everywhere, perspective ones
// towards the eye at u_eye.
vec3 directionToEye(vec3 p) {
    return u_params.y == 1.0 ? vec3(0.0, 0.0, 1.0) : normalize(u_eye.xyz - p);
}

// |p - e| of 4.1's on-the-point rule, e the eye (the camera position, for orthographic
// cameras too).
float distanceFromEye(vec3 p) {
    return length(p - u_eye.xyz);
}

// intensity x factor for finite intensity and factor >= 0, saturated at the largest float:
// never Inf, so a later zero gives exactly zero, and where the true product overflows float
// the pixel gets FLT_MAX rather than losing the term (4.3). Every product that can overflow
// is formed here, with the intensity last, once all the finite factors are multiplied out.
vec3 saturatedProduct(vec3 intensity, vec3 factor) {
    return min(intensity * factor, vec3(GBR_MAX_FLOAT));
}

// 1 - max(dot(a, b), 0) for unit a and b, as |a - b|^2 / 2: for a small angle phi this is
// phi^2 / 2 to the relative precision of the vectors, where 1 - dot(a, b) rounds to 0 below
// phi ~ 3e-4 (0.02 degrees). A length error delta of a or b changes it only by
// delta (1 - cos phi) + delta^2 / 2, so it needs no renormalisation.
float oneMinusCosBetween(vec3 a, vec3 b) {
    vec3 diff = a - b;
    return min(0.5 * dot(diff, diff), 1.0);
}

// 2 atanh(s) = log((1 + s) / (1 - s)) for |s| <= 0.172: the odd series to s^11, whose first
// dropped term is below 5e-11 of the sum, far below float rounding.
float twoAtanhSeries(float s) {
    float s2 = s * s;
    return 2.0 * s * (1.0 + s2 * (1.0 / 3.0 + s2 * (1.0 / 5.0 + s2 * (1.0 / 7.0 +
                      s2 * (1.0 / 9.0 + s2 * (1.0 / 11.0))))));
}

// log(1 - v) for v in [0, 1) to a few float ulps relative, the log1p(-v) GLSL lacks. GLSL's
// log(1.0 - v) would keep only the absolute precision of 1 - v (6e-8), which pow(x, 1e4)
// multiplies by 1e4, and GL guarantees log only to 2^-21 absolute near 1. Near 1 the argument
// is reduced by 1 - v = (1 + s) / (1 - s), s = -v / (2 - v); below 1/sqrt(2) by the exponent.
//
// Both reductions share one series: llvmpipe executes both sides of a branch, so an early
// return for the first case would evaluate the series twice. The result is the same to the
// bit as choosing with a branch.
float logOfOneMinus(float v) {
    bool near_one = v <= 0.29289322;  // 1 - v >= 1/sqrt(2)
    int k;
    float m = frexp(1.0 - v, k);  // 1 - v = m 2^k, m in [0.5, 1): used only where v > 0.29
    if (m < 0.70710678) {
        m *= 2.0;
        k -= 1;
    }
    float series = twoAtanhSeries(near_one ? -v / (2.0 - v) : (m - 1.0) / (m + 1.0));
    return near_one ? series : float(k) * 0.69314718 + series;
}

// x^e for x = 1 - v, v in [0, 1] (the base already clamped to >= 0: 4.3), with x^0 = 1 for
// every x >= 0 (GLSL's pow is undefined for x = 0 when e <= 0) and 0^e = 0 otherwise.
// exp(e log1p(-v)) keeps the relative precision of v: the result is off by about e v times
// the relative rounding of v, against e times the absolute rounding of x (5e-4 at e = 1e4)
// for pow(x, e). v = 0 returns 1 without the exp: drivers may evaluate exp(e L) as
// exp2((e log2(e)) L), which for e above FLT_MAX / log2(e) is inf x 0 = NaN at L = 0
// (tests/gl/test_shading_parity.cpp found it on llvmpipe); for smaller e, exp(0) is 1 anyway.
float powOfOneMinus(float v, float e) {
    if (e == 0.0 || v == 0.0) return 1.0;
    if (v >= 1.0) return 0.0;
    return exp(e * logOfOneMinus(v));
}

// 1 / D(d) with D(d) = max(a + b d + c d^2, 1e-8): at most 1e8, so always finite.
float distanceFalloff(vec3 abc, float d) {
    return 1.0 / max(abc.x + abc.y * d + abc.z * d * d, GBR_MIN_ATTENUATION);
}

// w(d) = clamp(1 - (d / range)^4, 0, 1); range 0 means no window.
float rangeWindow(float range, float d) {
    if (range <= 0.0) return 1.0;
    float r = d / range;
    float r2 = r * r;
    return clamp(1.0 - r2 * r2, 0.0, 1.0);
}

// The cone factor of a spot light for unit direction of travel l, in 1 - cos throughout: the
// light carries 1 - cos(cutoff) and 1 - cos(inner), computed stably in double on the CPU, so
// cos_phi >= cos(cutoff) becomes 1 - cos_phi <= 1 - cos(cutoff), and cos(inner) - cos(cutoff)
// becomes (1 - cos(cutoff)) - (1 - cos(inner)).
float spotCone(GpuLight light, vec3 l) {
    float one_minus_cos_phi = oneMinusCosBetween(l, light.direction_one_minus_cos_cutoff.xyz);
    float one_minus_cos_cutoff = light.direction_one_minus_cos_cutoff.w;
    if (one_minus_cos_phi > one_minus_cos_cutoff) return 0.0;
    float one_minus_cos_inner = light.attenuation_one_minus_cos_inner.w;
    if (one_minus_cos_inner == GBR_USE_EXPONENT)
        return powOfOneMinus(one_minus_cos_phi, light.intensity_exponent.w);
    float t = clamp((one_minus_cos_cutoff - one_minus_cos_phi) /
                        max(GBR_MIN_SMOOTH_CONE_WIDTH, one_minus_cos_cutoff - one_minus_cos_inner), 0.0, 1.0);
    return t * t;
}

// The precision of positions near p (SPEC 4.1): 1e-6 (1 + |p - e|).
float positionPrecision(vec3 p) {
    return GBR_ON_THE_POINT * (1.0 + distanceFromEye(p));
}

// 4.1: a light within position precision of the shaded point lies on it.
bool lightOnThePoint(float d, vec3 p) {
    return d <= positionPrecision(p);
}

// 4.2's gate for a light in the surface's plane: a light whose height above the tangent plane
// of p, dot(L - p, n), is within position precision lies in the plane (or behind it) and adds
// nothing. Near such a light dot(-l, n) = height / d is rounding noise over d, as large as
// 1e-6 / d, whose sign the incidence gate alone would follow from pixel to pixel.
bool lightInThePlane(vec3 from_light, vec3 normal, vec3 p) {
    return dot(-from_light, normal) <= positionPrecision(p);
}

// Direction of travel from a light at distance d from p (d = 0: on the point, where it
// shines straight onto the surface, so normalize never sees zero).
vec3 travelDirection(vec3 from_light, float d, vec3 normal) {
    return d > 0.0 ? from_light / d : -normal;
}

#ifdef GBR_HAS_SHADOWS
// The shadow maps (passes/shadow_pass.h): one R32F 2D array of every map's layers, each map in
// the lower-left `size` x `size` texels of its layers, and per map a record of
// GBR_SHADOW_RECORD_VEC4S vec4s in a uniform block (engine/frame/shadow_plan.h, planShadowMaps):
//   0..2 the rows of the affine map from shading space to the light's space (the distances),
//   3: (kind, size, first layer, uv scale), 4: (texel footprint factor, comparisons per side,
//   near, 0). Kinds as ShadowMapKind. A uniform block, not a buffer texture: llvmpipe reads a
// block with plain loads, where each buffer-texture texel is a texture fetch of its own
// (docs/benchmarks.md, "Shadow maps: what a shadowed frame costs").
const int GBR_SHADOW_RECORD_VEC4S = 5;  // kShadowRecordVec4s
const int GBR_MAX_SHADOW_MAPS = 204;    // kMaxShadowMaps
layout(std140, binding = GBR_BINDING_SHADOW_RECORDS) uniform ShadowRecords {
    // Within each kind's run of the light table the casting lights come first
    // (lighting/light_list.h, LightList::casting_ends): lights [lightsBegin(k), this[k]) cast.
    uvec4 u_shadow_casting_ends;
    vec4 u_shadow_records[GBR_MAX_SHADOW_MAPS * GBR_SHADOW_RECORD_VEC4S];
};
uint castingEnd(uint kind) { return u_shadow_casting_ends[kind]; }
layout(binding = GBR_UNIT_SHADOW_MAPS) uniform sampler2DArray u_shadow_maps;
const float GBR_SHADOW_PERSPECTIVE = 0.0;
const float GBR_SHADOW_CUBE = 1.0;
const float GBR_SHADOW_ORTHOGRAPHIC = 2.0;

// `shadowed` of SPEC 7 for the dump: the lights with I_e > 0 whose V < 0.5 at this pixel.
uint g_shadowed_lights = 0u;

// A direction's face (0..5: +X -X +Y -Y +Z -Z) and its place on it in [0, 1]^2, by GL's table
// of major axes (GL 4.5 core, table 8.19): the texel frame/view.h's cubeFaceView drew it in.
vec2 cubeFaceCoordinates(vec3 d, out int face) {
    vec3 a = abs(d);
    float ma;
    vec2 sc_tc;
    if (a.x >= a.y && a.x >= a.z) {
        face = d.x >= 0.0 ? 0 : 1;
        ma = a.x;
        sc_tc = vec2(d.x >= 0.0 ? -d.z : d.z, -d.y);
    } else if (a.y >= a.z) {
        face = d.y >= 0.0 ? 2 : 3;
        ma = a.y;
        sc_tc = vec2(d.x, d.y >= 0.0 ? d.z : -d.z);
    } else {
        face = d.z >= 0.0 ? 4 : 5;
        ma = a.z;
        sc_tc = vec2(d.z >= 0.0 ? d.x : -d.x, -d.y);
    }
    return 0.5 * (sc_tc / ma + 1.0);
}

// V of one map at surface s for light travelling along l (docs/shadows.md, "Bias"): the
// receiver moves along its normal (turned towards the light) by half a texel's footprint at
// the receiver per (1 + kernel radius), and the comparison allows the depth a tilted plane
// spans across the kernel (the slope term). `hard` compares once (V is 0 or 1); `pcf` averages
// taps x taps comparisons centred on the receiver's texel.
float shadowMapVisibility(int map, Surface s, vec3 l) {
    int t = map * GBR_SHADOW_RECORD_VEC4S;
    vec4 row0 = u_shadow_records[t];
    vec4 row1 = u_shadow_records[t + 1];
    vec4 row2 = u_shadow_records[t + 2];
    vec4 info = u_shadow_records[t + 3];
    vec4 bias = u_shadow_records[t + 4];
    float kind = info.x;
    float size = info.y;
    float taps = bias.y;
    float radius = 0.5 * (taps - 1.0);
    vec3 n = s.normal;
    float cos_theta = dot(n, -l);
    if (cos_theta < 0.0) {
        n = -n;
        cos_theta = -cos_theta;
    }
    cos_theta = max(cos_theta, 0.01);  // tan(theta) at most 100 (89.4 degrees)
    float tan_theta = sqrt(max(1.0 - cos_theta * cos_theta, 0.0)) / cos_theta;
    vec4 p0 = vec4(s.position, 1.0);
    vec3 q0 = vec3(dot(row0, p0), dot(row1, p0), dot(row2, p0));
    vec3 aq = abs(q0);
    float axial = kind == GBR_SHADOW_PERSPECTIVE ? -q0.z
                : kind == GBR_SHADOW_CUBE        ? max(aq.x, max(aq.y, aq.z))
                                                 : 1.0;
    float footprint = bias.x * max(axial, 0.0);  // the texel's width at the receiver
    // The receiver moved along n, in the light's space: the transform is affine.
    vec3 q = q0 + (0.5 * (1.0 + radius) * footprint) * vec3(dot(row0.xyz, n), dot(row1.xyz, n), dot(row2.xyz, n));
    float distance = kind == GBR_SHADOW_ORTHOGRAPHIC ? -q.z : length(q);
    // The slope term, and the float rounding of the stored and the computed distance.
    float reference = distance - (radius + 0.7072) * footprint * tan_theta - 4e-6 * abs(distance);
    vec2 uv;
    int layer = int(info.z);
    if (kind == GBR_SHADOW_CUBE) {
        int face;
        uv = cubeFaceCoordinates(q, face);
        layer += face;
    } else {
        if (kind == GBR_SHADOW_PERSPECTIVE && q.z >= 0.0) return 1.0;  // behind a spot light: outside its cone
        uv = 0.5 * (q.xy * (kind == GBR_SHADOW_PERSPECTIVE ? info.w / -q.z : info.w) + 1.0);
    }
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return 1.0;  // outside the map
    ivec2 centre = ivec2(min(floor(uv * size), vec2(size - 1.0)));
    int r = int(radius);
    int last = int(size) - 1;
    float lit = 0.0;
    for (int j = -r; j <= r; ++j)
        for (int i = -r; i <= r; ++i) {
            ivec2 c = clamp(centre + ivec2(i, j), ivec2(0), ivec2(last));
            lit += reference <= texelFetch(u_shadow_maps, ivec3(c, layer), 0).r ? 1.0 : 0.0;
        }
    return lit / (taps * taps);
}
#endif

// V_L of SPEC 4.5 for a light travelling along l to s, `reaches` when its I_e > 0 there: the
// light record's extras.x names its shadow map (-1: none). Counts the occluded lights that
// reach into `shadowed` (SPEC 7). The reference (engine/reference/shading.cpp) traces exact
// shadow rays in its place.
//
// `may_cast` false (a constant at the loops over the lights that cast none) compiles the lookup
// out: llvmpipe runs both sides of a branch on its masked SIMD lanes, so a test of the map index
// alone would still pay for the lookup.
float lightVisibility(GpuLight light, Surface s, vec3 l, bool reaches, bool may_cast) {
#ifdef GBR_HAS_SHADOWS
    int map = int(light.extras.x);
    if (!may_cast || map < 0 || !reaches) return 1.0;
    float v = shadowMapVisibility(map, s, l);
    if (v < 0.5) ++g_shadowed_lights;
    return v;
#else
    return 1.0;
#endif
}

// 4.2 for one light of intensity I travelling along l, scaled by `scale` (1 / D, the range
// window, the cone and the visibility V: finite, at most 1e8). The diffuse factor f and the specular factor s
// become bands for the toon model.
void addDirectLight(vec3 l, vec3 intensity, float scale, Surface s, GpuMaterial m,
                    inout LightingTerms terms) {
    float n_dot_l = dot(-l, s.normal);
    if (n_dot_l <= GBR_MIN_COS_INCIDENCE) return;  // light behind (or in) the surface
    float f = n_dot_l;
#ifdef GBR_HAS_TOON
    bool toon = m.k_diffuse_specular_shininess_model.w == 1.0;
    float bands = m.emission_toon_bands.w;
    if (toon) f = ceil(f * bands) / bands;
#endif
    // The factors in the order of I k_d C f, the intensity moved last.
    terms.diffuse += saturatedProduct(
        intensity, (scale * m.k_diffuse_specular_shininess_model.x) * s.diffuse_color * f);
#ifdef GBR_HAS_SPECULAR
    vec3 r = l - 2.0 * dot(s.normal, l) * s.normal;
    float spec = powOfOneMinus(oneMinusCosBetween(r, s.to_eye),
                               m.k_diffuse_specular_shininess_model.z);
#ifdef GBR_HAS_TOON
    if (toon) spec = spec >= 0.5 ? 1.0 : 0.0;
#endif
    terms.specular += saturatedProduct(
        intensity, (scale * m.k_diffuse_specular_shininess_model.y) *
                       m.specular_color_k_ambient.rgb * spec);
#endif
}

// A light of a positioned kind (GBR_LIGHT_POINT, GBR_LIGHT_SPOT; a constant at every call
// but the light volumes', so each call compiles only its kind's factors).
void addLocalLight(GpuLight light, uint kind, Surface s, GpuMaterial m,
                   inout LightingTerms terms, bool may_cast) {
    vec3 from_light = s.position - light.position_range.xyz;
    float d = length(from_light);
    bool on_the_point = lightOnThePoint(d, s.position);
    if (on_the_point) d = 0.0;
#ifndef GBR_HAS_SHADOWS
    else if (lightInThePlane(from_light, s.normal, s.position)) return;
#endif
    float falloff = distanceFalloff(light.attenuation_one_minus_cos_inner.xyz, d);
    // 4.4: with a cutoff, the light is zero wherever max(intensity) / D(d) < EPS.
    vec3 intensity = light.intensity_exponent.rgb;
    float largest = max(intensity.r, max(intensity.g, intensity.b));
    if (falloff * largest < u_params.x) return;
    vec3 l = travelDirection(from_light, d, s.normal);
    float scale = falloff * rangeWindow(light.position_range.w, d);
    if (kind == GBR_LIGHT_SPOT) scale *= spotCone(light, l);
    float v = lightVisibility(light, s, l, scale * largest > 0.0, may_cast);
#ifdef GBR_HAS_SHADOWS
    // With shadows the in-plane gate follows the visibility, as in the reference: `shadowed`
    // counts every light with I_e > 0, whichever side of the surface it is on (SPEC 7).
    if (!on_the_point && lightInThePlane(from_light, s.normal, s.position)) return;
#endif
    addDirectLight(l, intensity, scale * v, s, m, terms);
}

// A light that may cast, whose map (if any) the lookup reads.
void addLocalLight(GpuLight light, uint kind, Surface s, GpuMaterial m, inout LightingTerms terms) {
    addLocalLight(light, kind, s, m, terms, true);
}

// A directional light: its direction of travel and intensity, times V.
void addDirectionalLight(GpuLight light, Surface s, GpuMaterial m, inout LightingTerms terms, bool may_cast) {
    vec3 l = light.direction_one_minus_cos_cutoff.xyz;
    vec3 intensity = light.intensity_exponent.rgb;
    addDirectLight(l, intensity,
                   lightVisibility(light, s, l, max(intensity.r, max(intensity.g, intensity.b)) > 0.0, may_cast),
                   s, m, terms);
}

void addDirectionalLight(GpuLight light, Surface s, GpuMaterial m, inout LightingTerms terms) {
    addDirectionalLight(light, s, m, terms, true);
}

// The directional lights [begin, end), all casting or none (`may_cast`, a constant).
void addDirectionalLights(uint begin, uint end, Surface s, GpuMaterial m, inout LightingTerms terms,
                          bool may_cast) {
    for (uint i = begin; i < end; ++i) addDirectionalLight(lightAt(i), s, m, terms, may_cast);
}

// 1 when p lies inside light `index`'s reach sphere, else 0: outside it the light adds exactly
// zero (the sphere holds every point where addLocalLight's own cutoff, range and cone tests
// can pass), so skipping it there changes no bit of the image.
uint insideReach(uint index, vec3 p) {
    vec4 sphere = lightReachAt(index);
    vec3 v = p - sphere.xyz;
    return uint(dot(v, v) <= sphere.w);
}

// insideReach of lights i .. i + 3 as bits 0 .. 3, lights from `end` on counting as 0: four
// tests written out, so that a loop over them takes a quarter of the iterations.
uint reachBits4(uint i, uint end, vec3 p) {
    return (i < end ? insideReach(i, p) : 0u) | (i + 1u < end ? insideReach(i + 1u, p) << 1 : 0u) |
           (i + 2u < end ? insideReach(i + 2u, p) << 2 : 0u) | (i + 3u < end ? insideReach(i + 3u, p) << 3 : 0u);
}

// Takes the lowest set bit of `reaching` (at least one is set) and returns its position.
uint takeLowestBit(inout uint reaching) {
    uint j = uint(findLSB(reaching));
    reaching &= reaching - 1u;
    return j;
}

// The lights of a positioned kind that reach s, in ascending order. llvmpipe runs both
// sides of every branch on masked SIMD lanes, so an early return saves no work; only a loop
// ends once all its lanes are done. So the lights are tested 32 at a time into a bit mask, a
// few operations each, and the full evaluation loops over the set bits: as often as the most
// lights reaching one lane of the group needs, instead of once per light.
//
// llvmpipe also ends a shader's loops after 65535 iterations in all. The plain form takes up
// to N / 32 + 2 N for N lights, safe to 32000 (ShaderFeatures::long_light_loops); beyond,
// GBR_LONG_LIGHT_LOOPS tests 4 lights and evaluates 2 an iteration, N / 32 + N / 4 + N / 2,
// safe to 84000 lights all reaching one pixel, at about 25% more time per pixel.
//
// Lights [begin, end) of the kind, all casting or none (`may_cast`, a constant): with shadows,
// each kind's casting lights come first in its run and get a loop of their own
// (addReachingLights), so the lights that cast none run no lookup.
void addReachingLightsIn(uint kind, uint begin, uint end, Surface s, GpuMaterial m, inout LightingTerms terms,
                         bool may_cast) {
    for (uint first = begin; first < end; first += 32u) {
        uint reaching = 0u;
#ifdef GBR_LONG_LIGHT_LOOPS
        for (uint j = 0u; j < 32u; j += 4u) reaching |= reachBits4(first + j, end, s.position) << j;
        while (reaching != 0u) {
            addLocalLight(lightAt(first + takeLowestBit(reaching)), kind, s, m, terms, may_cast);
            if (reaching != 0u) addLocalLight(lightAt(first + takeLowestBit(reaching)), kind, s, m, terms, may_cast);
        }
#else
        uint count = min(32u, end - first);
        for (uint j = 0u; j < count; ++j) reaching |= insideReach(first + j, s.position) << j;
        while (reaching != 0u) addLocalLight(lightAt(first + takeLowestBit(reaching)), kind, s, m, terms, may_cast);
#endif
    }
}

// A loop runs its body at least once on llvmpipe (masked, when no lane has work), so the split
// costs one evaluation per kind where a range is empty: only frames with lights that cast none
// (GBR_HAS_UNSHADOWED) split; where every light casts, one loop looks up every light.
void addReachingLights(uint kind, Surface s, GpuMaterial m, inout LightingTerms terms) {
#if defined(GBR_HAS_SHADOWS) && defined(GBR_HAS_UNSHADOWED)
    addReachingLightsIn(kind, lightsBegin(kind), castingEnd(kind), s, m, terms, true);
    addReachingLightsIn(kind, castingEnd(kind), lightsEnd(kind), s, m, terms, false);
#else  // without GBR_HAS_SHADOWS there is no lookup to compile in or out
    addReachingLightsIn(kind, lightsBegin(kind), lightsEnd(kind), s, m, terms, true);
#endif
}

#ifdef GBR_HAS_DIRECTIONAL
// Every directional light, the casting ones (first in the run) with the lookup.
void addDirectionalLightsOfKind(Surface s, GpuMaterial m, inout LightingTerms terms) {
#if defined(GBR_HAS_SHADOWS) && defined(GBR_HAS_UNSHADOWED)
    addDirectionalLights(lightsBegin(GBR_LIGHT_DIRECTIONAL), castingEnd(GBR_LIGHT_DIRECTIONAL), s, m, terms, true);
    addDirectionalLights(castingEnd(GBR_LIGHT_DIRECTIONAL), lightsEnd(GBR_LIGHT_DIRECTIONAL), s, m, terms, false);
#else  // without GBR_HAS_SHADOWS there is no lookup to compile in or out
    addDirectionalLights(lightsBegin(GBR_LIGHT_DIRECTIONAL), lightsEnd(GBR_LIGHT_DIRECTIONAL), s, m, terms, true);
#endif
}
#endif

// Lights [begin, end) of the light list, by type; a light-list strategy (tiled,
// clustered) calls addLight on the indices it kept.
void addLight(uint index, Surface s, GpuMaterial m, inout LightingTerms terms) {
    GpuLight light = lightAt(index);
#ifdef GBR_HAS_DIRECTIONAL
    if (index < lightsEnd(GBR_LIGHT_DIRECTIONAL)) {
        addDirectionalLight(light, s, m, terms);
        return;
    }
#endif
    addLocalLight(light, lightKindAt(index), s, m, terms);
}

// The default rig's environment reflected by a metal, m I_env C_dif; unlitTerms passes
// I_env = u_ambient.w (0 outside the rig; docs/gltf.md, "Metals under the rig").
vec3 environmentTerm(Surface s, float environment) {
    return saturatedProduct(vec3(environment), clamp(s.metallic_roughness.x, 0.0, 1.0) * s.diffuse_color);
}

// Ambient (with environmentTerm) and emission: the terms that need no light. The ambient is
// saturated first, as the light intensities are when the light list is packed.
LightingTerms unlitTerms(Surface s, GpuMaterial m) {
    LightingTerms terms;
    terms.ambient = saturatedProduct(min(u_ambient.rgb, vec3(GBR_MAX_FLOAT)),
                                     s.diffuse_color * m.specular_color_k_ambient.w);
    if (u_ambient.w > 0.0) terms.ambient += environmentTerm(s, u_ambient.w);
    terms.diffuse = vec3(0.0);
    terms.specular = vec3(0.0);
    terms.emission = s.emission;
    return terms;
}

// Every light of the scene, each type's loop compiled only when the scene has that type.
LightingTerms shadeAllLights(Surface s) {
    GpuMaterial m = surfaceMaterial(s);
    LightingTerms terms = unlitTerms(s, m);
#ifdef GBR_HAS_DIRECTIONAL
    addDirectionalLightsOfKind(s, m, terms);
#endif
#ifdef GBR_HAS_POINT
    addReachingLights(GBR_LIGHT_POINT, s, m, terms);
#endif
#ifdef GBR_HAS_SPOT
    addReachingLights(GBR_LIGHT_SPOT, s, m, terms);
#endif
    return terms;
}

vec3 totalRadiance(LightingTerms t) {
    return t.emission + t.ambient + t.diffuse + t.specular;
}

// Saturate to the largest finite float so no pixel is ever Inf (4.3): a sum of saturated
// terms may still overflow to +Inf. NaN cannot arise from the code above, but a NaN input is
// mapped to 0 rather than propagated.
vec3 finiteRadiance(vec3 c) {
    return vec3(isnan(c.r) ? 0.0 : min(c.r, GBR_MAX_FLOAT),
                isnan(c.g) ? 0.0 : min(c.g, GBR_MAX_FLOAT),
                isnan(c.b) ? 0.0 : min(c.b, GBR_MAX_FLOAT));
}
