// Building the shading inputs of a rasterised fragment: the geometry pass stores them in the
// G-buffer, the forward paths shade them at once. One copy, so both see the same surface.
//
// Variant defines: GBR_HAS_TEXTURES (base colour textures are sampled),
// GBR_HAS_METALLIC_ROUGHNESS_TEXTURE (glTF metallicRoughness textures are sampled).

in vec3 v_position;  // shading space (view axes, origin near the geometry)
in vec3 v_normal;    // view space, not normalised
in vec4 v_tangent;   // view space tangent, w = handedness x sign(det)
in vec2 v_uv0;
in vec2 v_uv1;
in vec4 v_color;

uniform uint u_material;       // index into the material table
uniform vec4 u_base_color;     // rgb material colour, a opacity
uniform int u_double_sided;    // 1: flip the normal to face the viewer
uniform float u_alpha_cutoff;  // alpha-masked materials: discard below; < 0: no mask
uniform int u_base_texture_uv; // -1: no base texture; else the UV set it uses
uniform mat3 u_base_uv_transform; // KHR_texture_transform of the base texture (else identity)

uniform int u_normal_texture_uv;   // -1: no normal map; else the UV set it uses
uniform mat3 u_normal_uv_transform;
uniform float u_normal_scale;
uniform int u_emissive_texture_uv; // -1: no emissive texture; else the UV set it uses
uniform mat3 u_emissive_uv_transform;
uniform int u_metallic_roughness_texture_uv; // -1: no metallicRoughness texture; else its UV set
uniform mat3 u_metallic_roughness_uv_transform;

#ifdef GBR_HAS_TEXTURES
layout(binding = GBR_UNIT_BASE_TEXTURE) uniform sampler2D u_base_texture;
#endif
#ifdef GBR_HAS_EMISSIVE_TEXTURE
layout(binding = GBR_UNIT_EMISSIVE_TEXTURE) uniform sampler2D u_emissive_texture;
#endif
#ifdef GBR_HAS_METALLIC_ROUGHNESS_TEXTURE
layout(binding = GBR_UNIT_METALLIC_ROUGHNESS_TEXTURE) uniform sampler2D u_metallic_roughness_texture;
#endif
// Whether a vector of this squared length can be normalised: not (nearly) zero, and finite
// (a NaN or infinite vertex normal or tangent must fall back like a zero one, SPEC 4.3).
bool usableSquaredLength(float length2) {
    return !isnan(length2) && !isinf(length2) && length2 >= GBR_MIN_SQUARED_LENGTH;
}

#ifdef GBR_HAS_NORMAL_MAP
layout(binding = GBR_UNIT_NORMAL_TEXTURE) uniform sampler2D u_normal_texture;

// The tangent-space normal map applied to unit normal n (glTF: scaled xy, bitangent
// w * cross(n, t)); a surface without usable tangents (zero, NaN or infinite) keeps n.
vec3 applyNormalMap(vec3 n) {
    if (u_normal_texture_uv < 0) return n;
    vec3 t = v_tangent.xyz - dot(v_tangent.xyz, n) * n;  // Gram-Schmidt against n
    if (!usableSquaredLength(dot(t, t))) return n;
    t = normalize(t);
    vec3 b = (v_tangent.w < 0.0 ? -1.0 : 1.0) * cross(n, t);
    vec2 uv = u_normal_texture_uv == 0 ? v_uv0 : v_uv1;
    vec3 m = texture(u_normal_texture, (u_normal_uv_transform * vec3(uv, 1.0)).xy).rgb * 2.0 - 1.0;
    m.xy *= u_normal_scale;
    vec3 perturbed = t * m.x + b * m.y + n * m.z;
    return dot(perturbed, perturbed) < GBR_MIN_SQUARED_LENGTH ? n : normalize(perturbed);
}
#endif

// The unit shading normal of 4.3: the interpolated normal, else (zero, NaN or infinite) the
// geometric normal, else the direction to the eye; flipped towards the viewer for
// double-sided materials.
vec3 shadingNormal(vec3 to_eye) {
    vec3 n = v_normal;
    if (!usableSquaredLength(dot(n, n))) {
        // cross(dFdx, dFdy) faces the viewer; the winding normal of a back face does not.
        n = cross(dFdx(v_position), dFdy(v_position));
        if (!gl_FrontFacing) n = -n;
        if (!usableSquaredLength(dot(n, n))) n = to_eye;
    }
    n = normalize(n);
#ifdef GBR_HAS_NORMAL_MAP
    n = applyNormalMap(n);
#endif
    if (u_double_sided == 1 && dot(n, to_eye) < 0.0) n = -n;
    return n;
}

// C_dif with its alpha (material x texture x vertex colour).
vec4 diffuseColorAndAlpha() {
    vec4 c = u_base_color * v_color;
#ifdef GBR_HAS_TEXTURES
    if (u_base_texture_uv >= 0) {
        vec2 uv = u_base_texture_uv == 0 ? v_uv0 : v_uv1;
        c *= texture(u_base_texture, (u_base_uv_transform * vec3(uv, 1.0)).xy);
    }
#endif
    return c;
}

// Emission x emissive texture.
vec3 surfaceEmission() {
    vec3 e = materialAt(u_material).emission_toon_bands.rgb;
#ifdef GBR_HAS_EMISSIVE_TEXTURE
    if (u_emissive_texture_uv >= 0) {
        vec2 uv = u_emissive_texture_uv == 0 ? v_uv0 : v_uv1;
        e *= texture(u_emissive_texture, (u_emissive_uv_transform * vec3(uv, 1.0)).xy).rgb;
    }
#endif
    return e;
}

// glTF metallic and roughness: the material's factors, times the metallicRoughness texture's
// blue and green (linear) where it has one.
vec2 surfaceMetallicRoughness() {
    vec2 mr = materialAt(u_material).metallic_roughness.xy;
#ifdef GBR_HAS_METALLIC_ROUGHNESS_TEXTURE
    if (u_metallic_roughness_texture_uv >= 0) {
        vec2 uv = u_metallic_roughness_texture_uv == 0 ? v_uv0 : v_uv1;
        mr *= texture(u_metallic_roughness_texture, (u_metallic_roughness_uv_transform * vec3(uv, 1.0)).xy).bg;
    }
#endif
    return clamp(mr, 0.0, 1.0);
}

// The surface at this fragment; discards fragments an alpha mask removes.
Surface rasterSurface() {
    vec4 color = diffuseColorAndAlpha();
    if (color.a < u_alpha_cutoff) discard;
    Surface s;
    s.position = v_position;
    s.to_eye = directionToEye(v_position);
    s.normal = shadingNormal(s.to_eye);
    s.diffuse_color = color.rgb;
    s.emission = surfaceEmission();
    s.material = u_material;
    s.metallic_roughness = surfaceMetallicRoughness();
    return s;
}
