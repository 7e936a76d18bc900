// The shading model of SPEC 4, the one GLSL copy used by every pass that lights a surface.
// engine/reference/shading.cpp implements the same equations in double, function for
// function and in the same order, so the two can be read side by side.
//
// Everything is in view space: the eye is at the origin, so v = normalize(-p). Lighting in
// camera-relative coordinates keeps the precision of scenes far from the world origin (4.3).
//
// Variant defines (from ShaderFlags): GBR_HAS_DIRECTIONAL, GBR_HAS_POINT, GBR_HAS_SPOT,
// GBR_HAS_SPECULAR, GBR_HAS_TOON.

const float GBR_USE_EXPONENT = 2.0;     // GpuLight.attenuation_cos_inner.w: no smooth cone
const float GBR_MIN_ATTENUATION = 1e-8; // D(d) floor of 4.1
const float GBR_MIN_SQUARED_LENGTH = 1e-30; // below this a vector is treated as zero (4.3)
// dot(-l, n) at or below this counts as "light behind the surface". SPEC 4.2's gate is at 0,
// but a light lying in the surface's plane gives dot(-l, n) = +-1e-8 after float rounding of
// view-space positions, and the gate then lets the full highlight through on one side (for
// shininess 0 it is k_s I). Below 1e-6 the diffuse term is below 1e-6 of its peak anyway.
const float GBR_MIN_COS_INCIDENCE = 1e-6;

// A surface point ready to be lit: position, unit shading normal (already facing the viewer
// for double-sided materials), unit direction towards the eye, and its material.
struct Surface {
    vec3 position;
    vec3 normal;
    vec3 to_eye;
    vec3 diffuse_color;  // C_dif = colour x texture x vertex colour
    vec3 emission;       // material emission x emissive texture
    uint material;
};

// The four terms of 4.2, kept apart for `gbr dump`; their sum is the pixel.
struct LightingTerms {
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    vec3 emission;
};

// v of 4.2 in view space: orthographic cameras look along -z everywhere, perspective ones
// towards the eye at the origin.
vec3 directionToEye(vec3 p) {
    return u_params.y == 1.0 ? vec3(0.0, 0.0, 1.0) : normalize(-p);
}

// x^e with the base clamped to >= 0 and x^0 = 1 for every x >= 0 (4.3); GLSL's pow is
// undefined for x = 0 when e <= 0.
float safePow(float x, float e) {
    if (e == 0.0) return 1.0;
    return x <= 0.0 ? 0.0 : pow(x, e);
}

// 1 / D(d) with D(d) = max(a + b d + c d^2, 1e-8).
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

// The cone factor of a spot light for unit direction of travel l.
float spotCone(GpuLight light, vec3 l) {
    float cos_phi = max(dot(l, light.direction_cos_cutoff.xyz), 0.0);
    float cos_cutoff = light.direction_cos_cutoff.w;
    if (cos_phi < cos_cutoff) return 0.0;
    float cos_inner = light.attenuation_cos_inner.w;
    if (cos_inner == GBR_USE_EXPONENT) return safePow(cos_phi, light.intensity_exponent.w);
    float t = clamp((cos_phi - cos_cutoff) / max(1e-3, cos_inner - cos_cutoff), 0.0, 1.0);
    return t * t;
}

// Direction of travel from a light at `light_position` to p. A light exactly on the surface
// has no direction; it then shines straight down the normal, so normalize never sees zero.
vec3 travelDirection(vec3 from_light, float d, vec3 normal) {
    return d * d > GBR_MIN_SQUARED_LENGTH ? from_light / d : -normal;
}

