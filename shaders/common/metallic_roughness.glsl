// glTF metallic-roughness to Phong, per pixel: the float mirror of
// engine/scene/metallic_roughness.cpp (docs/gltf.md has the formulas and why). A material
// whose metallicRoughness texture is sampled per pixel (GpuMaterial.metallic_roughness.z = 1)
// gets its C_spec, k_diffuse, k_specular and shininess from the pixel's C_dif, metallic and
// roughness instead of the table's values (which hold the rule applied to the texture's mean).
// Needs common/scene_data.glsl (GpuMaterial) and common/shading.glsl (the generated constants
// GBR_DIELECTRIC_F0, GBR_MIN_ROUGHNESS_ALPHA, GBR_MAX_ROUGHNESS_SHININESS).

// `m` with the terms of the rule for base colour `base` (what a metal reflects: the pixel's
// C_dif), metallic and roughness; k_ambient stays the table's (the rule's constant 0.1).
GpuMaterial withMetallicRoughness(GpuMaterial m, vec3 base, vec2 metallic_roughness) {
    vec3 b = clamp(base, 0.0, 1.0);
    float metallic = clamp(metallic_roughness.x, 0.0, 1.0);
    float roughness = clamp(metallic_roughness.y, 0.0, 1.0);
    vec3 f0 = mix(vec3(GBR_DIELECTRIC_F0), b, metallic);
    float e = max(f0.r, max(f0.g, f0.b));
    vec3 specular_color = e > 0.0 ? clamp(f0 / e, 0.0, 1.0) : vec3(1.0);
    float alpha = max(roughness * roughness, GBR_MIN_ROUGHNESS_ALPHA);
    float shininess = clamp((2.0 / (alpha * alpha) - 2.0) / 4.0, 1.0, GBR_MAX_ROUGHNESS_SHININESS);
    float k_ambient = m.specular_color_k_ambient.w;
    float cap = (1.0 - k_ambient) * (1.0 / 3.0 + (2.0 / 3.0) * metallic);
    float k_specular = min(e * (shininess + 2.0) / 2.0, cap);
    float k_diffuse = (1.0 - metallic) * (1.0 - k_ambient - k_specular);
    m.specular_color_k_ambient.rgb = specular_color;
    m.k_diffuse_specular_shininess_model.xyz = vec3(k_diffuse, k_specular, shininess);
    return m;
}