// 4.2 for one light with incident intensity I_e travelling along l. The diffuse factor
// f and the specular factor s become bands for the toon model.
void addDirectLight(vec3 l, vec3 incident, Surface s, GpuMaterial m,
                    inout LightingTerms terms) {
    float n_dot_l = dot(-l, s.normal);
    if (n_dot_l <= GBR_MIN_COS_INCIDENCE) return;  // light behind (or in) the surface
    float f = n_dot_l;
#ifdef GBR_HAS_TOON
    bool toon = m.k_diffuse_specular_shininess_model.w == 1.0;
    float bands = m.emission_toon_bands.w;
    if (toon) f = ceil(f * bands) / bands;
#endif
    terms.diffuse += incident * m.k_diffuse_specular_shininess_model.x * s.diffuse_color * f;
#ifdef GBR_HAS_SPECULAR
    vec3 r = l - 2.0 * dot(s.normal, l) * s.normal;
    float spec = safePow(max(dot(r, s.to_eye), 0.0), m.k_diffuse_specular_shininess_model.z);
#ifdef GBR_HAS_TOON
    if (toon) spec = spec >= 0.5 ? 1.0 : 0.0;
#endif
    terms.specular += incident * m.k_diffuse_specular_shininess_model.y *
                      m.specular_color_k_ambient.rgb * spec;
#endif
}

void addPointOrSpot(GpuLight light, bool spot, Surface s, GpuMaterial m,
                    inout LightingTerms terms) {
    vec3 from_light = s.position - light.position_range.xyz;
    float d = length(from_light);
    float falloff = distanceFalloff(light.attenuation_cos_inner.xyz, d);
    // 4.4: with a cutoff, the light is zero wherever max(intensity) / D(d) < EPS.
    vec3 intensity = light.intensity_exponent.rgb;
    if (falloff * max(intensity.r, max(intensity.g, intensity.b)) < u_params.x) return;
    vec3 l = travelDirection(from_light, d, s.normal);
    vec3 incident = intensity * (falloff * rangeWindow(light.position_range.w, d));
    if (spot) incident *= spotCone(light, l);
    addDirectLight(l, incident, s, m, terms);
}

// Lights u_lights[begin, end) of the light list, by type; a light-list strategy (tiled,
// clustered) calls addLight on the indices it kept.
void addLight(uint index, Surface s, GpuMaterial m, inout LightingTerms terms) {
    GpuLight light = u_lights[index];
#ifdef GBR_HAS_DIRECTIONAL
    if (index < u_light_ranges.x) {
        addDirectLight(light.direction_cos_cutoff.xyz, light.intensity_exponent.rgb, s, m, terms);
        return;
    }
#endif
    addPointOrSpot(light, index >= u_light_ranges.y, s, m, terms);
}

// Ambient and emission: the terms that need no light.
LightingTerms unlitTerms(Surface s, GpuMaterial m) {
    LightingTerms terms;
    terms.ambient = u_ambient.rgb * m.specular_color_k_ambient.w * s.diffuse_color;
    terms.diffuse = vec3(0.0);
    terms.specular = vec3(0.0);
    terms.emission = s.emission;
    return terms;
}

// Every light of the scene, each type's loop compiled only when the scene has that type.
LightingTerms shadeAllLights(Surface s) {
    GpuMaterial m = u_materials[s.material];
    LightingTerms terms = unlitTerms(s, m);
#ifdef GBR_HAS_DIRECTIONAL
    for (uint i = 0u; i < u_light_ranges.x; ++i)
        addDirectLight(u_lights[i].direction_cos_cutoff.xyz, u_lights[i].intensity_exponent.rgb,
                       s, m, terms);
#endif
#ifdef GBR_HAS_POINT
    for (uint i = u_light_ranges.x; i < u_light_ranges.y; ++i)
        addPointOrSpot(u_lights[i], false, s, m, terms);
#endif
#ifdef GBR_HAS_SPOT
    for (uint i = u_light_ranges.y; i < u_light_ranges.z; ++i)
        addPointOrSpot(u_lights[i], true, s, m, terms);
#endif
    return terms;
}

vec3 totalRadiance(LightingTerms t) {
    return t.emission + t.ambient + t.diffuse + t.specular;
}

// Saturate to the largest finite float so no pixel is ever Inf (4.3); NaN cannot arise from
// the code above, but a NaN input is mapped to 0 rather than propagated.
vec3 finiteRadiance(vec3 c) {
    const float kMaxFloat = 3.4028234e38;
    return vec3(isnan(c.r) ? 0.0 : min(c.r, kMaxFloat),
                isnan(c.g) ? 0.0 : min(c.g, kMaxFloat),
                isnan(c.b) ? 0.0 : min(c.b, kMaxFloat));
}
